# One mistake: the bias limit of 5.3.3.1.1 is given in volts, not as an angular rate.
requirements:
  drift_rate:
    bias:
      limit: 10 V
tests:
  drift_rate_series:
    bias:
      classes: [acceptance]
