requirements:
  input_rate_limits:
    ranges:
      - positive: 77lsb7777777777d9
        negative: 490 deg/s
