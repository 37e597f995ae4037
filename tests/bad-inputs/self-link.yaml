additional:
  requirements:
    - id: R-1
      title: Latency
      statement: The output delay shall not exceed 2 ms.
  tests:
    - id: T-1
      title: Latency test
      procedure: Step the table and time the response.
      verifies: [T-1]
