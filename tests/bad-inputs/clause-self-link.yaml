requirements:
  input_rate_limits:
    ranges:
      - positive: 490 deg/s
        negative: 490 deg/s
tests:
  input_rate_limits:
    classes: [acceptance]
    verifies: ["6.6.10"]
