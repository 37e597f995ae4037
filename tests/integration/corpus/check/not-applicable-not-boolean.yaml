# One mistake: `applicable: no` is text under strict booleans, not false.
requirements:
  run_down_time:
    applicable: no
    reason: The resonator Q is too low for a useful run-down measurement.
tests:
  run_down_time:
    classes: [qualification]
