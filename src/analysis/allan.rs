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
//! the compensated mean of the differences): a bias a million times the noise leaves exact differences,
//! and a constant record gives exact zeros. Running sums are never carried across the record: the record
//! is cut into blocks of [`BLOCK`] samples with compensated checkpoint sums at block starts, and every
//! window sum is rebuilt from its nearest checkpoint, so rounding does not accumulate with M. Memory is
//! the input plus M / [`BLOCK`] checkpoints (no copy of the record), so 1e8 f32 samples need 400 MB.
//!
//! # Cost
//! M operations per τ. Clusters with 2n ≤ [`BLOCK`] share one rebuilt window per block (in cache);
//! larger ones read two windows far away, shared between octave neighbours (k0 + 2n of one cluster is
//! k0 + n of the next). Blocks run in parallel with rayon, each thread with its own scratch buffers,
//! and their partial sums are added in block order, so the result is the same for any number of
//! threads.

use std::fmt;

use rayon::prelude::*;

use super::Sample;
use super::compensated::CompensatedSum;

/// Samples per block: the unit of work and the checkpoint spacing (a power of two, so octave cluster
/// sizes of at least one block start their windows on checkpoints; 128 KiB of f64 per window fits
/// the L2 cache).
pub const BLOCK: usize = 16384;
/// Cluster sizes with 2n ≤ this share one rebuilt window per block.
const SMALL_SPAN: usize = BLOCK;
/// Cluster sizes evaluated per parallel pass (bounds the memory of per-block partial sums).
const TAU_BATCH: usize = 64;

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
    let record = Centred::new(rate);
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

/// A record centred on a constant, with compensated checkpoint sums P(b·BLOCK) = Σ_{i<b·BLOCK} y_i.
struct Centred<'a, T> {
    rate: &'a [T],
    first: f64,
    offset: f64,
    checkpoints: Vec<(f64, f64)>,
}

impl<'a, T: Sample> Centred<'a, T> {
    fn new(rate: &'a [T]) -> Self {
        let first = rate[0].to_f64();
        // any constant centres the record; the mean keeps the local sums small, and plain block sums
        // are accurate enough for it
        let raw_block_sums: Vec<f64> = rate
            .chunks(BLOCK)
            .map(|c| sum4(c.iter().map(|v| v.to_f64() - first)))
            .collect();
        let offset = super::compensated::sum(raw_block_sums.iter().copied()) / rate.len() as f64;
        let mut checkpoints = Vec::with_capacity(raw_block_sums.len() + 1);
        let mut acc = CompensatedSum::default();
        checkpoints.push((0.0, 0.0));
        for (b, s) in raw_block_sums.iter().enumerate() {
            let len = BLOCK.min(rate.len() - b * BLOCK) as f64;
            acc.add(*s);
            acc.add(-offset * len);
            checkpoints.push(acc.pair());
        }
        Centred {
            rate,
            first,
            offset,
            checkpoints,
        }
    }

    /// Fills `out[j] = Σ_{i=start}^{start+j−1} y_i` for j = 0…len (so `out.len() == len + 1`).
    fn local_sums(&self, start: usize, len: usize, out: &mut Vec<f64>) {
        out.clear();
        out.resize(len + 1, 0.0);
        let (first, offset) = (self.first, self.offset);
        let mut s = 0.0;
        for (o, v) in out[1..].iter_mut().zip(&self.rate[start..start + len]) {
            s += (v.to_f64() - first) - offset;
            *o = s;
        }
    }

    /// Two [`Self::local_sums`] in one loop, so the two dependency chains overlap.
    fn local_sums_pair(
        &self,
        (start1, len1, out1): (usize, usize, &mut Vec<f64>),
        (start2, len2, out2): (usize, usize, &mut Vec<f64>),
    ) {
        let common = len1.min(len2);
        out1.clear();
        out1.resize(len1 + 1, 0.0);
        out2.clear();
        out2.resize(len2 + 1, 0.0);
        let (first, offset) = (self.first, self.offset);
        let y = |v: &T| (v.to_f64() - first) - offset;
        let (mut a, mut b) = (0.0, 0.0);
        let x1 = &self.rate[start1..start1 + len1];
        let x2 = &self.rate[start2..start2 + len2];
        for (((o1, o2), v1), v2) in out1[1..=common]
            .iter_mut()
            .zip(&mut out2[1..=common])
            .zip(&x1[..common])
            .zip(&x2[..common])
        {
            a += y(v1);
            b += y(v2);
            *o1 = a;
            *o2 = b;
        }
        for (o, v) in out1[common + 1..].iter_mut().zip(&x1[common..]) {
            a += y(v);
            *o = a;
        }
        for (o, v) in out2[common + 1..].iter_mut().zip(&x2[common..]) {
            b += y(v);
            *o = b;
        }
    }

    /// Σ_k (S_B − S_A)² for each cluster size of `ns`, over k = 0…M−2n.
    fn sums_of_squared_differences(&self, ns: &[usize]) -> Vec<f64> {
        let m = self.rate.len();
        let blocks = m.div_ceil(BLOCK);
        let partials: Vec<Vec<f64>> = (0..blocks)
            .into_par_iter()
            .map_init(Scratch::default, |scratch, b| {
                self.block_sums(b, ns, scratch)
            })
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

    /// The contributions of the second differences starting in block `b`.
    fn block_sums(&self, b: usize, ns: &[usize], scratch: &mut Scratch) -> Vec<f64> {
        let Scratch { q, sums } = scratch;
        let m = self.rate.len();
        let k0 = b * BLOCK;
        let mut out = vec![0.0; ns.len()];
        let count = |n: usize| (m + 1 - 2 * n).saturating_sub(k0).min(BLOCK);
        // small clusters: one local prefix sum from k0 serves all of them, offsets cancel exactly
        let small_max = ns
            .iter()
            .copied()
            .filter(|&n| 2 * n <= SMALL_SPAN && count(n) > 0)
            .max();
        // the local sums from k0 serve every cluster: the whole buffer for the small ones, its first
        // BLOCK + 1 entries as the window at k0 of the large ones
        let reach = small_max.map_or(0, |n| 2 * n);
        self.local_sums(k0, (BLOCK - 1 + reach).min(m - k0), q);
        // the large clusters' windows at k0 + n and k0 + 2n, each rebuilt once from its checkpoint
        // (octave clusters share them: k0 + 2n of one is k0 + n of the next)
        let mut wanted: Vec<(usize, usize)> = Vec::new();
        for &n in ns {
            let c = count(n);
            if 2 * n > SMALL_SPAN && c > 0 {
                for s in [k0 + n, k0 + 2 * n] {
                    wanted.push((s / BLOCK, s % BLOCK + c - 1));
                }
            }
        }
        wanted.sort_unstable();
        let mut windows: Vec<(usize, usize)> = Vec::with_capacity(wanted.len());
        for (cb, len) in wanted {
            match windows.last_mut() {
                Some(last) if last.0 == cb => last.1 = last.1.max(len),
                _ => windows.push((cb, len)),
            }
        }
        if sums.len() < windows.len() {
            sums.resize_with(windows.len(), Vec::new);
        }
        for (pair, out_pair) in windows.chunks(2).zip(sums[..windows.len()].chunks_mut(2)) {
            match (pair, out_pair) {
                ([(c1, l1), (c2, l2)], [o1, o2]) => {
                    self.local_sums_pair((c1 * BLOCK, *l1, o1), (c2 * BLOCK, *l2, o2))
                }
                ([(c1, l1)], [o1]) => self.local_sums(c1 * BLOCK, *l1, o1),
                _ => unreachable!("chunks of equal-length slices pair up"),
            }
        }
        let window = |s: usize| {
            let cb = s / BLOCK;
            let i = windows.partition_point(|w| w.0 < cb);
            (&sums[i][s % BLOCK..], self.checkpoints[cb])
        };
        for (slot, &n) in out.iter_mut().zip(ns) {
            let c = count(n);
            if c == 0 {
                continue;
            }
            *slot = if 2 * n <= SMALL_SPAN {
                sum_sq(&q[..c], &q[n..n + c], &q[2 * n..2 * n + c], 0.0)
            } else {
                // P(s + j) = C(s / BLOCK) + w(s mod BLOCK + j)
                let (w1, c1) = window(k0 + n);
                let (w2, c2) = window(k0 + 2 * n);
                // C2 − 2C1 + C0 in double-double
                let mut cc = CompensatedSum::default();
                for (v, f) in [c2, c1, self.checkpoints[b]].iter().zip([1.0, -2.0, 1.0]) {
                    cc.add(f * v.0);
                    cc.add(f * v.1);
                }
                sum_sq(&q[..c], &w1[..c], &w2[..c], cc.value())
            };
        }
        out
    }
}

/// Per-thread buffers of local sums, reused from block to block (no allocation in the hot loop).
#[derive(Default)]
struct Scratch {
    q: Vec<f64>,
    sums: Vec<Vec<f64>>,
}

/// Σ_j (k + (w2_j − w1_j) − (w1_j − w0_j))², eight accumulators in a fixed order (vectorizable,
/// enough independent chains to hide the add latency; deterministic).
#[inline]
fn sum_sq(w0: &[f64], w1: &[f64], w2: &[f64], k: f64) -> f64 {
    const LANES: usize = 8;
    let mut acc = [0.0f64; LANES];
    let c0 = w0.chunks_exact(LANES);
    let c1 = w1.chunks_exact(LANES);
    let c2 = w2.chunks_exact(LANES);
    let (r0, r1, r2) = (c0.remainder(), c1.remainder(), c2.remainder());
    for ((a, b), c) in c0.zip(c1).zip(c2) {
        for l in 0..LANES {
            let d = k + ((c[l] - b[l]) - (b[l] - a[l]));
            acc[l] += d * d;
        }
    }
    for ((a, b), c) in r0.iter().zip(r1).zip(r2) {
        let d = k + ((c - b) - (b - a));
        acc[0] += d * d;
    }
    let mut total = CompensatedSum::default();
    for a in acc {
        total.add(a);
    }
    total.value()
}

/// A plain sum with four accumulators (vectorizable; error ~ε·√(len/4) relative).
fn sum4(values: impl Iterator<Item = f64>) -> f64 {
    let mut acc = [0.0f64; 4];
    for (i, v) in values.enumerate() {
        acc[i % 4] += v;
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3])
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

    #[test]
    fn explicit_tau_must_be_a_multiple() {
        let e = cluster_sizes(1000, 0.01, &TauSet::Seconds(vec![0.015])).unwrap_err();
        assert!(matches!(e, AllanError::TauNotMultiple { .. }));
        let ok = cluster_sizes(1000, 0.01, &TauSet::Seconds(vec![0.03, 0.01])).unwrap();
        assert_eq!(ok, vec![1, 3]);
    }
}
