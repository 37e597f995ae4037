# Writer-added ids must be a letter followed by letters, digits, `.`, `_` or `-`: a formula prefix,
# a leading digit and a space are each refused where they are written.
additional:
  requirements:
    - id: "=HYPERLINK(1)"
      title: Latency
      statement: The output delay shall not exceed 2 ms.
    - id: 7-R
      title: Warm-up
      statement: The gyro shall meet its limits 1 s after power is applied.
  tests:
    - id: T 1
      title: Latency test
      procedure: Step the table and time the response.
      verifies: ["=HYPERLINK(1)", 7-R]
