requirements:
  drift_rate:
    environmental:
      temperature_hysteresis:
        range: 85 degC .. -40 degC
