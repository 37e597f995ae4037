requirements:
  input_rate_limits:
    ranges:
      - positive: .nan
        negative: 490 deg/s
