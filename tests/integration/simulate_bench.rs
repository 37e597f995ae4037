//! `check --simulate`: the virtual test bench (testability/simulated-resolution).
//!
//! The verdicts below rest on pass probabilities far from the 95 % / 5 % thresholds (stated at each
//! assertion with their standard error), and every run is seeded, so each assertion is either always
//! or never true for this code.

use cvgspec::check::simulate::{self, FRACTIONS, Settings, SimulationResult};
use cvgspec::spec::{self, Limits, Spec};
use serde_json::Value;

use super::common::{cvgspec, examples, rel, root};

const SHORT: &str = "tests/integration/fixtures/simulate/drift-too-short.yaml";
const GOOD: &str = "tests/integration/fixtures/simulate/well-designed.yaml";

fn load(path: &str) -> Spec {
    let bytes = std::fs::read(root().join(path)).unwrap();
    spec::load(path, &bytes, Limits::default())
        .spec
        .expect("the fixture binds")
}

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

fn simulated_findings(file: &Value) -> Vec<&Value> {
    file["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|d| d["code"] == simulate::CODE)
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
    let spec = load(SHORT);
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
    assert_eq!(deterministic(&one.results), deterministic(&two.results));
    assert_eq!(one.diagnostics, two.diagnostics);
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

/// The examples' simulated findings at 100 trials: none is an error. N, linearity and misalignment
/// resolve in every example (r at its floor of 1.22); K, read only in the last octaves of each
/// record, and the tactical B, read where N and K leave little plateau, are warnings that the
/// analytic `testability/drift-record-length` rule also raises.
#[test]
fn the_examples_on_the_bench() {
    let expected: [(&str, &[&str]); 3] = [
        ("examples/automotive-open-loop-analog.yaml", &[]),
        ("examples/navigation-hrg-whole-angle.yaml", &[]),
        ("examples/tactical-mems-digital.yaml", &[]),
    ];
    assert_eq!(
        examples().iter().map(|p| rel(p)).collect::<Vec<_>>(),
        expected.iter().map(|e| e.0).collect::<Vec<_>>()
    );
    for (path, errors) in expected {
        let report = simulate::bench(
            &load(path),
            Settings {
                trials: 100,
                ..Settings::default()
            },
        );
        // The bias benches (12.11.4.1.1, 12.11.4.2, 12.11.4.3) are checked in simulate_bench_bias.
        let simulated: Vec<&str> = report
            .results
            .iter()
            .filter(|r| !r.procedure.starts_with("12.11.4"))
            .map(|r| r.requirement)
            .collect();
        assert_eq!(
            simulated,
            [
                "5.3.3.2.a",
                "5.3.3.2.b",
                "5.3.3.2.c",
                "5.3.2.1.1",
                "5.3.4.1"
            ],
            "{path}"
        );
        let mut found: Vec<&str> = report
            .diagnostics
            .iter()
            .filter(|d| d.severity == cvgspec::diagnostic::Severity::Error)
            .filter(|d| {
                !d.clauses
                    .iter()
                    .any(|c| ["12.11.4.1.1", "12.11.4.2", "12.11.4.3.1"].contains(&c.as_str()))
            })
            .flat_map(|d| d.clauses.first())
            .map(String::as_str)
            .collect();
        found.sort_unstable();
        assert_eq!(found, errors, "{path}");
        for r in &report.results {
            if ["5.3.3.2.a", "5.3.2.1.1", "5.3.4.1"].contains(&r.requirement) {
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
