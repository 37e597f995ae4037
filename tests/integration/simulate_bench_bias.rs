//! `check --simulate`: the bias (5.3.3.1.1), its repeatability (5.3.3.1.1, 12.11.3.2) and the drift
//! rate temperature sensitivity (5.3.3.1.2.b, 12.11.3.3.1) on the virtual test bench.
//!
//! Every run is seeded, so each assertion is either always or never true for this code; the bounds
//! below are derived from the fixtures' numbers (stated at each) and sit several standard errors
//! from what the bench measures.

use cvgspec::check::simulate::{self, Settings, SimulationResult};

use super::common::{cvgspec, root};
use super::simulate_support::{load, parse as load_text, simulate_json, simulated_findings};

const RESOLVED: &str = "tests/integration/fixtures/simulate/bias-resolved.yaml";
const UNRESOLVED: &str = "tests/integration/fixtures/simulate/bias-unresolved.yaml";

fn settings() -> Settings {
    Settings {
        trials: 100,
        ..Settings::default()
    }
}

fn find<'a>(results: &'a [SimulationResult], symbol: &str) -> &'a SimulationResult {
    results
        .iter()
        .find(|r| r.symbol == symbol)
        .unwrap_or_else(|| panic!("{symbol} in {results:?}"))
}

#[test]
fn each_unresolvable_requirement_is_an_error_with_its_clauses() {
    let (code, file) = simulate_json(UNRESOLVED, "100");
    assert_eq!(code, 1, "{file}");
    let file = &file;
    let found = simulated_findings(file);
    let expected: [(u64, [&str; 3], &[&str]); 3] = [
        (
            16,
            ["5.3.3.1.1", "12.11.3.1", "12.11.4.1.1"],
            &[
                "DF limit 0.001 deg/h",
                "mounting error drawn per run within 10.0 mrad",
            ],
        ),
        (
            19,
            ["5.3.3.1.1", "12.11.3.2", "12.11.4.2"],
            &["bias repeatability limit 1 deg/h", "3 runs, each turned on"],
        ),
        (
            23,
            ["5.3.3.1.2.b", "12.11.3.3.1", "12.11.4.3.1"],
            &[
                "DT limit 0.1 (deg/h)/degC",
                "2 temperatures (25.0 to 27.0 °C)",
            ],
        ),
    ];
    assert_eq!(found.len(), expected.len(), "{found:?}");
    for (d, (line, clauses, texts)) in found.iter().zip(expected) {
        assert_eq!(d["severity"], "error");
        assert_eq!(d["line"], line);
        assert_eq!(d["clauses"], serde_json::json!(clauses));
        let message = d["message"].as_str().unwrap();
        for text in texts.iter().chain(&["resolution factor r > 2"]) {
            assert!(message.contains(text), "{text} in {message}");
        }
    }
    let simulation = file["simulation"].as_array().unwrap();
    let p = |symbol: &str| -> Vec<f64> {
        let s = simulation
            .iter()
            .find(|s| s["symbol"] == symbol)
            .unwrap_or_else(|| panic!("{symbol}"));
        assert!(s["resolution_factor"].is_null(), "{s}");
        s["pass_probability"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    // DF: the tilt's north component is uniform over a disc of radius R = 0.106 deg/h projected on
    // a line, of density at most 2/(πR); |DF̂| ≤ 0.001 deg/h then holds with probability at most
    // 0.004/(πR) = 0.012 at every fraction, far below the 0.95 a pass needs.
    assert!(p("DF")[0] < 0.2, "{:?}", p("DF"));
    // Repeatability: three noise-free runs; at twice the limit, s < limit when χ²₂ < 2·(1/2)², with
    // probability 1 − e^(−1/4) = 0.22 (the 10 mrad mounting adds 0.05 deg/h per run beside σ =
    // 2 deg/h), far above the 0.05 a sure fail allows.
    assert!(p("bias repeatability")[3] > 0.1);
    // DT: the fitted slope is DT·(1 + (u₂ − u₁)/2) with uᵢ uniform on ±2 °C; at twice the limit it
    // passes when u₂ − u₁ (triangular on ±4 °C) falls in [−3, −1] °C: probability 0.25.
    assert!(p("DT")[3] > 0.1);
}

#[test]
fn a_well_designed_document_passes_the_bias_bench() {
    let report = simulate::bench(&load(RESOLVED), settings());
    assert!(report.diagnostics.is_empty(), "{:?}", report.diagnostics);
    assert!(
        report.not_simulated.is_empty(),
        "{:?}",
        report.not_simulated
    );
    let simulated: Vec<(&str, &str)> = report
        .results
        .iter()
        .map(|r| (r.requirement, r.procedure))
        .collect();
    assert_eq!(
        simulated,
        [
            ("5.3.3.1.1", "12.11.4.1.1"),
            ("5.3.3.1.1", "12.11.4.2"),
            ("5.3.3.1.2.b", "12.11.4.3")
        ]
    );
    // DF: the run mean's σ = N/√T = 0.032 deg/h against 1 deg/h. Repeatability: 100 runs give the
    // sample σ within ±25 % with probability 1 − P(χ²₉₉ < 63.4) − P(χ²₉₉ > 154.7) > 0.99. DT: the
    // set-point tolerance moves the slope by 0.5 % (1σ) over 125 °C. Each passes surely at 0.5 and
    // 0.8 and fails surely at 1.25 and 2: r at the interpolation floor of these fractions.
    for r in &report.results {
        assert!(r.resolution_factor.is_some_and(|r| r <= 1.25), "{r:?}");
        assert!(r.pass_probability[1] >= 0.95 && r.pass_probability[2] <= 0.05);
    }
    assert!(
        find(&report.results, "DF")
            .model
            .contains("within 0.100 mrad")
    );
}

#[test]
fn a_document_without_repetitions_or_temperatures_lists_those_not_simulated() {
    let text = std::fs::read_to_string(root().join(RESOLVED)).unwrap();
    let repetitions = "        setup:\n          repetitions: 100\n";
    let temperatures = "        setup:\n          temperature:\n            first: 25 degC ± 1 degC\n            additional:\n              - -40 degC ± 1 degC\n              - 85 degC ± 1 degC\n";
    assert!(text.contains(repetitions) && text.contains(temperatures));
    let bare = text.replace(repetitions, "").replace(temperatures, "");
    let report = simulate::bench(
        &load_text("bare.yaml", &bare),
        Settings {
            trials: 4,
            ..Settings::default()
        },
    );
    let n = report
        .not_simulated
        .iter()
        .find(|n| n.procedure == "12.11.4.2")
        .expect("the repeatability is listed");
    assert_eq!(n.requirement, "5.3.3.1.1");
    assert_eq!(n.reason, "12.11.3.2 states no number of repetitions");
    let t = report
        .not_simulated
        .iter()
        .find(|n| n.procedure == "12.11.4.3")
        .expect("the temperature sensitivity is listed");
    assert_eq!(t.requirement, "5.3.3.1.2.b");
    assert_eq!(t.reason, "12.11.3.3.1 states no test temperatures");
    let simulated: Vec<&str> = report.results.iter().map(|r| r.procedure).collect();
    assert_eq!(simulated, ["12.11.4.1.1"]);
}

#[test]
fn the_bias_bench_is_reproducible() {
    let spec = load(UNRESOLVED);
    let settings = Settings {
        trials: 40,
        seed: 5,
    };
    let zero = |r: Vec<SimulationResult>| {
        r.into_iter()
            .map(|r| SimulationResult { seconds: 0.0, ..r })
            .collect::<Vec<_>>()
    };
    let with = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| simulate::bench(&spec, settings))
    };
    let (one, two) = (with(1), with(2));
    assert_eq!(zero(one.results), zero(two.results));
    assert_eq!(one.diagnostics, two.diagnostics);
}

/// The examples on the bias bench, at 100 trials. A device at every stated limit has its rate
/// random walk at the K limit, which moves the mean of a run of length T by σ = K·√(T/3) from the
/// bias it started with: 82 deg/h over the automotive 8 h run, 6 deg/h over the tactical 12 h run
/// (no K is stated for the navigation gyro, whose runs scatter by their flicker). The examples'
/// limits were set with this bench: bias 360, 0.015 and 25 deg/h, repeatability (1σ, ten runs)
/// 250, 0.01 and 15 deg/h, so the wander is at most 40 % of a limit at half the limit. Each
/// is resolved: half the limit passes (p > 0.8; a ten-run sample σ lies within 0.61–1.37 of the
/// true σ with 90 %, which with the wander keeps p(0.5) ≥ 0.95 and p(2) ≤ 0.05) and twice it fails.
#[test]
fn the_examples_on_the_bias_bench() {
    for path in [
        "examples/automotive-open-loop-analog.yaml",
        "examples/navigation-hrg-whole-angle.yaml",
        "examples/tactical-mems-digital.yaml",
    ] {
        let report = simulate::bench(&load(path), settings());
        let ours: Vec<&SimulationResult> = report
            .results
            .iter()
            .filter(|r| r.procedure.starts_with("12.11.4") && r.requirement != "5.3.3.1.2.d")
            .collect();
        let symbols: Vec<&str> = ours.iter().map(|r| r.symbol).collect();
        assert_eq!(symbols, ["DF", "bias repeatability", "DT"], "{path}");
        for r in ours {
            assert!(r.resolution_factor.is_some(), "{path}: {r:?}");
            assert!(r.pass_probability[0] > 0.8, "{path}: {r:?}");
            assert!(r.pass_probability[3] <= 0.05, "{path}: {r:?}");
        }
    }
}

#[test]
fn the_human_table_aligns_the_longer_names() {
    let run = cvgspec(&[
        "check",
        "--simulate",
        "--trials",
        "10",
        "--color",
        "never",
        RESOLVED,
    ]);
    let lines: Vec<&str> = run.stdout.lines().collect();
    let header = lines
        .iter()
        .position(|l| l.trim_start().starts_with("clause"))
        .expect("the table's heading");
    let column = |line: &str, text: &str| {
        line.find(text)
            .unwrap_or_else(|| panic!("{text} in {line}"))
    };
    let (quantity, procedure) = (
        column(lines[header], "quantity"),
        column(lines[header], "procedure"),
    );
    for (symbol, name) in [
        ("DF", "12.11.4.1.1"),
        ("bias repeatability", "12.11.4.2"),
        ("DT", "12.11.4.3"),
    ] {
        let row = lines[header + 1..]
            .iter()
            .find(|l| l.contains(name))
            .unwrap_or_else(|| panic!("{name} in {}", run.stdout));
        assert_eq!(column(row, symbol), quantity, "{row}");
        assert_eq!(column(row, name), procedure, "{row}");
    }
}

/// A bias limit of 2 deg/h beside an angle random walk of 1 deg/√h over a 1 h run.
const GAUSSIAN: &str = "
gyro:
  mode: force-rebalance
  output: digital
requirements:
  scale_factor:
    ranges:
      - nominal: 0.001 (deg/s)/LSB ± 1000 ppm
  drift_rate:
    bias:
      limit: 2 deg/h
      sign: plus-minus
    random:
      angle_random_walk:
        limit: 1 deg/sqrt(h)
tests:
  drift_rate_series:
    bias:
      classes: [acceptance]
    setup:
      orientation: vertical
      duration: 1 h
      sample_interval: 1 s
project:
  latitude: 45 deg
";

#[test]
fn the_bias_pass_probabilities_are_those_of_the_run_mean() {
    let report = simulate::bench(
        &load_text("gaussian.yaml", GAUSSIAN),
        Settings {
            trials: 400,
            ..Settings::default()
        },
    );
    let df = find(&report.results, "DF");
    assert!(
        df.model.contains("random drift N at the stated limits"),
        "{}",
        df.model
    );
    // DF̂ = f·2 deg/h/(1 + εK0) + e with e normal of σ = N/√T = 1 deg/h, so
    // p(f) = Φ(2 − 2f) − Φ(−2 − 2f) (the 1000 ppm εK0 moves it by less than 0.001):
    // Φ(1) − Φ(−3), Φ(0.4) − Φ(−3.6), Φ(−0.5) − Φ(−4.5), Φ(−2) − Φ(−6) from the normal table.
    let exact = [0.8400, 0.6553, 0.3085, 0.0228];
    for (p, q) in df.pass_probability.iter().zip(exact) {
        // Four standard errors √(q(1 − q)/400) of 400 trials.
        let se = (q * (1.0 - q) / 400.0f64).sqrt();
        assert!((p - q).abs() <= 4.0 * se, "{p} against {q}: {df:?}");
    }
}
