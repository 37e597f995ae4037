//! `consistency/…` rules: each fixture under fixtures/consistency/ triggers its rules with the
//! numbers in the message; `consistent.yaml` triggers none.

use serde_json::Value;

use crate::common::cvgspec;

/// The consistency and testability findings of a fixture, from the JSON report.
pub fn findings(fixture: &str) -> Vec<Value> {
    let path = format!("tests/integration/fixtures/consistency/{fixture}");
    let run = cvgspec(&["check", "--format", "json", &path]);
    let report: Value = serde_json::from_str(&run.stdout).expect("the JSON report parses");
    report["files"][0]["diagnostics"]
        .as_array()
        .expect("diagnostics")
        .iter()
        .filter(|d| {
            let code = d["code"].as_str().unwrap_or("");
            code.starts_with("consistency/") || code.starts_with("testability/")
        })
        .cloned()
        .collect()
}

/// The one finding of a code, asserting that there is exactly one.
pub fn only<'a>(found: &'a [Value], code: &str) -> &'a Value {
    let matching: Vec<&Value> = found.iter().filter(|d| d["code"] == code).collect();
    assert_eq!(matching.len(), 1, "one {code} in {found:#?}");
    matching[0]
}

/// The message, clauses, severity and line of a finding.
pub fn parts(d: &Value) -> (String, Vec<String>, String, u64) {
    let clauses = d["clauses"]
        .as_array()
        .expect("clauses")
        .iter()
        .map(|c| c.as_str().expect("clause").to_owned())
        .collect();
    (
        d["message"].as_str().expect("message").to_owned(),
        clauses,
        d["severity"].as_str().expect("severity").to_owned(),
        d["line"].as_u64().expect("line"),
    )
}

#[test]
fn consistent_specification_has_no_finding() {
    assert_eq!(findings("consistent.yaml"), Vec::<Value>::new());
}

#[test]
fn scale_factor_tolerance_smaller_than_its_temperature_change() {
    let found = findings("scale-factor-budget.yaml");
    let (message, clauses, severity, line) = parts(only(&found, "consistency/scale-factor-budget"));
    assert_eq!(severity, "error");
    assert_eq!(line, 5);
    for c in ["5.3.2", "5.3", "5.3.2.2.1", "5.3.2.1.1"] {
        assert!(clauses.contains(&c.to_owned()), "{c} in {clauses:?}");
    }
    // 800 + 100 = 900 ppm; √(800² + 100²) = 806.2 ppm
    for text in [
        "800 ppm",
        "100 ppm",
        "= 900 ppm > 500 ppm",
        "root-sum-square 806 ppm",
        "line 11",
    ] {
        assert!(message.contains(text), "{text} in {message}");
    }
    assert_eq!(found.len(), 1, "{found:#?}");
}

#[test]
fn every_other_consistency_rule_fires_on_its_violation() {
    let found = findings("inconsistent.yaml");
    // (code, line of the main value, a number the message must state)
    let expected = [
        ("consistency/scale-factor-budget", 5, "= 210 ppm > 100 ppm"),
        (
            "consistency/linearity-exceeds-tolerance",
            8,
            "200 ppm > 100 ppm",
        ),
        ("consistency/reference-outside-range", 12, "100 degC"),
        // 0.1 (deg/h)/degC × 62.5 degC (middle 22.5 degC to −40 degC) = 6.25 deg/h
        ("consistency/bias-budget", 20, "6.25 deg/h > 1.00 deg/h"),
        ("consistency/turn-on-after-warm-up", 26, "120 s > 60 s"),
        ("consistency/angle-storage-order", 31, "30 deg"),
        (
            "consistency/operating-outside-survival",
            39,
            "-30 .. 70 degC",
        ),
        (
            "consistency/thermal-shock-outside-survival",
            44,
            "-60 .. 70 degC",
        ),
        ("consistency/test-temperature-outside-range", 65, "90 degC"),
        ("consistency/data-rate-below-nyquist", 70, "= 200 Hz"),
    ];
    for (code, line, text) in expected {
        let (message, _, severity, at) = parts(only(&found, code));
        assert_eq!(severity, "error", "{code}");
        assert_eq!(at, line, "{code}");
        assert!(message.contains(text), "{code}: {text} in {message}");
    }
    // 5 V × 0.01 (deg/s)/V = 0.05 deg/s, below both ±100 deg/s limits
    let capacity: Vec<&Value> = found
        .iter()
        .filter(|d| d["code"] == "consistency/output-capacity")
        .collect();
    assert_eq!(capacity.len(), 2);
    assert!(
        capacity[0]["message"]
            .as_str()
            .unwrap()
            .contains("0.0500 deg/s")
    );
}
