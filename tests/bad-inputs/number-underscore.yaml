requirements:
  input_rate_limits:
    ranges:
      - positive: 1_000 deg/s
        negative: 490 deg/s
