//! The worst case of 8.3 over a box is exact: over 100 random boxes and coefficient sets (with
//! nonlinearity, asymmetry, misalignment, Sa·a and εT·ΔT), no point of a dense grid has a larger
//! error, and the grid through the reported point reaches it.

use cvgspec::model::{Coefficients, EnvironmentRange, Inputs, OutputType, Variable, worst_case};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

const DEG: f64 = std::f64::consts::PI / 180.0;
const G: f64 = 9.80665;

/// The model's own error at `x`, the quantity the worst case bounds.
fn error(c: &Coefficients, x: &Inputs) -> f64 {
    let out = c.output(x).unwrap();
    c.indicated_rate(out, x).unwrap() - x.omega[0]
}

fn sym(rng: &mut ChaCha8Rng, scale: f64) -> f64 {
    rng.random_range(-scale..=scale)
}

fn range(variable: Variable, a: f64, b: f64) -> EnvironmentRange {
    EnvironmentRange {
        variable,
        low: a.min(b),
        high: a.max(b),
    }
}

/// A random coefficient set of tactical-grade size and a random box over ωIRA, ωXRA, ΔT and a(IRA).
fn case(rng: &mut ChaCha8Rng) -> (Coefficients, Vec<EnvironmentRange>) {
    let mut c = Coefficients::ideal(OutputType::Analog, 0.1 * DEG);
    c.bias = sym(rng, 20.0) * DEG / 3600.0;
    c.scale_factor_error = sym(rng, 3000e-6);
    c.scale_factor_temperature = sym(rng, 60e-6);
    c.scale_factor_acceleration = [sym(rng, 200e-6) / G, 0.0, 0.0];
    c.scale_factor_asymmetry = sym(rng, 800e-6);
    // up to 5e-7 per (deg/s)² : a few thousand ppm at 100 deg/s
    c.scale_factor_nonlinearity = sym(rng, 5e-7) / (DEG * DEG);
    c.misalignment_y = sym(rng, 5e-3);
    c.drift_temperature = sym(rng, 0.2) * DEG / 3600.0;
    c.drift_acceleration = [sym(rng, 5.0) * DEG / 3600.0 / G, 0.0, 0.0];
    let w = 300.0 * DEG;
    let ranges = vec![
        range(Variable::Rate(0), sym(rng, w), sym(rng, w)),
        range(Variable::Rate(1), sym(rng, w), sym(rng, w)),
        range(Variable::DeltaTemperature, sym(rng, 70.0), sym(rng, 70.0)),
        range(
            Variable::Acceleration(0),
            sym(rng, 10.0 * G),
            sym(rng, 10.0 * G),
        ),
    ];
    (c, ranges)
}

/// `n` evenly spaced points of a range, and `extra` (the reported coordinate) among them.
fn axis(r: &EnvironmentRange, n: usize, extra: f64) -> Vec<f64> {
    let mut v: Vec<f64> = (0..n)
        .map(|i| r.low + (r.high - r.low) * i as f64 / (n - 1) as f64)
        .collect();
    v.push(extra);
    v
}

fn set(x: &mut Inputs, v: Variable, value: f64) {
    match v {
        Variable::Rate(i) => x.omega[i] = value,
        Variable::DeltaTemperature => x.delta_temperature = value,
        Variable::Acceleration(i) => x.acceleration[i] = value,
        _ => unreachable!("the boxes range these four"),
    }
}

#[test]
fn the_worst_case_is_the_maximum_over_100_random_boxes() {
    let mut rng = ChaCha8Rng::seed_from_u64(1431);
    let mut interior = 0;
    for case_no in 0..100 {
        let (c, ranges) = case(&mut rng);
        let wc = worst_case(&c, &Inputs::default(), &ranges).unwrap();
        let reported: Vec<f64> = wc.corner.iter().map(|p| p.1).collect();
        let axes: Vec<Vec<f64>> = ranges
            .iter()
            .zip(&reported)
            .zip([41, 41, 5, 5])
            .map(|((r, &at), n)| axis(r, n, at))
            .collect();
        // Tolerance: an evaluation's rounding is a few ulps of its largest term, the rate
        // W ≤ 300 deg/s (indicated rate ≈ ω, their difference the error): at most 8 roundings of
        // ≤ 2W each, taken twice (the worst case's form and the model evaluate in different
        // orders), so 32·ε·W.
        let w = ranges[..2]
            .iter()
            .map(|r| r.low.abs().max(r.high.abs()))
            .fold(0.0, f64::max);
        let tol = 32.0 * f64::EPSILON * w;
        let mut grid_max: f64 = 0.0;
        let mut x = Inputs::default();
        for &a in &axes[0] {
            for &b in &axes[1] {
                for &t in &axes[2] {
                    for &g in &axes[3] {
                        for (r, v) in ranges.iter().zip([a, b, t, g]) {
                            set(&mut x, r.variable, v);
                        }
                        grid_max = grid_max.max(error(&c, &x).abs());
                    }
                }
            }
        }
        assert!(
            wc.error.abs() >= grid_max - tol,
            "case {case_no}: reported {} below the grid's {grid_max}",
            wc.error.abs()
        );
        if wc.limit.is_none() {
            // the grid holds the reported point: it reaches the reported value
            assert!(
                grid_max >= wc.error.abs() - tol,
                "case {case_no}: reported {} above anything the grid through it finds ({grid_max})",
                wc.error.abs()
            );
            let mut at = Inputs::default();
            for (r, v) in ranges.iter().zip(&reported) {
                set(&mut at, r.variable, *v);
            }
            assert_eq!(
                error(&c, &at),
                wc.error,
                "case {case_no}: the model at the point"
            );
        }
        let on_end = |i: usize| reported[i] == ranges[i].low || reported[i] == ranges[i].high;
        if !on_end(0) || !on_end(1) {
            interior += 1;
        }
    }
    // the boxes exercise the stationary points, not only the corners (this seed: 8 of 100)
    assert!(
        interior >= 5,
        "only {interior} extremes off the rate corners"
    );
}

/// The audit's case (issue 17): εK0 = −2000 ppm, εT = −50 ppm/K, nonlinearity 1.6667e−7 (deg/s)⁻²,
/// 25 … 85 °C, ±150 deg/s. At ΔT = 60 K, e(ω) = −ω·ε/(1 + ε) with ε = −a + u, a = 0.005,
/// u = nl·ω²; de/dω = 0 gives u² + (a + 3b)·u − a·b = 0 with b = 1 − a, so
/// u = (√((a + 3b)² + 4ab) − (a + 3b))/2 and |e| = ω·(a − u)/(b + u), written here by hand.
#[test]
fn the_audit_case_reports_the_true_extremum() {
    let mut c = Coefficients::ideal(OutputType::Analog, 0.1 * DEG);
    c.scale_factor_error = -2000e-6;
    c.scale_factor_temperature = -50e-6;
    let nl_deg = 1.6666666666666667e-7;
    c.scale_factor_nonlinearity = nl_deg / (DEG * DEG);
    let ranges = [
        range(Variable::DeltaTemperature, 0.0, 60.0),
        range(Variable::Rate(0), -150.0 * DEG, 150.0 * DEG),
    ];
    let wc = worst_case(&c, &Inputs::default(), &ranges).unwrap();
    let (a, b): (f64, f64) = (0.005, 0.995);
    let s = a + 3.0 * b;
    let u = ((s * s + 4.0 * a * b).sqrt() - s) / 2.0;
    let omega = (u / nl_deg).sqrt();
    let expected = omega * (a - u) / (b + u);
    let got = wc.error.abs() / DEG;
    // the cancellation ω/(1+ε) − ω loses log10(ω/e) ≈ 2.5 digits of the rate's ulp
    assert!(
        (got - expected).abs() <= 1e3 * f64::EPSILON * expected,
        "{got} vs {expected}"
    );
    assert_eq!(wc.corner[0], (Variable::DeltaTemperature, 60.0));
    // the maximum is flat: its location is known to √ε relative
    let at = wc.corner[1].1.abs() / DEG;
    assert!((at - omega).abs() <= 1e-6 * omega, "{at} vs {omega}");
}
