# One mistake: a misspelt blank key (`postive` for `positive`) in 5.3.1; expect a did-you-mean.
requirements:
  input_rate_limits:
    ranges:
      - postive: 490 deg/s
        negative: -490 deg/s
tests:
  input_rate_limits:
    classes: [acceptance]
