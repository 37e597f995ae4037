# One mistake: the 5.8.2 MTBF is infinite.
requirements:
  reliability:
    mtbf:
      minimum: inf h
tests:
  reliability:
    classes: [reliability]
