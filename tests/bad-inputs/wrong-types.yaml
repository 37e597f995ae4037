document: [1, 2]
requirements: text
tests:
  input_rate_limits:
    classes: acceptance
gyro: 5
additional:
  requirements: {id: 3}
  tests: [1]
quality: [a]
requirements2: x
