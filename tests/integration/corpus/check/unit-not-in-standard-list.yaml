# One finding, a warning: the 5.3.2.2.2 acceleration is in g, of the right kind but not the m/s^2 the
# standard lists there; the file still passes (exit 0).
requirements:
  scale_factor:
    sensitivities:
      acceleration:
        limit: 100 ppm
        acceleration: 10 g
tests:
  scale_factor_series:
    scale_factor:
      classes: [acceptance]
    sensitivities:
      acceleration:
        classes: [qualification]
