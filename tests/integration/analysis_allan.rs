//! Accuracy and stability of the overlapping Allan variance (12.11.4.1.2 b)) against an independent
//! evaluation of the definition in double-double arithmetic and against published reference values.

use crate::analysis_support;

use analysis_support::Dd;
use cvgspec::analysis::allan::{
    AllanError, BLOCK, TauSet, max_cluster_size, overlapping_allan_variance,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// The definition, written out: θ_k = T0 Σ_{i<k} Ω_i, σ² = Σ (θ_{k+2n} − 2θ_{k+n} + θ_k)² / (2τ²(M+1−2n)),
/// every operation in double-double (T0 = 1 here, so θ is the plain running sum).
fn reference_avar(rate: &[f64], n: usize) -> f64 {
    let mut theta = Vec::with_capacity(rate.len() + 1);
    let mut acc = Dd::from(0.0);
    theta.push(acc);
    for &r in rate {
        acc = acc.add(Dd::from(r));
        theta.push(acc);
    }
    let m = rate.len();
    let terms = m + 1 - 2 * n;
    let mut sum = Dd::from(0.0);
    for k in 0..terms {
        let d = theta[k + 2 * n]
            .add(theta[k + n].mul(Dd::from(-2.0)))
            .add(theta[k]);
        sum = sum.add(d.mul(d));
    }
    sum.div(Dd::from(2.0 * (n * n) as f64 * terms as f64)).0
}

fn white(seed: u64, m: usize, sigma: f64, bias: f64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..m)
        .map(|_| {
            let z: f64 = StandardNormal.sample(&mut rng);
            bias + sigma * z
        })
        .collect()
}

/// A record mixing white noise, a random walk and a slow sinusoid, so every τ sees structure.
fn mixed(seed: u64, m: usize) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut walk = 0.0;
    (0..m)
        .map(|i| {
            let a: f64 = StandardNormal.sample(&mut rng);
            let b: f64 = StandardNormal.sample(&mut rng);
            walk += 0.01 * b;
            a + walk + 0.3 * (i as f64 * 1e-3).sin()
        })
        .collect()
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// ≤ 1e-12 relative to the double-double definition: the estimator's rounding is a few ulps of the
/// window sums relative to their second difference (≈ 2.2e-16·√(BLOCK) at worst), far inside 1e-12.
#[test]
fn matches_double_double_definition_on_random_data() {
    // 70 000 samples span several blocks, so second differences within one block (small n) and
    // across checkpoints (every n ≥ BLOCK, and the block ends of the small ones) both run.
    const { assert!(BLOCK < 70_000 / 4) };
    let rate = mixed(1, 70_000);
    let avar = overlapping_allan_variance(&rate, 1.0, &TauSet::Octave).unwrap();
    assert_eq!(avar.points.len(), 16); // n = 1 … 32768 < 34999.5
    for p in &avar.points {
        let r = reference_avar(&rate, p.n);
        assert!(rel(p.avar, r) <= 1e-12, "n {}: {} vs {}", p.n, p.avar, r);
        assert_eq!(p.terms, rate.len() + 1 - 2 * p.n);
    }
    // cluster sizes that are not block multiples cross a checkpoint inside a block's range
    let taus = TauSet::Seconds(vec![3.0, 8193.0, 16385.0, 20000.0, 34998.0]);
    let avar = overlapping_allan_variance(&rate, 1.0, &taus).unwrap();
    for p in &avar.points {
        let r = reference_avar(&rate, p.n);
        assert!(rel(p.avar, r) <= 1e-12, "n {}: {} vs {}", p.n, p.avar, r);
    }
}

/// NBS 1000-point reference set (x_k = n_k/(2³¹−1), n_0 = 1234567890, n_{k+1} = 16807 n_k mod 2³¹−1),
/// overlapping ADEV published to 7 significant digits. A correct evaluation lies within half a unit of
/// the 7th digit of each published value (at most 1.7e-7 relative for these three), inside 1e-6.
#[test]
fn nbs_reference_vectors() {
    let mut n: u64 = 1_234_567_890;
    let mut x = Vec::with_capacity(1000);
    for _ in 0..1000 {
        x.push(n as f64 / 2_147_483_647.0);
        n = 16_807 * n % 2_147_483_647;
    }
    let avar =
        overlapping_allan_variance(&x, 1.0, &TauSet::Seconds(vec![1.0, 10.0, 100.0])).unwrap();
    let published: [f64; 3] = [2.922319e-1, 9.159953e-2, 3.241343e-2];
    for (p, want) in avar.points.iter().zip(published) {
        // half a unit in the 7th significant digit: 5e-8 × 10^floor(log10 want)
        let half_ulp = 0.5e-6 * 10f64.powf(want.log10().floor());
        assert!(
            (p.adev() - want).abs() <= half_ulp,
            "tau {}: {} vs {}",
            p.tau,
            p.adev(),
            want
        );
        assert!(rel(p.adev(), want) <= 1e-6);
    }
}

/// A bias 1e6 times the noise σ: centring keeps the differences exact, so the result agrees with the
/// double-double definition to the same ≤ 1e-9 (here, in fact, 1e-12).
#[test]
fn huge_bias_does_not_cost_digits() {
    let rate = white(2, 10_000, 1.0, 1e6);
    let avar = overlapping_allan_variance(&rate, 1.0, &TauSet::Octave).unwrap();
    for p in &avar.points {
        let r = reference_avar(&rate, p.n);
        assert!(rel(p.avar, r) <= 1e-9, "n {}: {} vs {}", p.n, p.avar, r);
    }
}

/// f32 samples are read as the f64 values they represent: the result equals that of the widened record.
#[test]
fn f32_input_equals_widened_record() {
    let rate: Vec<f32> = white(3, 9_000, 0.1, 5.0)
        .iter()
        .map(|&v| v as f32)
        .collect();
    let wide: Vec<f64> = rate.iter().map(|&v| f64::from(v)).collect();
    let a = overlapping_allan_variance(&rate, 0.01, &TauSet::Octave).unwrap();
    let b = overlapping_allan_variance(&wide, 0.01, &TauSet::Octave).unwrap();
    assert_eq!(a, b);
    for p in &b.points {
        assert!(rel(p.avar, reference_avar(&wide, p.n)) <= 1e-12);
    }
}

/// The largest cluster allowed (n < (M−1)/2) still matches the definition; one more is refused.
#[test]
fn tau_near_half_record() {
    for m in [1_001usize, 1_002, 8_193] {
        let rate = white(4, m, 1.0, 0.0);
        let n = max_cluster_size(m);
        assert!(2 * n < m - 1 && 2 * (n + 1) >= m - 1);
        let avar =
            overlapping_allan_variance(&rate, 1.0, &TauSet::Seconds(vec![n as f64])).unwrap();
        assert_eq!(avar.points[0].terms, m + 1 - 2 * n);
        assert!(rel(avar.points[0].avar, reference_avar(&rate, n)) <= 1e-12);
        let e = overlapping_allan_variance(&rate, 1.0, &TauSet::Seconds(vec![(n + 1) as f64]))
            .unwrap_err();
        assert!(matches!(e, AllanError::TauOutOfRange { .. }));
    }
}

#[test]
fn constant_record_gives_exact_zeros() {
    let rate = vec![0.123_456_789_f64; 50_000];
    let avar = overlapping_allan_variance(&rate, 0.01, &TauSet::Octave).unwrap();
    assert!(avar.points.iter().all(|p| p.avar == 0.0));
}

#[test]
fn short_and_bad_records_are_errors() {
    let none: [f64; 0] = [];
    assert_eq!(
        overlapping_allan_variance(&none, 1.0, &TauSet::Octave),
        Err(AllanError::Empty)
    );
    assert!(matches!(
        overlapping_allan_variance(&[1.0], 1.0, &TauSet::Octave),
        Err(AllanError::TooFewSamples { found: 1, .. })
    ));
    assert_eq!(
        overlapping_allan_variance(&[1.0, 2.0, f64::NAN, 4.0, 5.0], 1.0, &TauSet::Octave),
        Err(AllanError::NonFinite { index: 2 })
    );
}

/// Results do not depend on the number of threads (block partial sums are added in block order), and
/// one thread reusing its buffers over every block still matches the definition. 300 000 samples make
/// the number of far windows per block shrink from 5 (n = 16384 … 131072) to 3 near the record's end,
/// so a buffer left over from an earlier block would be read if the reuse were wrong.
#[test]
fn same_result_on_one_thread() {
    let rate = mixed(5, 300_000);
    let many = overlapping_allan_variance(&rate, 1.0, &TauSet::Octave).unwrap();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let one = pool.install(|| overlapping_allan_variance(&rate, 1.0, &TauSet::Octave).unwrap());
    assert_eq!(many, one);
    for p in &one.points {
        let r = reference_avar(&rate, p.n);
        assert!(rel(p.avar, r) <= 1e-12, "n {}: {} vs {}", p.n, p.avar, r);
    }
}
