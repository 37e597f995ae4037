# Short lists of IEEE Std 1431-2004 that are not clauses.
standard: IEEE 1431-2004

# 6.2.1: the individual (acceptance) tests usually specified, as 6.6 ids, in the printed order.
acceptance_tests: ["6.6.1", "6.6.2.1", "6.6.2.2", "6.6.4", "6.6.5", "6.6.6", "6.6.7", "6.6.9.1", "6.6.9.2", "6.6.10", "6.6.11.1", "6.6.11.3", "6.6.12.1"]

# 6.1 a) to c), plus the sample tests of 6.2.2 (see notes.yaml).
test_classes:
  - {id: acceptance, title: Acceptance tests, clause: "6.2"}
  - {id: sample, title: Sample tests, clause: "6.2.2.2"}
  - {id: qualification, title: Qualification tests, clause: "6.3"}
  - {id: reliability, title: Reliability tests, clause: "6.4"}

# 8.3: the model equation forms, by output type. Every form shares [I + D][1 + 1e-6 eK]^-1 on the
# right-hand side; S0 times the output (the left-hand side) is the indicated rate.
model_forms:
  - {output: analog, symbol: Vo, output_unit: V, s0_unit: "(deg/h)/V", extra_terms: []}
  - {output: digital, symbol: Vd, output_unit: LSB, s0_unit: "(deg/h)/LSB", extra_terms: []}
  - {output: frequency, symbol: F, output_unit: Hz, s0_unit: "(deg/h)/Hz", extra_terms: []}
  - {output: ratiometric, symbol: Vo, output_unit: V, s0_unit: "(deg/h)/V", extra_terms: [Vref, Vp, Kr]}
  - {output: whole-angle, symbol: dtheta_pickoff/dt, output_unit: LSB/s, s0_unit: deg/LSB, extra_terms: [dt]}
