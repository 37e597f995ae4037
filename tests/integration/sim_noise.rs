//! The random drift processes against their Allan variances: over 200 seeds, the 95 % confidence
//! intervals of the analysis (12.11.4.1.2 b), EDF and χ²) must contain the true value at least 90 % of
//! the time. Why 90 %: with 200 independent trials and a true coverage of 95 %, the count of hits is
//! Binomial(200, 0.95), mean 190, σ = 3.1; 180 hits is 3.2σ below the mean (p ≈ 1e-3 per check),
//! while an estimator or generator off by the width of one interval would cover ~50 %.
//!
//! Records: 4096 samples at 100 Hz, each trial its own ChaCha stream (trial index), seed fixed.

use cvgspec::analysis::allan::{TauSet, overlapping_allan_variance};
use cvgspec::analysis::confidence::{NoiseType, edf, variance_interval};
use cvgspec::model::{Coefficients, Markov, NoiseCoefficients, OutputType};
use cvgspec::sim::flicker::{self, Flicker};
use cvgspec::sim::{Conditions, FlickerMethod, Orientation, Quantization, Scene, Simulation};

const TRIALS: u64 = 200;
const SEED: u64 = 20261213;
const RATE_HZ: f64 = 100.0;

fn simulation(noise: NoiseCoefficients, samples: usize) -> Simulation {
    let mut c = Coefficients::ideal(OutputType::Rate, 1.0);
    c.noise = noise;
    let scene = Scene::Drift {
        orientation: Orientation::IraEast,
        duration: samples as f64 / RATE_HZ,
    };
    // Latitude 0 and IRA east: no earth rate on the IRA, so the record is the random drift alone.
    Simulation::new(
        &c,
        &scene,
        &Conditions::default(),
        RATE_HZ,
        Quantization::WhiteAngleNoise,
    )
    .unwrap()
}

/// Counts, at each cluster size, the trials whose 95 % interval contains `truth(n)`.
fn coverage(
    sim: &Simulation,
    ns: &[usize],
    noise: NoiseType,
    truth: impl Fn(usize) -> f64,
) -> Vec<u64> {
    let tau0 = 1.0 / RATE_HZ;
    let taus = TauSet::Seconds(ns.iter().map(|&n| n as f64 * tau0).collect());
    let mut hits = vec![0u64; ns.len()];
    for trial in 0..TRIALS {
        let rates = sim.rates(SEED, trial).unwrap();
        let av = overlapping_allan_variance(&rates, tau0, &taus).unwrap();
        for (i, p) in av.points.iter().enumerate() {
            let (lo, hi) = variance_interval(p.avar, edf(noise, rates.len(), p.n), 0.95).unwrap();
            if (lo..=hi).contains(&truth(p.n)) {
                hits[i] += 1;
            }
        }
    }
    hits
}

fn assert_coverage(name: &str, ns: &[usize], hits: &[u64]) {
    eprintln!("{name}: hits {hits:?} of {TRIALS} at n = {ns:?}");
    for (n, h) in ns.iter().zip(hits) {
        assert!(
            *h >= 180,
            "{name}: at n = {n} only {h} of {TRIALS} intervals contain the true value"
        );
    }
}

#[test]
fn white_rate_noise_gives_n_squared_over_tau() {
    let n_coef = 1e-3;
    let sim = simulation(
        NoiseCoefficients {
            n: n_coef,
            ..Default::default()
        },
        4096,
    );
    let ns = [1, 4, 16, 64, 256];
    let hits = coverage(&sim, &ns, NoiseType::AngleRandomWalk, |n| {
        n_coef * n_coef / (n as f64 / RATE_HZ)
    });
    assert_coverage("N", &ns, &hits);
}

#[test]
fn rate_random_walk_gives_k_squared_tau_over_three_with_small_m_correction() {
    let k = 1e-4;
    let sim = simulation(
        NoiseCoefficients {
            k,
            ..Default::default()
        },
        4096,
    );
    let ns = [1, 2, 8, 32, 128];
    // Point samples of r(n) = r(n−1) + K√Δt·w: σ²(m) = K²Δt·(2m² + 1)/(6m) = K²τ/3·(1 + 1/(2m²)),
    // from the weights of the white steps in the difference of two adjacent m-means (1, 2, …, m, …, 1).
    let hits = coverage(&sim, &ns, NoiseType::RateRandomWalk, |n| {
        let m = n as f64;
        let tau = m / RATE_HZ;
        k * k * tau / 3.0 * (1.0 + 1.0 / (2.0 * m * m))
    });
    assert_coverage("K", &ns, &hits);
}

#[test]
fn white_angle_noise_gives_three_q_squared_over_tau_squared() {
    let q = 1e-6;
    let sim = simulation(
        NoiseCoefficients {
            q,
            ..Default::default()
        },
        4096,
    );
    let ns = [1, 4, 16, 64, 256];
    // θ(k) = e(k) − e(−1): the second difference has variance 6Q² for every m ≥ 1, so 3Q²/τ² exactly.
    let hits = coverage(&sim, &ns, NoiseType::Quantization, |n| {
        let tau = n as f64 / RATE_HZ;
        3.0 * q * q / (tau * tau)
    });
    assert_coverage("Q", &ns, &hits);
}

#[test]
fn kasdin_flicker_gives_the_plateau_of_0_664_b() {
    let b = 1e-5;
    let samples = 8192;
    let sim = simulation(
        NoiseCoefficients {
            b,
            ..Default::default()
        },
        samples,
    )
    .with_flicker(FlickerMethod::Kasdin)
    .unwrap();
    assert_eq!(sim.flicker_method(), Some(FlickerMethod::Kasdin));
    let length = flicker::filter_length(samples);
    let (lo, hi) = flicker::plateau_range(length);
    let ns: Vec<usize> = [8, 16, 32, 64, 128]
        .into_iter()
        .filter(|n| (lo..=hi).contains(n))
        .collect();
    assert_eq!(ns.len(), 5, "plateau range {lo}..{hi} for L = {length}");
    let plateau = 2.0 * std::f64::consts::LN_2 / std::f64::consts::PI * b * b;
    // Against 0.664·B itself; the generated process's exact variance differs from it by < 1 % here
    // (`flicker_exact_variance_is_on_the_plateau`), small against the ±20 % width of an interval at
    // these EDF, and counted against too.
    let hits = coverage(&sim, &ns, NoiseType::BiasInstability, |_| plateau);
    assert_coverage("B (0.664·B)", &ns, &hits);
    let exact = coverage(&sim, &ns, NoiseType::BiasInstability, |n| {
        Flicker::allan_variance(b, length, n)
    });
    assert_coverage("B (exact)", &ns, &exact);
}

#[test]
fn flicker_exact_variance_is_on_the_plateau() {
    let b = 1.0;
    let plateau = (2.0 * std::f64::consts::LN_2 / std::f64::consts::PI).sqrt();
    for length in [256usize, 4096, 1 << 16] {
        let (lo, hi) = flicker::plateau_range(length);
        let mut m = lo;
        while m <= hi {
            let adev = Flicker::allan_variance(b, length, m).sqrt();
            let rel = adev / plateau - 1.0;
            assert!(
                rel.abs() <= 0.01,
                "L = {length}, m = {m}: ADEV off the plateau by {rel:+.4}"
            );
            m *= 2;
        }
    }
    // Outside the range the departure is real (the documented error): at m = 1 the discrete
    // process's variance is (2/π)·B², 44 % above the plateau (the integral of sin x on (0, π/2)).
    let v1 = Flicker::allan_variance(b, 4096, 1);
    let expected = 2.0 / std::f64::consts::PI;
    assert!(
        (v1 / expected - 1.0).abs() < 1e-3,
        "m = 1: {v1} vs {expected}"
    );
}

#[test]
fn markov_is_stationary_with_the_exact_variance_for_any_correlation_time() {
    // σ² = qc²·Tc/2 at every sample, including the first (drawn from the stationary law) and for
    // Tc ≪ Δt and Tc ≫ the record. 2000 trials: the sample variance of 2000 normal values has a
    // relative standard error √(2/2000) = 3.2 %; 5σ = 16 % bounds it.
    for tc in [1e-6, 0.5, 1e6] {
        let qc = 1e-3;
        let sim = simulation(
            NoiseCoefficients {
                markov: vec![Markov { qc, tc }],
                ..Default::default()
            },
            64,
        );
        let sigma2 = qc * qc * tc / 2.0;
        let (mut first, mut last, mut lag) = (0.0, 0.0, 0.0);
        let trials = 2000;
        for trial in 0..trials {
            let r = sim.rates(SEED, trial).unwrap();
            assert!(r.iter().all(|v| v.is_finite()));
            first += r[0] * r[0];
            last += r[63] * r[63];
            lag += r[62] * r[63];
        }
        let n = trials as f64;
        for v in [first / n, last / n] {
            assert!(
                (v / sigma2 - 1.0).abs() < 0.16,
                "Tc = {tc}: variance {v} vs {sigma2}"
            );
        }
        // Lag-one covariance φσ², φ = e^(−Δt/Tc): its estimate's standard error is ≤ σ²·√(2/n).
        let phi = (-0.01f64 / tc).exp();
        let err = (lag / n - phi * sigma2).abs() / sigma2;
        assert!(
            err < 5.0 * (2.0 / n).sqrt(),
            "Tc = {tc}: lag covariance off by {err}"
        );
    }
}

#[test]
fn records_do_not_depend_on_chunk_size_or_threads() {
    let sim = simulation(
        NoiseCoefficients {
            n: 1e-3,
            b: 1e-5,
            k: 1e-5,
            r: 1e-7,
            q: 1e-6,
            markov: vec![Markov { qc: 1e-4, tc: 2.0 }],
        },
        5000,
    );
    let whole = sim.rates(7, 3).unwrap();
    for chunk in [1, 7, 4096, 10_000] {
        let mut got = Vec::new();
        sim.run(7, 3, chunk, |c| {
            got.extend(c.iter().map(|s| s.rate));
            Ok::<(), ()>(())
        })
        .unwrap();
        assert!(got == whole, "chunk {chunk} changed the record");
    }
    assert!(
        sim.rates(7, 4).unwrap() != whole,
        "another trial is another stream"
    );
    use rayon::prelude::*;
    let run_in = |threads: usize| -> Vec<Vec<f64>> {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| {
                (0..8u64)
                    .into_par_iter()
                    .map(|t| sim.rates(7, t).unwrap())
                    .collect()
            })
    };
    assert!(run_in(1) == run_in(2), "thread count changed the records");
    // Bit-exact pins of the portability claim (ChaCha8 is integer arithmetic, the ziggurat table
    // based): a platform or dependency change that alters the generated record fails here. (The
    // values changed once, when the Markov-sum flicker became the default and N, Q became one
    // moving average.)
    assert_eq!(whole[0].to_bits(), 13781687358648251534);
    assert_eq!(whole[4999].to_bits(), 4577031449541344964);
    // Kasdin's generator, also chunk independent (its blocks are the filter's, not the caller's)
    let kasdin = sim.with_flicker(FlickerMethod::Kasdin).unwrap();
    let whole = kasdin.rates(7, 3).unwrap();
    for chunk in [1, 7, 4096] {
        let mut got = Vec::new();
        kasdin
            .run(7, 3, chunk, |c| {
                got.extend(c.iter().map(|s| s.rate));
                Ok::<(), ()>(())
            })
            .unwrap();
        assert!(got == whole, "Kasdin: chunk {chunk} changed the record");
    }
}

#[test]
fn white_rate_and_angle_noise_together_have_the_covariance_of_their_sum() {
    // N and Q are drawn as one moving average; its law must be that of the sum of independent white
    // rate noise (variance N²/Δt) and differenced white angle noise (Q²): lag-0 covariance
    // γ0 = N²/Δt + 2Q²/Δt², lag-1 γ1 = −Q²/Δt², lag-2 zero. Estimated from four sample triples per
    // trial, two samples apart so they are independent, over 4000 trials (n = 16000 per lag): a product
    // of two normals of variance γ0 has standard deviation ≤ √2·γ0, so each mean has standard error
    // ≤ √2·γ0/√n, and 5 of them bound it (p ≈ 6e-7). Here γ1 is 6 bounds from zero.
    let (n_coef, q) = (1e-3, 1e-4);
    let dt = 1.0 / RATE_HZ;
    let sim = simulation(
        NoiseCoefficients {
            n: n_coef,
            q,
            ..Default::default()
        },
        16,
    );
    let g0 = n_coef * n_coef / dt + 2.0 * q * q / (dt * dt);
    let g1 = -q * q / (dt * dt);
    let trials = 4000;
    let (mut c0, mut c1, mut c2) = (0.0, 0.0, 0.0);
    for trial in 0..trials {
        let r = sim.rates(SEED, trial).unwrap();
        for s in [0, 4, 8, 12] {
            c0 += r[s] * r[s];
            c1 += r[s] * r[s + 1];
            c2 += r[s] * r[s + 2];
        }
    }
    let n = 4.0 * trials as f64;
    let bound = 5.0 * 2f64.sqrt() * g0 / n.sqrt();
    for (name, got, want) in [("γ0", c0 / n, g0), ("γ1", c1 / n, g1), ("γ2", c2 / n, 0.0)] {
        assert!(
            (got - want).abs() < bound,
            "{name}: {got} vs {want} (bound {bound})"
        );
    }
}
