//! `check --simulate`: the drift rate temperature ramp sensitivity DṪ (5.3.3.1.2.d) through the
//! 12.11.3.3.2 ramp run and the 12.11.4.3.2 reduction on the virtual test bench.
//!
//! Every run is seeded, so each assertion is either always or never true for this code; the bounds
//! are derived from the fixtures' numbers (stated at each).

use cvgspec::check::simulate::{self, Settings, SimulationResult};
use serde_json::Value;

use super::simulate_support::{parse as load_text, result, simulate_json as json, text as fixture};

const RESOLVED: &str = "tests/integration/fixtures/simulate/ramp-resolved.yaml";
const WITH_DT: &str = "tests/integration/fixtures/simulate/ramp-with-dt.yaml";
const CLAUSES: [&str; 3] = ["5.3.3.1.2.d", "12.11.3.3.2", "12.11.4.3.2"];

fn ramp_findings(file: &Value) -> Vec<&Value> {
    file["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|d| d["code"] == simulate::CODE && d["clauses"][0] == "5.3.3.1.2.d")
        .collect()
}

/// No DT: the bias change during the ramp is DṪ·Ṫ = f × 1.67 deg/h, divided by 1 + εK0 = 1.001.
/// The noise of a change is that of a 300 s window mean less the 30 min stabilization mean,
/// σ = N·√(1/300 s + 1/1800 s) = 0.037 deg/h; the margins to the limit, (1.001 − 0.8) × 1.67 =
/// 0.33 deg/h at 0.8 and (1.25 − 1.001) × 1.67 = 0.41 deg/h at 1.25, are 9 and 11 σ, so every
/// trial passes at 0.5 and 0.8 and fails at 1.25 and 2 (the chance of one exception in the ten
/// windows of 800 trials is below 10⁻¹⁴): r is at the interpolation floor of these fractions.
#[test]
fn a_ramp_run_without_dt_resolves_its_limit_and_reports_it_in_json() {
    let (code, file) = json(RESOLVED, "50");
    assert!(ramp_findings(&file).is_empty(), "{file}");
    let simulation = file["simulation"].as_array().unwrap();
    let s = simulation
        .iter()
        .find(|s| s["requirement"] == "5.3.3.1.2.d")
        .unwrap_or_else(|| panic!("5.3.3.1.2.d in {simulation:?}"));
    assert_eq!(s["procedure"], "12.11.4.3");
    assert_eq!(s["symbol"], "DṪ");
    assert_eq!(s["limit"], "100 (deg/h)/(degC/s)");
    assert_eq!(s["trials"], 50);
    assert_eq!(s["fractions"], serde_json::json!([0.5, 0.8, 1.25, 2.0]));
    assert_eq!(
        s["pass_probability"],
        serde_json::json!([1.0, 1.0, 0.0, 0.0])
    );
    assert!(
        s["resolution_factor"].as_f64().is_some_and(|r| r <= 1.25),
        "{s}"
    );
    let model = s["model"].as_str().unwrap();
    for text in [
        "30.0 min at the start temperature (drawn within 24.0 to 26.0 °C), then ramped to 75.0 °C at 1 degC/min (50.0 min)",
        "10 windows of 300 s, an assumed averaging time (12.11.4.3.2 states none): N/√w = 0.035 deg/h per window",
        "DṪ·Ṫ = 1.67 deg/h at the limit",
    ] {
        assert!(model.contains(text), "{text} in {model}");
    }
    assert!(!model.contains("DT·ΔT"), "{model}");
    assert!(
        file["not_simulated"]
            .as_array()
            .unwrap()
            .iter()
            .all(|n| n["requirement"] != "5.3.3.1.2.d"),
        "{file}"
    );
    // No other finding of the fixture is an error (0: no findings, or only warnings).
    assert_eq!(code, 0, "{file}");
}

/// The same run with DT = 0.1 (deg/h)/degC: at the end of the 50 °C ramp DT adds 5 deg/h of bias
/// change (4.75 deg/h at the last window's centre) to DṪ·Ṫ, so the estimate is at least
/// 4.75/(1/60 °C/s)/1.001 = 285 (deg/h)/(degC/s) at every fraction, 2.8 × the limit and 100 σ
/// above it: no trial passes.
#[test]
fn the_literal_reduction_cannot_resolve_a_ramp_beside_a_stated_dt() {
    let (code, file) = json(WITH_DT, "50");
    assert_eq!(code, 1);
    let found = ramp_findings(&file);
    assert_eq!(found.len(), 1, "{file}");
    let d = found[0];
    assert_eq!(d["severity"], "error");
    assert_eq!(d["clauses"], serde_json::json!(CLAUSES));
    assert_eq!(d["line"], 16);
    let message = d["message"].as_str().unwrap();
    for text in [
        "DṪ limit 100 (deg/h)/(degC/s)",
        "12.11.4.3.2 as written does not remove DT·ΔT: the DT limit 0.1 (deg/h)/degC over the 50.0 °C ramp at 1 degC/min alone charges 300 (deg/h)/(degC/s) to the ramp sensitivity, 3.00 × its limit 100 (deg/h)/(degC/s)",
        "p = 0.00, 0.00, 0.00, 0.00",
        "resolution factor r > 2",
    ] {
        assert!(message.contains(text), "{text} in {message}");
    }
    let related: Vec<&str> = d["related"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["label"].as_str().unwrap())
        .collect();
    assert!(related.contains(&"5.3.3.1.2.b DT"), "{related:?}");
    let s = ramp_result(&file);
    assert!(s["resolution_factor"].is_null(), "{s}");
}

fn ramp_result(file: &Value) -> &Value {
    file["simulation"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["requirement"] == "5.3.3.1.2.d")
        .expect("5.3.3.1.2.d on the bench")
}

#[test]
fn a_document_without_a_ramp_lists_the_ramp_sensitivity_not_simulated() {
    let text = fixture(RESOLVED);
    let ramp_setup = "        setup:\n          ramp:\n            stabilization: 30 min\n            start: 25 degC ± 1 degC\n            end: 75 degC\n            rate: 1 degC/min\n";
    assert!(text.contains(ramp_setup));
    let report = simulate::bench(
        &load_text("bare.yaml", &text.replace(ramp_setup, "")),
        Settings {
            trials: 4,
            ..Settings::default()
        },
    );
    assert!(
        report
            .results
            .iter()
            .all(|r| r.requirement != "5.3.3.1.2.d")
    );
    let n = report
        .not_simulated
        .iter()
        .find(|n| n.requirement == "5.3.3.1.2.d")
        .expect("the ramp sensitivity is listed");
    assert_eq!(n.procedure, "12.11.4.3");
    assert_eq!(
        n.reason,
        "12.11.3.3.2 states no temperature ramp (stabilization time, start temperature, end temperature and rate)"
    );
}

/// Φ(x), the standard normal distribution, from erfc by the rational approximation of Numerical
/// Recipes (2nd ed., 6.2, `erfcc`: fractional error below 1.2e-7).
fn phi(x: f64) -> f64 {
    let z = (x / std::f64::consts::SQRT_2).abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let erfc = t * poly.exp();
    if x >= 0.0 {
        1.0 - 0.5 * erfc
    } else {
        0.5 * erfc
    }
}

/// The resolved run with N = 0.06 deg/√h and the start exactly at 25 °C (a 3000 s ramp).
fn noisy() -> String {
    let text = fixture(RESOLVED);
    let (n, start) = ("limit: 0.01 deg/sqrt(h)", "start: 25 degC ± 1 degC");
    assert!(text.contains(n) && text.contains(start));
    text.replace(n, "limit: 0.06 deg/sqrt(h)")
        .replace(start, "start: 25 degC ± 0 degC")
}

/// The resolved run with N = 0.06 deg/√h: a window mean has σ_w = N/√(300 s) = 0.208 deg/h and
/// the stabilization mean σ₀ = N/√(1800 s) = 0.0849 deg/h (white noise: exact at the simulated
/// 64 samples per window). With L = 1.67 deg/h the bias change at the limit, a trial passes when
/// |f·L + e_k − x| ≤ 1.001·L for all ten windows (e_k ~ N(0, σ_w²) independent, x ~ N(0, σ₀²)
/// the stabilization mean, the 1.001 = 1 + εK0 the indicated rate divides by), so
/// p(f) = ∫ φ(x) Π_k [Φ((1.001·L − f·L + x)/σ_w) − Φ((−1.001·L − f·L + x)/σ_w)] dx / σ₀.
/// The start temperature's tolerance moves nothing without DT (εT is not stated).
#[test]
fn the_ramp_pass_probabilities_are_those_of_the_window_means() {
    let trials = 400u32;
    let text = noisy();
    let report = simulate::bench(
        &load_text("noisy.yaml", &text),
        Settings {
            trials,
            ..Settings::default()
        },
    );
    let r = result(&report.results, "5.3.3.1.2.d");
    let l = 100.0 / 60.0;
    let (sw, s0) = (0.06 / (300.0f64 / 3600.0).sqrt(), 0.06 / 0.5f64.sqrt());
    // Simpson's rule over ±8 σ₀ in 2000 steps: the integrand is smooth on the scale of σ₀/250.
    let exact = |f: f64| {
        let steps = 2000;
        let h = 16.0 * s0 / steps as f64;
        (0..=steps)
            .map(|i| {
                let x = -8.0 * s0 + h * i as f64;
                let weight = if i == 0 || i == steps {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                let window = phi((1.001 * l - f * l + x) / sw) - phi((-1.001 * l - f * l + x) / sw);
                let density =
                    (-0.5 * (x / s0).powi(2)).exp() / (s0 * (2.0 * std::f64::consts::PI).sqrt());
                weight * density * window.powi(10)
            })
            .sum::<f64>()
            * h
            / 3.0
    };
    for (p, f) in r.pass_probability.iter().zip(&r.fractions) {
        let q = exact(*f);
        // Four standard errors √(q(1 − q)/400) of 400 trials, plus one trial's 1/400 so that a
        // probability near 0 or 1 allows the odd exception (at q = 0.9997, three or more failures
        // have probability 3·10⁻⁴).
        let bound = 4.0 * (q * (1.0 - q) / f64::from(trials)).sqrt() + 1.0 / f64::from(trials);
        assert!(
            (p - q).abs() <= bound,
            "f = {f}: {p} against {q} ± {bound}: {r:?}"
        );
    }
    // The fixture's point: p(0.8) is where the noise decides.
    assert!(exact(0.8) > 0.2 && exact(0.8) < 0.8, "{}", exact(0.8));
}

#[test]
fn the_ramp_bench_is_reproducible() {
    let spec = load_text("noisy.yaml", &noisy());
    let settings = Settings {
        trials: 40,
        seed: 5,
    };
    let with = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| simulate::bench(&spec, settings))
    };
    let (one, two) = (with(1), with(2));
    let zero = |r: &SimulationResult| SimulationResult {
        seconds: 0.0,
        ..r.clone()
    };
    assert_eq!(
        zero(result(&one.results, "5.3.3.1.2.d")),
        zero(result(&two.results, "5.3.3.1.2.d"))
    );
    assert_eq!(one.diagnostics, two.diagnostics);
}

/// The examples state DT and leave 5.3.3.1.2.d not applicable, because the literal reduction charges
/// DT·ΔT/Ṫ to DṪ: 0.25 × 125 °C / (1/60 °C/s) = 1875, 4 × 125 / (2/60) = 15000 and
/// 0.0002 × 111 / (0.5/60) = 2.66 (deg/h)/(degC/s) against the limits they first had, 60, 1800 and
/// 0.5, c = 31.2, 8.33 and 5.33 times the limit. With that limit put back, the last window reads 95 %
/// of ΔT, so at f = 0.5 the estimate is about (0.5 + 0.95·c) × the limit; to pass, the noise would
/// have to cancel at least 90 % of DT·ΔT, while its 1σ over the ramp is at most a seventh of DT·ΔT
/// (K·√T = 4.3 of 31 deg/h tactical, 51 of 500 deg/h automotive; the navigation flicker floor 0.002
/// of 0.022 deg/h): more than six σ, so no trial passes at any fraction, and 10 trials show it.
#[test]
fn the_examples_ramp_limits_are_charged_their_dt_times_the_swing() {
    for (path, limit, line, charged) in [
        (
            "examples/automotive-open-loop-analog.yaml",
            "1800 (deg/h)/(degC/s)",
            179,
            "the DT limit 4 (deg/h)/degC over the 125 °C ramp at 2 degC/min alone charges 15000 (deg/h)/(degC/s) to the ramp sensitivity, 8.33 × its limit 1800 (deg/h)/(degC/s)",
        ),
        (
            "examples/navigation-hrg-whole-angle.yaml",
            "0.5 (deg/h)/(degC/s)",
            197,
            "the DT limit 0.0002 (deg/h)/degC over the 111 °C ramp at 0.5 degC/min alone charges 2.66 (deg/h)/(degC/s) to the ramp sensitivity, 5.33 × its limit 0.5 (deg/h)/(degC/s)",
        ),
        (
            "examples/tactical-mems-digital.yaml",
            "60 (deg/h)/(degC/s)",
            183,
            "the DT limit 0.25 (deg/h)/degC over the 125 °C ramp at 1 degC/min alone charges 1875 (deg/h)/(degC/s) to the ramp sensitivity, 31.2 × its limit 60 (deg/h)/(degC/s)",
        ),
    ] {
        let written = simulate::bench(
            &load_text(path, &fixture(path)),
            Settings {
                trials: 10,
                ..Settings::default()
            },
        );
        assert!(
            written
                .results
                .iter()
                .all(|r| r.requirement != "5.3.3.1.2.d")
                && written
                    .not_simulated
                    .iter()
                    .all(|n| n.requirement != "5.3.3.1.2.d"),
            "{path}: 5.3.3.1.2.d is not applicable"
        );
        // the limit put back in place of the not-applicable block, on the same line
        let text = fixture(path);
        let start = text
            .find("      temperature_ramp:\n        applicable: false\n")
            .expect("the ramp block");
        let end = start
            + text[start..]
                .find("effects instead.\n")
                .expect("its reason")
            + 17;
        let restored = format!(
            "{}      temperature_ramp:\n        limit: {limit}\n{}",
            &text[..start],
            &text[end..]
        );
        let report = simulate::bench(
            &load_text(path, &restored),
            Settings {
                trials: 10,
                ..Settings::default()
            },
        );
        let r = result(&report.results, "5.3.3.1.2.d");
        assert_eq!(r.pass_probability, [0.0; 4], "{path}: {r:?}");
        assert!(r.resolution_factor.is_none(), "{path}");
        let d = report
            .diagnostics
            .iter()
            .find(|d| d.clauses.first().is_some_and(|c| c == "5.3.3.1.2.d"))
            .unwrap_or_else(|| panic!("{path}: {:?}", report.diagnostics));
        assert_eq!(d.severity, cvgspec::diagnostic::Severity::Error, "{path}");
        assert_eq!(d.clauses, CLAUSES, "{path}");
        assert!(d.message.contains(charged), "{path}: {}", d.message);
        assert_eq!(d.location.map(|l| l.line), Some(line), "{path}");
    }
}
