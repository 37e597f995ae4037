additional:
  requirements:
    - id: R-1
      title: Latency
      statement: The output delay shall not exceed 2 ms.
  tests:
    - id: T-1
      title: Latency test
      procedure: Step the table and time the response.
      verifies: [T-2]
    - id: T-2
      title: Latency repeat
      procedure: Repeat T-1.
      verifies: [T-1]
