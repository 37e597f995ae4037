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
    // It says why the drift bench of --simulate, which fits every cluster time, may disagree.
    assert!(
        message.contains("fits the coefficients over every cluster time"),
        "{message}"
    );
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
fn the_ira_to_fixture_alignment_of_11_1_2_2_enters_the_misalignment_test() {
    // Regression: the rule read only the project's fixture accuracy. 2000 arcsec against a
    // 100 arcsec limit: r = 2000 / (100 − 2000) is unbounded, an error.
    let found = findings("misalignment-ira-fixture.yaml");
    let (message, clauses, severity, line) =
        parts(only(&found, "testability/misalignment-fixture"));
    assert_eq!(severity, "error");
    assert_eq!(line, 10);
    assert!(clauses.contains(&"11.1.2.2".to_owned()), "{clauses:?}");
    for text in [
        "IRA to fixture alignment 2000 arcsec",
        "2000 % of the limit",
    ] {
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

#[test]
fn a_rate_random_walk_moves_the_run_mean_past_the_bias_limit() {
    // K·√(T/3) = 3 × √(12/3) = 6 deg/h; 1.645 × 6 = 9.87 deg/h of a 10 deg/h limit:
    // r = 10/(10 − 9.87) = 76 > 2
    let found = findings("bias-wander.yaml");
    let (message, clauses, severity, line) = parts(only(&found, "testability/drift-bias-wander"));
    assert_eq!(severity, "error");
    assert_eq!(line, 6);
    for c in ["5.3.3.1.1", "12.11.3.1", "12.11.4.1.1", "5.3.3.2.c"] {
        assert!(clauses.contains(&c.to_owned()), "{c} in {clauses:?}");
    }
    for text in [
        "1.645 × 6.00 deg/h",
        "= 9.87 deg/h (95 %)",
        "99 % of the limit",
        "> 2",
    ] {
        assert!(message.contains(text), "{text} in {message}");
    }
    // the same run against 40 deg/h: r = 40/(40 − 9.87) = 1.33, a warning
    let found = findings("bias-wander-loose.yaml");
    let (message, _, severity, _) = parts(only(&found, "testability/drift-bias-wander"));
    assert_eq!(severity, "warning");
    assert!(message.contains("r = 1.33"), "{message}");
    // without K or R the rule has nothing to weigh
    let found = findings("drift-record-short.yaml");
    assert!(all(&found, "testability/drift-bias-wander").is_empty());
}

/// The findings of one code, in document order.
fn all<'a>(found: &'a [serde_json::Value], code: &str) -> Vec<&'a serde_json::Value> {
    found.iter().filter(|d| d["code"] == code).collect()
}

#[test]
fn scale_factor_and_input_rate_limit_tests_that_cannot_verify_their_limits() {
    let found = findings("scale-factor-tests.yaml");
    // 12.10.3: neither ±490 deg/s is tabulated (largest 300 positive, 100 negative)
    let untested = all(&found, "testability/input-rate-limits-not-tested");
    assert_eq!(untested.len(), 2, "{found:#?}");
    let (message, clauses, severity, line) = parts(untested[0]);
    assert_eq!((severity.as_str(), line), ("error", 5));
    assert_eq!(clauses, ["12.10.3", "5.3.1", "12.9.3.1"]);
    assert!(
        message.contains("positive input rate limit 490 deg/s"),
        "{message}"
    );
    assert!(message.contains("300 deg/s"), "{message}");
    assert!(
        parts(untested[1])
            .0
            .contains("negative input rate limit -490 deg/s")
    );

    // -10 ± 1 .. 60 ± 1 degC against -40 .. 85 degC: 29 degC short below, 24 degC above
    let (message, clauses, severity, line) =
        parts(only(&found, "testability/scale-factor-temperature-span"));
    assert_eq!((severity.as_str(), line), ("error", 37));
    assert!(clauses.contains(&"5.3.2.2.1".to_owned()), "{clauses:?}");
    for text in ["29.0 degC above -40 degC", "24.0 degC below 85 degC"] {
        assert!(message.contains(text), "{text} in {message}");
    }

    // tilts 0°, 30°: g·sin 30° = 4.903 m/s² across the input axis < 9.8 m/s²
    let (message, _, severity, line) =
        parts(only(&found, "testability/scale-factor-tilt-acceleration"));
    assert_eq!((severity.as_str(), line), ("error", 22));
    assert!(
        message.contains("4.90 m/s^2 across the input axis"),
        "{message}"
    );

    // rate accuracy 100 ppm: linearity r = 150/(150 − 100) = 3, asymmetry r = 300/(300 − 200) = 3,
    // both warnings (independent settings assumed); scale factor 100 ppm + (20 mrad)²/2 = 300 ppm,
    // r = 500/200 = 2.5, an error
    let table = all(&found, "testability/scale-factor-table");
    assert_eq!(table.len(), 3, "{found:#?}");
    let by_line: Vec<(u64, String, String)> = table
        .iter()
        .map(|d| {
            let (m, _, s, l) = parts(d);
            (l, s, m)
        })
        .collect();
    assert_eq!(by_line[0].0, 9);
    assert_eq!(by_line[0].1, "error");
    assert!(
        by_line[0].2.contains("= 300 ppm of systematic error"),
        "{}",
        by_line[0].2
    );
    assert!(by_line[0].2.contains("r = 2.50"), "{}", by_line[0].2);
    for (line, severity, message) in &by_line[1..] {
        assert_eq!(severity, "warning", "line {line}");
        assert!(message.contains("r = 3.00"), "{message}");
        assert!(message.contains("this assumes"), "{message}");
    }

    // 12.15.3 up to 50 Hz against a 100 Hz bandwidth
    let (message, _, severity, line) =
        parts(only(&found, "testability/transfer-function-frequencies"));
    assert_eq!((severity.as_str(), line), ("error", 55));
    assert!(message.contains("50 Hz ≤ 100 Hz"), "{message}");

    // 10 rad/s = 573 deg/s beyond 490 deg/s; 0.1 rad/s against 1 deg/s = 0.01745 rad/s
    let (message, _, severity, line) = parts(only(&found, "testability/turn-on-table-rate"));
    assert_eq!((severity.as_str(), line), ("error", 29));
    assert!(message.contains("573 deg/s"), "{message}");
    let (message, clauses, severity, line) = parts(only(&found, "testability/turn-on-tolerance"));
    assert_eq!((severity.as_str(), line), ("error", 31));
    assert_eq!(clauses, ["12.5.4", "5.3.6.1"]);
    assert!(message.contains("= 0.0175 rad/s"), "{message}");
    assert_eq!(found.len(), 10, "{found:#?}");
}

#[test]
fn scale_factor_tests_that_reach_their_limits_pass() {
    assert_eq!(
        findings("scale-factor-tests-pass.yaml"),
        Vec::<serde_json::Value>::new()
    );
}

#[test]
fn acceleration_beyond_one_g_needs_a_centrifuge() {
    let found = findings("tilt-centrifuge.yaml");
    let (message, _, severity, line) =
        parts(only(&found, "testability/scale-factor-tilt-acceleration"));
    // the tilt procedure alone is assumed: a warning that names the centrifuge
    assert_eq!((severity.as_str(), line), ("warning", 7));
    for text in ["at most 1 g = 9.81 m/s^2", "centrifuge", "this assumes"] {
        assert!(message.contains(text), "{text} in {message}");
    }
}

#[test]
fn gyro_noise_over_a_short_measurement_hides_linearity_and_asymmetry() {
    let found = findings("scale-factor-noise.yaml");
    let noise = all(&found, "testability/scale-factor-noise");
    assert_eq!(noise.len(), 2, "{found:#?}");
    // linearity at the worst rate, 1 deg/s over 360 s: σ = 6 (deg/h)/√Hz / √360 s = 0.3162 deg/h
    // = 87.8 ppm of 3600 deg/h; 1.645σ = 144.4 ppm; r = 200/(200 − 144.4) = 3.60
    let (message, clauses, severity, line) = parts(noise[0]);
    assert_eq!((severity.as_str(), line), ("error", 8));
    assert_eq!(clauses, ["12.9.3.1", "5.3.2.1.1", "5.3.3.2.a"]);
    for text in ["at 1 deg/s", "360 s", "= 144 ppm", "r = 3.60"] {
        assert!(message.contains(text), "{text} in {message}");
    }
    // asymmetry at the best pair, ±100 deg/s over 360 s: 1.645 × √2 × 0.878 ppm = 2.04 ppm;
    // r = 10/(10 − 2.04) = 1.26, a warning
    let (message, _, severity, line) = parts(noise[1]);
    assert_eq!((severity.as_str(), line), ("warning", 10));
    for text in ["at 100 deg/s", "= 2.04 ppm", "r = 1.26"] {
        assert!(message.contains(text), "{text} in {message}");
    }
}

#[test]
fn long_measurements_resolve_linearity_and_asymmetry() {
    assert_eq!(
        findings("scale-factor-noise-pass.yaml"),
        Vec::<serde_json::Value>::new()
    );
}

#[test]
fn asymmetry_at_its_limit_breaks_the_linearity_of_output() {
    // ±1, ±10, ±100 deg/s: the line's intercept is A/2 × the mean |Ω| of 37 deg/s, so at 1 deg/s
    // the residual is A/2 × 36 of the output = 50 ppm × 36 = 1800 ppm, 360 % of 500 ppm
    let found = findings("linearity-asymmetry.yaml");
    let (message, clauses, severity, line) = parts(only(&found, "testability/linearity-asymmetry"));
    // a warning: 12.9.4.2.1 also allows the error over a limited range or after compensation
    assert_eq!(severity, "warning");
    assert_eq!(line, 9);
    assert_eq!(
        clauses,
        [
            "5.3.2.1.1",
            "5.3.2.1.2",
            "12.9.3.1",
            "12.9.4.1",
            "12.9.4.2.1"
        ]
    );
    for text in [
        "asymmetry limit 100 ppm",
        "A/2 × 36.0 = 1.80e3 ppm of output at 1 deg/s (12.9.3.1, line 17)",
        "360 % of the limit",
        "> 2",
        "this assumes one line",
    ] {
        assert!(message.contains(text), "{text} in {message}");
    }
    // the same table against 1 % of output: 1800 ppm is 18 %, r = 1/(1 − 0.18) = 1.22 ≤ 1.25
    let found = findings("linearity-asymmetry-loose.yaml");
    assert!(
        all(&found, "testability/linearity-asymmetry").is_empty(),
        "{found:#?}"
    );
}
