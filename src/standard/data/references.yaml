# What each "clause ___" blank of Part II refers to. Every clause-reference blank of part2.yaml has
# exactly one entry (the catalog refuses to load otherwise), named by its clause and its key.
#
# `target` is the kind of clause the blank asks for; `refers_to` lists the clauses that are that
# target, read from the procedure's own words in IEEE Std 1431-2004: a results subclause names the
# requirement it judges, a setup names where its conditions are stated. A lettered item of a clause
# that the catalog keeps as one clause is {clause, item, keys}: it prints as "5.3.3.1.1 b)" and is
# stated when a blank below one of `keys` is filled. `environment-requirement` (the generic 12.17
# outline) takes the Annex C rows of each environmental test method it serves instead of a list.
references:
  - {clause: "12.1", key: results.requirement, target: judged-requirement, refers_to: ["5.4.1", "5.4.2", "5.4.3", "5.4.4", "5.4.6"]}
  - {clause: "12.2.1.4", key: results.requirement, target: judged-requirement, refers_to: ["5.5.8"]}
  - {clause: "12.2.2.3", key: setup.temperature_clause, target: test-temperature, refers_to: ["11.1.1.1.2"]}
  - {clause: "12.2.2.3", key: setup.impedances_clause, target: impedances, refers_to: ["5.5.2"]}
  - {clause: "12.2.2.4", key: results.requirement, target: judged-requirement, refers_to: ["5.5.2"]}
  - {clause: "12.2.3.4", key: results.requirement, target: judged-requirement, refers_to: ["5.5.9"]}
  - {clause: "12.2.4.4", key: esd.results.requirement, target: judged-requirement, refers_to: ["5.5.11"]}
  - {clause: "12.3.4", key: results.requirement, target: judged-requirement, refers_to: ["5.4.5"]}
  - {clause: "12.4.3", key: setup.power_clause, target: applied-power, refers_to: ["5.5.3"]}
  - {clause: "12.4.4", key: results.requirement, target: judged-requirement, refers_to: ["5.5.3"]}
  - {clause: "12.5.4", key: results.requirement, target: judged-requirement, refers_to: ["5.3.6.1"]}
  - {clause: "12.6.4", key: results.requirement, target: judged-requirement, refers_to: ["5.3.6.2"]}
  - {clause: "12.7.1", key: ira_clause, target: ira-definition, refers_to: ["5.4.3"]}
  - {clause: "12.7.4", key: results.requirement, target: judged-requirement, refers_to: ["5.3.9.1", "5.3.9.2"]}
  - {clause: "12.8.1.4", key: results.output_requirement, target: judged-requirement, refers_to: [{clause: "5.5.7", item: a, keys: [output, self_heating]}]}
  - {clause: "12.8.1.4", key: results.scale_factor_requirement, target: judged-requirement, refers_to: [{clause: "5.5.7", item: b, keys: [scale_factor_sign, scale_factor]}]}
  - {clause: "12.8.2.4", key: results.requirement, target: judged-requirement, refers_to: ["5.3.5"]}
  - {clause: "12.9.4.1", key: results.requirement, target: judged-requirement, refers_to: ["5.3.2"]}
  - {clause: "12.9.4.2.1", key: results.requirement, target: judged-requirement, refers_to: ["5.3.2.1.1"]}
  - {clause: "12.9.4.2.2", key: results.requirement, target: judged-requirement, refers_to: ["5.3.2.1.2"]}
  - {clause: "12.9.4.2.3", key: results.requirement, target: judged-requirement, refers_to: ["5.3.2.1.3"]}
  - {clause: "12.9.4.2.4", key: results.requirement, target: judged-requirement, refers_to: ["5.3.2.1.4"]}
  - {clause: "12.9.4.2.5", key: results.requirement, target: judged-requirement, refers_to: ["5.3.2.1.5"]}
  - {clause: "12.9.4.3.1", key: results.requirement, target: judged-requirement, refers_to: ["5.3.2.2.1"]}
  - {clause: "12.9.4.3.2", key: results.requirement, target: judged-requirement, refers_to: ["5.3.2.2.2"]}
  - {clause: "12.10.3", key: setup.rate_limits_clause, target: input-rate-limits, refers_to: ["5.3.1"]}
  - {clause: "12.10.4", key: results.maximum_rate_clause, target: input-rate-limits, refers_to: ["5.3.1"]}
  - {clause: "12.10.4", key: results.requirement, target: judged-requirement, refers_to: ["5.3.2.1.1"]}
  - {clause: "12.11.3.2", key: setup.conditions_clause, target: repetition-conditions, refers_to: [{clause: "5.3.3.1.1", item: b, keys: [repeatability.conditions]}]}
  - {clause: "12.11.4.1.1", key: results.requirement, target: judged-requirement, refers_to: [{clause: "5.3.3.1.1", item: a, keys: [limit, sign, trend]}]}
  - {clause: "12.11.4.1.2", key: results.requirement, target: judged-requirement, refers_to: ["5.3.3.2.a", "5.3.3.2.b", "5.3.3.2.c", "5.3.3.2.d", "5.3.3.2.e", "5.3.3.2.f"]}
  - {clause: "12.11.4.2", key: results.requirement, target: judged-requirement, refers_to: [{clause: "5.3.3.1.1", item: b, keys: [repeatability]}]}
  - {clause: "12.11.4.3.1", key: results.temperature.requirement, target: judged-requirement, refers_to: ["5.3.3.1.2.b"]}
  - {clause: "12.11.4.3.2", key: results.ramp.requirement, target: judged-requirement, refers_to: ["5.3.3.1.2.d"]}
  - {clause: "12.12.3.2", key: setup.conditions_clause, target: repetition-conditions, refers_to: [{clause: "5.3.4.2", item: "", keys: [conditions]}]}
  - {clause: "12.12.4.1", key: results.requirement, target: judged-requirement, refers_to: ["5.3.4.1"]}
  - {clause: "12.12.4.2", key: results.requirement, target: judged-requirement, refers_to: ["5.3.4.2"]}
  - {clause: "12.13.1.3", key: setup.environment_clause, target: operating-limits, refers_to: ["5.6.3.1"]}
  - {clause: "12.13.1.4", key: results.requirement, target: judged-requirement, refers_to: ["5.3.7.1"]}
  - {clause: "12.13.2.3", key: setup.environment_clause, target: operating-limits, refers_to: ["5.6.3.1"]}
  - {clause: "12.13.2.4", key: results.requirement, target: judged-requirement, refers_to: ["5.3.7.2"]}
  - {clause: "12.13.3.3", key: setup.environment_clause, target: operating-limits, refers_to: ["5.6.3.1"]}
  - {clause: "12.13.3.3", key: setup.interrupt_clause, target: interrupt-time, refers_to: ["5.3.7.3"]}
  - {clause: "12.13.3.4", key: results.whole_angle_requirement, target: judged-requirement, refers_to: ["5.3.7.3"]}
  - {clause: "12.13.3.4", key: results.force_rebalance_requirement, target: judged-requirement, refers_to: ["5.3.7.3"]}
  - {clause: "12.14.4", key: results.requirement, target: judged-requirement, refers_to: ["5.3.8"]}
  - {clause: "12.15.4", key: results.requirement, target: judged-requirement, refers_to: ["5.3.11"]}
  - {clause: "12.16.1.4", key: results.requirement, target: judged-requirement, refers_to: ["5.5.10"]}
  - {clause: "12.16.2.4", key: results.requirement, target: judged-requirement, refers_to: ["5.4.7"]}
  - {clause: "12.17.1.4", key: results.requirement, target: environment-requirement, refers_to: []}
  - {clause: "12.18.1.4", key: results.requirement, target: judged-requirement, refers_to: ["5.3.2", {clause: "5.3.3.1.1", item: a, keys: [limit, sign, trend]}]}
  - {clause: "12.18.2.3", key: setup.cycles_clause, target: on-off-cycles, refers_to: ["5.7.2"]}
  - {clause: "12.18.2.3", key: setup.completion_clause, target: life-completion, refers_to: ["5.7.2"]}
  - {clause: "12.18.2.4", key: results.requirement, target: judged-requirement, refers_to: ["5.3.2", {clause: "5.3.3.1.1", item: a, keys: [limit, sign, trend]}]}
  - {clause: "12.19.3", key: setup.cycles_clause, target: on-off-cycles, refers_to: ["5.7.2"]}
  - {clause: "12.19.4", key: results.requirement, target: judged-requirement, refers_to: ["5.8.2"]}
