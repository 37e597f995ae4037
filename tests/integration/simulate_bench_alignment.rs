//! `check --simulate`: the IA misalignment repeatability (5.3.4.2) through the repeated 12.12.3.1
//! run of 12.12.3.2, reduced by 12.12.4.2, on the virtual test bench.
//!
//! Every run is seeded, so each assertion is either always or never true for this code; the bounds
//! are derived from the fixtures' numbers (stated at each).

use cvgspec::check::simulate::{self, Settings, SimulationResult};

use super::simulate_support::{
    parse as load_text, result, simulate_json, simulated_findings, text,
};

const RESOLVED: &str = "tests/integration/fixtures/simulate/alignment-repeatability-resolved.yaml";
const UNRESOLVED: &str =
    "tests/integration/fixtures/simulate/alignment-repeatability-unresolved.yaml";

/// P(χ²ν ≤ x) for an even ν: 1 − e^(−x/2) Σ_{k < ν/2} (x/2)^k / k! (the Poisson sum).
fn chi_square_even(nu: u32, x: f64) -> f64 {
    let h = x / 2.0;
    let mut term = 1.0;
    let mut sum = 1.0;
    for k in 1..nu / 2 {
        term *= h / f64::from(k);
        sum += term;
    }
    1.0 - (-h).exp() * sum
}

#[test]
fn a_single_repetition_cannot_resolve_a_one_sigma_limit() {
    let (code, file) = simulate_json(UNRESOLVED, "400");
    assert_eq!(code, 1, "{file}");
    let file = &file;
    let found = simulated_findings(file);
    assert_eq!(found.len(), 1, "{found:?}");
    let d = found[0];
    assert_eq!(d["severity"], "error");
    // The 5.3.4.2 limit's line in the fixture.
    let line = text(UNRESOLVED)
        .lines()
        .position(|l| l.trim() == "limit: 100 urad")
        .unwrap()
        + 1;
    assert_eq!(d["line"], line as u64);
    assert_eq!(
        d["clauses"],
        serde_json::json!(["5.3.4.2", "12.12.3.2", "12.12.4.2"])
    );
    let message = d["message"].as_str().unwrap();
    for text in [
        "misalignment repeatability limit 100 urad",
        "2 runs (12.12.3.1 and 1 repetition)",
        "within ±0.00100 mrad of perpendicular",
        "resolution factor r > 2",
    ] {
        assert!(message.contains(text), "{text} in {message}");
    }
    let simulation = file["simulation"].as_array().unwrap();
    let s = simulation
        .iter()
        .find(|s| s["requirement"] == "5.3.4.2")
        .expect("5.3.4.2 in the simulation array");
    assert_eq!(s["procedure"], "12.12.4.2");
    assert_eq!(s["trials"], 400);
    assert!(s["resolution_factor"].is_null(), "{s}");
    let p: Vec<f64> = s["pass_probability"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    // Two runs: each angle's sample deviation is |z1 − z2|/√2 times σ/1.001 (the 1000 ppm εK0), so
    // it is within the limit with probability erf(1.001/(f√2)) and both angles with its square:
    // 0.9115, 0.6228, 0.3326, 0.1469 (math.erf); the ±1 urad tilt adds 3e-5 of σ² at most. Four
    // standard errors √(q(1 − q)/400) bound each; at f = 2 that keeps p above 0.05 (5.5 of them),
    // which is why r is not bounded.
    let exact = [0.9115, 0.6228, 0.3326, 0.1469];
    for (p, q) in p.iter().zip(exact) {
        let se = (q * (1.0 - q) / 400.0f64).sqrt();
        assert!((p - q).abs() <= 4.0 * se, "{p} against {q}");
    }
    assert!(p[3] > 0.05);
}

#[test]
fn fifty_repetitions_resolve_the_limit() {
    let report = simulate::bench(
        &load_text(RESOLVED, &text(RESOLVED)),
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
    let r = result(&report.results, "5.3.4.2");
    assert!(r.model.contains("51 runs"), "{}", r.model);
    // 51 runs: each angle's s²·50/σ² is χ²₅₀; the 5.8 urad (1σ) tilt and the 4.4 urad white rate
    // noise add (5.8² + 4.4²)/80² = 0.8 % to σ² at 0.8 × the limit. At 0.8, P(χ²₅₀ ≤ 78.1) = 0.993
    // for each angle, 0.986 for both; at 1.25, P(χ²₅₀ ≤ 32.0) = 0.022, 0.0005 for both
    // (Wilson–Hilferty). With 100 trials a pass probability of 0.986 falls below 0.95 (six or
    // more failures, Poisson 1.4) with probability 0.003 and one of 0.0005 rises above 0.05 with
    // less than 1e-9: r at the interpolation floor of the fractions, 1.22.
    assert!(r.pass_probability[1] >= 0.95, "{r:?}");
    assert!(r.pass_probability[2] <= 0.05, "{r:?}");
    assert!(r.resolution_factor.is_some_and(|r| r <= 1.25), "{r:?}");
}

#[test]
fn the_pass_probabilities_are_those_of_the_sample_deviations() {
    // Ten repetitions without a stated perpendicularity, the device noise free: each angle's
    // s²·10/σ² is χ²₁₀ with σ = f·limit/1.001 (the 1000 ppm εK0), the angles independent, so
    // p(f) = P(χ²₁₀ ≤ 10·(1.001/f)²)².
    let ten = text(UNRESOLVED)
        .replace("repetitions: 1\n", "repetitions: 10\n")
        .replace("      alignment: 0.001 mrad\n", "");
    assert_ne!(ten, text(UNRESOLVED));
    let trials = 400u32;
    let report = simulate::bench(
        &load_text("ten.yaml", &ten),
        Settings {
            trials,
            ..Settings::default()
        },
    );
    let r = result(&report.results, "5.3.4.2");
    assert!(r.model.contains("no mounting error"), "{}", r.model);
    for (f, p) in r.fractions.iter().zip(&r.pass_probability) {
        let q = chi_square_even(10, 10.0 * (1.001 / f).powi(2)).powi(2);
        // Four standard errors √(q(1 − q)/400), and one trial's worth where q is 0 or 1.
        let se = (q * (1.0 - q) / f64::from(trials)).sqrt();
        assert!(
            (p - q).abs() <= 4.0 * se + 1.0 / f64::from(trials),
            "f = {f}: {p} against {q}"
        );
    }
}

#[test]
fn a_document_without_repetitions_or_statistic_lists_it_not_simulated() {
    let base = text(RESOLVED);
    let repetitions = "      setup:\n        repetitions: 50\n";
    assert!(base.contains(repetitions));
    let bare = base.replace(repetitions, "");
    let settings = Settings {
        trials: 2,
        ..Settings::default()
    };
    let report = simulate::bench(&load_text("bare.yaml", &bare), settings);
    let n = report
        .not_simulated
        .iter()
        .find(|n| n.requirement == "5.3.4.2")
        .expect("the repeatability is listed");
    assert_eq!(n.procedure, "12.12.4.2");
    assert_eq!(n.reason, "12.12.3.2 states no number of repetitions");
    assert!(report.results.iter().all(|r| r.requirement != "5.3.4.2"));

    let no_statistic = base.replace("      statistic: 1-sigma\n", "");
    let report = simulate::bench(&load_text("bare.yaml", &no_statistic), settings);
    let n = report
        .not_simulated
        .iter()
        .find(|n| n.requirement == "5.3.4.2")
        .expect("the repeatability is listed");
    assert_eq!(
        n.reason,
        "5.3.4.2 states no statistic (maximum spread or 1σ)"
    );

    // A zero limit is stated but not a limit a device can be put at a fraction of.
    let zero = base.replace("limit: 100 urad", "limit: 0 urad");
    let report = simulate::bench(&load_text("zero.yaml", &zero), settings);
    let n = report
        .not_simulated
        .iter()
        .find(|n| n.requirement == "5.3.4.2")
        .expect("the repeatability is listed");
    assert_eq!(n.procedure, "12.12");
    assert_eq!(
        n.reason,
        "the repeatability bench needs a positive 5.3.4.2 limit"
    );
}

#[test]
fn the_repeatability_bench_is_the_same_on_any_number_of_threads() {
    let spec = load_text(UNRESOLVED, &text(UNRESOLVED));
    let settings = Settings {
        trials: 40,
        seed: 7,
    };
    let with = |threads: usize| {
        let report = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| simulate::bench(&spec, settings));
        SimulationResult {
            seconds: 0.0,
            ..result(&report.results, "5.3.4.2").clone()
        }
    };
    assert_eq!(with(1), with(2));
}
