//! The Markov-sum flicker generator (B, bias instability): its exact Allan variance against two
//! independent evaluations, its plateau against 0.664·B, and generated records against both.

use cvgspec::analysis::allan::{TauSet, overlapping_allan_variance};
use cvgspec::analysis::confidence::{NoiseType, edf, variance_interval};
use cvgspec::model::{Coefficients, NoiseCoefficients, OutputType};
use cvgspec::sim::markov_flicker::{
    MarkovFlicker, PLATEAU_START, PLATEAU_TOLERANCE, pole_allan_variance,
};
use cvgspec::sim::{Conditions, FlickerMethod, Orientation, Quantization, Scene, Simulation};

const PLATEAU: f64 = 2.0 * std::f64::consts::LN_2 / std::f64::consts::PI;

/// The Allan variance of one held Markov process of unit variance, straight from its definition:
/// for each hold phase θ, sample n holds update ⌊(n + θ)/H⌋; the variance of (mean of the second m
/// samples − mean of the first m) is Σ_ij c_i c_j φ^|b_i − b_j|, halved and averaged over θ. Written
/// with φ^d − 1 (the c sum to zero) so slow poles keep their digits.
fn brute_force(tc: f64, hold: u64, m: usize) -> f64 {
    let mut total = 0.0;
    for theta in 0..hold {
        let block = |i: usize| (i as u64 + theta) / hold;
        let c = |i: usize| if i < m { -1.0 } else { 1.0 } / m as f64;
        let mut v = 0.0;
        for i in 0..2 * m {
            for j in 0..2 * m {
                let d = block(i).abs_diff(block(j)) as f64;
                v += c(i) * c(j) * (-d * hold as f64 / tc).exp_m1();
            }
        }
        total += 0.5 * v;
    }
    total / hold as f64
}

#[test]
fn pole_variance_is_the_phase_average_of_the_held_process() {
    // Both sides are exact; each sums at most (2m)²·H terms of size ≤ 1/m², so their rounding is
    // below 1e-13 relative: 1e-10 leaves room and still catches any wrong term of the closed form.
    for tc in [0.5, 3.0, 50.0, 1e4] {
        for hold in [1u64, 2, 4, 8] {
            for m in [1usize, 2, 3, 5, 8, 13, 32] {
                let closed = pole_allan_variance(tc, hold, m);
                let direct = brute_force(tc, hold, m);
                assert!(
                    (closed - direct).abs() <= 1e-10 * direct.abs(),
                    "Tc = {tc}, H = {hold}, m = {m}: {closed} vs {direct}"
                );
            }
        }
    }
}

#[test]
fn unheld_pole_matches_the_textbook_markov_allan_variance() {
    // H = 1 is the ordinary first-order Markov process with R(k) = φ^k: (V(m) − C(m))/m² with
    // V(m) = m(1+φ)/(1−φ) − 2φ(1−φ^m)/(1−φ)² (variance of an m-sum) and
    // C(m) = φ(1−φ^m)²/(1−φ)² (covariance of adjacent m-sums). For Tc of a few samples neither
    // form cancels more than a few digits: 1e-12 relative.
    for tc in [0.3, 2.0, 10.0, 40.0] {
        let phi = (-1.0f64 / tc).exp();
        for m in [1usize, 2, 7, 16, 100, 1000] {
            let pm = phi.powi(m as i32);
            let a = 1.0 - phi;
            let v = m as f64 * (1.0 + phi) / a - 2.0 * phi * (1.0 - pm) / (a * a);
            let c = phi * (1.0 - pm) * (1.0 - pm) / (a * a);
            let textbook = (v - c) / (m * m) as f64;
            let closed = pole_allan_variance(tc, 1, m);
            assert!(
                (closed / textbook - 1.0).abs() < 1e-12,
                "Tc = {tc}, m = {m}: {closed} vs {textbook}"
            );
        }
    }
}

/// Every m from the start of the plateau to 2000, then steps of 2 %, up to `hi`.
fn dense(hi: usize) -> Vec<usize> {
    let mut ms = Vec::new();
    let mut m = PLATEAU_START;
    while m <= hi {
        ms.push(m);
        m = if m < 2000 { m + 1 } else { m + m / 50 };
    }
    ms.push(hi);
    ms
}

#[test]
fn plateau_is_within_its_tolerance_over_every_analysable_tau() {
    for samples in [34usize, 1000, 8192, 1_000_000, 100_000_000] {
        let design = MarkovFlicker::for_record(samples).unwrap();
        let (lo, hi) = design.range();
        assert_eq!(lo, PLATEAU_START);
        assert_eq!(hi, ((samples - 2) / 2).max(PLATEAU_START));
        assert!(design.ripple() <= PLATEAU_TOLERANCE);
        for m in dense(hi) {
            let rel = (design.allan_variance(m) / PLATEAU).sqrt() - 1.0;
            assert!(
                rel.abs() <= PLATEAU_TOLERANCE,
                "M = {samples}, m = {m}: ADEV off the plateau by {rel:+.5}"
            );
        }
        // the cost claim: under one normal deviate per sample
        assert!(design.deviates_per_sample() < 1.0);
    }
    // Below the plateau the documented departure is real: at m = 1 the held fast poles give
    // 0.62 × 0.664·B, not the plateau.
    let design = MarkovFlicker::for_record(8192).unwrap();
    let low = (design.allan_variance(1) / PLATEAU).sqrt();
    assert!((low - 0.619).abs() < 5e-3, "m = 1: {low}");
}

#[test]
fn generated_records_cover_the_exact_plateau() {
    // Over 200 trials, the 95 % intervals of the analysis (EDF of flicker, χ²) must contain the
    // exact Allan variance (and 0.664·B, which differs from it by < 0.2 % in variance) at least 180
    // times: hits ~ Binomial(200, 0.95), mean 190, σ = 3.1, so 180 is 3.2σ below (p ≈ 1e-3).
    let rate_hz = 100.0;
    let samples = 8192;
    let b = 1e-5;
    let mut c = Coefficients::ideal(OutputType::Rate, 1.0);
    c.noise = NoiseCoefficients {
        b,
        ..Default::default()
    };
    let sim = Simulation::new(
        &c,
        &Scene::Drift {
            orientation: Orientation::IraEast,
            duration: samples as f64 / rate_hz,
        },
        &Conditions::default(),
        rate_hz,
        Quantization::WhiteAngleNoise,
    )
    .unwrap();
    assert_eq!(sim.flicker_method(), Some(FlickerMethod::MarkovSum));
    let design = MarkovFlicker::for_record(samples).unwrap();
    assert_eq!(sim.flicker_plateau(), Some(design.range()));
    let ns = [16usize, 64, 256, 1024, 4000];
    let tau0 = 1.0 / rate_hz;
    let taus = TauSet::Seconds(ns.iter().map(|&n| n as f64 * tau0).collect());
    let (mut exact, mut nominal) = ([0u32; 5], [0u32; 5]);
    for trial in 0..200 {
        let rates = sim.rates(20261213, trial).unwrap();
        let av = overlapping_allan_variance(&rates, tau0, &taus).unwrap();
        for (i, p) in av.points.iter().enumerate() {
            let nu = edf(NoiseType::BiasInstability, samples, p.n);
            let (lo, hi) = variance_interval(p.avar, nu, 0.95).unwrap();
            exact[i] += (lo..=hi).contains(&(b * b * design.allan_variance(p.n))) as u32;
            nominal[i] += (lo..=hi).contains(&(b * b * PLATEAU)) as u32;
        }
    }
    eprintln!("Markov flicker coverage at n = {ns:?}: exact {exact:?}, 0.664·B {nominal:?}");
    for i in 0..ns.len() {
        assert!(exact[i] >= 180 && nominal[i] >= 180, "n = {}", ns[i]);
    }
}
