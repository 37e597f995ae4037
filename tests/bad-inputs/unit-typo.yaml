requirements:
  input_rate_limits:
    ranges:
      - positive: 490 deg/sec
        negative: 490 dgr/s
