# One mistake: the 5.3.2.2.1 temperature range is written high .. low.
requirements:
  scale_factor:
    sensitivities:
      temperature:
        limit: 1500 ppm
        reference_temperature: 22.5 degC
        range: 85 .. -40 degC
tests:
  scale_factor_series:
    scale_factor:
      classes: [acceptance]
    sensitivities:
      temperature:
        classes: [qualification]
