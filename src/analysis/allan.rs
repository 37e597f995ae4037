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
//! # Magnitude
//! The record is multiplied by a power of two 2^−e that brings its largest magnitude into [1, 2)
//! before anything else (exact: no bit of any sample changes but the exponent), and σ² is multiplied
//! by 2^2e at the end, so records from 1e−300 to 1e300 are reduced without overflow or underflow of
//! their sums and squares. A σ² outside the normal f64 range (σ beyond about 1.5e−154 … 1.3e154 in
//! the record's unit) cannot be returned and is the error [`AllanError::OutOfRange`] naming that
//! limit, never a silent 0 or ∞.
//!
//! # Cost
//! One pass over the record for the local sums and the block totals (parallel over blocks); then M
//! second differences per τ, each three subtractions and a fused multiply-add (four f64 per AVX
//! register where the CPU has AVX and FMA). Octave sizes n, 2n, 4n share one pass over the windows
//! at 0, n, 2n, 4n, 8n (five loads for three terms) where all lie in the block or n is a whole
//! number of blocks; for 10^7 samples the second kind halves the traffic from memory, which bounds
//! the large τ, while the small τ are bound by the adds. Cost grows as M·(number of τ).
//! Memory: [`overlapping_allan_variance_owned`] turns the caller's record into the local sums in
//! place (nothing beside it); [`overlapping_allan_variance`] copies the samples into one f64 each
//! (80 MB for 10^7 samples, 800 MB for 10^8), in huge pages where Linux allows.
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
    /// σ²(τ) is outside the normal f64 range: σ is below [`MIN_DEVIATION`] or above
    /// [`MAX_DEVIATION`] in the record's unit.
    OutOfRange { tau: f64, adev: f64 },
}

/// The smallest Allan deviation whose variance is a normal f64 (√f64::MIN_POSITIVE).
pub const MIN_DEVIATION: f64 = 1.491_668_146_240_041_3e-154;
/// The largest Allan deviation whose variance is a finite f64 (√f64::MAX).
pub const MAX_DEVIATION: f64 = 1.340_780_792_994_259_6e154;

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
            AllanError::OutOfRange { tau, adev } => write!(
                f,
                "at tau = {tau} s the Allan deviation is about {adev:e} in the record's unit, outside {MIN_DEVIATION:e} .. {MAX_DEVIATION:e} where its variance is a normal number: give the samples in a unit that brings them nearer 1"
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
/// The local sums are formed in a work buffer of one f64 per sample; [`overlapping_allan_variance_owned`]
/// forms them in the memory of a record the caller hands over instead.
pub fn overlapping_allan_variance<T: Sample>(
    rate: &[T],
    tau0: f64,
    taus: &TauSet,
) -> Result<AllanVariance, AllanError> {
    check_record(rate)?;
    let ns = cluster_sizes(rate.len(), tau0, taus)?;
    allan_points(&BlockSums::copied(rate), tau0, &ns)
}

/// [`overlapping_allan_variance`] of a record handed over by the caller: the local sums overwrite the
/// samples in place, so the record is neither copied nor doubled in memory. The result has the same
/// bits as the borrowing form.
pub fn overlapping_allan_variance_owned(
    rate: Vec<f64>,
    tau0: f64,
    taus: &TauSet,
) -> Result<AllanVariance, AllanError> {
    check_record(&rate)?;
    let ns = cluster_sizes(rate.len(), tau0, taus)?;
    allan_points(&BlockSums::in_place(rate), tau0, &ns)
}

/// The overlapping Allan variance of a record cut into gap-free `segments` (ranges of `rate`, e.g.
/// at dropped frames): each segment's sums of squared second differences and term counts are
/// pooled per cluster size, σ² = Σ_s Σ_k (…)² / (2 n² Σ_s (M_s + 1 − 2n)), so no second difference
/// spans a gap. The cluster sizes are those of the longest segment; a segment too short for a size
/// adds no term to it. Each segment is copied into a work buffer in turn (memory: the record plus its
/// longest segment).
pub fn overlapping_allan_variance_segments(
    rate: &[f64],
    segments: &[std::ops::Range<usize>],
    tau0: f64,
    taus: &TauSet,
) -> Result<AllanVariance, AllanError> {
    let longest = segments.iter().map(|s| s.len()).max().unwrap_or(0);
    if longest == 0 {
        return Err(AllanError::Empty);
    }
    if let Some(index) = rate.iter().position(|v| !v.is_finite()) {
        return Err(AllanError::NonFinite { index });
    }
    if max_cluster_size(longest) == 0 {
        return Err(AllanError::TooFewSamples {
            found: longest,
            minimum: 4,
        });
    }
    let ns = cluster_sizes(longest, tau0, taus)?;
    // per cluster size: Σ (S_B − S_A)² (in the record's unit squared) and the number of terms
    let mut pooled = vec![(0.0, 0usize); ns.len()];
    let mut samples = 0;
    for s in segments {
        samples += s.len();
        let fits: Vec<usize> = ns
            .iter()
            .copied()
            .take_while(|&n| n <= max_cluster_size(s.len()))
            .collect();
        if fits.is_empty() {
            continue;
        }
        let part = allan_points(&BlockSums::copied(&rate[s.clone()]), tau0, &fits)?;
        for (slot, p) in pooled.iter_mut().zip(&part.points) {
            let n = p.n as f64;
            slot.0 += p.avar * 2.0 * n * n * p.terms as f64;
            slot.1 += p.terms;
        }
    }
    let points = ns
        .iter()
        .zip(pooled)
        .map(|(&n, (sum, terms))| AllanPoint {
            n,
            tau: n as f64 * tau0,
            avar: sum / (2.0 * (n as f64) * (n as f64) * terms as f64),
            terms,
        })
        .collect();
    Ok(AllanVariance {
        samples,
        tau0,
        points,
    })
}

/// σ²(τ) = Σ (S_B − S_A)² / (2 n² (M + 1 − 2n)) for each cluster size of `ns`.
/// The result is brought back from the record's scaled unit by 2^2e, checked to be a normal number
/// (or an exact zero).
fn allan_points(record: &BlockSums, tau0: f64, ns: &[usize]) -> Result<AllanVariance, AllanError> {
    let m = record.samples;
    let mut points = Vec::with_capacity(ns.len());
    let unscale = 1.0 / record.scale;
    for batch in ns.chunks(TAU_BATCH) {
        let sums = record.sums_of_squared_differences(batch);
        for (&n, s) in batch.iter().zip(sums) {
            let terms = m + 1 - 2 * n;
            let tau = n as f64 * tau0;
            let scaled = s / (2.0 * (n as f64) * (n as f64) * terms as f64);
            let avar = scaled * unscale * unscale;
            if scaled != 0.0 && !(avar.is_finite() && avar >= f64::MIN_POSITIVE) {
                return Err(AllanError::OutOfRange {
                    tau,
                    adev: scaled.sqrt() * unscale,
                });
            }
            points.push(AllanPoint {
                n,
                tau,
                avar,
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

/// The power of two 2^−e that brings the largest |sample| of `rate` into [1, 2) (1 for a record of
/// zeros); e is kept within ±1000 so that 2^−e and 2^e are both normal numbers.
fn magnitude_scale<T: Sample>(rate: &[T]) -> f64 {
    let max = rate
        .par_iter()
        .map(|v| v.to_f64().abs())
        .reduce(|| 0.0, f64::max);
    if max == 0.0 {
        return 1.0;
    }
    let e = (max.log2().floor() as i32).clamp(-1000, 1000);
    // 2^−e built from its bits: exact
    f64::from_bits(((1023 - e) as u64) << 52)
}

/// The prefix sums P(i) = Σ_{j<i} y_j (i = 0…M) of the centred record y, held as
/// P(i) = C(i / BLOCK) + L(i): compensated checkpoint sums C at block starts and local sums L from the
/// start of each block.
struct BlockSums {
    /// L(i) for i = 0…M − 1 (zero at every block start), in the memory the samples came in.
    local: Vec<f64>,
    /// L(M), the one local sum past the record's last sample.
    last: f64,
    /// C(b) = Σ_{j < b·BLOCK} y_j as a double-double pair, b = 0…⌈M / BLOCK⌉.
    checkpoints: Vec<(f64, f64)>,
    /// M.
    samples: usize,
    /// The power of two the samples were multiplied by (see [`magnitude_scale`]).
    scale: f64,
}

impl BlockSums {
    /// Turns the samples of `record` into local sums, in place.
    fn in_place(mut local: Vec<f64>) -> Self {
        let scale = magnitude_scale(&local);
        let (first, offset) = centring(&local, scale);
        let totals = scan(&mut local, |_, v| (v * scale - first) - offset);
        BlockSums::from_scan(local, &totals, scale)
    }

    /// The local sums of `rate` in a new buffer: the same operations as [`BlockSums::in_place`],
    /// reading each sample from `rate` instead of from its slot, so the same bits.
    fn copied<T: Sample>(rate: &[T]) -> Self {
        let scale = magnitude_scale(rate);
        let (first, offset) = centring(rate, scale);
        let mut local = huge_page_buffer(rate.len());
        let totals = scan(&mut local, |i, _| {
            (rate[i].to_f64() * scale - first) - offset
        });
        BlockSums::from_scan(local, &totals, scale)
    }

    /// The checkpoints from the block totals of [`scan`]: C(b + 1) − C(b) is exactly the chain the
    /// local sums of block b come from.
    fn from_scan(local: Vec<f64>, totals: &[[f64; 2]], scale: f64) -> Self {
        let m = local.len();
        let blocks = m.div_ceil(BLOCK);
        let totals: Vec<f64> = totals.iter().flatten().copied().take(blocks).collect();
        let mut checkpoints = Vec::with_capacity(blocks + 1);
        let mut acc = CompensatedSum::default();
        checkpoints.push((0.0, 0.0));
        for total in &totals {
            acc.add(*total);
            checkpoints.push(acc.pair());
        }
        // P(M) = C(M / BLOCK) + L(M): past a whole last block, L(M) starts a new (empty) block
        let last = if m.is_multiple_of(BLOCK) {
            0.0
        } else {
            totals[blocks - 1]
        };
        BlockSums {
            local,
            last,
            checkpoints,
            samples: m,
            scale,
        }
    }

    /// C(b2) − 2 C(b1) + C(b0) as a double-double pair; zero when the three blocks are one, where
    /// the checkpoints cancel exactly.
    fn checkpoint_combination(&self, [b0, b1, b2]: [usize; 3]) -> (f64, f64) {
        if b0 == b1 && b1 == b2 {
            return (0.0, 0.0);
        }
        let mut k = CompensatedSum::default();
        for (b, f) in [b2, b1, b0].into_iter().zip([1.0, -2.0, 1.0]) {
            let (hi, lo) = self.checkpoints[b];
            k.add(f * hi);
            k.add(f * lo);
        }
        k.pair()
    }

    /// Σ_k (S_B − S_A)² for each cluster size of `ns`, over k = 0…M−2n: the terms k < M − 2n block
    /// by block, added in block order, then the last term, whose third point is P(M).
    fn sums_of_squared_differences(&self, ns: &[usize]) -> Vec<f64> {
        let chains = chains(ns);
        let blocks = self.samples.div_ceil(BLOCK);
        let partials: Vec<Vec<f64>> = (0..blocks)
            .into_par_iter()
            .map(|b| self.block_sums(b, ns, &chains))
            .collect();
        ns.iter()
            .enumerate()
            .map(|(t, &n)| {
                let mut acc = CompensatedSum::default();
                for p in &partials {
                    acc.add(p[t]);
                }
                acc.add(self.last_term(n));
                acc.value()
            })
            .collect()
    }

    /// (P(M) − 2 P(M − n) + P(M − 2n))², the term k = M − 2n.
    fn last_term(&self, n: usize) -> f64 {
        let m = self.samples;
        let (i0, i1) = (m - 2 * n, m - n);
        let k = self.checkpoint_combination([i0 / BLOCK, i1 / BLOCK, m / BLOCK]);
        let d = second_difference::<true>(self.local[i0], self.local[i1], self.last, k);
        d * d
    }

    /// The number of terms k < M − 2n of cluster size `n` that start in the block at `s0`.
    fn count(&self, n: usize, s0: usize) -> usize {
        (self.samples - 2 * n).saturating_sub(s0).min(BLOCK)
    }

    /// The contributions of block `b` for every cluster size of `ns`: each chain's terms in one pass
    /// over its windows where the pass's checkpoint constants hold, the rest term by term.
    fn block_sums(&self, b: usize, ns: &[usize], chains: &[Chain]) -> Vec<f64> {
        let s0 = b * BLOCK;
        let mut out = vec![0.0; ns.len()];
        let mut from = vec![0usize; ns.len()];
        for chain in chains {
            let n = ns[chain.members[0]];
            let mut end = chain
                .members
                .iter()
                .map(|&i| self.count(ns[i], s0))
                .min()
                .unwrap_or(0);
            if !chain.aligned {
                end = end.min(BLOCK - (n << chain.members.len()));
            }
            if end == 0 {
                continue;
            }
            let window = |offset: usize| &self.local[s0 + offset..s0 + offset + end];
            // windows at 0, n, 2n, …, 2^T·n (the slots past the chain's own are not read)
            let len = chain.members.len();
            let windows: [&[f64]; CHAIN + 1] =
                std::array::from_fn(|t| window(if t <= len { n << t } else { 0 }));
            let constants: [(f64, f64); CHAIN] = std::array::from_fn(|t| {
                let nt = n << t;
                if t < len {
                    self.checkpoint_combination([b, (s0 + nt) / BLOCK, (s0 + 2 * nt) / BLOCK])
                } else {
                    (0.0, 0.0)
                }
            });
            let sums = sum_sq_chain(
                window(0),
                &windows[..=len],
                &constants[..len],
                chain.aligned,
            );
            for (&i, s) in chain.members.iter().zip(sums) {
                out[i] = s;
                from[i] = end;
            }
        }
        for ((o, &n), &lo) in out.iter_mut().zip(ns).zip(&from) {
            *o += self.block_sum(b, n, lo);
        }
        out
    }

    /// The contribution of the second differences of cluster size `n` starting in block `b`, from
    /// the term j = `lo` on: Σ_j (P(s2 + j) − 2 P(s1 + j) + P(s0 + j))² with s0 = b·BLOCK,
    /// s1 = s0 + n, s2 = s0 + 2n. The range of j is cut where s1 + j or s2 + j enters a new block, so
    /// that in each piece the three checkpoints are constant and their combination C2 − 2C1 + C0 is
    /// one double-double constant.
    fn block_sum(&self, b: usize, n: usize, lo: usize) -> f64 {
        let s0 = b * BLOCK;
        let count = self.count(n, s0);
        let starts = [s0, s0 + n, s0 + 2 * n];
        let mut total = 0.0;
        let mut j = lo;
        while j < count {
            let end = starts
                .iter()
                .map(|&s| j + BLOCK - (s + j) % BLOCK)
                .fold(count, usize::min);
            let k = self.checkpoint_combination(starts.map(|s| (s + j) / BLOCK));
            let [w0, w1, w2] = starts.map(|s| &self.local[s + j..s + end]);
            total += sum_sq(w0, w1, w2, k);
            j = end;
        }
        total
    }
}

/// The first sample and the mean of the differences to it at every OFFSET_STRIDE-th sample: any
/// constant centres the record; this one keeps the local sums as small as the mean of all would (its
/// error is far below the spread of a block's samples) and reads an eighth of the record's cache
/// lines.
/// The samples are taken multiplied by `scale`.
fn centring<T: Sample>(rate: &[T], scale: f64) -> (f64, f64) {
    let first = rate[0].to_f64() * scale;
    let offset = super::compensated::sum(
        rate.iter()
            .step_by(OFFSET_STRIDE)
            .map(|v| v.to_f64() * scale - first),
    ) / rate.len().div_ceil(OFFSET_STRIDE) as f64;
    (first, offset)
}

/// An exclusive scan per block: slot b·BLOCK + j takes the sum of the block's centred samples before
/// j, where `sample(i, slot)` gives the centred sample i (from the slot's old value or elsewhere).
/// Each block's chain runs on over its last sample to the block total, returned per pair of blocks.
/// Two blocks per loop keep two dependency chains in flight.
fn scan(local: &mut [f64], sample: impl Fn(usize, f64) -> f64 + Sync) -> Vec<[f64; 2]> {
    local
        .par_chunks_mut(2 * BLOCK)
        .enumerate()
        .map(|(pair, chunk)| {
            let start = 2 * pair * BLOCK;
            let (x1, x2) = chunk.split_at_mut(BLOCK.min(chunk.len()));
            let common = x2.len();
            let (head, tail) = x1.split_at_mut(common);
            let (mut a, mut b) = (0.0, 0.0);
            for (j, (v1, v2)) in head.iter_mut().zip(x2.iter_mut()).enumerate() {
                let (y1, y2) = (sample(start + j, *v1), sample(start + BLOCK + j, *v2));
                *v1 = a;
                *v2 = b;
                a += y1;
                b += y2;
            }
            for (j, v) in tail.iter_mut().enumerate() {
                let y1 = sample(start + common + j, *v);
                *v = a;
                a += y1;
            }
            [a, b]
        })
        .collect()
}

/// The longest chain of cluster sizes one pass sums together.
const CHAIN: usize = 3;

/// Cluster sizes n, 2n, …, 2^(T−1)·n of one τ set whose terms one pass sums together: their points
/// lie at the windows 0, n, 2n, …, 2^T·n, so T terms take T + 2 loads instead of 3T. Either every
/// window lies in the block (`aligned` false: the pass stops where the last window leaves it, and
/// the checkpoints cancel) or n is a whole number of blocks (`aligned`: every window lies in one
/// block over the whole pass, so each term's checkpoint constant holds for all of it).
struct Chain {
    /// Indices into the τ set, in increasing n.
    members: Vec<usize>,
    aligned: bool,
}

/// The chains of `ns` (increasing, without repeats), longest first from the smallest n; a size in no
/// chain is summed alone. An unaligned chain is formed only where its last window leaves at least
/// half the block to the pass.
fn chains(ns: &[usize]) -> Vec<Chain> {
    let mut used = vec![false; ns.len()];
    let mut chains = Vec::new();
    for i in 0..ns.len() {
        if used[i] {
            continue;
        }
        let n = ns[i];
        let aligned = n.is_multiple_of(BLOCK);
        let mut members = vec![i];
        while members.len() < CHAIN {
            let next = n << members.len();
            if !aligned && 4 * next > BLOCK {
                break;
            }
            match ns[i + 1..].binary_search(&next) {
                Ok(j) if !used[i + 1 + j] => members.push(i + 1 + j),
                _ => break,
            }
        }
        if members.len() > 1 {
            for &m in &members {
                used[m] = true;
            }
            chains.push(Chain { members, aligned });
        }
    }
    chains
}

/// Σ_j ((k_hi + ((w2_j − w1_j) − (w1_j − w0_j))) + k_lo)², with element j added into accumulator
/// j mod 8 and the eight accumulators summed in order at the end (enough independent chains to hide
/// the add latency; deterministic). The checkpoint constant k is a double-double pair: k_hi and the
/// local second difference nearly cancel (their sum is then exact), and k_lo keeps the rounding of
/// k, which would otherwise be the same for every term of a block, out of the sum. A zero `k` is not
/// added (x + 0 = x but for the sign of zero, which the square drops). On x86-64 CPUs with AVX and FMA the
/// same operations run in the same order on four-wide registers; the square is accumulated by a
/// fused multiply-add on both (`f64::mul_add`, one rounding per term), so the result is
/// bit-identical on every CPU.
fn sum_sq(w0: &[f64], w1: &[f64], w2: &[f64], k: (f64, f64)) -> f64 {
    sum_sq_chain(w0, &[w1, w2], &[k], k.0 != 0.0)[0]
}

const LANES: usize = 8;

/// The second difference (w2 − w1) − (w1 − w0), plus the pair `k` when `ADD_K`: differences of
/// neighbouring local sums first, so that each rounding is relative to a window sum of n samples,
/// not to the local sums themselves.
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
        acc[0] = d.mul_add(d, acc[0]);
    }
    let mut total = CompensatedSum::default();
    for a in acc {
        total.add(a);
    }
    total.value()
}

/// The sums of [`sum_sq`] for the T = `k.len()` cluster sizes n·2^t of a [`Chain`], in the first T
/// slots, from the window `w0` at 0 and the windows `w` at n, 2n, …, 2^T·n: term t is
/// (w0, w[t], w[t + 1]) with constant k[t] (added when `add_k`), each term with its own eight
/// accumulators. AVX where the CPU has it, with the same bits.
fn sum_sq_chain(w0: &[f64], w: &[&[f64]], k: &[(f64, f64)], add_k: bool) -> [f64; CHAIN] {
    match (k.len(), add_k) {
        (1, false) => chain::<1, 2, false>(w0, w, k),
        (1, true) => chain::<1, 2, true>(w0, w, k),
        (2, false) => chain::<2, 3, false>(w0, w, k),
        (2, true) => chain::<2, 3, true>(w0, w, k),
        (3, false) => chain::<3, 4, false>(w0, w, k),
        (3, true) => chain::<3, 4, true>(w0, w, k),
        (t, _) => unreachable!("chains have at most {CHAIN} terms, not {t}"),
    }
}

/// [`sum_sq_chain`] for T terms over W = T + 1 windows, in the first T of [`CHAIN`] slots (no heap
/// allocation: this runs for every chain of every block).
fn chain<const T: usize, const W: usize, const ADD_K: bool>(
    w0: &[f64],
    w: &[&[f64]],
    k: &[(f64, f64)],
) -> [f64; CHAIN] {
    let w: [&[f64]; W] = std::array::from_fn(|i| &w[i][..w0.len()]);
    let k: [(f64, f64); T] = std::array::from_fn(|t| k[t]);
    let sums = {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx") && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: the CPU has AVX and FMA (checked just above), the requirements of `avx::chain`.
            unsafe { avx::chain::<T, W, ADD_K>(w0, w, k) }
        } else {
            chain_portable::<T, W, ADD_K>(w0, w, k)
        }
        #[cfg(not(target_arch = "x86_64"))]
        chain_portable::<T, W, ADD_K>(w0, w, k)
    };
    let mut out = [0.0; CHAIN];
    out[..T].copy_from_slice(&sums);
    out
}

/// The first `whole` values of `w` as chunks of eight.
fn lane_chunks(w: &[f64], whole: usize) -> &[[f64; LANES]] {
    w[..whole].as_chunks().0
}

/// Each term's accumulators finished with its windows' values from `whole` on.
fn finish_chain<const T: usize, const W: usize, const ADD_K: bool>(
    acc: [[f64; LANES]; T],
    w0: &[f64],
    w: [&[f64]; W],
    k: [(f64, f64); T],
    whole: usize,
) -> [f64; T] {
    std::array::from_fn(|t| {
        let rest = (&w0[whole..], &w[t][whole..], &w[t + 1][whole..]);
        finish::<ADD_K>(acc[t], rest, k[t])
    })
}

fn chain_portable<const T: usize, const W: usize, const ADD_K: bool>(
    w0: &[f64],
    w: [&[f64]; W],
    k: [(f64, f64); T],
) -> [f64; T] {
    let whole = w0.len() - w0.len() % LANES;
    let c0 = lane_chunks(w0, whole);
    let cw: [&[[f64; LANES]]; W] = w.map(|x| lane_chunks(x, whole));
    let mut acc = [[0.0f64; LANES]; T];
    for (q, a) in c0.iter().enumerate() {
        for t in 0..T {
            let (b, c) = (&cw[t][q], &cw[t + 1][q]);
            for l in 0..LANES {
                let d = second_difference::<ADD_K>(a[l], b[l], c[l], k[t]);
                acc[t][l] = d.mul_add(d, acc[t][l]);
            }
        }
    }
    finish_chain::<T, W, ADD_K>(acc, w0, w, k, whole)
}

/// [`chain_portable`] on AVX registers: each term's accumulators 0–3 in one register, 4–7 in
/// another.
#[cfg(target_arch = "x86_64")]
mod avx {
    use super::{LANES, finish_chain, lane_chunks};
    use std::arch::x86_64::{
        __m256d, _mm256_add_pd, _mm256_fmadd_pd, _mm256_loadu_pd, _mm256_set1_pd,
        _mm256_setzero_pd, _mm256_storeu_pd, _mm256_sub_pd,
    };

    #[target_feature(enable = "avx,fma")]
    pub(super) fn chain<const T: usize, const W: usize, const ADD_K: bool>(
        w0: &[f64],
        w: [&[f64]; W],
        k: [(f64, f64); T],
    ) -> [f64; T] {
        let whole = w0.len() - w0.len() % LANES;
        let c0 = lane_chunks(w0, whole);
        let cw: [&[[f64; LANES]]; W] = w.map(|x| lane_chunks(x, whole));
        let k_hi: [__m256d; T] = k.map(|k| _mm256_set1_pd(k.0));
        let k_lo: [__m256d; T] = k.map(|k| _mm256_set1_pd(k.1));
        // acc[h][t]: lanes 4·h to 4·h + 3 of term t
        let mut acc = [[_mm256_setzero_pd(); T]; 2];
        for (q, a) in c0.iter().enumerate() {
            for (h, acc) in acc.iter_mut().enumerate() {
                // SAFETY: each chunk holds eight f64, so the four at 4·h are in bounds; an
                // unaligned load has no other requirement.
                let a = unsafe { _mm256_loadu_pd(a.as_ptr().add(4 * h)) };
                let v: [__m256d; W] =
                    cw.map(|c| unsafe { _mm256_loadu_pd(c[q].as_ptr().add(4 * h)) });
                for t in 0..T {
                    let (b, c) = (v[t], v[t + 1]);
                    let d = _mm256_sub_pd(_mm256_sub_pd(c, b), _mm256_sub_pd(b, a));
                    let d = if ADD_K {
                        _mm256_add_pd(_mm256_add_pd(k_hi[t], d), k_lo[t])
                    } else {
                        d
                    };
                    acc[t] = _mm256_fmadd_pd(d, d, acc[t]);
                }
            }
        }
        let spilled: [[f64; LANES]; T] = std::array::from_fn(|t| spill(&[acc[0][t], acc[1][t]]));
        finish_chain::<T, W, ADD_K>(spilled, w0, w, k, whole)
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
}

/// A zeroed buffer of `len` f64 that the kernel may back with 2 MiB pages: a zeroed f64 vector comes
/// from a zeroed allocation, so no page is touched before the advice, and the first writes fault
/// once per 2 MiB instead of once per 4 KiB (for 10^7 samples, 40 faults instead of 20 000, which
/// cost more than a fifth of the run otherwise).
fn huge_page_buffer(len: usize) -> Vec<f64> {
    let buffer = vec![0.0; len];
    #[cfg(target_os = "linux")]
    {
        const PAGE: usize = 4096;
        let start = buffer.as_ptr() as usize;
        let end = start + len * std::mem::size_of::<f64>();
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

    /// The AVX loop performs the portable loop's operations in its order: equal bits for chains of
    /// one to three terms, on windows whose length is not a multiple of the eight lanes, with and
    /// without the constants; and a chain's sums are the sums of its terms taken one by one.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx_and_portable_chains_are_bit_identical() {
        if !(std::arch::is_x86_feature_detected!("avx")
            && std::arch::is_x86_feature_detected!("fma"))
        {
            return;
        }
        let mut x = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        const LEN: usize = 1003;
        let w: Vec<f64> = (0..5 * LEN).map(|_| 100.0 * next()).collect();
        let windows: Vec<&[f64]> = w.chunks(LEN).collect();
        let ks = [(3.25e-3, 1.5e-20), (-7.5e-1, 2.5e-18), (1.0e2, -3.0e-15)];
        fn both<const T: usize, const W: usize, const ADD_K: bool>(
            w0: &[f64],
            w: &[&[f64]],
            k: &[(f64, f64)],
        ) -> ([f64; T], [f64; T]) {
            let w: [&[f64]; W] = std::array::from_fn(|i| w[i]);
            let k: [(f64, f64); T] = std::array::from_fn(|t| k[t]);
            // SAFETY: AVX is present (checked by the caller).
            let fast = unsafe { avx::chain::<T, W, ADD_K>(w0, w, k) };
            (fast, chain_portable::<T, W, ADD_K>(w0, w, k))
        }
        for len in [0, 1, 7, 8, 9, LEN] {
            let cut: Vec<&[f64]> = windows.iter().map(|w| &w[..len]).collect();
            let (w0, rest) = (cut[0], &cut[1..]);
            let pairs = [
                both::<1, 2, false>(w0, rest, &ks).into_vec(),
                both::<1, 2, true>(w0, rest, &ks).into_vec(),
                both::<2, 3, false>(w0, rest, &ks).into_vec(),
                both::<2, 3, true>(w0, rest, &ks).into_vec(),
                both::<3, 4, false>(w0, rest, &ks).into_vec(),
                both::<3, 4, true>(w0, rest, &ks).into_vec(),
            ];
            for (case, (fast, portable)) in pairs.iter().enumerate() {
                let add_k = case % 2 == 1;
                for t in 0..fast.len() {
                    assert_eq!(
                        fast[t].to_bits(),
                        portable[t].to_bits(),
                        "len {len}, case {case}"
                    );
                    let k = if add_k { ks[t] } else { (0.0, 0.0) };
                    let alone = if add_k {
                        chain_portable::<1, 2, true>(w0, [rest[t], rest[t + 1]], [k])[0]
                    } else {
                        chain_portable::<1, 2, false>(w0, [rest[t], rest[t + 1]], [k])[0]
                    };
                    assert_eq!(
                        portable[t].to_bits(),
                        alone.to_bits(),
                        "len {len}, case {case}"
                    );
                }
            }
        }
    }

    /// A helper of the test above: both results as vectors.
    trait IntoVec {
        fn into_vec(self) -> (Vec<f64>, Vec<f64>);
    }

    impl<const T: usize> IntoVec for ([f64; T], [f64; T]) {
        fn into_vec(self) -> (Vec<f64>, Vec<f64>) {
            (self.0.to_vec(), self.1.to_vec())
        }
    }

    /// Octave sets chain in threes inside a block and in threes of whole blocks; sizes between
    /// stay alone.
    #[test]
    fn octave_sizes_chain_in_threes() {
        let ns = cluster_sizes(10_000_000, 1.0, &TauSet::Octave).unwrap();
        let groups: Vec<(Vec<usize>, bool)> = chains(&ns)
            .into_iter()
            .map(|c| (c.members.iter().map(|&i| ns[i]).collect(), c.aligned))
            .collect();
        let b = BLOCK;
        assert_eq!(
            groups,
            vec![
                (vec![1, 2, 4], false),
                (vec![8, 16, 32], false),
                (vec![64, 128, 256], false),
                (vec![512, 1024, 2048], false),
                (vec![b, 2 * b, 4 * b], true),
                (vec![8 * b, 16 * b, 32 * b], true),
                (vec![64 * b, 128 * b, 256 * b], true),
            ]
        );
    }

    /// The owned form gives the bits of the borrowing form, for a record that ends inside a block
    /// and one that ends on a block boundary.
    #[test]
    fn owned_and_borrowed_agree() {
        for m in [3 * BLOCK + 77, 4 * BLOCK] {
            let rate: Vec<f64> = (0..m)
                .map(|i| ((i * 7919) % 1013) as f64 * 1e-3 + 5.0)
                .collect();
            let ns = [
                1,
                2,
                4,
                7,
                100,
                4096,
                8192,
                BLOCK,
                BLOCK + 3,
                max_cluster_size(m),
            ];
            let taus = TauSet::Seconds(ns.iter().map(|&n| n as f64).collect());
            let a = overlapping_allan_variance(&rate, 1.0, &taus).unwrap();
            let b = overlapping_allan_variance_owned(rate, 1.0, &taus).unwrap();
            assert_eq!(a, b);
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
