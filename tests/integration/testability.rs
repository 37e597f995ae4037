//! `testability/…` rules against fixtures/consistency/.

use crate::consistency::{findings, only, parts};

#[test]
fn drift_record_too_short_for_bias_instability() {
    let found = findings("drift-record-short.yaml");
    let (message, clauses, severity, line) = parts(only(&found, "testability/drift-record-length"));
    assert_eq!(severity, "error");
    assert_eq!(line, 12);
    for c in ["12.11.3.1", "12.11.4.1.2", "5.3.3.2.b"] {
        assert!(clauses.contains(&c.to_owned()), "{c} in {clauses:?}");
    }
    // 0.2 h / 0.01 s = 72000 samples
    for text in ["B limit 0.01 deg/h", "0.2 h", "72000 samples", "> 2"] {
        assert!(message.contains(text), "{text} in {message}");
    }
}

#[test]
fn a_long_record_resolves_the_same_limits() {
    // consistent.yaml: 12 h at 1 ms resolves N = 0.1 deg/√h and B = 1 deg/h
    let found = findings("consistent.yaml");
    assert!(
        found
            .iter()
            .all(|d| d["code"] != "testability/drift-record-length")
    );
}

#[test]
fn mounting_alignment_coarser_than_misalignment_limit() {
    let found = findings("misalignment-fixture.yaml");
    let (message, clauses, severity, line) =
        parts(only(&found, "testability/misalignment-fixture"));
    assert_eq!(severity, "error");
    assert_eq!(line, 9);
    for c in ["12.12.3.1", "5.3.4.1", "11.1.2.2"] {
        assert!(clauses.contains(&c.to_owned()), "{c} in {clauses:?}");
    }
    // 0.5 mrad = 103.13 arcsec; + 20 arcsec = 123 arcsec; √(103.13² + 20²) = 105 arcsec
    for text in ["= 123 arcsec", "root-sum-square 105 arcsec", "100 arcsec"] {
        assert!(message.contains(text), "{text} in {message}");
    }
}

#[test]
fn earth_rate_reliability_and_sample_rate() {
    let found = findings("inconsistent.yaml");
    // Ω_E cos 45° × 50 mrad = 7.292115e-5 × 0.7071 × 0.05 rad/s = 0.532 deg/h of a 1 deg/h limit:
    // r = 1/(1 − 0.532) = 2.14 > 2
    let (message, _, severity, _) = parts(only(&found, "testability/drift-earth-rate"));
    assert_eq!(severity, "error");
    assert!(message.contains("0.532 deg/h"), "{message}");
    // 5 × 100 h = 500 h < 1000 h
    let (message, _, _, _) = parts(only(&found, "testability/reliability-hours"));
    assert!(message.contains("= 500 h"), "{message}");
    // χ²(0.90; 2)/2 = −ln 0.1 = 2.303: 10000 h needs 2.30e4 h
    let (message, _, severity, _) = parts(only(&found, "testability/reliability-demonstration"));
    assert_eq!(severity, "error");
    assert!(message.contains("2.30e4 h"), "{message}");
    // 1/0.1 s = 10 Hz < 2 × 100 Hz
    let (_, _, severity, _) = parts(only(&found, "testability/drift-sample-rate"));
    assert_eq!(severity, "warning");
}
