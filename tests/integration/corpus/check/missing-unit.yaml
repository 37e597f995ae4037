# One mistake: the 5.3.1 positive limit is a bare number without its unit.
requirements:
  input_rate_limits:
    ranges:
      - positive: 490
        negative: -490 deg/s
tests:
  input_rate_limits:
    classes: [acceptance]
