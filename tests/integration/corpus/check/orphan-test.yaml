# One mistake: the 6.6.14 run-down time test is included but 5.3.8 is not stated.
requirements:
  input_rate_limits:
    ranges:
      - positive: 490 deg/s
        negative: -490 deg/s
tests:
  input_rate_limits:
    classes: [acceptance]
  run_down_time:
    classes: [qualification]
