//! 12.11.4.1.2 b) The overlapping Allan variance of the random drift, formed from the integrated angle
//! θ_k = T0 · Σ_{i<k} Ω_i (θ_0 = 0, k = 0…M) at cluster times τ = n·T0 for n < (M − 1)/2:
//!
//! σ²(τ) = Σ_{k=0}^{M−2n} (θ_{k+2n} − 2θ_{k+n} + θ_k)² / (2 τ² (M + 1 − 2n)).
//!
//! The sum has M + 1 − 2n terms (the `terms` of each point). The second difference of θ equals
//! T0 · (S_B − S_A), the difference of two adjacent window sums of n rate samples, so the variance is
//! computed from rate sums without forming θ: σ² = Σ (S_B − S_A)² / (2 n² (M + 1 − 2n)).
//!
//! # Numerics
//! A constant rate does not change σ², so the samples are centred first (on the first sample, then on
//! the compensated mean of the differences at every 64th sample): a bias a million times the noise
//! leaves exact differences, and a constant record gives exact zeros. Running sums are never carried
//! across the record: the prefix sums P(i) = Σ_{j<i} y_j are held as compensated (double-double)
//! checkpoint sums C at the start of every block of [`BLOCK`] samples plus local sums L from that
//! start, so rounding does not accumulate with M; each checkpoint adds the block's own chain total,
//! so C and L describe one chain. Each second difference P(k+2n) − 2P(k+n) + P(k) is formed from the
//! three local sums and the checkpoints' combination C2 − 2C1 + C0, a double-double pair evaluated
//! once per block and cluster size (zero when the three points lie in one block).
//!
//! # Cost
//! One pass over the record for the local sums and the block totals (parallel over blocks); then M
//! second differences per τ, each three loads, three subtractions, a square and an add (four
//! f64 per AVX register where the CPU has it, else two; octave pairs n, 2n share one pass of four
//! loads where all their points lie in one block). Memory: the input plus one f64 per sample for
//! the local sums (80 MB for 10^7 samples, 800 MB for 10^8), in huge pages where Linux allows.
//! Blocks run in parallel with rayon and their partial sums are added in block order, so the result
//! is the same for any number of threads.

use std::fmt;

use rayon::prelude::*;

use super::Sample;
use super::compensated::CompensatedSum;

/// Samples per block: the unit of work and the checkpoint spacing (a power of two, so octave cluster
/// sizes of at least one block start their windows on checkpoints; 128 KiB of f64 per window fits
/// the L2 cache; local sums stay within about √BLOCK standard deviations).
pub const BLOCK: usize = 16384;
/// Cluster sizes evaluated per parallel pass (bounds the memory of per-block partial sums).
const TAU_BATCH: usize = 64;
/// The record is centred on the mean of every this many samples.
const OFFSET_STRIDE: usize = 64;

/// Which cluster times τ = n·T0 to evaluate.
#[derive(Clone, Debug, PartialEq)]
pub enum TauSet {
    /// n = 1, 2, 4, 8, … while n < (M − 1)/2.
    Octave,
    /// Every n = 1, 2, 3, … with n < (M − 1)/2 (cost M²/2: for short records).
    All,
    /// The listed cluster times in seconds; each must be a whole number of sample intervals.
    Seconds(Vec<f64>),
}

/// One point of the Allan variance curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AllanPoint {
    /// Cluster size n (samples per cluster).
    pub n: usize,
    /// Cluster time τ = n·T0 in s.
    pub tau: f64,
    /// σ²(τ) in (rad/s)² when the samples are in rad/s.
    pub avar: f64,
    /// Number of second differences averaged, M + 1 − 2n.
    pub terms: usize,
}

impl AllanPoint {
    /// The Allan deviation σ(τ).
    pub fn adev(&self) -> f64 {
        self.avar.sqrt()
    }
}

/// The overlapping Allan variance of a record.
#[derive(Clone, Debug, PartialEq)]
pub struct AllanVariance {
    /// Number of rate samples M.
    pub samples: usize,
    /// Sample interval T0 in s.
    pub tau0: f64,
    /// The points in increasing τ.
    pub points: Vec<AllanPoint>,
}

/// Why an Allan variance could not be formed.
#[derive(Clone, Debug, PartialEq)]
pub enum AllanError {
    /// The record has no samples.
    Empty,
    /// The record is too short for any cluster time (n = 1 needs M ≥ 4).
    TooFewSamples { found: usize, minimum: usize },
    /// A sample is NaN or infinite.
    NonFinite { index: usize },
    /// The sample interval is not a positive finite number.
    BadSampleInterval { tau0: f64 },
    /// A requested τ is not a whole number of sample intervals.
    TauNotMultiple { tau: f64, tau0: f64 },
    /// A requested τ is outside (0, (M − 1)/2 · T0).
    TauOutOfRange { tau: f64, max_tau: f64 },
}

impl fmt::Display for AllanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AllanError::Empty => write!(f, "the record is empty: an Allan variance needs samples"),
            AllanError::TooFewSamples { found, minimum } => write!(
                f,
                "the record has {found} sample(s); an Allan variance needs at least {minimum} (12.11.4.1.2 b) n < (M-1)/2)"
            ),
            AllanError::NonFinite { index } => {
                write!(f, "sample {index} is not a finite number")
            }
            AllanError::BadSampleInterval { tau0 } => {
                write!(
                    f,
                    "the sample interval {tau0} s is not a positive finite number"
                )
            }
            AllanError::TauNotMultiple { tau, tau0 } => write!(
                f,
                "tau = {tau} s is not a whole number of sample intervals ({tau0} s)"
            ),
            AllanError::TauOutOfRange { tau, max_tau } => write!(
                f,
                "tau = {tau} s is outside the usable range: it must be positive and below (M-1)/2 sample intervals = {max_tau} s"
            ),
        }
    }
}

impl std::error::Error for AllanError {}

/// The largest cluster size allowed by 12.11.4.1.2 b): the largest n with n < (M − 1)/2.
pub fn max_cluster_size(samples: usize) -> usize {
    // n < (M-1)/2  <=>  2n < M-1  <=>  2n <= M-2
    samples.saturating_sub(2) / 2
}

/// Checks a record: not empty, finite, long enough for n = 1.
pub(crate) fn check_record<T: Sample>(rate: &[T]) -> Result<(), AllanError> {
    if rate.is_empty() {
        return Err(AllanError::Empty);
    }
    if let Some(index) = rate.iter().position(|v| !v.to_f64().is_finite()) {
        return Err(AllanError::NonFinite { index });
    }
    if max_cluster_size(rate.len()) == 0 {
        return Err(AllanError::TooFewSamples {
            found: rate.len(),
            minimum: 4,
        });
    }
    Ok(())
}

/// Resolves a τ set to cluster sizes (increasing, without repeats).
pub fn cluster_sizes(samples: usize, tau0: f64, taus: &TauSet) -> Result<Vec<usize>, AllanError> {
    if !(tau0.is_finite() && tau0 > 0.0) {
        return Err(AllanError::BadSampleInterval { tau0 });
    }
    let max_n = max_cluster_size(samples);
    let mut ns = match taus {
        TauSet::Octave => std::iter::successors(Some(1usize), |n| n.checked_mul(2))
            .take_while(|&n| n <= max_n)
            .collect(),
        TauSet::All => (1..=max_n).collect(),
        TauSet::Seconds(list) => {
            let mut ns = Vec::with_capacity(list.len());
            for &tau in list {
                let max_tau = max_n as f64 * tau0;
                if !(tau.is_finite() && tau > 0.0) {
                    return Err(AllanError::TauOutOfRange { tau, max_tau });
                }
                let n = (tau / tau0).round();
                // a τ typed in decimal seconds is a multiple of T0 to within a few ulps of the ratio
                if (n * tau0 - tau).abs() > 1e-9 * tau {
                    return Err(AllanError::TauNotMultiple { tau, tau0 });
                }
                if n < 1.0 || n > max_n as f64 {
                    return Err(AllanError::TauOutOfRange { tau, max_tau });
                }
                ns.push(n as usize);
            }
            ns
        }
    };
    ns.sort_unstable();
    ns.dedup();
    Ok(ns)
}

/// 12.11.4.1.2 b) The overlapping Allan variance of rate samples `rate` taken every `tau0` seconds.
pub fn overlapping_allan_variance<T: Sample>(
    rate: &[T],
    tau0: f64,
    taus: &TauSet,
) -> Result<AllanVariance, AllanError> {
    check_record(rate)?;
    let ns = cluster_sizes(rate.len(), tau0, taus)?;
    let record = BlockSums::new(rate);
    let m = rate.len();
    let mut points = Vec::with_capacity(ns.len());
    for batch in ns.chunks(TAU_BATCH) {
        let sums = record.sums_of_squared_differences(batch);
        for (&n, s) in batch.iter().zip(sums) {
            let terms = m + 1 - 2 * n;
            points.push(AllanPoint {
                n,
                tau: n as f64 * tau0,
                avar: s / (2.0 * (n as f64) * (n as f64) * terms as f64),
                terms,
            });
        }
    }
    Ok(AllanVariance {
        samples: m,
        tau0,
        points,
    })
}

/// The prefix sums P(i) = Σ_{j<i} y_j (i = 0…M) of the centred record y, held as
/// P(i) = C(i / BLOCK) + L(i): compensated checkpoint sums C at block starts and local sums L from the
/// start of each block.
struct BlockSums {
    /// L(i) for i = 0…M (zero at every block start).
    local: Vec<f64>,
    /// C(b) = Σ_{j < b·BLOCK} y_j as a double-double pair, b = 0…⌈M / BLOCK⌉.
    checkpoints: Vec<(f64, f64)>,
    /// M.
    samples: usize,
}

impl BlockSums {
    fn new<T: Sample>(rate: &[T]) -> Self {
        let m = rate.len();
        let first = rate[0].to_f64();
        // any constant centres the record; the mean of every OFFSET_STRIDE-th sample keeps the local
        // sums as small as the mean of all would (its error is far below the spread of a block's
        // samples) and reads an eighth of the record's cache lines
        let offset = super::compensated::sum(
            rate.iter()
                .step_by(OFFSET_STRIDE)
                .map(|v| v.to_f64() - first),
        ) / m.div_ceil(OFFSET_STRIDE) as f64;
        let mut local = huge_page_buffer(m + 1);
        let y = |v: &T| (v.to_f64() - first) - offset;
        // L(b·BLOCK + j) sums the block's samples before j; each block's chain runs on over its
        // last sample to the block total, from which the checkpoints are built, so that
        // C(b + 1) − C(b) is exactly the chain the local sums of block b come from. Two blocks per
        // loop, so that two dependency chains are in flight.
        let totals: Vec<[f64; 2]> = local
            .par_chunks_mut(2 * BLOCK)
            .enumerate()
            .map(|(pair, out)| {
                let start = 2 * pair * BLOCK;
                let (out1, out2) = out.split_at_mut(BLOCK.min(out.len()));
                let block = |from: usize| &rate[from.min(m)..(from + BLOCK).min(m)];
                let (x1, x2) = (block(start), block(start + BLOCK));
                let (n1, n2) = (out1.len() - 1, out2.len().saturating_sub(1));
                let (mut a, mut b) = (0.0, 0.0);
                let common = n1.min(n2);
                for (((o1, o2), v1), v2) in out1[1..=common]
                    .iter_mut()
                    .zip(out2.iter_mut().skip(1))
                    .zip(&x1[..common])
                    .zip(&x2[..common])
                {
                    a += y(v1);
                    b += y(v2);
                    *o1 = a;
                    *o2 = b;
                }
                for (o, v) in out1[common + 1..].iter_mut().zip(&x1[common..n1]) {
                    a += y(v);
                    *o = a;
                }
                for (o, v) in out2.iter_mut().skip(common + 1).zip(&x2[common..n2]) {
                    b += y(v);
                    *o = b;
                }
                // the samples whose sums no local entry holds: the last of a full block
                a = x1[n1..].iter().fold(a, |a, v| a + y(v));
                b = x2[n2.min(x2.len())..].iter().fold(b, |b, v| b + y(v));
                [a, b]
            })
            .collect();
        let mut checkpoints = Vec::with_capacity(2 * totals.len() + 1);
        let mut acc = CompensatedSum::default();
        checkpoints.push((0.0, 0.0));
        for total in totals.iter().flatten() {
            acc.add(*total);
            checkpoints.push(acc.pair());
        }
        BlockSums {
            local,
            checkpoints,
            samples: m,
        }
    }

    /// Σ_k (S_B − S_A)² for each cluster size of `ns`, over k = 0…M−2n.
    fn sums_of_squared_differences(&self, ns: &[usize]) -> Vec<f64> {
        let blocks = self.samples.div_ceil(BLOCK);
        let partials: Vec<Vec<f64>> = (0..blocks)
            .into_par_iter()
            .map(|b| self.block_sums(b, ns))
            .collect();
        (0..ns.len())
            .map(|t| {
                let mut acc = CompensatedSum::default();
                for p in &partials {
                    acc.add(p[t]);
                }
                acc.value()
            })
            .collect()
    }

    /// The contributions of block `b` for every cluster size of `ns`. Where `ns` holds n and 2n
    /// with 4n < BLOCK, the terms of both whose points all lie in block b are summed in one pass
    /// over four windows instead of two passes over three.
    fn block_sums(&self, b: usize, ns: &[usize]) -> Vec<f64> {
        let s0 = b * BLOCK;
        let count = |n: usize| (self.samples + 1 - 2 * n).saturating_sub(s0).min(BLOCK);
        let mut out = vec![0.0; ns.len()];
        let mut from = vec![0usize; ns.len()];
        let mut paired = vec![false; ns.len()];
        for i in 0..ns.len() {
            let n = ns[i];
            if paired[i] || 4 * n >= BLOCK {
                continue;
            }
            let Some(i2) = (i + 1..ns.len()).find(|&k| ns[k] == 2 * n && !paired[k]) else {
                continue;
            };
            let end = count(n).min(count(2 * n)).min(BLOCK - 4 * n);
            if end == 0 {
                continue;
            }
            let w = |off: usize| &self.local[s0 + off..s0 + off + end];
            let (a, c) = sum_sq_pair(w(0), w(n), w(2 * n), w(4 * n));
            out[i] = a;
            out[i2] = c;
            from[i] = end;
            from[i2] = end;
            paired[i] = true;
            paired[i2] = true;
        }
        for ((o, &n), &lo) in out.iter_mut().zip(ns).zip(&from) {
            *o += self.block_sum(b, n, lo);
        }
        out
    }

    /// The contribution of the second differences of cluster size `n` starting in block `b`:
    /// Σ_j (P(s2 + j) − 2 P(s1 + j) + P(s0 + j))² with s0 = b·BLOCK, s1 = s0 + n, s2 = s0 + 2n. The
    /// range of j is cut where s1 + j or s2 + j enters a new block, so that in each piece the three
    /// checkpoints are constant and their combination C2 − 2C1 + C0 is one double-double constant.
    /// from the term j = `lo` on.
    fn block_sum(&self, b: usize, n: usize, lo: usize) -> f64 {
        let s0 = b * BLOCK;
        let count = (self.samples + 1 - 2 * n).saturating_sub(s0).min(BLOCK);
        let starts = [s0, s0 + n, s0 + 2 * n];
        let mut total = 0.0;
        let mut j = lo;
        while j < count {
            let end = starts
                .iter()
                .map(|&s| j + BLOCK - (s + j) % BLOCK)
                .fold(count, usize::min);
            let [b0, b1, b2] = starts.map(|s| (s + j) / BLOCK);
            // within one block the checkpoints cancel exactly
            let k = if b0 == b1 && b1 == b2 {
                (0.0, 0.0)
            } else {
                let mut k = CompensatedSum::default();
                for (b, f) in [b2, b1, b0].into_iter().zip([1.0, -2.0, 1.0]) {
                    let (hi, lo) = self.checkpoints[b];
                    k.add(f * hi);
                    k.add(f * lo);
                }
                k.pair()
            };
            let [w0, w1, w2] = starts.map(|s| &self.local[s + j..s + end]);
            total += sum_sq(w0, w1, w2, k);
            j = end;
        }
        total
    }
}

/// Σ_j ((k_hi + ((w2_j − w1_j) − (w1_j − w0_j))) + k_lo)², with element j added into accumulator
/// j mod 8 and the eight accumulators summed in order at the end (enough independent chains to hide
/// the add latency; deterministic). The checkpoint constant k is a double-double pair: k_hi and the
/// local second difference nearly cancel (their sum is then exact), and k_lo keeps the rounding of
/// k, which would otherwise be the same for every term of a block, out of the sum. A zero `k` is not
/// added (x + 0 = x but for the sign of zero, which the square drops). On x86-64 CPUs with AVX the same operations run in the same
/// order on four-wide registers (no fused multiply-add), so the result is bit-identical on every CPU.
fn sum_sq(w0: &[f64], w1: &[f64], w2: &[f64], k: (f64, f64)) -> f64 {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: the CPU has AVX (checked just above), the only requirement of `avx::sum_sq`.
        return unsafe {
            if k.0 == 0.0 {
                avx::sum_sq::<false>(w0, w1, w2, k)
            } else {
                avx::sum_sq::<true>(w0, w1, w2, k)
            }
        };
    }
    if k.0 == 0.0 {
        sum_sq_portable::<false>(w0, w1, w2, k)
    } else {
        sum_sq_portable::<true>(w0, w1, w2, k)
    }
}

const LANES: usize = 8;

/// The second difference (w2 − w1) − (w1 − w0), plus the pair `k` when `ADD_K`.
#[inline(always)]
fn second_difference<const ADD_K: bool>(w0: f64, w1: f64, w2: f64, k: (f64, f64)) -> f64 {
    let d = (w2 - w1) - (w1 - w0);
    if ADD_K { (k.0 + d) + k.1 } else { d }
}

/// The last `len mod 8` terms into accumulator 0, then the accumulators in order, compensated.
fn finish<const ADD_K: bool>(
    mut acc: [f64; LANES],
    (w0, w1, w2): (&[f64], &[f64], &[f64]),
    k: (f64, f64),
) -> f64 {
    for ((a, b), c) in w0.iter().zip(w1).zip(w2) {
        let d = second_difference::<ADD_K>(*a, *b, *c, k);
        acc[0] += d * d;
    }
    let mut total = CompensatedSum::default();
    for a in acc {
        total.add(a);
    }
    total.value()
}

/// Splits three windows at the largest common multiple of eight: (whole chunks, remainders).
#[allow(clippy::type_complexity)]
fn chunks<'a>(
    w0: &'a [f64],
    w1: &'a [f64],
    w2: &'a [f64],
) -> (
    (&'a [[f64; LANES]], &'a [[f64; LANES]], &'a [[f64; LANES]]),
    (&'a [f64], &'a [f64], &'a [f64]),
) {
    let len = w0.len().min(w1.len()).min(w2.len());
    let whole = len - len % LANES;
    (
        (
            w0[..whole].as_chunks().0,
            w1[..whole].as_chunks().0,
            w2[..whole].as_chunks().0,
        ),
        (&w0[whole..len], &w1[whole..len], &w2[whole..len]),
    )
}

fn sum_sq_portable<const ADD_K: bool>(w0: &[f64], w1: &[f64], w2: &[f64], k: (f64, f64)) -> f64 {
    let ((c0, c1, c2), rest) = chunks(w0, w1, w2);
    let mut acc = [0.0f64; LANES];
    for ((a, b), c) in c0.iter().zip(c1).zip(c2) {
        for l in 0..LANES {
            let d = second_difference::<ADD_K>(a[l], b[l], c[l], k);
            acc[l] += d * d;
        }
    }
    finish::<ADD_K>(acc, rest, k)
}

/// The sums of [`sum_sq`] (k = 0) for cluster sizes n and 2n at once, from the windows at 0, n, 2n
/// and 4n: Σ ((w2 − w1) − (w1 − w0))² and Σ ((w4 − w2) − (w2 − w0))², each with its own eight
/// accumulators as in [`sum_sq`]; AVX where the CPU has it, with the same bits.
fn sum_sq_pair(w0: &[f64], w1: &[f64], w2: &[f64], w4: &[f64]) -> (f64, f64) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: the CPU has AVX (checked just above), the only requirement of `avx::sum_sq_pair`.
        return unsafe { avx::sum_sq_pair(w0, w1, w2, w4) };
    }
    sum_sq_pair_portable(w0, w1, w2, w4)
}

/// The first `whole` values of `w` as chunks of eight.
fn lane_chunks(w: &[f64], whole: usize) -> &[[f64; LANES]] {
    w[..whole].as_chunks().0
}

/// The values of `w` from `whole` on.
fn lane_rest(w: &[f64], whole: usize) -> &[f64] {
    &w[whole..]
}

fn sum_sq_pair_portable(w0: &[f64], w1: &[f64], w2: &[f64], w4: &[f64]) -> (f64, f64) {
    let len = w0.len();
    let whole = len - len % LANES;
    let mut acc1 = [0.0f64; LANES];
    let mut acc2 = [0.0f64; LANES];
    let chunks = |w| lane_chunks(w, whole);
    for (((a, b), c), e) in chunks(w0)
        .iter()
        .zip(chunks(w1))
        .zip(chunks(w2))
        .zip(chunks(w4))
    {
        for l in 0..LANES {
            let d1 = second_difference::<false>(a[l], b[l], c[l], (0.0, 0.0));
            let d2 = second_difference::<false>(a[l], c[l], e[l], (0.0, 0.0));
            acc1[l] += d1 * d1;
            acc2[l] += d2 * d2;
        }
    }
    let rest = |w| &lane_rest(w, whole)[..len - whole];
    (
        finish::<false>(acc1, (rest(w0), rest(w1), rest(w2)), (0.0, 0.0)),
        finish::<false>(acc2, (rest(w0), rest(w2), rest(w4)), (0.0, 0.0)),
    )
}

/// [`sum_sq`] on AVX registers: accumulators 0–3 in one register, 4–7 in another.
#[cfg(target_arch = "x86_64")]
mod avx {
    use super::{LANES, chunks, finish, lane_chunks, lane_rest};
    use std::arch::x86_64::{
        __m256d, _mm256_add_pd, _mm256_loadu_pd, _mm256_mul_pd, _mm256_set1_pd, _mm256_setzero_pd,
        _mm256_storeu_pd, _mm256_sub_pd,
    };

    #[target_feature(enable = "avx")]
    pub(super) fn sum_sq<const ADD_K: bool>(
        w0: &[f64],
        w1: &[f64],
        w2: &[f64],
        k: (f64, f64),
    ) -> f64 {
        let ((c0, c1, c2), rest) = chunks(w0, w1, w2);
        let (k_hi, k_lo) = (_mm256_set1_pd(k.0), _mm256_set1_pd(k.1));
        let mut acc = [_mm256_setzero_pd(); 2];
        for ((a, b), c) in c0.iter().zip(c1).zip(c2) {
            for (h, acc) in acc.iter_mut().enumerate() {
                // SAFETY: each chunk holds eight f64, so the four at 4·h are in bounds; an
                // unaligned load has no other requirement.
                let [a, b, c]: [__m256d; 3] =
                    [a, b, c].map(|w| unsafe { _mm256_loadu_pd(w.as_ptr().add(4 * h)) });
                let d = _mm256_sub_pd(_mm256_sub_pd(c, b), _mm256_sub_pd(b, a));
                let d = if ADD_K {
                    _mm256_add_pd(_mm256_add_pd(k_hi, d), k_lo)
                } else {
                    d
                };
                *acc = _mm256_add_pd(*acc, _mm256_mul_pd(d, d));
            }
        }
        finish::<ADD_K>(spill(&acc), rest, k)
    }

    /// The eight accumulators of two registers, in lane order.
    #[target_feature(enable = "avx")]
    fn spill(acc: &[__m256d; 2]) -> [f64; LANES] {
        let mut out = [0.0f64; LANES];
        for (h, acc) in acc.iter().enumerate() {
            // SAFETY: `out` holds eight f64, so the four at 4·h are in bounds.
            unsafe { _mm256_storeu_pd(out.as_mut_ptr().add(4 * h), *acc) };
        }
        out
    }

    #[target_feature(enable = "avx")]
    pub(super) fn sum_sq_pair(w0: &[f64], w1: &[f64], w2: &[f64], w4: &[f64]) -> (f64, f64) {
        let len = w0.len();
        let whole = len - len % LANES;
        let chunks = |w| lane_chunks(w, whole);
        let mut acc1 = [_mm256_setzero_pd(); 2];
        let mut acc2 = [_mm256_setzero_pd(); 2];
        for (((a, b), c), e) in chunks(w0)
            .iter()
            .zip(chunks(w1))
            .zip(chunks(w2))
            .zip(chunks(w4))
        {
            for h in 0..2 {
                // SAFETY: each chunk holds eight f64, so the four at 4·h are in bounds; an
                // unaligned load has no other requirement.
                let [a, b, c, e]: [__m256d; 4] =
                    [a, b, c, e].map(|w| unsafe { _mm256_loadu_pd(w.as_ptr().add(4 * h)) });
                let d1 = _mm256_sub_pd(_mm256_sub_pd(c, b), _mm256_sub_pd(b, a));
                let d2 = _mm256_sub_pd(_mm256_sub_pd(e, c), _mm256_sub_pd(c, a));
                acc1[h] = _mm256_add_pd(acc1[h], _mm256_mul_pd(d1, d1));
                acc2[h] = _mm256_add_pd(acc2[h], _mm256_mul_pd(d2, d2));
            }
        }
        let rest = |w| &lane_rest(w, whole)[..len - whole];
        (
            finish::<false>(spill(&acc1), (rest(w0), rest(w1), rest(w2)), (0.0, 0.0)),
            finish::<false>(spill(&acc2), (rest(w0), rest(w2), rest(w4)), (0.0, 0.0)),
        )
    }
}

/// A zeroed buffer of `len` f64 that the kernel may back with 2 MiB pages: the pages are not touched
/// before the advice, so the first writes fault once per 2 MiB instead of once per 4 KiB (for 10^7
/// samples, 40 faults instead of 20 000, which cost more than a fifth of the run otherwise).
fn huge_page_buffer(len: usize) -> Vec<f64> {
    // a zeroed f64 vector comes from a zeroed allocation: no page is written here
    let buffer = vec![0.0; len];
    #[cfg(target_os = "linux")]
    {
        const PAGE: usize = 4096;
        let start = buffer.as_ptr() as usize;
        let end = start + std::mem::size_of_val(buffer.as_slice());
        let first = start.next_multiple_of(PAGE);
        if end > first + (2 << 20) {
            let pages = (end - first) / PAGE * PAGE;
            // SAFETY: [first, first + pages) is page-aligned and inside `buffer`'s allocation;
            // MADV_HUGEPAGE changes only how the kernel backs those pages, never their contents, and
            // its failure (no transparent huge pages) leaves ordinary pages.
            unsafe { libc::madvise(first as *mut libc::c_void, pages, libc::MADV_HUGEPAGE) };
        }
    }
    buffer
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn octave_sizes_stop_below_half_record() {
        // M = 20: n < 9.5, so n = 1, 2, 4, 8
        assert_eq!(
            cluster_sizes(20, 1.0, &TauSet::Octave).unwrap(),
            vec![1, 2, 4, 8]
        );
        assert_eq!(max_cluster_size(20), 9);
        assert_eq!(max_cluster_size(21), 9); // n < 10
    }

    /// The AVX loop performs the portable loop's operations in its order: equal bits, on windows
    /// whose length is not a multiple of the eight lanes, with and without the constant.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx_and_portable_sums_are_bit_identical() {
        if !std::arch::is_x86_feature_detected!("avx") {
            return;
        }
        let mut x = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let w: Vec<f64> = (0..3 * 1003).map(|_| 100.0 * next()).collect();
        let (w0, rest) = w.split_at(1003);
        let (w1, w2) = rest.split_at(1003);
        for len in [0, 1, 7, 8, 9, 1003] {
            for k in [(0.0, 0.0), (3.25e-3, 1.5e-20)] {
                let (a, b, c) = (&w0[..len], &w1[..len], &w2[..len]);
                // SAFETY: AVX is present (checked above).
                let fast = unsafe {
                    if k.0 == 0.0 {
                        avx::sum_sq::<false>(a, b, c, k)
                    } else {
                        avx::sum_sq::<true>(a, b, c, k)
                    }
                };
                let portable = if k.0 == 0.0 {
                    sum_sq_portable::<false>(a, b, c, k)
                } else {
                    sum_sq_portable::<true>(a, b, c, k)
                };
                assert_eq!(fast.to_bits(), portable.to_bits(), "len {len}, k {k:?}");
            }
            let (a, b, c) = (&w0[..len], &w1[..len], &w2[..len]);
            let e: Vec<f64> = c.iter().map(|v| 0.5 * v).collect();
            // SAFETY: AVX is present (checked above).
            let fast = unsafe { avx::sum_sq_pair(a, b, c, &e) };
            let portable = sum_sq_pair_portable(a, b, c, &e);
            assert_eq!(fast.0.to_bits(), portable.0.to_bits(), "pair, len {len}");
            assert_eq!(fast.1.to_bits(), portable.1.to_bits(), "pair, len {len}");
            // the pair's sums are the two single sums
            assert_eq!(portable.0, sum_sq_portable::<false>(a, b, c, (0.0, 0.0)));
            assert_eq!(portable.1, sum_sq_portable::<false>(a, c, &e, (0.0, 0.0)));
        }
    }

    #[test]
    fn explicit_tau_must_be_a_multiple() {
        let e = cluster_sizes(1000, 0.01, &TauSet::Seconds(vec![0.015])).unwrap_err();
        assert!(matches!(e, AllanError::TauNotMultiple { .. }));
        let ok = cluster_sizes(1000, 0.01, &TauSet::Seconds(vec![0.03, 0.01])).unwrap();
        assert_eq!(ok, vec![1, 3]);
    }
}
