requirements:
  scale_factor:
    ranges:
      - nominal: 0.25 (deg/h)/count ± 0.3 %
