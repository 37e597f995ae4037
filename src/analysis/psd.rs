//! 12.11.4.1.2 a) The power spectral density of the rate record by Welch's method (Welch, IEEE Trans.
//! Audio Electroacoust. AU-15, 1967): segments of L samples with 50 % overlap, each with its mean
//! removed and a periodic Hann window w, |DFT|² averaged over segments and scaled by 1/(f_s Σw²).
//!
//! Convention: `Sided::Two` is the two-sided density S(f) on f ∈ [0, f_s/2] (its mirror at negative
//! frequencies is implied); `Sided::One` is G(f) = 2 S(f) except at 0 and f_s/2, so that ∫₀^{f_s/2} G = the
//! variance. White rate noise with Allan variance N²/τ has S = N²: N[°/√h] = √S[(°/h)²/Hz] / 60.

use std::fmt;

use realfft::RealFftPlanner;

use super::Sample;

/// One- or two-sided density.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sided {
    One,
    Two,
}

impl Sided {
    /// "one" or "two".
    pub fn name(&self) -> &'static str {
        match self {
            Sided::One => "one",
            Sided::Two => "two",
        }
    }
}

/// A PSD estimate: `psd[i]` in (rad/s)²/Hz at `freq_hz[i]` for samples in rad/s.
#[derive(Clone, Debug, PartialEq)]
pub struct Psd {
    pub freq_hz: Vec<f64>,
    pub psd: Vec<f64>,
    pub sided: Sided,
    /// Samples per segment L.
    pub segment_len: usize,
    /// Number of averaged segments.
    pub segments: usize,
}

/// Why a PSD could not be formed.
#[derive(Clone, Debug, PartialEq)]
pub enum PsdError {
    Empty,
    TooFewSamples { found: usize, minimum: usize },
    NonFinite { index: usize },
    BadSampleRate { hz: f64 },
    BadSegment { segment_len: usize, samples: usize },
}

impl fmt::Display for PsdError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PsdError::Empty => write!(f, "the record is empty: a PSD needs samples"),
            PsdError::TooFewSamples { found, minimum } => write!(
                f,
                "the record has {found} sample(s); a PSD needs at least {minimum}"
            ),
            PsdError::NonFinite { index } => write!(f, "sample {index} is not a finite number"),
            PsdError::BadSampleRate { hz } => {
                write!(f, "the sample rate {hz} Hz is not a positive finite number")
            }
            PsdError::BadSegment {
                segment_len,
                samples,
            } => write!(
                f,
                "a segment of {segment_len} samples does not fit a record of {samples} (it needs 2 .. {samples})"
            ),
        }
    }
}

impl std::error::Error for PsdError {}

/// The default segment length: the largest power of two not above M/4 (seven half-overlapping segments
/// or more), and at least 2.
pub fn default_segment_len(samples: usize) -> usize {
    let target = (samples / 4).max(2);
    1usize << (usize::BITS - 1 - target.leading_zeros())
}

/// Welch PSD of `rate` sampled at `sample_rate_hz`, with segments of `segment_len` samples (default
/// [`default_segment_len`]).
pub fn welch_psd<T: Sample>(
    rate: &[T],
    sample_rate_hz: f64,
    segment_len: Option<usize>,
    sided: Sided,
) -> Result<Psd, PsdError> {
    if rate.is_empty() {
        return Err(PsdError::Empty);
    }
    if let Some(index) = rate.iter().position(|v| !v.to_f64().is_finite()) {
        return Err(PsdError::NonFinite { index });
    }
    if rate.len() < 2 {
        return Err(PsdError::TooFewSamples {
            found: rate.len(),
            minimum: 2,
        });
    }
    if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
        return Err(PsdError::BadSampleRate { hz: sample_rate_hz });
    }
    let len = segment_len.unwrap_or_else(|| default_segment_len(rate.len()));
    if len < 2 || len > rate.len() {
        return Err(PsdError::BadSegment {
            segment_len: len,
            samples: rate.len(),
        });
    }
    let step = (len / 2).max(1);
    let segments = (rate.len() - len) / step + 1;
    let window: Vec<f64> = (0..len)
        .map(|i| {
            let s = (std::f64::consts::PI * i as f64 / len as f64).sin();
            s * s
        })
        .collect();
    let window_power: f64 = window.iter().map(|w| w * w).sum();
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(len);
    let mut input = fft.make_input_vec();
    let mut spectrum = fft.make_output_vec();
    let mut acc = vec![0.0f64; len / 2 + 1];
    for s in 0..segments {
        let seg = &rate[s * step..s * step + len];
        let mean = super::compensated::sum(seg.iter().map(|v| v.to_f64())) / len as f64;
        for ((x, v), w) in input.iter_mut().zip(seg).zip(&window) {
            *x = (v.to_f64() - mean) * w;
        }
        // lengths come from the plan itself, so the transform cannot fail
        if fft.process(&mut input, &mut spectrum).is_err() {
            unreachable!("realfft buffers are made by the plan");
        }
        for (a, c) in acc.iter_mut().zip(&spectrum) {
            *a += c.norm_sqr();
        }
    }
    let scale = 1.0 / (sample_rate_hz * window_power * segments as f64);
    let nyquist = if len.is_multiple_of(2) {
        Some(len / 2)
    } else {
        None
    };
    let psd = acc
        .iter()
        .enumerate()
        .map(|(k, a)| {
            let two = a * scale;
            match sided {
                Sided::Two => two,
                Sided::One if k == 0 || Some(k) == nyquist => two,
                Sided::One => 2.0 * two,
            }
        })
        .collect();
    let freq_hz = (0..acc.len())
        .map(|k| k as f64 * sample_rate_hz / len as f64)
        .collect();
    Ok(Psd {
        freq_hz,
        psd,
        sided,
        segment_len: len,
        segments,
    })
}
