requirements:
  operating_temperature:
    value: 70 degC +- -2 degC
