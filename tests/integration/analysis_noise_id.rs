//! 12.11.4.1.2 b) noise identification (`analysis::random_drift`): the same coefficients at any record
//! magnitude, exact recovery from a noise-free curve, the τ-range rules, and, on a few seeded white
//! noise records, interval coverage and the selection's absent terms within their binomial bounds
//! (the measurement over 200 seeds per case is `benches/noise_coverage.rs`).

use cvgspec::analysis::allan::{AllanPoint, AllanVariance, TauSet, overlapping_allan_variance};
use cvgspec::analysis::allan_fit::DriftCoefficients;
use cvgspec::analysis::confidence::NoiseType;
use cvgspec::analysis::random_drift::{Method, NoiseIdentifier, NoiseOptions, TauRule, TermChoice};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

const DEG: f64 = std::f64::consts::PI / 180.0;
const HOUR: f64 = 3600.0;

/// N = 0.15 °/√h, B = 0.8 °/h, K = 3 (°/h)/√h (the tactical example's limits).
fn tactical() -> DriftCoefficients {
    DriftCoefficients {
        n: 0.15 * DEG / HOUR.sqrt(),
        b: 0.8 * DEG / HOUR,
        k: 3.0 * DEG / HOUR / HOUR.sqrt(),
        r: 0.0,
        q: 0.0,
    }
}

/// The exact model curve at octave τ of a 12 h record at 100 Hz.
fn model_curve(c: &DriftCoefficients) -> AllanVariance {
    let tau0 = 0.01;
    let samples = 4_320_000usize;
    let points = (0..21)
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

fn nbk() -> Vec<NoiseType> {
    vec![
        NoiseType::AngleRandomWalk,
        NoiseType::BiasInstability,
        NoiseType::RateRandomWalk,
    ]
}

#[test]
fn noise_free_curve_gives_the_coefficients_back() {
    let truth = tactical();
    let id = NoiseIdentifier::new(NoiseOptions::new(false, false))
        .identify(&model_curve(&truth))
        .unwrap();
    assert_eq!(id.terms, nbk());
    for (fit, want) in [
        (id.fit.n, truth.n),
        (id.fit.b, truth.b),
        (id.fit.k, truth.k),
    ] {
        assert!((fit / want - 1.0).abs() < 1e-9, "{fit} vs {want}");
    }
    for (j, want) in [truth.n, truth.b, truth.k].into_iter().enumerate() {
        let (lo, hi) = id.intervals[j].unwrap();
        assert!(lo < want && want < hi, "{j}: [{lo}, {hi}] {want}");
    }
    assert_eq!(id.tau_rule, TauRule::FirstOctaves);
    assert!((id.tau_range.0 - 0.16).abs() < 1e-12);
}

/// The fit divides the curve by its scale: an Allan variance 1e-290 … 1e300 times another (the
/// record scaled by 1e-145 … 1e150; below 1e-290 this curve's smallest point, 7e-12 (rad/s)², would
/// turn subnormal) gives the same terms and coefficients scaled by the square root.
/// Generalized least squares on exact data is exact too (any weighting solves a consistent system).
#[test]
fn generalized_least_squares_gives_a_noise_free_curve_back() {
    let truth = tactical();
    let mut o = NoiseOptions::new(false, false);
    o.method = Method::Gls;
    let id = NoiseIdentifier::new(o)
        .identify(&model_curve(&truth))
        .unwrap();
    assert_eq!(id.terms, nbk());
    for (fit, want) in [
        (id.fit.n, truth.n),
        (id.fit.b, truth.b),
        (id.fit.k, truth.k),
    ] {
        assert!((fit / want - 1.0).abs() < 1e-9, "{fit} vs {want}");
    }
    for (j, want) in [truth.n, truth.b, truth.k].into_iter().enumerate() {
        let (lo, hi) = id.intervals[j].unwrap();
        assert!(lo < want && want < hi, "{j}: [{lo}, {hi}] {want}");
    }
}

#[test]
fn coefficients_follow_the_record_scale() {
    let curve = model_curve(&tactical());
    // a curve with noise on it, so that the selection has something to decide
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut noisy = curve.clone();
    for p in &mut noisy.points {
        let z: f64 = StandardNormal.sample(&mut rng);
        p.avar *= 1.0 + 0.05 * z;
    }
    let identifier = NoiseIdentifier::new(NoiseOptions::new(true, false));
    let reference = identifier.identify(&noisy).unwrap();
    for exponent in [-290, -200, -100, -10, 10, 100, 200, 300] {
        let factor = 10f64.powi(exponent);
        let mut scaled = noisy.clone();
        for p in &mut scaled.points {
            p.avar *= factor;
        }
        let id = identifier.identify(&scaled).unwrap();
        assert_eq!(id.terms, reference.terms, "1e{exponent}");
        let root = factor.sqrt();
        for (a, b) in [
            (id.fit.n, reference.fit.n),
            (id.fit.b, reference.fit.b),
            (id.fit.k, reference.fit.k),
            (id.fit.r, reference.fit.r),
        ] {
            assert!(
                (a - b * root).abs() <= 1e-9 * (b * root).abs(),
                "1e{exponent}: {a} vs {}",
                b * root
            );
        }
        for (i, r) in id.intervals.iter().zip(reference.intervals) {
            match (i, r) {
                (Some((lo, hi)), Some((rlo, rhi))) => {
                    assert!((lo - rlo * root).abs() <= 1e-9 * rlo * root);
                    if rhi.is_finite() {
                        assert!((hi - rhi * root).abs() <= 1e-9 * rhi * root);
                    } else {
                        assert!(hi.is_infinite());
                    }
                }
                (None, None) => {}
                _ => panic!("1e{exponent}: interval {i:?} vs {r:?}"),
            }
        }
    }
}

#[test]
fn tau_range_rules() {
    let curve = model_curve(&tactical());
    let range = |o: NoiseOptions| NoiseIdentifier::new(o).identify(&curve).unwrap();
    // 5.3.11 bandwidth 10 Hz: τ ≥ 10/f = 1 s, the next octave 1.28 s is the first read
    let mut o = NoiseOptions::new(false, false);
    o.bandwidth = Some(10.0);
    let id = range(o);
    assert_eq!(id.tau_rule, TauRule::Bandwidth(10.0));
    assert!((id.tau_range.0 - 1.0).abs() < 1e-12);
    // Q a candidate: from the sample interval
    let id = range(NoiseOptions::new(false, true));
    assert_eq!(id.tau_rule, TauRule::Quantization);
    assert!((id.tau_range.0 - 0.01).abs() < 1e-15);
    // stated
    let mut o = NoiseOptions::new(false, false);
    o.tau_min = Some(2.0);
    o.tau_max = Some(1000.0);
    let id = range(o);
    assert_eq!(
        (id.tau_rule, id.tau_range),
        (TauRule::Stated, (2.0, 1000.0))
    );
    // three points at 1, 2, 4 s: 16·τ0 would leave one, so the range widens to all three
    let short = AllanVariance {
        points: curve.points[..3].to_vec(),
        ..curve.clone()
    };
    let id = NoiseIdentifier::new(NoiseOptions::new(false, false))
        .identify(&short)
        .unwrap();
    assert_eq!(id.tau_rule, TauRule::Widened(1));
}

#[test]
fn fixed_terms_are_fitted_as_given() {
    let mut o = NoiseOptions::new(false, false);
    o.terms = TermChoice::Fixed(vec![NoiseType::AngleRandomWalk, NoiseType::BiasInstability]);
    let id = NoiseIdentifier::new(o)
        .identify(&model_curve(&tactical()))
        .unwrap();
    assert_eq!(
        id.terms,
        vec![NoiseType::AngleRandomWalk, NoiseType::BiasInstability]
    );
    assert_eq!(id.fit.k, 0.0);
}

/// White rate noise, 20 records of 2^16 samples: the 95 % interval of N holds the truth in at
/// least 16 of 20 (binomial, p = 0.95: P(≤ 15) = 0.0026), and the 1 % test fits B or K in at most
/// 2 of the 40 chances (P(≥ 3) = 0.008 at a 1 % rate).
#[test]
fn white_noise_interval_covers_and_absent_terms_stay_out() {
    let (samples, tau0, n): (usize, f64, f64) = (1 << 16, 0.01, 1e-3);
    let identifier = NoiseIdentifier::new(NoiseOptions::new(false, false));
    let (mut covered, mut spurious) = (0, 0);
    for seed in 0..20 {
        let mut rng = ChaCha8Rng::seed_from_u64(1000 + seed);
        let sigma = n / tau0.sqrt();
        let rate: Vec<f64> = (0..samples)
            .map(|_| {
                let z: f64 = StandardNormal.sample(&mut rng);
                sigma * z
            })
            .collect();
        let avar = overlapping_allan_variance(&rate, tau0, &TauSet::Octave).unwrap();
        let id = identifier.identify(&avar).unwrap();
        if let Some((lo, hi)) = id.intervals[0]
            && lo <= n
            && n <= hi
        {
            covered += 1;
        }
        spurious += usize::from(id.fit.b > 0.0) + usize::from(id.fit.k > 0.0);
    }
    assert!(covered >= 16, "N interval held in {covered} of 20");
    assert!(spurious <= 2, "B or K fitted {spurious} times in 40");
}
