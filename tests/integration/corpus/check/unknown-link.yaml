# One mistake: a writer-added test `verifies:` a clause that does not exist (5.3.99).
additional:
  requirements:
    - id: R-1
      title: Output latency
      statement: The delay from input to output shall not exceed 2 ms.
  tests:
    - id: T-1
      title: Latency test
      procedure: Step the rate table and time the output's response.
      verifies: [R-1, "5.3.99"]
      classes: [qualification]
