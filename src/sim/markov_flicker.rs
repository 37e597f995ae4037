//! B, bias instability as a weighted sum of first-order Markov processes, updated multirate.
//!
//! Why: a flicker (1/f) rate PSD is a superposition of Lorentzians whose correlation times are
//! spread uniformly in log τ (A. van der Ziel, "On the noise spectra of semi-conductor noise and of
//! flicker effect", Physica 16, 1950); one Markov process per octave of correlation time, with
//! weights chosen so the sum's Allan deviation is 0.664·B over the τ range the record can analyse,
//! gives the plateau at a cost independent of the record length.
//!
//! Layout, in samples (the design is scale free: B only scales it):
//! - pole p is updated every `H(p) = 2^(p+1)` samples ([`FIRST_HOLD`] = 2) with the exact
//!   discretization over `H·Δt`: `x ← φ·x + σ·√(1 − φ²)·w`, `φ = e^(−H/Tc)`, and held in between;
//!   its correlation time is `Tc(p) = HOLD_RATIO·H(p)` = 2·H(p), one pole per octave from Tc = 4
//!   samples. The whole sum costs Σ 1/H(p) < 1 normal deviate per sample plus one add, for any
//!   record length. (Holding longer relative to Tc, or starting at H = 4, leaves 1–7 % ripple at
//!   m = 16; updating the fastest pole every sample halves the plateau start to m = 8 for twice the
//!   deviates.)
//! - poles run from p = 0 until `Tc` passes `TOP_RATIO` times the largest cluster size
//!   m_hi = ⌊(M − 2)/2⌋ of the record (12.11.4.1.2 b) n < (M − 1)/2).
//! - the variances σ²(p) (per B²) are the least-squares solution that puts the exact Allan variance
//!   of the sum on `(2 ln 2/π)·B²` at four cluster sizes per octave from [`PLATEAU_START`] to m_hi.
//!
//! Exact Allan variance. Holding makes each pole cyclostationary; the overlapping estimator averages
//! over every start position, so what it estimates is the variance of the process with a uniformly
//! random hold phase, which is stationary with the covariance (per unit variance)
//! `R(qH + r) = (1 − r/H)·φ^q + (r/H)·φ^(q+1)` (0 ≤ r < H): two samples k apart are q or q + 1
//! updates apart with probabilities (H − r)/H and r/H. With `V(m)` the variance of an m-sample sum,
//! the Allan variance at m is `(4·V(m) − V(2m))/(2m²)` (adjacent sums A, B: Var(B − A) =
//! 2V(m) − 2Cov(A, B) and 2Cov(A, B) = V(2m) − 2V(m)). V is summed in closed form over each hold
//! segment of R (linear in r), with R − 1 written through `expm1` so that slow poles (H/Tc ≪ 1) lose
//! no digits ([`pole_allan_variance`]). With H = 1 this is the ordinary Markov process.
//!
//! Errors (the documented departures, checked in `tests/integration/sim_markov_flicker.rs`):
//! - plateau ripple: the exact Allan deviation of the sum is within [`PLATEAU_TOLERANCE`] of
//!   0.664·B for [`PLATEAU_START`] ≤ m ≤ m_hi (the largest departure of a design is
//!   [`MarkovFlicker::ripple`]);
//! - short τ: below m = 16 the fastest poles are missing and their holds show: the exact Allan
//!   deviation is 0.967, 0.866, 0.737, 0.619 × 0.664·B at m = 8, 4, 2, 1 (the exact curve is
//!   [`MarkovFlicker::allan_variance`]); Kasdin's generator is the one to use below m = 16;
//! - the estimator's average over start positions equals the random-phase value exactly when the
//!   number of terms M + 1 − 2m is a multiple of every hold reached; otherwise it differs by a
//!   fraction ≤ H/(M + 1 − 2m) of that pole's share;
//! - the PSD is 1/f only between 1/(2π·Tc_max) and ~1/(2π·Δt), with the same small ripple; a test
//!   that needs the flicker spectrum itself should use Kasdin's generator ([`super::flicker`]).

use nalgebra::{DMatrix, DVector};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

use super::SimError;

/// The smallest cluster size of the designed plateau.
pub const PLATEAU_START: usize = 16;
/// Correlation time of each pole in units of its hold: the hold of a pole is half its Tc.
pub const HOLD_RATIO: f64 = 2.0;
/// The hold of the fastest pole.
pub const FIRST_HOLD: u64 = 2;
/// The slowest pole's correlation time is at least this many times the largest cluster size.
pub const TOP_RATIO: f64 = 4.0;
/// Bound on the relative departure of the Allan deviation from 0.664·B over the plateau range.
pub const PLATEAU_TOLERANCE: f64 = 1e-3;
/// Grid points per octave of m at which the weights are fitted.
const GRID_PER_OCTAVE: f64 = 4.0;
/// Above this many hold segments, φ^q has fallen below 1e-18 for every pole (q·H/Tc > 41.5).
const NEGLIGIBLE_EXPONENT: f64 = 41.5;

/// The flicker plateau factor 2 ln 2 / π (σ² = factor·B²).
const PLATEAU: f64 = 2.0 * std::f64::consts::LN_2 / std::f64::consts::PI;

/// One Markov process of the sum, in sample units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pole {
    /// Correlation time in samples.
    pub tc: f64,
    /// Samples between updates (a power of two).
    pub hold: u64,
    /// Stationary variance per B².
    pub variance: f64,
}

/// A designed Markov-sum flicker: the poles and the τ range (in samples) of its plateau.
#[derive(Clone, Debug, PartialEq)]
pub struct MarkovFlicker {
    poles: Vec<Pole>,
    range: (usize, usize),
}

/// The variance of the sum of `m` consecutive samples of a held Markov process of unit variance,
/// minus m² (that is, Σ_{|k|<m} (m − |k|)·(R(k) − 1)): the form with no cancellation for slow poles.
fn centred_sum_variance(tc: f64, hold: u64, m: usize) -> f64 {
    let h = hold as f64;
    let mut total = 0.0;
    let mut q = 0usize;
    loop {
        let start = q as f64 * h;
        let c = m as f64 - start;
        if c <= 0.0 {
            break;
        }
        let x = start / tc;
        if x > NEGLIGIBLE_EXPONENT {
            // R − 1 = −1 to below 1e-18 from here on: Σ_{j=1}^{c} j·(−1), each side
            total -= c * (c + 1.0) / 2.0;
            break;
        }
        let len = h.min(c);
        let s1 = len * (len - 1.0) / 2.0;
        let s2 = (len - 1.0) * len * (2.0 * len - 1.0) / 6.0;
        // R(qH + r) − 1 = α + β·r
        let alpha = (-x).exp_m1();
        let beta = (-x).exp() * (-h / tc).exp_m1() / h;
        total += alpha * (c * len - s1) + beta * (c * s1 - s2);
        q += 1;
    }
    // the k = 0 term is zero; the sum over k < 0 mirrors k > 0
    2.0 * total
}

/// The Allan variance at cluster size `m` of one held Markov process of unit variance with
/// correlation time `tc` samples and hold `hold` samples, for a uniformly random hold phase:
/// (4·V(m) − V(2m))/(2m²) (the m² parts cancel exactly and are left out).
pub fn pole_allan_variance(tc: f64, hold: u64, m: usize) -> f64 {
    let v1 = centred_sum_variance(tc, hold, m);
    let v2 = centred_sum_variance(tc, hold, 2 * m);
    ((4.0 * v1 - v2) / (2.0 * (m as f64) * (m as f64))).max(0.0)
}

/// The cluster sizes at which the weights are fitted: four per octave from `lo` to `hi`, and `hi`.
fn grid(lo: usize, hi: usize) -> Vec<usize> {
    let mut ms = Vec::new();
    let mut j = 0.0;
    loop {
        let m = (lo as f64 * 2f64.powf(j / GRID_PER_OCTAVE)).round() as usize;
        if m >= hi {
            break;
        }
        if ms.last() != Some(&m) {
            ms.push(m);
        }
        j += 1.0;
    }
    ms.push(hi);
    ms
}

impl MarkovFlicker {
    /// The design whose plateau reaches the largest cluster size of a record of `samples`.
    pub fn for_record(samples: usize) -> Result<MarkovFlicker, SimError> {
        let hi = (samples.saturating_sub(2) / 2).max(PLATEAU_START);
        MarkovFlicker::new(PLATEAU_START, hi)
    }

    /// The design with a plateau over cluster sizes `lo ..= hi` (samples).
    pub fn new(lo: usize, hi: usize) -> Result<MarkovFlicker, SimError> {
        MarkovFlicker::with_layout(lo, hi, FIRST_HOLD, HOLD_RATIO)
    }

    /// The design with poles of holds `first_hold·2^p` (a power of two) and correlation times
    /// `ratio` times the hold (the layout trade-off of the module documentation).
    pub fn with_layout(
        lo: usize,
        hi: usize,
        first_hold: u64,
        ratio: f64,
    ) -> Result<MarkovFlicker, SimError> {
        if lo < 1
            || hi < lo
            || hi > 1 << 40
            || !first_hold.is_power_of_two()
            || ratio.is_nan()
            || ratio <= 0.0
        {
            return Err(SimError::Invalid {
                what: "the Markov flicker design needs 1 <= lo <= hi <= 2^40 samples, a power-of-two hold and a positive ratio",
            });
        }
        let mut poles = Vec::new();
        let mut hold = first_hold;
        loop {
            let tc = ratio * hold as f64;
            poles.push(Pole {
                tc,
                hold,
                variance: 0.0,
            });
            if tc >= TOP_RATIO * hi as f64 {
                break;
            }
            hold *= 2;
        }
        let ms = grid(lo, hi);
        let mut a = DMatrix::<f64>::zeros(ms.len(), poles.len());
        for (i, &m) in ms.iter().enumerate() {
            for (j, p) in poles.iter().enumerate() {
                a[(i, j)] = pole_allan_variance(p.tc, p.hold, m) / PLATEAU;
            }
        }
        let ones = DVector::<f64>::from_element(ms.len(), 1.0);
        let w = solve_least_squares(&a, &ones).ok_or(SimError::Invalid {
            what: "the Markov flicker weights have no non-negative least-squares solution",
        })?;
        for (p, v) in poles.iter_mut().zip(w.iter()) {
            p.variance = *v;
        }
        Ok(MarkovFlicker {
            poles,
            range: (lo, hi),
        })
    }

    /// The poles, fastest first.
    pub fn poles(&self) -> &[Pole] {
        &self.poles
    }

    /// The cluster sizes (samples) over which the plateau is designed.
    pub fn range(&self) -> (usize, usize) {
        self.range
    }

    /// The exact Allan variance (per B²) of the generated process at cluster size `m`.
    pub fn allan_variance(&self, m: usize) -> f64 {
        self.poles
            .iter()
            .map(|p| p.variance * pole_allan_variance(p.tc, p.hold, m))
            .sum()
    }

    /// The largest relative departure of the exact Allan deviation from 0.664·B at every cluster
    /// size of the fit grid (four per octave over the range).
    pub fn ripple(&self) -> f64 {
        grid(self.range.0, self.range.1)
            .into_iter()
            .map(|m| ((self.allan_variance(m) / PLATEAU).sqrt() - 1.0).abs())
            .fold(0.0, f64::max)
    }

    /// Normal deviates drawn per sample on average (Σ 1/H over the poles).
    pub fn deviates_per_sample(&self) -> f64 {
        self.poles.iter().map(|p| 1.0 / p.hold as f64).sum()
    }
}

/// Least squares with non-negative solution, by Householder QR on columns scaled to unit norm;
/// columns whose coefficient comes out negative are dropped and the rest refitted (an active-set
/// step, repeated until the solution is non-negative).
fn solve_least_squares(a: &DMatrix<f64>, y: &DVector<f64>) -> Option<Vec<f64>> {
    let mut active: Vec<usize> = (0..a.ncols()).collect();
    loop {
        if active.is_empty() {
            return None;
        }
        let mut sub = a.select_columns(&active);
        let scale: Vec<f64> = (0..sub.ncols()).map(|j| sub.column(j).norm()).collect();
        for (j, s) in scale.iter().enumerate() {
            if *s > 0.0 {
                sub.column_mut(j).unscale_mut(*s);
            }
        }
        let qr = sub.qr();
        let x = qr.r().solve_upper_triangular(&(qr.q().transpose() * y))?;
        let worst = x
            .iter()
            .zip(&scale)
            .enumerate()
            .filter(|(_, (v, s))| !(v.is_finite() && **v >= 0.0 && **s > 0.0))
            .min_by(|a, b| a.1.0.total_cmp(b.1.0))
            .map(|(i, _)| i);
        match worst {
            Some(i) => {
                active.remove(i);
            }
            None => {
                let mut w = vec![0.0; a.ncols()];
                for ((&j, v), s) in active.iter().zip(x.iter()).zip(&scale) {
                    w[j] = v / s;
                }
                return Some(w);
            }
        }
    }
}

/// One running pole of a trial.
struct Running {
    /// hold − 1 (holds are powers of two).
    mask: u64,
    phi: f64,
    drive: f64,
    value: f64,
}

/// The Markov-sum flicker generator of one trial.
pub struct MarkovFlickerGenerator {
    poles: Vec<Running>,
    total: f64,
    index: u64,
    rng: ChaCha8Rng,
}

fn normal(rng: &mut ChaCha8Rng) -> f64 {
    StandardNormal.sample(rng)
}

impl MarkovFlickerGenerator {
    /// The generator of flicker with coefficient `b` (rad/s) by `design`; every pole starts from
    /// its stationary distribution and all deviates come from `rng`, in sample order.
    pub fn new(b: f64, design: &MarkovFlicker, mut rng: ChaCha8Rng) -> MarkovFlickerGenerator {
        let poles: Vec<Running> = design
            .poles
            .iter()
            .filter(|p| p.variance > 0.0)
            .map(|p| {
                let sigma = b * p.variance.sqrt();
                let x = p.hold as f64 / p.tc;
                Running {
                    mask: p.hold - 1,
                    phi: (-x).exp(),
                    drive: sigma * (-(-2.0 * x).exp_m1()).sqrt(),
                    value: sigma * normal(&mut rng),
                }
            })
            .collect();
        let total = poles.iter().map(|p| p.value).sum();
        MarkovFlickerGenerator {
            poles,
            total,
            index: 0,
            rng,
        }
    }

    /// Updates the poles due at the current sample (index a multiple of their hold).
    fn update(&mut self) {
        let n = self.index;
        let mut every = true;
        for p in &mut self.poles {
            if n & p.mask != 0 {
                every = false;
                break;
            }
            let next = p.phi * p.value + p.drive * normal(&mut self.rng);
            self.total += next - p.value;
            p.value = next;
        }
        if every {
            // re-add from scratch whenever every pole moved, so rounding of the running total
            // cannot build up over a long record
            self.total = self.poles.iter().map(|p| p.value).sum();
        }
    }

    /// Adds the next `out.len()` flicker samples (rad/s) to `out`.
    pub fn add_to(&mut self, out: &mut [f64]) {
        let Some(first) = self.poles.first() else {
            return;
        };
        let mask = first.mask;
        let mut done = 0;
        while done < out.len() {
            if self.index != 0 && self.index & mask == 0 {
                self.update();
            }
            let boundary = (self.index | mask) + 1;
            let take = ((boundary - self.index) as usize).min(out.len() - done);
            let total = self.total;
            out[done..done + take].iter_mut().for_each(|o| *o += total);
            done += take;
            self.index += take as u64;
        }
    }
}
