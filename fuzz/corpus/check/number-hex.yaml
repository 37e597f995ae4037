requirements:
  input_rate_limits:
    ranges:
      - positive: 0x1F deg/s
        negative: 490 deg/s
