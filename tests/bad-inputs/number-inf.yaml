requirements:
  input_rate_limits:
    ranges:
      - positive: .inf
        negative: 490 deg/s
