# One mistake: a test class that 6.1 does not define (`acceptence`).
requirements:
  input_rate_limits:
    ranges:
      - positive: 490 deg/s
        negative: -490 deg/s
tests:
  input_rate_limits:
    classes: [acceptence]
