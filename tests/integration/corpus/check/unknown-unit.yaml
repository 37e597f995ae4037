# One mistake: an unknown unit spelling (`dg/s`) for the 5.3.1 positive limit; expect a did-you-mean.
requirements:
  input_rate_limits:
    ranges:
      - positive: 490 dg/s
        negative: -490 deg/s
tests:
  input_rate_limits:
    classes: [acceptance]
