# Links the trace adds to Annex C, each the resolution of a note in notes.yaml (the note is named by
# its first clause). Annex C itself stays as printed; procedures are derived from the tests.
links:
  - {requirement: "5.6.4.4", tests: ["6.6.17.1"], note: "5.6.4.4"}
  - {requirement: "5.3.3.1.1", tests: ["6.6.11.1.1"], note: "6.6.11.1.1"}
  - {requirement: "5.3.3.2", tests: ["6.6.11.2"], note: "6.6.11.1.1"}
  - {requirement: "5.3.3.2.a", tests: ["6.6.11.3.1"], note: "5.3.3.2"}
  - {requirement: "5.3.3.2.b", tests: ["6.6.11.3.2"], note: "5.3.3.2"}
  - {requirement: "5.3.3.2.c", tests: ["6.6.11.3.3"], note: "5.3.3.2"}
  - {requirement: "5.3.3.2.d", tests: ["6.6.11.3.4"], note: "5.3.3.2"}
  - {requirement: "5.3.3.2.e", tests: ["6.6.11.3"], note: "5.3.3.2"}
  - {requirement: "5.3.3.2.f", tests: ["6.6.11.3"], note: "5.3.3.2"}
  - {requirement: "5.3.3.1.2.a", tests: ["6.6.11.1.2"], note: "5.3.3.2"}
  - {requirement: "5.3.3.1.2.b", tests: ["6.6.11.1.2"], note: "5.3.3.2"}
  - {requirement: "5.3.3.1.2.c", tests: ["6.6.11.1.2"], note: "5.3.3.2"}
  - {requirement: "5.3.3.1.2.d", tests: ["6.6.11.1.2"], note: "5.3.3.2"}
  - {requirement: "5.3.3.1.2.e", tests: ["6.6.11.1.2"], note: "5.3.3.2"}
  - {requirement: "5.3.3.1.2.f", tests: ["6.6.11.1.2"], note: "5.3.3.2"}
  - {requirement: "5.3.3.1.2.g", tests: ["6.6.11.1.2"], note: "5.3.3.2"}
  - {requirement: "5.3.3.1.2.h", tests: ["6.6.11.1.2"], note: "5.3.3.2"}
  - {requirement: "5.3.3.1.2.i", tests: ["6.6.11.1.2"], note: "5.3.3.2"}
  - {requirement: "5.3.3.1.2.j", tests: ["6.6.11.1.2"], note: "5.3.3.2"}
  - {requirement: "5.3.3.1.2.k", tests: ["6.6.11.1.2"], note: "5.3.3.2"}
  - {requirement: "5.3.3.1.2.l", tests: ["6.6.11.1.2"], note: "5.3.3.2"}
  - {requirement: "5.3.3.1.2.m", tests: ["6.6.11.1.2"], note: "5.3.3.2"}
