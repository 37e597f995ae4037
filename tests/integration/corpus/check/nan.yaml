# One mistake: the 5.3.3.2.a angle random walk limit is not a finite number.
requirements:
  drift_rate:
    random:
      angle_random_walk:
        limit: NaN deg/sqrt(h)
tests:
  drift_rate_series:
    random_drift:
      classes: [acceptance]
      angle_random_walk:
        classes: [acceptance]
