requirements:
  input_rate_limits:
    ranges:
      - positive: 1e400
        negative: 490 deg/s
