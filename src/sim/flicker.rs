//! B, bias instability: flicker rate noise by Kasdin's fractional differencing.
//!
//! Choice and why: N. J. Kasdin, "Discrete simulation of colored noise and stochastic processes and
//! 1/f^α power law noise generation", Proc. IEEE 83(5), 1995, eq. (116): white noise w of variance
//! B² filtered by `(1 − z⁻¹)^(−α/2)` with α = 1, whose impulse response is `h0 = 1`,
//! `hk = h(k−1)·(k − 1/2)/k`. Its two-sided PSD is `B²·Δt/|2·sin(πfΔt)|`, which tends to
//! `B²/(2πf)` — the bias instability PSD of IEEE Std 952 Annex C — at low frequency, with one
//! deviate per sample. It is the generator to use where the 1/f spectrum itself matters (PSD work)
//! or below m = 16; the simulator's default is the cheaper multirate Markov sum of
//! [`super::markov_flicker`], whose plateau is flatter over the analysable τ but whose spectrum is
//! a sum of Lorentzians.
//!
//! The filter is truncated to `L` taps and run as a stationary FIR filter (its first output already
//! has `L − 1` past inputs, drawn before the record starts), by overlap-save FFT convolution in
//! blocks of `L`: cost O(log L) per sample, memory O(L). Because the generated process is exactly
//! this FIR process, its overlapping Allan variance is known exactly ([`Flicker::allan_variance`]),
//! and its departure from the plateau `(2·ln 2/π)·B²` is the documented error:
//! at m = 1 the discrete process sits 44 % above the plateau in variance (aliasing of 1/f), the
//! excess falls as ~ln(m)/m², and the truncation adds a rise as m approaches L (in deviation, for
//! L = 2^16: +0.8 % at m = 8, +0.2 % at L/64, +1.6 % at L/8, +3.5 % at L/4, +8.8 % at L/2). The
//! default L is the record length rounded up to a power of two, so m ≤ (M − 1)/2 < L/2 always.
//! `tests/integration/sim_noise.rs` checks that the Allan deviation is
//! within 1 % of 0.664·B for 8 ≤ m ≤ L/64 (0.8 % at m = 8, ≤ 0.3 % from m = 16 to L/64) (see [`plateau_range`]).

use std::sync::Arc;

use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use realfft::num_complex::Complex;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};

use super::SimError;

/// Most taps of the flicker filter (2^20): it bounds the memory and sets the upper end of the plateau.
pub const MAX_FILTER_LENGTH: usize = 1 << 20;
/// Fewest taps of the flicker filter.
pub const MIN_FILTER_LENGTH: usize = 256;

/// The filter length used for a record of `samples`: the next power of two at or above the record
/// length, clamped to [`MIN_FILTER_LENGTH`]..=[`MAX_FILTER_LENGTH`].
pub fn filter_length(samples: usize) -> usize {
    samples
        .max(1)
        .next_power_of_two()
        .clamp(MIN_FILTER_LENGTH, MAX_FILTER_LENGTH)
}

/// The averaging factors m (τ = m·Δt) over which the Allan deviation of the generated flicker
/// is within 1 % of 0.664·B for a filter of `length` taps: `8 ..= length/64`.
pub fn plateau_range(length: usize) -> (usize, usize) {
    (8, length / 64)
}

/// Kasdin's coefficients for α = 1.
fn coefficients(length: usize) -> Vec<f64> {
    let mut h = Vec::with_capacity(length);
    let mut hk = 1.0;
    for k in 0..length {
        if k > 0 {
            hk *= (k as f64 - 0.5) / k as f64;
        }
        h.push(hk);
    }
    h
}

fn normal(rng: &mut ChaCha8Rng) -> f64 {
    StandardNormal.sample(rng)
}

/// The filter of the flicker generator, planned once and shared by every trial of a simulation:
/// the FFT plans and the spectrum of the taps.
#[derive(Clone)]
pub struct FlickerFilter {
    length: usize,
    spectrum: Arc<Vec<Complex<f64>>>,
    forward: Arc<dyn RealToComplex<f64>>,
    inverse: Arc<dyn ComplexToReal<f64>>,
}

impl FlickerFilter {
    /// The filter of `length` taps (a power of two of at least 2).
    pub fn new(length: usize) -> Result<FlickerFilter, SimError> {
        if !length.is_power_of_two() || length < 2 {
            return Err(SimError::Invalid {
                what: "the flicker filter length must be a power of two of at least 2",
            });
        }
        let size = 2 * length;
        let mut planner = RealFftPlanner::<f64>::new();
        let forward = planner.plan_fft_forward(size);
        let inverse = planner.plan_fft_inverse(size);
        let mut taps = coefficients(length);
        // Fold the inverse FFT's 1/size into the filter spectrum.
        let scale = 1.0 / size as f64;
        taps.iter_mut().for_each(|t| *t *= scale);
        taps.resize(size, 0.0);
        let mut spectrum = forward.make_output_vec();
        forward
            .process(&mut taps, &mut spectrum)
            .map_err(|_| SimError::Fft)?;
        Ok(FlickerFilter {
            length,
            spectrum: Arc::new(spectrum),
            forward,
            inverse,
        })
    }

    /// The number of taps.
    pub fn length(&self) -> usize {
        self.length
    }
}

/// The flicker generator of one trial.
pub struct Flicker {
    b: f64,
    length: usize,
    spectrum: Arc<Vec<Complex<f64>>>,
    forward: Arc<dyn RealToComplex<f64>>,
    inverse: Arc<dyn ComplexToReal<f64>>,
    /// The last `length − 1` inputs.
    history: Vec<f64>,
    block_in: Vec<f64>,
    block_freq: Vec<Complex<f64>>,
    block_out: Vec<f64>,
    /// Outputs of the current block not yet handed out: `block_out[next..]` of the valid part.
    next: usize,
    rng: ChaCha8Rng,
}

impl Flicker {
    /// A generator of flicker with coefficient `b` (rad/s) through `filter`.
    pub fn new(b: f64, filter: &FlickerFilter, mut rng: ChaCha8Rng) -> Flicker {
        let length = filter.length;
        let history = (0..length - 1).map(|_| b * normal(&mut rng)).collect();
        Flicker {
            b,
            length,
            block_in: filter.forward.make_input_vec(),
            block_freq: filter.forward.make_output_vec(),
            block_out: filter.inverse.make_output_vec(),
            spectrum: Arc::clone(&filter.spectrum),
            forward: Arc::clone(&filter.forward),
            inverse: Arc::clone(&filter.inverse),
            history,
            next: length,
            rng,
        }
    }

    /// The number of filter taps.
    pub fn length(&self) -> usize {
        self.length
    }

    /// Computes the next block of `length` outputs.
    fn refill(&mut self) -> Result<(), SimError> {
        let l = self.length;
        self.block_in[..l - 1].copy_from_slice(&self.history);
        for v in &mut self.block_in[l - 1..2 * l - 1] {
            *v = self.b * normal(&mut self.rng);
        }
        self.block_in[2 * l - 1] = 0.0;
        self.history.copy_from_slice(&self.block_in[l..2 * l - 1]);
        self.forward
            .process(&mut self.block_in, &mut self.block_freq)
            .map_err(|_| SimError::Fft)?;
        for (x, h) in self.block_freq.iter_mut().zip(self.spectrum.iter()) {
            *x *= h;
        }
        self.inverse
            .process(&mut self.block_freq, &mut self.block_out)
            .map_err(|_| SimError::Fft)?;
        self.next = 0;
        Ok(())
    }

    /// Adds the next `out.len()` flicker samples (rad/s) to `out`.
    pub fn add_to(&mut self, out: &mut [f64]) -> Result<(), SimError> {
        let l = self.length;
        let mut done = 0;
        while done < out.len() {
            if self.next == l {
                self.refill()?;
            }
            let take = (l - self.next).min(out.len() - done);
            let valid = &self.block_out[l - 1 + self.next..l - 1 + self.next + take];
            for (o, v) in out[done..done + take].iter_mut().zip(valid) {
                *o += v;
            }
            self.next += take;
            done += take;
        }
        Ok(())
    }

    /// The exact overlapping Allan variance ((rad/s)²) of the generated process at averaging factor
    /// `m`: `½·B²·Σj cj²` with `cj = (P(j) − 2·P(j−m) + P(j−2m))/m` and P the running sum of the taps
    /// (the difference of two adjacent m-sample means, written in the white inputs).
    pub fn allan_variance(b: f64, length: usize, m: usize) -> f64 {
        let h = coefficients(length);
        let mut prefix = Vec::with_capacity(length);
        let mut acc = 0.0;
        for v in &h {
            acc += v;
            prefix.push(acc);
        }
        let p = |i: isize| -> f64 {
            if i < 0 {
                0.0
            } else {
                prefix[(i as usize).min(length - 1)]
            }
        };
        let m_i = m as isize;
        let mut sum = 0.0;
        let mut compensation = 0.0;
        for j in 0..(length as isize + 2 * m_i) {
            let c = (p(j) - 2.0 * p(j - m_i) + p(j - 2 * m_i)) / m as f64;
            // Kahan summation: the terms span many orders of magnitude.
            let y = c * c - compensation;
            let t = sum + y;
            compensation = (t - sum) - y;
            sum = t;
        }
        0.5 * b * b * sum
    }
}
