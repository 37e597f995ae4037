//! Resonator quantities that a specification states or requires, from the resonator parameters
//! (SI in, SI out). These are what the `consistency/resonator-…` checks compare with a spec.

use std::fmt;

use super::analytic;
use super::envelope::{self, C, Inputs, Pendulum, Propagator};
use super::mechanization::PiGains;
use super::parameters::Resonator;
use super::stimulus::RateProfile;

/// Why a resonator quantity cannot be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum ProductError {
    /// An argument is outside its domain (named, with the value found).
    OutOfRange {
        name: &'static str,
        value: f64,
        expected: &'static str,
    },
    /// The resonator does not decay in that orientation, so it never runs down.
    NoDecay,
    /// No frequency below the search limit meets the criterion.
    NotFound {
        criterion: &'static str,
        limit_hz: f64,
    },
}

impl fmt::Display for ProductError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProductError::OutOfRange {
                name,
                value,
                expected,
            } => {
                write!(f, "the {name} is {value}, but it must be {expected}")
            }
            ProductError::NoDecay => {
                write!(
                    f,
                    "the resonator has no damping along the orbit, so it never runs down"
                )
            }
            ProductError::NotFound {
                criterion,
                limit_hz,
            } => {
                write!(
                    f,
                    "no frequency up to {limit_hz} Hz meets the {criterion} criterion"
                )
            }
        }
    }
}

impl std::error::Error for ProductError {}

fn positive(name: &'static str, v: f64) -> Result<f64, ProductError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(ProductError::OutOfRange {
            name,
            value: v,
            expected: "a finite number greater than zero",
        })
    }
}

/// 5.3.8 Run-down time: the time for the free vibration to decay from `a0` to `threshold` with the
/// orbit at angle θ (rad), t = τ_eff·ln(a0/threshold) with 1/τ_eff = 1/τ + ½Δ(1/τ)·cos 2(θ − θτ)
/// (free decay of the averaged equations; τ = 2Q/ω).
pub fn run_down_time(
    r: &Resonator,
    a0: f64,
    threshold: f64,
    theta: f64,
) -> Result<f64, ProductError> {
    let a0 = positive("initial amplitude", a0)?;
    let th = positive("threshold amplitude", threshold)?;
    if th >= a0 {
        return Err(ProductError::OutOfRange {
            name: "threshold amplitude",
            value: th,
            expected: "below the initial amplitude",
        });
    }
    let rate = analytic::decay_rate(r, theta);
    if rate <= 0.0 {
        return Err(ProductError::NoDecay);
    }
    Ok((a0 / th).ln() / rate)
}

/// 5.3.8: the shortest run-down time over all orbit orientations, along the τ-short axis:
/// 1/τ_eff = 1/τ + ½|Δ(1/τ)|.
pub fn run_down_time_worst(r: &Resonator, a0: f64, threshold: f64) -> Result<f64, ProductError> {
    let theta = if r.delta_inverse_tau >= 0.0 {
        r.theta_tau
    } else {
        r.theta_tau + std::f64::consts::FRAC_PI_2
    };
    run_down_time(r, a0, threshold, theta)
}

/// 5.3.7.1 Angle storage (force rebalance): the largest pendulum angle |θ| ≈ |cy/cx0| the rebalance
/// loop lets build up under the rate profile over `duration` (rad), from the averaged readout
/// equation ċy/cx0 = −kΩ − (cy/cx0)/τy − u (`analytic::force_rebalance_response`).
pub fn angle_storage(
    r: &Resonator,
    gains: &PiGains,
    rate: &RateProfile,
    duration: f64,
) -> Result<f64, ProductError> {
    let duration = positive("duration", duration)?;
    let wl = positive("rebalance loop integral gain", gains.integral)?.sqrt();
    let k = r.angular_gain;
    // Sample 200 points per loop period (and per rate period) so the peak is found to 1e-4.
    let mut h = 2.0 * std::f64::consts::PI / wl / 200.0;
    if let RateProfile::Sinusoid { frequency_hz, .. } = rate {
        h = h.min(1.0 / (200.0 * frequency_hz.abs().max(1e-300)));
    }
    let steps = (duration / h).ceil().min(5e7) as u64;
    let h = duration / steps as f64;
    let a = [
        [
            C::new(-(gains.proportional + r.inverse_tau_y()), 0.0),
            C::new(-gains.integral, 0.0),
        ],
        [C::new(1.0, 0.0), C::new(0.0, 0.0)],
    ];
    let p = Propagator::new(&a, h);
    let mut z = [
        C::new(0.0, 0.0),
        C::new(-k * rate.rate(0.0) / gains.integral, 0.0),
    ];
    let mut peak: f64 = 0.0;
    for j in 0..steps {
        let t = (j as f64 + 0.5) * h;
        z = p.apply(&z, &[C::new(-k * rate.rate(t), 0.0), C::new(0.0, 0.0)]);
        peak = peak.max(z[0].re.abs());
    }
    Ok(peak)
}

/// 5.3.7.3 Angle error across a power interrupt (whole angle): with the loops' forces off for
/// `duration` (s) the pendulum runs free under the averaged equations (split, damping, damping
/// asymmetry and rate Ω all act); the error is θ(end) − (θ0 − kΩ·duration), rad. The orbit starts
/// at angle θ0 with q = 0.
pub fn power_interrupt_angle_error(
    r: &Resonator,
    theta0: f64,
    rate: f64,
    duration: f64,
) -> Result<f64, ProductError> {
    let duration = positive("interrupt duration", duration)?;
    let n = envelope::averaged_matrix(
        r,
        r.omega,
        &Inputs {
            rate,
            rate_derivative: 0.0,
        },
    );
    let p = Propagator::new(&n, duration);
    let z0 = Pendulum {
        a: 1.0,
        q: 0.0,
        theta: theta0,
        phase: 0.0,
    }
    .envelope();
    let z = p.apply(&z0, &[C::new(0.0, 0.0), C::new(0.0, 0.0)]);
    let ideal = theta0 - r.angular_gain * rate * duration;
    let end = Pendulum::from_envelope(&z, ideal);
    Ok(end.theta - ideal)
}

/// B.25: the open-loop scale factor as the readout amplitude per unit rate, |cy0/Ω| =
/// k·cx0/√(1/τy² + (ωy − ωfx)²) (m per rad/s).
pub fn open_loop_scale_factor(r: &Resonator, forcing_frequency: f64, cx0: f64) -> f64 {
    analytic::open_loop_sensitivity(r, forcing_frequency, cx0)
}

/// The open-loop rate-to-output response at rate frequency ν (rad/s), normalized to 1 at ν = 0.
/// The readout envelope obeys Ẏ = −(1/τy + iΔ)·Y − k·cx0·Ω (B.21 averaged, Δ = ωy − ωfx); the
/// output is Y demodulated at the phase of its steady response, so a real Ω = cos νt gives
/// H(ν) = [ū·G(iν) + u·conj(G(−iν))]/2 with G(s) = 1/(s + 1/τy + iΔ) and u = G(0)/|G(0)|.
pub fn open_loop_response(r: &Resonator, forcing_frequency: f64, nu: f64) -> C {
    let d = r.omega_y_squared().sqrt() - forcing_frequency;
    let p = C::new(r.inverse_tau_y(), d);
    let g = |s: C| C::new(1.0, 0.0) / (s + p);
    let g0 = g(C::new(0.0, 0.0));
    let u = g0 / g0.norm();
    (u.conj() * g(C::new(0.0, nu)) + u * g(C::new(0.0, -nu)).conj()) * 0.5 / g0.norm()
}

/// 5.3.11 open-loop bandwidth (Hz): the lowest rate frequency at which the gain has fallen to
/// 1/√2 (−3 dB) of its value at zero frequency, from `open_loop_response`. Limits: 1/τy when the
/// readout is tuned to the forcing frequency; about 1.55·|ωy − ωfx| when the split dominates.
pub fn open_loop_bandwidth(r: &Resonator, forcing_frequency: f64) -> Result<f64, ProductError> {
    let target = std::f64::consts::FRAC_1_SQRT_2;
    let two_pi = 2.0 * std::f64::consts::PI;
    let limit = forcing_frequency / two_pi / 4.0;
    first_crossing(
        |f| open_loop_response(r, forcing_frequency, two_pi * f).norm() <= target,
        limit,
        "−3 dB",
    )
}

/// Bias from damping asymmetry (B.15), rad/s: B = Δ(1/τ)·sin 2θτ/(2k) in force rebalance (and in
/// open loop, where the same damping coupling adds in phase with the Coriolis term of B.21).
pub fn bias_from_damping_asymmetry(r: &Resonator) -> f64 {
    analytic::force_rebalance_bias(r)
}

/// Whole-angle drift from damping asymmetry at pendulum angle θ, as an equivalent rate (rad/s):
/// the averaged θ̇ = −k(Ω + B_θ) gives B_θ = −Δ(1/τ)·sin 2(θ − θτ)/(2k).
pub fn whole_angle_bias(r: &Resonator, theta: f64) -> f64 {
    -analytic::damping_drift(r, theta) / r.angular_gain
}

/// 5.3.11: the force-rebalance transfer function at `frequency_hz` (`analytic::force_rebalance_transfer`).
pub fn force_rebalance_transfer_function(r: &Resonator, gains: &PiGains, frequency_hz: f64) -> C {
    analytic::force_rebalance_transfer(
        r,
        gains,
        C::new(0.0, 2.0 * std::f64::consts::PI * frequency_hz),
    )
}

/// 5.3.11 bandwidths of the force-rebalance loop (Hz): (−3 dB gain, −90° phase). The phase
/// crossing does not exist for this second-order loop with a zero, so it is `None` then.
pub fn force_rebalance_bandwidth(
    r: &Resonator,
    gains: &PiGains,
) -> Result<(f64, Option<f64>), ProductError> {
    let limit = 1e3 * gains.integral.sqrt().max(gains.proportional) / (2.0 * std::f64::consts::PI);
    let h0 = force_rebalance_transfer_function(r, gains, 0.0).norm();
    let gain = first_crossing(
        |f| {
            force_rebalance_transfer_function(r, gains, f).norm()
                <= h0 * std::f64::consts::FRAC_1_SQRT_2
        },
        limit,
        "−3 dB",
    )?;
    let phase = first_crossing(
        |f| force_rebalance_transfer_function(r, gains, f).arg() <= -std::f64::consts::FRAC_PI_2,
        limit,
        "−90°",
    )
    .ok();
    Ok((gain, phase))
}

/// The lowest frequency (Hz) up to `limit` where `pred`
/// turns true: a logarithmic scan then bisection to 1e-10 relative.
fn first_crossing(
    pred: impl Fn(f64) -> bool,
    limit: f64,
    criterion: &'static str,
) -> Result<f64, ProductError> {
    let mut lo = limit * 1e-12;
    if pred(lo) {
        return Ok(lo);
    }
    let mut hi = lo;
    while !pred(hi) {
        lo = hi;
        hi *= 1.05;
        if hi > limit {
            return Err(ProductError::NotFound {
                criterion,
                limit_hz: limit,
            });
        }
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if pred(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
        if hi - lo <= 1e-10 * hi {
            break;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// 5.3.11: the PI gains of the rebalance loop (the `PiGains::for_bandwidth` design, ζ = 1/√2) whose
/// −3 dB gain bandwidth (`force_rebalance_bandwidth`) is `bandwidth_hz`. For 1/τy ≪ ωL the closed
/// loop (Kp·s + Ki)/(s² + Kp·s + Ki) falls to 1/√2 where x⁴ − 4x² − 1 = 0, x = ν/ωL, i.e. at
/// x = √(2 + √5) ≈ 2.058; the exact ωL (with 1/τy) is found by bisection about that guess.
pub fn rebalance_gains_for_bandwidth(
    r: &Resonator,
    bandwidth_hz: f64,
) -> Result<PiGains, ProductError> {
    let target = positive("rebalance loop bandwidth", bandwidth_hz)?;
    let x = (2.0 + 5.0_f64.sqrt()).sqrt();
    let at = |loop_hz: f64| -> Result<f64, ProductError> {
        Ok(force_rebalance_bandwidth(r, &PiGains::for_bandwidth(loop_hz))?.0)
    };
    let (mut lo, mut hi) = (target / x / 4.0, target / x * 4.0);
    if at(lo)? > target || at(hi)? < target {
        return Err(ProductError::NotFound {
            criterion: "−3 dB",
            limit_hz: target,
        });
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if at(mid)? < target {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-12 * hi {
            break;
        }
    }
    Ok(PiGains::for_bandwidth(0.5 * (lo + hi)))
}
