//! A 1e8-sample record (12.11.4.1.2 b)), held as f32 (400 MB; f64 would need 800 MB) and analysed in
//! place: the estimator makes no copy. Run with `cargo test --release`.

use crate::analysis_support;

use analysis_support::streamed_avar;
use cvgspec::analysis::allan::{TauSet, overlapping_allan_variance};
use cvgspec::analysis::confidence::{NoiseType, edf};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[test]
fn hundred_million_f32_samples() {
    const M: usize = 100_000_000;
    let mut rng = ChaCha8Rng::seed_from_u64(42);
    // uniform on [−0.5, 0.5) (24-bit grid) on a bias of 3: variance 1/12 to within 1e-14
    let rate: Vec<f32> = (0..M)
        .map(|_| 3.0 + ((rng.random::<u32>() >> 8) as f32 / 16_777_216.0 - 0.5))
        .collect();
    let avar = overlapping_allan_variance(&rate, 1.0, &TauSet::Octave).unwrap();
    assert_eq!(avar.points.len(), 26); // n = 1 … 2^25 < (1e8 − 1)/2
    // against the definition: the same ≤ 1e-12 as on short records (rounding does not grow with M)
    for p in [&avar.points[0], &avar.points[13], &avar.points[25]] {
        let r = streamed_avar(&rate, p.n);
        assert!(
            ((p.avar - r) / r).abs() <= 1e-12,
            "n {}: {} vs {r}",
            p.n,
            p.avar
        );
    }
    // against the truth σ²/n of white noise: within 5 standard errors √(2/ν) of each estimate
    // (two-sided normal tail 5.7e-7 per point)
    for p in &avar.points {
        let truth = 1.0 / 12.0 / p.n as f64;
        let se = (2.0 / edf(NoiseType::AngleRandomWalk, M, p.n)).sqrt();
        assert!(
            ((p.avar - truth) / truth).abs() <= 5.0 * se,
            "n {}: {} vs {truth} (se {se:e})",
            p.n,
            p.avar
        );
    }
}
