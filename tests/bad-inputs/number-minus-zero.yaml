requirements:
  input_rate_limits:
    ranges:
      - positive: -0 deg/s
        negative: 490 deg/s
