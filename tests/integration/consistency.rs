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

#[test]
fn digital_rate_word_too_short_for_the_input_rate_limits() {
    let found = findings("digital-word.yaml");
    let capacity: Vec<&Value> = found
        .iter()
        .filter(|d| d["code"] == "consistency/output-capacity")
        .collect();
    assert_eq!(capacity.len(), 2, "{found:#?}");
    let (message, clauses, severity, line) = parts(capacity[0]);
    assert_eq!(severity, "error");
    assert_eq!(line, 8);
    for c in ["5.3.1", "5.3.2", "X.5.5.6.word_length"] {
        assert!(clauses.contains(&c.to_owned()), "{c} in {clauses:?}");
    }
    // (2^15 − 1) × 0.25 deg/h = 8191.75 deg/h = 2.2755 deg/s
    for text in ["16-bit", "(2^15 − 1) LSB", "= 2.28 deg/s", "490 deg/s"] {
        assert!(message.contains(text), "{text} in {message}");
    }
    assert_eq!(found.len(), 2, "{found:#?}");
}

#[test]
fn wide_digital_words_hold_the_input_rate_limits() {
    // 24 bits: (2^23 − 1) × 0.25 deg/h = 582.5 deg/s ≥ 490 deg/s
    assert_eq!(findings("digital-word-fits.yaml"), Vec::<Value>::new());
}

#[test]
fn pulse_rate_and_quantization_of_an_angle_output() {
    let found = findings("angle-output.yaml");
    let capacity: Vec<&Value> = found
        .iter()
        .filter(|d| d["code"] == "consistency/output-capacity")
        .collect();
    assert_eq!(capacity.len(), 2, "{found:#?}");
    let (message, clauses, _, line) = parts(capacity[0]);
    assert_eq!(line, 9);
    assert!(clauses.contains(&"5.5.6".to_owned()), "{clauses:?}");
    // 1/10 µs = 1e5 Hz; × 0.001 deg = 100 deg/s
    for text in ["1/0.00001 s", "1.00e5 Hz", "= 100 deg/s"] {
        assert!(message.contains(text), "{text} in {message}");
    }
    let (message, clauses, severity, line) =
        parts(only(&found, "consistency/quantization-below-lsb"));
    assert_eq!(severity, "error");
    assert_eq!(line, 17);
    for c in ["5.3.3.2.e", "5.3.2", "8.3"] {
        assert!(clauses.contains(&c.to_owned()), "{c} in {clauses:?}");
    }
    // 0.001 deg = 3.6 arcsec; 3.6/√12 = 1.0392 arcsec
    for text in ["3.60 arcsec", "LSB/√12 = 1.04 arcsec > 0.5 arcsec"] {
        assert!(message.contains(text), "{text} in {message}");
    }
    assert_eq!(found.len(), 3, "{found:#?}");
}

#[test]
fn fine_angle_output_passes_pulse_rate_and_quantization() {
    // 0.36″/√12 = 0.104″ ≤ 0.2″; 1/0.2 µs × 1e-4 deg = 500 deg/s ≥ 200 deg/s
    assert_eq!(findings("angle-output-fits.yaml"), Vec::<Value>::new());
}

#[test]
fn random_drift_figures_that_disagree_with_n() {
    let found = findings("noise-coherence.yaml");
    let coherence: Vec<&Value> = found
        .iter()
        .filter(|d| d["code"] == "consistency/random-drift-coherence")
        .collect();
    assert_eq!(coherence.len(), 2, "{found:#?}");
    // 60 × 0.10 = 6.00 (deg/h)/√Hz against 10: the difference 4.00 exceeds the rounding
    // 60 × 0.005 + 0.5 = 0.800; an error, the density convention needs no assumption
    let (message, clauses, severity, line) = parts(coherence[0]);
    assert_eq!((severity.as_str(), line), ("error", 10));
    assert!(clauses.contains(&"5.3.3.2.a".to_owned()), "{clauses:?}");
    for text in ["6.00 (deg/h)/sqrt(Hz)", "two-sided", "60·N", "0.800"] {
        assert!(message.contains(text), "{text} in {message}");
    }
    // 60 × 0.10 × √200 = 84.85 deg/h against 50; a warning, B assumed noise-equivalent
    let (message, _, severity, line) = parts(coherence[1]);
    assert_eq!((severity.as_str(), line), ("warning", 11));
    for text in ["84.9 deg/h", "√(2B)", "noise-equivalent bandwidth"] {
        assert!(message.contains(text), "{text} in {message}");
    }
}

#[test]
fn bias_budget_includes_the_operating_temperature_ramp() {
    let found = findings("bias-ramp.yaml");
    let (message, clauses, severity, line) = parts(only(&found, "consistency/bias-budget"));
    assert_eq!(severity, "error");
    assert_eq!(line, 6);
    for c in ["5.3.3.1.2.d", "5.3.3.1.2.b"] {
        assert!(clauses.contains(&c.to_owned()), "{c} in {clauses:?}");
    }
    // DT·ΔT = 0.05 × 62.5 = 3.125 deg/h; ramp 60 (deg/h)/(degC/s) × 125 degC / 50 s = 150 deg/h;
    // 3.125 + 150 = 153 deg/h > 100 deg/h
    for text in ["2.50 degC/s", "= 150 deg/h", "= 153 deg/h > 100 deg/h"] {
        assert!(message.contains(text), "{text} in {message}");
    }
}

#[test]
fn restated_conditions_must_agree() {
    let found = findings("restated.yaml");
    let restated: Vec<&Value> = found
        .iter()
        .filter(|d| d["code"] == "consistency/restated-value")
        .collect();
    assert_eq!(restated.len(), 2, "{found:#?}");
    // 0.5 rad/s = 28.65 deg/s; 10 deg/s widened by 0.5 deg/s and 0.05 rad/s = 2.865 deg/s
    let (message, clauses, severity, line) = parts(restated[0]);
    assert_eq!((severity.as_str(), line), ("error", 13));
    assert_eq!(clauses, ["5.3.6.1", "12.5.3"]);
    assert!(
        message.contains("28.6 deg/s is not within 6.64"),
        "{message}"
    );
    // 450 .. 550 V against 490 .. 510 V widened by 0.5 V + 0.5 V
    let (message, _, _, line) = parts(restated[1]);
    assert_eq!(line, 17);
    assert!(
        message.contains("450 .. 550 V is not within 489 .. 511 V"),
        "{message}"
    );
}

#[test]
fn restated_conditions_within_their_requirement_pass() {
    assert_eq!(findings("restated-agrees.yaml"), Vec::<Value>::new());
}
