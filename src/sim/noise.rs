//! DR, the random drift of 8.3: DRN + DRB + DRK + DRR + DRM + DRQ, generated sample by sample in SI.
//!
//! Each sample is the rate at one sample instant `t = n·Δt` (point samples), with the variances of
//! IEEE Std 952 Annex C (referred to by 12.11.4.1.2):
//! - N, angle random walk: white rate noise of variance `N²/Δt` (σ²(τ) = N²/τ);
//! - B, bias instability: flicker rate noise, by a multirate sum of Markov processes (the default,
//!   see [`super::markov_flicker`]) or by Kasdin's fractional differencing ([`super::flicker`]);
//! - K, rate random walk: `r(n) = r(n−1) + K·√Δt·w(n)`; for point samples the overlapping Allan
//!   variance is exactly `K²τ/3·(1 + 1/(2m²))` (the small-m correction, derived in
//!   `tests/integration/sim_noise.rs`);
//! - R, rate ramp: `R·t` (σ²(τ) = R²τ²/2);
//! - Q, quantization as white angle noise: an angle error e(n) of variance Q², entering the rate as
//!   `(e(n) − e(n−1))/Δt` (σ²(τ) = 3Q²/τ²); generated together with N as one moving average
//!   (one deviate per sample for both, the same Gaussian process; see `WhiteRateAndAngle`). This is the standard's statistical model of
//!   quantization; rounding an actual output word is [`super::Quantization::OutputWord`], which is
//!   the same only for an angle (pulse or whole-angle) output with the residue carried, where the
//!   rounding error of the accumulated angle is near-uniform with `Q = LSB/√12`;
//! - Markov (qc, Tc): `x(n) = φ·x(n−1) + σ·√(1 − φ²)·w(n)`, φ = e^(−Δt/Tc), σ² = qc²·Tc/2,
//!   started from the stationary distribution: the exact discretization for any Δt/Tc, so Tc ≪ Δt
//!   gives white samples of variance σ² and Tc ≫ the record a nearly constant offset (1 − φ² is
//!   computed as −expm1(−2Δt/Tc), exact to rounding even when Δt/Tc is 1e-12).

use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

use super::SimError;
use super::flicker::{Flicker, FlickerFilter};
use super::markov_flicker::{MarkovFlicker, MarkovFlickerGenerator};
use super::rng::{MAX_MARKOV_TERMS, Stream, generator};
use crate::model::NoiseCoefficients;

fn normal(rng: &mut ChaCha8Rng) -> f64 {
    StandardNormal.sample(rng)
}

struct RandomWalk {
    step: f64,
    value: f64,
    rng: ChaCha8Rng,
}

/// N and Q together: white rate noise of variance σ² = N²/Δt plus the difference of white angle
/// noise of variance Q², `(e(n) − e(n−1))/Δt`. Their sum is the moving average
/// `x(n) = a·u(n) + b·u(n−1)` of one white unit sequence u, with `a + b = σ` and
/// `a − b = √(σ² + 4Q²/Δt²)`: the same autocovariance (γ0 = σ² + 2Q²/Δt², γ1 = −Q²/Δt², zero
/// beyond) and both Gaussian, so the same process, at one deviate per sample instead of two. With
/// Q = 0 it is the white noise N alone (a = σ, b = 0); with N = 0 it is Q's angle difference
/// (a = −b = Q/Δt), each from its own stream, so those records are those of the separate terms.
struct WhiteRateAndAngle {
    a: f64,
    b: f64,
    previous: f64,
    rng: ChaCha8Rng,
}

struct Markov {
    phi: f64,
    drive: f64,
    value: f64,
    rng: ChaCha8Rng,
}

/// The planned flicker generator of a simulation, shared by its trials.
#[derive(Clone)]
pub enum FlickerDesign {
    /// Kasdin's fractional differencing through an FFT-convolved filter.
    Kasdin(FlickerFilter),
    /// A multirate sum of Markov processes.
    MarkovSum(MarkovFlicker),
}

enum FlickerState {
    Kasdin(Flicker),
    MarkovSum(MarkovFlickerGenerator),
}

/// The random drift generator of one trial.
pub struct RandomDrift {
    white: Option<WhiteRateAndAngle>,
    flicker: Option<FlickerState>,
    walk: Option<RandomWalk>,
    ramp: f64,
    markov: Vec<Markov>,
    dt: f64,
    /// Index of the next sample (for the ramp's time).
    index: u64,
}

impl RandomDrift {
    /// The generator for `noise` at sample interval `dt` (s), trial `trial` of seed `seed`; the
    /// flicker term (if B is given) runs through `flicker`, which must then be given.
    pub fn new(
        noise: &NoiseCoefficients,
        dt: f64,
        flicker: Option<&FlickerDesign>,
        seed: u64,
        trial: u64,
    ) -> Result<RandomDrift, SimError> {
        if noise.markov.len() > MAX_MARKOV_TERMS {
            return Err(SimError::Invalid {
                what: "at most 58 Markov noise terms are supported",
            });
        }
        let white = (noise.n > 0.0 || noise.q > 0.0).then(|| {
            let sigma = noise.n / dt.sqrt();
            let spread = sigma.hypot(2.0 * noise.q / dt);
            let stream = if noise.n > 0.0 {
                Stream::AngleRandomWalk
            } else {
                Stream::Quantization
            };
            let mut rng = generator(seed, trial, stream);
            // u(−1), drawn only when it enters (Q given), as the separate Q term drew e(−1)
            let previous = if noise.q > 0.0 { normal(&mut rng) } else { 0.0 };
            WhiteRateAndAngle {
                a: 0.5 * (sigma + spread),
                b: 0.5 * (sigma - spread),
                previous,
                rng,
            }
        });
        let flicker = match (noise.b > 0.0, flicker) {
            (false, _) => None,
            (true, Some(design)) => {
                let rng = generator(seed, trial, Stream::BiasInstability);
                Some(match design {
                    FlickerDesign::Kasdin(filter) => {
                        FlickerState::Kasdin(Flicker::new(noise.b, filter, rng))
                    }
                    FlickerDesign::MarkovSum(sum) => {
                        FlickerState::MarkovSum(MarkovFlickerGenerator::new(noise.b, sum, rng))
                    }
                })
            }
            (true, None) => {
                return Err(SimError::Invalid {
                    what: "a flicker design is needed when B is given",
                });
            }
        };
        let walk = (noise.k > 0.0).then(|| RandomWalk {
            step: noise.k * dt.sqrt(),
            value: 0.0,
            rng: generator(seed, trial, Stream::RateRandomWalk),
        });
        let markov = noise
            .markov
            .iter()
            .enumerate()
            .filter(|(_, m)| m.qc > 0.0)
            .map(|(i, m)| {
                let sigma = m.qc * (m.tc / 2.0).sqrt();
                let mut rng = generator(seed, trial, Stream::Markov(i));
                let value = sigma * normal(&mut rng);
                Markov {
                    phi: (-dt / m.tc).exp(),
                    drive: sigma * (-(-2.0 * dt / m.tc).exp_m1()).sqrt(),
                    value,
                    rng,
                }
            })
            .collect();
        Ok(RandomDrift {
            white,
            flicker,
            walk,
            ramp: noise.r,
            markov,
            dt,
            index: 0,
        })
    }

    /// Adds the next `out.len()` samples of DR (rad/s) to `out`.
    pub fn add_to(&mut self, out: &mut [f64]) -> Result<(), SimError> {
        if let Some(w) = &mut self.white {
            if w.b == 0.0 {
                for o in out.iter_mut() {
                    *o += w.a * normal(&mut w.rng);
                }
            } else {
                for o in out.iter_mut() {
                    let u = normal(&mut w.rng);
                    *o += w.a * u + w.b * w.previous;
                    w.previous = u;
                }
            }
        }
        match &mut self.flicker {
            Some(FlickerState::Kasdin(f)) => f.add_to(out)?,
            Some(FlickerState::MarkovSum(f)) => f.add_to(out),
            None => {}
        }
        if let Some(k) = &mut self.walk {
            for o in out.iter_mut() {
                k.value += k.step * normal(&mut k.rng);
                *o += k.value;
            }
        }
        if self.ramp != 0.0 {
            for (i, o) in out.iter_mut().enumerate() {
                *o += self.ramp * (self.index + i as u64) as f64 * self.dt;
            }
        }
        for m in &mut self.markov {
            for o in out.iter_mut() {
                m.value = m.phi * m.value + m.drive * normal(&mut m.rng);
                *o += m.value;
            }
        }
        self.index += out.len() as u64;
        Ok(())
    }
}
