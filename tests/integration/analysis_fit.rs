//! 12.11.4.1.2 b) fit of N, B, K, R, Q: exact recovery from a noise-free curve whose design matrix is
//! hopeless unless its columns are scaled, the read-off cross-check, and confidence-interval coverage
//! on white rate noise.

use cvgspec::analysis::allan::{AllanPoint, AllanVariance, TauSet, overlapping_allan_variance};
use cvgspec::analysis::allan_fit::{
    DriftCoefficients, FLICKER_FACTOR, FitError, fit_drift_coefficients, fit_selected_coefficients,
};
use cvgspec::analysis::confidence::{NoiseType, edf, variance_interval};
use nalgebra::DMatrix;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

const DEG: f64 = std::f64::consts::PI / 180.0;
const HOUR: f64 = 3600.0;

/// A gyro with every term: N = 0.15 °/√h, B = 0.5 °/h, K = 0.01 (°/h)/√h, R = 0.02 (°/h)/h, Q = 1 µrad.
fn gyro() -> DriftCoefficients {
    DriftCoefficients {
        n: 0.15 * DEG / HOUR.sqrt(),
        b: 0.5 * DEG / HOUR,
        k: 0.01 * DEG / HOUR / HOUR.sqrt(),
        r: 0.02 * DEG / HOUR / HOUR,
        q: 1e-6,
    }
}

/// The exact model curve at octave τ from 1 ms to 2^30 ms (12 days), M = 2^32 samples at 1 kHz.
fn model_curve(c: &DriftCoefficients) -> AllanVariance {
    let tau0 = 1e-3;
    let samples = 1usize << 32;
    let points = (0..30)
        .map(|j| {
            let n = 1usize << j;
            let tau = n as f64 * tau0;
            AllanPoint {
                n,
                tau,
                avar: c.avar(tau),
                terms: samples + 1 - 2 * n,
            }
        })
        .collect();
    AllanVariance {
        samples,
        tau0,
        points,
    }
}

fn condition_number(a: &DMatrix<f64>) -> f64 {
    let sv = a.clone().singular_values();
    sv.max() / sv.min()
}

/// Noise-free data over nine decades of τ: the weighted fit must return the coefficients to within the
/// rounding that the scaled problem amplifies: for the scaled unknowns x, |δx_j| ≤ cond · 100 ε · ‖x‖
/// (100 ulps for the QR and the weights), so unknown j has relative error cond · 100 ε · ‖x‖/|x_j|,
/// halved for the coefficient (the square root of the unknown). Unscaled, the weighted design matrix has a condition number whose square (that of its
/// normal equations) exceeds 1/ε: solved that way, not one digit would be certain.
#[test]
fn recovers_all_five_coefficients_of_an_ill_conditioned_curve() {
    let c = gyro();
    let curve = model_curve(&c);
    // the design matrix of the fit, weighted like the fit weights its rows (1/σ̂², up to √(ν/2))
    let rows = curve.points.len();
    let mut raw = DMatrix::<f64>::zeros(rows, 5);
    for (i, p) in curve.points.iter().enumerate() {
        let t = p.tau;
        let f = [1.0 / t, FLICKER_FACTOR, t / 3.0, t * t / 2.0, 3.0 / (t * t)];
        let w = (edf(NoiseType::AngleRandomWalk, curve.samples, p.n) / 2.0).sqrt() / p.avar;
        for j in 0..5 {
            raw[(i, j)] = w * f[j];
        }
    }
    let mut scaled = raw.clone();
    let mut norms = [0.0; 5];
    for (j, norm) in norms.iter_mut().enumerate() {
        *norm = scaled.column(j).norm();
        scaled.column_mut(j).unscale_mut(*norm);
    }
    let squares = [c.n, c.b, c.k, c.r, c.q].map(|v| v * v);
    let x: Vec<f64> = squares.iter().zip(norms).map(|(s, n)| s * n).collect();
    let x_norm = x.iter().map(|v| v * v).sum::<f64>().sqrt();
    let cond_raw = condition_number(&raw);
    let cond_scaled = condition_number(&scaled);
    assert!(
        cond_raw * cond_raw > 1.0 / f64::EPSILON,
        "raw condition {cond_raw:e}"
    );
    assert!(cond_scaled < 10.0, "scaled condition {cond_scaled:e}");
    let fit = fit_drift_coefficients(&curve).unwrap().fit;
    for (j, (got, want, name)) in [
        (fit.n, c.n, "N"),
        (fit.b, c.b, "B"),
        (fit.k, c.k, "K"),
        (fit.r, c.r, "R"),
        (fit.q, c.q, "Q"),
    ]
    .into_iter()
    .enumerate()
    {
        let tol = 0.5 * 100.0 * cond_scaled * f64::EPSILON * x_norm / x[j];
        assert!(tol < 1e-6, "{name}: tolerance {tol:e}");
        assert!(
            ((got - want) / want).abs() <= tol,
            "{name}: {got:e} vs {want:e} (tol {tol:e})"
        );
    }
}

/// The read-off values bound the fit from above and equal it for the term that dominates alone.
#[test]
fn read_off_cross_check() {
    let only_n = DriftCoefficients {
        n: 1e-4,
        b: 0.0,
        k: 0.0,
        r: 0.0,
        q: 0.0,
    };
    let nf = fit_drift_coefficients(&model_curve(&only_n)).unwrap();
    assert!(((nf.read_off.n - 1e-4) / 1e-4).abs() < 1e-12);
    assert!(((nf.fit.n - 1e-4) / 1e-4).abs() < 1e-9);
    let all = fit_drift_coefficients(&model_curve(&gyro())).unwrap();
    for (r, f) in [
        (all.read_off.n, all.fit.n),
        (all.read_off.b, all.fit.b),
        (all.read_off.k, all.fit.k),
        (all.read_off.r, all.fit.r),
        (all.read_off.q, all.fit.q),
    ] {
        assert!(r >= f * (1.0 - 1e-9));
    }
}

/// White rate noise of σ per sample (τ0 = 1) has E[σ̂²(τ)] = σ²/n exactly. Over 200 seeds, the 95 %
/// intervals (EDF of the fitted dominant term, χ²) should contain it 190 times on average; with a
/// binomial(200, 0.95) count, P(count < 180) ≈ 6e-4 (z = −3.25) and P(count = 200) ≈ 3.5e-5, so the
/// test fails if the intervals are too narrow (coverage < 90 %) or so wide that all 200 cover.
#[test]
fn confidence_intervals_cover_white_noise_truth() {
    const SEEDS: u64 = 200;
    let m = 8192;
    let ns = [1usize, 4, 16, 64, 256, 1024];
    let mut covered = [0u32; 6];
    for seed in 0..SEEDS {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let rate: Vec<f64> = (0..m).map(|_| StandardNormal.sample(&mut rng)).collect();
        let taus = TauSet::Seconds(ns.iter().map(|&n| n as f64).collect());
        let avar = overlapping_allan_variance(&rate, 1.0, &taus).unwrap();
        let fit = fit_drift_coefficients(&avar).unwrap();
        for (i, p) in avar.points.iter().enumerate() {
            let (lo, hi) = variance_interval(p.avar, fit.edf[i], 0.95).unwrap();
            let truth = 1.0 / p.n as f64;
            if lo <= truth && truth <= hi {
                covered[i] += 1;
            }
        }
    }
    for (n, c) in ns.iter().zip(covered) {
        assert!(
            (180..200).contains(&c),
            "n = {n}: {c} of {SEEDS} intervals cover"
        );
    }
}

/// A fit restricted to some terms holds the others at zero and, on an exact curve of those terms,
/// recovers them; selecting none is an error, not a zero fit.
#[test]
fn selected_terms_fit_holds_the_others_at_zero() {
    let mut c = gyro();
    c.r = 0.0;
    let curve = model_curve(&c);
    let terms = [
        NoiseType::AngleRandomWalk,
        NoiseType::BiasInstability,
        NoiseType::RateRandomWalk,
        NoiseType::Quantization,
    ];
    let fit = fit_selected_coefficients(&curve, &terms).unwrap().fit;
    assert_eq!(fit.r, 0.0);
    // exact data, four well-scaled columns: the solution is exact to rounding amplified by the
    // scaled condition (< 10, above) over the smallest coefficient's share; 1e-6 bounds it widely
    for (got, want, name) in [
        (fit.n, c.n, "N"),
        (fit.b, c.b, "B"),
        (fit.k, c.k, "K"),
        (fit.q, c.q, "Q"),
    ] {
        assert!(
            ((got - want) / want).abs() <= 1e-6,
            "{name}: {got:e} vs {want:e}"
        );
    }
    let only_n = fit_selected_coefficients(&curve, &[NoiseType::AngleRandomWalk])
        .unwrap()
        .fit;
    assert!(only_n.n > 0.0 && only_n.b == 0.0 && only_n.k == 0.0 && only_n.q == 0.0);
    assert_eq!(
        fit_selected_coefficients(&curve, &[]).unwrap_err(),
        FitError::NoTerms
    );
}
