//! `check --simulate`: the virtual test bench (testability/simulated-resolution).
//!
//! The verdicts below rest on pass probabilities far from the 95 % / 5 % thresholds (stated at each
//! assertion with their standard error), and every run is seeded, so each assertion is either always
//! or never true for this code.

use cvgspec::check::simulate::{self, FRACTIONS, Settings, SimulationResult};
use cvgspec::spec::{self, Limits};
use serde_json::Value;

use super::common::{cvgspec, examples, rel, root};
use super::simulate_support::{load, simulated_findings};

const SHORT: &str = "tests/integration/fixtures/simulate/drift-too-short.yaml";
const GOOD: &str = "tests/integration/fixtures/simulate/well-designed.yaml";
const SF_SHORT: &str = "tests/integration/fixtures/simulate/scale-factor-unresolved.yaml";
const SF_GOOD: &str = "tests/integration/fixtures/simulate/scale-factor-resolved.yaml";

fn json(args: &[&str]) -> Value {
    let run = cvgspec(args);
    serde_json::from_str(&run.stdout).unwrap_or_else(|e| panic!("{e}: {}", run.stdout))
}

/// Every field but the wall-clock time.
fn deterministic(r: &[SimulationResult]) -> Vec<SimulationResult> {
    r.iter()
        .map(|r| SimulationResult {
            seconds: 0.0,
            ..r.clone()
        })
        .collect()
}

#[test]
fn a_drift_record_too_short_for_its_bias_instability_limit_is_an_error() {
    let out = json(&[
        "check",
        "--simulate",
        "--trials",
        "100",
        "--format",
        "json",
        SHORT,
    ]);
    let file = &out["files"][0];
    let found = simulated_findings(file);
    assert_eq!(found.len(), 1, "{found:?}");
    let d = found[0];
    assert_eq!(d["severity"], "error");
    // Located at the B limit (line 15 of the fixture).
    assert_eq!(d["line"], 15);
    let clauses: Vec<&str> = d["clauses"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    assert_eq!(clauses, ["5.3.3.2.b", "12.11.3.1", "12.11.4.1.2"]);
    let message = d["message"].as_str().unwrap();
    // 0.2 h / 0.01 s = 72000 stated samples, simulated at 8 × 0.01 s = 0.08 s: 9000.
    for text in [
        "B limit 0.01 deg/h (5.3.3.2.b, line 15)",
        "9000 of 72000 samples",
        "100 trials, seed 1431",
        "resolution factor r > 2",
    ] {
        assert!(message.contains(text), "{text} in {message}");
    }
    // Below the flicker floor, the fitted B hardly depends on the true one: the device at twice the
    // limit passes about 90 % of the time (standard error 0.03), far above the 5 % the verdict needs.
    let b = file["simulation"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["requirement"] == "5.3.3.2.b")
        .unwrap();
    assert!(b["resolution_factor"].is_null());
    assert!(b["pass_probability"][3].as_f64().unwrap() > 0.5, "{b}");
    // N is read where it dominates and is resolved.
    let n = file["simulation"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["requirement"] == "5.3.3.2.a")
        .unwrap();
    assert!(n["resolution_factor"].as_f64().unwrap() <= 1.25, "{n}");
}

#[test]
fn a_well_designed_document_passes_the_bench() {
    let report = simulate::bench(
        &load(GOOD),
        Settings {
            trials: 100,
            ..Settings::default()
        },
    );
    assert!(report.diagnostics.is_empty(), "{:?}", report.diagnostics);
    assert!(
        report.not_simulated.is_empty(),
        "{:?}",
        report.not_simulated
    );
    let simulated: Vec<&str> = report.results.iter().map(|r| r.requirement).collect();
    assert_eq!(
        simulated,
        ["5.3.3.2.a", "5.3.3.2.b", "5.3.2.1.1", "5.3.4.1"]
    );
    for r in &report.results {
        // Each passes surely at 0.5 and 0.8 of its limit and fails surely at 1.25 and 2 (every
        // estimate within a few % of the truth): the interpolation floor r = 1.22 of these fractions.
        let r_value = r.resolution_factor.unwrap();
        assert!(r_value <= 1.25, "{r:?}");
        assert!(r.pass_probability[0] >= 0.95 && r.pass_probability[3] <= 0.05);
    }
}

#[test]
fn the_same_seed_gives_the_same_results_and_another_seed_other_ones() {
    let spec = load(SHORT);
    let settings = Settings {
        trials: 40,
        seed: 7,
    };
    let a = simulate::bench(&spec, settings);
    let b = simulate::bench(&spec, settings);
    assert_eq!(deterministic(&a.results), deterministic(&b.results));
    assert_eq!(a.diagnostics, b.diagnostics);
    // B's pass probabilities sit between 0 and 1 (about 0.9), so 40 new trials move them.
    let c = simulate::bench(
        &spec,
        Settings {
            seed: 8,
            ..settings
        },
    );
    assert_ne!(a.results[1].pass_probability, c.results[1].pass_probability);
}

#[test]
fn results_do_not_depend_on_the_number_of_threads() {
    // The drift run, and the 12.9 series whose pass probabilities sit between 0 and 1.
    for path in [SHORT, SF_SHORT] {
        let spec = load(path);
        let settings = Settings {
            trials: 40,
            seed: 3,
        };
        let with = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| simulate::bench(&spec, settings))
        };
        let one = with(1);
        let two = with(2);
        assert!(!one.results.is_empty(), "{path}");
        assert_eq!(deterministic(&one.results), deterministic(&two.results));
        assert_eq!(one.diagnostics, two.diagnostics);
    }
}

#[test]
fn json_adds_the_simulation_of_each_file() {
    let out = json(&[
        "check",
        "--simulate",
        "--trials",
        "20",
        "--format",
        "json",
        GOOD,
    ]);
    let file = &out["files"][0];
    assert!(file["diagnostics"].is_array() && file["trace"].is_array());
    let simulation = file["simulation"].as_array().unwrap();
    assert_eq!(simulation.len(), 4);
    for s in simulation {
        for key in [
            "requirement",
            "procedure",
            "fractions",
            "pass_probability",
            "std_error",
            "resolution_factor",
            "trials",
            "seconds",
        ] {
            assert!(s.get(key).is_some(), "{key} in {s}");
        }
        let fractions: Vec<f64> = s["fractions"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f.as_f64().unwrap())
            .collect();
        assert_eq!(fractions, FRACTIONS);
        assert_eq!(s["trials"], 20);
        // std_error = √(p(1 − p)/n), exactly as printed.
        for (p, se) in s["pass_probability"]
            .as_array()
            .unwrap()
            .iter()
            .zip(s["std_error"].as_array().unwrap())
        {
            let p = p.as_f64().unwrap();
            assert_eq!(se.as_f64().unwrap(), (p * (1.0 - p) / 20.0).sqrt());
        }
        assert!(s["resolution_factor"].is_f64() || s["resolution_factor"].is_null());
        assert!(s["seconds"].as_f64().unwrap() >= 0.0);
    }
    let procedures: Vec<&str> = simulation
        .iter()
        .map(|s| s["procedure"].as_str().unwrap())
        .collect();
    assert_eq!(procedures, ["12.11", "12.11", "12.9", "12.12"]);
    // Without --simulate the report has no simulation.
    let plain = json(&["check", "--format", "json", GOOD]);
    assert!(plain["files"][0].get("simulation").is_none());
}

#[test]
fn the_human_table_lists_each_requirement() {
    let run = cvgspec(&[
        "check",
        "--simulate",
        "--trials",
        "20",
        "--color",
        "never",
        GOOD,
    ]);
    for text in [
        "simulated test bench, 20 trials per fraction, seed 1431",
        "5.3.3.2.a",
        "5.3.2.1.1  linearity error  12.9",
        "5.3.4.1    IA misalignment  12.12",
    ] {
        assert!(run.stdout.contains(text), "{text} in {}", run.stdout);
    }
}

#[test]
fn bad_trial_counts_are_usage_errors() {
    assert_eq!(
        cvgspec(&["check", "--simulate", "--trials", "0", GOOD]).code,
        2
    );
    assert_eq!(cvgspec(&["check", "--trials", "10", GOOD]).code, 2);
}

/// The examples' simulated findings at 100 trials: no errors. (The misalignment repeatability of
/// 5.3.4.2 was an error in the automotive and navigation examples until their perpendicularity and
/// limit were changed: each repetition of 12.12.3.1 remounts the gyro within a perpendicularity whose
/// tilt scatters each angle by a third of it, 1σ. The ramp sensitivity 5.3.3.1.2.d is not
/// applicable in the examples: the literal 12.11.4.3.2 reduction charges DT·ΔT/Ṫ, 5 to 31 times its
/// limit, `simulate_bench_ramp`.) N, Q, the scale factor
/// tolerance, linearity, asymmetry, temperature change, misalignment and turn-on time resolve in
/// every example that states them (r at its floor of 1.22); K, read only in the last octaves of each
/// record, and the tactical B, read where N and K leave little plateau, are warnings that the
/// analytic `testability/drift-record-length` rule also raises.
#[test]
fn the_examples_on_the_bench() {
    // (example, its drift coefficients on the bench); only the navigation example states Q (its
    // HRG's Q dominates below 3Q²/N² ≈ 33 s). Every example then has the same other benches, in
    // this order, and no error.
    let expected: [(&str, [&str; 3]); 3] = [
        (
            "examples/automotive-open-loop-analog.yaml",
            ["5.3.3.2.a", "5.3.3.2.b", "5.3.3.2.c"],
        ),
        (
            "examples/navigation-hrg-whole-angle.yaml",
            ["5.3.3.2.a", "5.3.3.2.b", "5.3.3.2.e"],
        ),
        (
            "examples/tactical-mems-digital.yaml",
            ["5.3.3.2.a", "5.3.3.2.b", "5.3.3.2.c"],
        ),
    ];
    const OTHERS: [&str; 11] = [
        "5.3.2",
        "5.3.2.1.1",
        "5.3.2.1.2",
        "5.3.2.2.1",
        "5.3.4.1",
        "5.3.4.2",
        "5.3.6.1",
        "5.3.3.1.1",
        "5.3.3.1.1",
        "5.3.3.1.2.b",
        "5.3.1",
    ];
    assert_eq!(
        examples().iter().map(|p| rel(p)).collect::<Vec<_>>(),
        expected.iter().map(|e| e.0).collect::<Vec<_>>()
    );
    for (path, drift) in expected {
        let benched: Vec<&str> = drift.iter().chain(&OTHERS).copied().collect();
        let report = simulate::bench(
            &load(path),
            Settings {
                trials: 100,
                ..Settings::default()
            },
        );
        let simulated: Vec<&str> = report.results.iter().map(|r| r.requirement).collect();
        assert_eq!(simulated, benched, "{path}");
        let mut found: Vec<&str> = report
            .diagnostics
            .iter()
            .filter(|d| d.severity == cvgspec::diagnostic::Severity::Error)
            .flat_map(|d| d.clauses.first())
            .map(String::as_str)
            .collect();
        found.sort_unstable();
        assert_eq!(found, Vec::<&str>::new(), "{path}");
        for r in &report.results {
            if [
                "5.3.3.2.a",
                "5.3.3.2.e",
                "5.3.2",
                "5.3.2.1.1",
                "5.3.2.1.2",
                "5.3.2.2.1",
                "5.3.4.1",
                "5.3.6.1",
                "5.3.1",
            ]
            .contains(&r.requirement)
            {
                assert!(
                    r.resolution_factor.is_some_and(|r| r <= 1.25),
                    "{path}: {r:?}"
                );
            }
        }
    }
}

#[test]
fn a_run_too_long_to_simulate_is_listed_not_run() {
    let text = std::fs::read_to_string(root().join(GOOD)).unwrap();
    let huge = text.replace(
        "      revolutions: 10\nproject:",
        "      revolutions: 1000000000\nproject:",
    );
    assert_ne!(huge, text);
    let spec = spec::load("huge.yaml", huge.as_bytes(), Limits::default())
        .spec
        .unwrap();
    let report = simulate::bench(
        &spec,
        Settings {
            trials: 2,
            ..Settings::default()
        },
    );
    // 4 runs × 4 samples per revolution × 10^9 revolutions = 1.6e10 samples per trial.
    let n = report
        .not_simulated
        .iter()
        .find(|n| n.requirement == "5.3.4.1")
        .expect("the misalignment run is not simulated");
    assert!(
        n.reason.contains("1.6e10 samples per trial"),
        "{}",
        n.reason
    );
    assert!(report.results.iter().all(|r| r.requirement != "5.3.4.1"));
}

/// 5.3.2 and 5.3.2.1.2 through a table of one revolution each way at 10 deg/s with N = 0.5
/// deg/sqrt(h): each 36 s run's mean has σ = N/√(36 s) = 0.0014 deg/s, 139 ppm of the rate. The
/// slope (y+ − y−)/2Ω then has σ = 98 ppm against a 20 ppm tolerance, so a device at half the
/// tolerance passes with p ≈ Φ(10/98) − Φ(−30/98) = 0.16; the asymmetry (y+ + y− − 2·zero)/Ω has
/// σ = √6 × 139 = 340 ppm against a 20 ppm limit, p(0.5) ≈ 0.05. Both are far below the 95 % the
/// verdict needs (standard error 0.04 at 100 trials).
#[test]
fn a_rate_table_too_short_for_its_tolerance_and_asymmetry_is_an_error() {
    let out = json(&[
        "check",
        "--simulate",
        "--trials",
        "100",
        "--format",
        "json",
        SF_SHORT,
    ]);
    let file = &out["files"][0];
    let found = simulated_findings(file);
    assert_eq!(found.len(), 2, "{found:?}");
    let expected = [
        (
            10,
            ["5.3.2", "12.9.3.1", "12.9.4.1"],
            "εK0 limit 20 ppm (5.3.2, line 10)",
        ),
        (
            13,
            ["5.3.2.1.2", "12.9.3.1", "12.9.4.2.2"],
            "asymmetry limit 20 ppm (5.3.2.1.2, line 13)",
        ),
    ];
    for (d, (line, clauses, text)) in found.iter().zip(expected) {
        assert_eq!(d["severity"], "error");
        assert_eq!(d["line"], line);
        let found: Vec<&str> = d["clauses"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_str().unwrap())
            .collect();
        assert_eq!(found, clauses);
        let message = d["message"].as_str().unwrap();
        for text in [text, "100 trials, seed 1431", "resolution factor r > 2"] {
            assert!(message.contains(text), "{text} in {message}");
        }
    }
    assert!(
        found[1]["message"]
            .as_str()
            .unwrap()
            .contains("read at 10 deg/s")
    );
    let simulation = file["simulation"].as_array().unwrap();
    let listed: Vec<(&str, &str)> = simulation
        .iter()
        .map(|s| {
            (
                s["requirement"].as_str().unwrap(),
                s["procedure"].as_str().unwrap(),
            )
        })
        .collect();
    assert_eq!(listed, [("5.3.2", "12.9"), ("5.3.2.1.2", "12.9")]);
    for s in simulation {
        assert!(s["resolution_factor"].is_null(), "{s}");
        assert!(s["pass_probability"][0].as_f64().unwrap() < 0.5, "{s}");
    }
}

/// A table to 300 deg/s each way with N = 0.01 deg/sqrt(h): the 36 s at 300 deg/s read the rate to
/// 0.1 ppm (the slope and the asymmetry are read there), a 12 s measurement at 10 deg/s to 4.8e-5
/// deg/s, 0.16 ppm of full scale (a linearity residual). The fractions nearest the limit, 0.8
/// and 1.25, put the 1000 ppm tolerance, the 300 ppm linearity error and the 300 ppm asymmetry at
/// least 60 ppm from their limits, over a hundred standard deviations of any of their estimates:
/// every device at 0.5 and 0.8 of its limit passes, every one at 1.25 and 2 fails.
#[test]
fn a_rate_table_that_resolves_its_scale_factor_limits_passes_the_bench() {
    let report = simulate::bench(
        &load(SF_GOOD),
        Settings {
            trials: 100,
            ..Settings::default()
        },
    );
    assert!(report.diagnostics.is_empty(), "{:?}", report.diagnostics);
    assert!(
        report.not_simulated.is_empty(),
        "{:?}",
        report.not_simulated
    );
    let simulated: Vec<&str> = report.results.iter().map(|r| r.requirement).collect();
    assert_eq!(simulated, ["5.3.2", "5.3.2.1.1", "5.3.2.1.2"]);
    for r in &report.results {
        assert_eq!(r.pass_probability, [1.0, 1.0, 0.0, 0.0], "{r:?}");
        assert!(r.resolution_factor.is_some_and(|r| r <= 1.25), "{r:?}");
    }
    // The JSON lists each of them.
    let out = json(&[
        "check",
        "--simulate",
        "--trials",
        "10",
        "--format",
        "json",
        SF_GOOD,
    ]);
    let listed: Vec<&str> = out["files"][0]["simulation"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["requirement"].as_str().unwrap())
        .collect();
    assert_eq!(listed, ["5.3.2", "5.3.2.1.1", "5.3.2.1.2"]);
    let run = cvgspec(&[
        "check",
        "--simulate",
        "--trials",
        "10",
        "--color",
        "never",
        SF_GOOD,
    ]);
    for text in [
        "5.3.2      εK0              12.9",
        "5.3.2.1.1  linearity error  12.9",
        "5.3.2.1.2  asymmetry        12.9",
    ] {
        assert!(run.stdout.contains(text), "{text} in {}", run.stdout);
    }
}

#[test]
fn a_rate_table_without_what_a_bench_needs_is_listed_not_run() {
    let text = std::fs::read_to_string(root().join(SF_SHORT)).unwrap();
    let bench = |text: &str| {
        let spec = spec::load("t.yaml", text.as_bytes(), Limits::default())
            .spec
            .unwrap();
        simulate::bench(
            &spec,
            Settings {
                trials: 2,
                ..Settings::default()
            },
        )
    };
    // Both lines positive: 12.9.4.2.2 has no pair to compare; the slope is still measured.
    let one_way = text.replace("direction: negative", "direction: positive");
    assert_ne!(one_way, text);
    let report = bench(&one_way);
    let simulated: Vec<&str> = report.results.iter().map(|r| r.requirement).collect();
    assert_eq!(simulated, ["5.3.2"]);
    let reasons: Vec<(&str, &str)> = report
        .not_simulated
        .iter()
        .map(|n| (n.requirement, n.reason.as_str()))
        .collect();
    assert_eq!(
        reasons,
        [(
            "5.3.2.1.2",
            "12.9.3.1 measures no input rate in both directions, which 12.9.4.2.2 compares"
        )]
    );
    // One line: no least-squares slope and no pair.
    let one_line = text.replace(
        "        - {input_rate: 10 deg/s, direction: negative, revolutions: 1, measurements: 1}\n",
        "",
    );
    assert_ne!(one_line, text);
    let report = bench(&one_line);
    assert!(report.results.is_empty(), "{:?}", report.results);
    let reasons: Vec<(&str, &str)> = report
        .not_simulated
        .iter()
        .map(|n| (n.requirement, n.reason.as_str()))
        .collect();
    assert_eq!(
        reasons,
        [
            ("5.3.2", "12.9.3.1 states fewer than two input rates"),
            ("5.3.2.1.2", "12.9.3.1 states fewer than two input rates")
        ]
    );
}

/// R and Q are read where each dominates the Allan variance; a record where neither ever dominates
/// cannot verify them.
#[test]
fn ramp_and_quantization_are_resolved_only_where_they_dominate() {
    let settings = Settings {
        trials: 100,
        ..Settings::default()
    };
    let resolved = simulate::bench(
        &load("tests/integration/fixtures/simulate/ramp-quantization-resolved.yaml"),
        settings,
    );
    assert!(
        resolved.diagnostics.is_empty(),
        "{:?}",
        resolved.diagnostics
    );
    for clause in ["5.3.3.2.d", "5.3.3.2.e"] {
        let r = resolved
            .results
            .iter()
            .find(|r| r.requirement == clause)
            .unwrap_or_else(|| panic!("{clause} on the bench"));
        // Each coefficient's own region spans several octaves: the estimates fall within a few %
        // of the truth, so p is 1 at 0.5 and 0 at 2 (not a borderline probability).
        assert!(r.resolution_factor.unwrap() <= 1.25, "{r:?}");
        assert!(r.pass_probability[0] >= 0.95 && r.pass_probability[3] <= 0.05);
    }
    let hidden = simulate::bench(
        &load("tests/integration/fixtures/simulate/ramp-quantization-hidden.yaml"),
        settings,
    );
    for (clause, line) in [("5.3.3.2.d", 19), ("5.3.3.2.e", 21)] {
        let r = hidden
            .results
            .iter()
            .find(|r| r.requirement == clause)
            .unwrap_or_else(|| panic!("{clause} on the bench"));
        // The fitted coefficient hardly depends on the true one: a device at twice the limit passes
        // about a third of the time (standard error 0.05), far above the 5 % a verdict needs.
        assert!(r.resolution_factor.is_none(), "{r:?}");
        assert!(r.pass_probability[3] > 0.15, "{r:?}");
        let d = hidden
            .diagnostics
            .iter()
            .find(|d| d.clauses.first().map(String::as_str) == Some(clause))
            .unwrap_or_else(|| panic!("a finding for {clause}"));
        assert_eq!(d.code, simulate::CODE);
        assert_eq!(d.severity, cvgspec::diagnostic::Severity::Error);
        assert_eq!(d.location.map(|l| l.line), Some(line));
        assert!(
            d.message.contains("resolution factor r > 2"),
            "{}",
            d.message
        );
    }
}

/// Every limit an example states and verifies through the 12.9, 12.11 or 12.12 series is either on
/// the bench or listed as not simulated with its reason.
#[test]
fn every_verified_limit_is_simulated_or_listed_with_a_reason() {
    use cvgspec::spec::BlankValue;
    use cvgspec::trace::{self, Status};
    for path in examples() {
        let path = rel(&path);
        let spec = load(&path);
        let report = simulate::bench(
            &spec,
            Settings {
                trials: 2,
                ..Settings::default()
            },
        );
        let accounted: Vec<&str> = report
            .results
            .iter()
            .map(|r| r.requirement)
            .chain(report.not_simulated.iter().map(|n| n.requirement))
            .collect();
        let (entries, _) = trace::trace(&spec);
        for e in entries {
            let data = e.procedures.iter().any(|p| {
                ["12.9", "12.11", "12.12"]
                    .iter()
                    .any(|d| p == d || p.starts_with(&format!("{d}.")))
            });
            let limit = spec.values.iter().any(|f| {
                f.clause.id == e.requirement
                    && matches!(f.value, BlankValue::Quantity(_) | BlankValue::Tolerance(_))
            });
            if e.status == Status::Verified && data && limit {
                assert!(
                    accounted.contains(&e.requirement.as_str()),
                    "{path}: {} is neither simulated nor listed",
                    e.requirement
                );
            }
        }
        assert!(report.not_simulated.iter().all(|n| !n.reason.is_empty()));
        let hysteresis = report
            .not_simulated
            .iter()
            .find(|n| n.requirement == "5.3.2.1.5")
            .expect("every example states a scale factor hysteresis");
        assert!(hysteresis.reason.contains("hysteresis"), "{hysteresis:?}");
    }
}

/// The turn-on time is resolved when 12.5.4 reads the indicated rate to the accuracy of 5.3.6.1, and
/// not when its tolerance is ten times wider: a transient from ten times the accuracy is then inside
/// the tolerance within a tenth of a reading.
#[test]
fn turn_on_time_is_resolved_with_the_stated_tolerance_only() {
    let settings = Settings {
        trials: 100,
        ..Settings::default()
    };
    let good = simulate::bench(
        &load("tests/integration/fixtures/simulate/turn-on.yaml"),
        settings,
    );
    assert!(good.diagnostics.is_empty(), "{:?}", good.diagnostics);
    let r = good
        .results
        .iter()
        .find(|r| r.requirement == "5.3.6.1")
        .expect("the turn-on time on the bench");
    // the readings' noise (N at 2000 Hz over 0.05 s: 0.011 deg/s) is 1 % of the tolerance, so
    // the estimate is the noise-free one: p = 1 at 0.5 and 0.8, 0 at 1.25 and 2
    assert_eq!(r.pass_probability, [1.0, 1.0, 0.0, 0.0], "{r:?}");
    let loose = simulate::bench(
        &load("tests/integration/fixtures/simulate/turn-on-loose-tolerance.yaml"),
        settings,
    );
    let r = loose
        .results
        .iter()
        .find(|r| r.requirement == "5.3.6.1")
        .unwrap();
    assert!(r.resolution_factor.is_none(), "{r:?}");
    assert_eq!(r.pass_probability[3], 1.0, "{r:?}");
    let d = &loose.diagnostics[0];
    assert_eq!(d.code, simulate::CODE);
    assert_eq!(d.clauses, ["5.3.6.1", "12.5.3", "12.5.4"]);
    assert_eq!(d.location.map(|l| l.line), Some(20));
    assert!(
        d.related
            .iter()
            .any(|r| r.label == "indicated rate tolerance"),
        "{d:?}"
    );
}
