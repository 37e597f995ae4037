//! Fidelity 1: the closed forms of Annex B.

use super::envelope::{C, CMat2, CVec2, Propagator};
use super::mechanization::PiGains;
use super::parameters::Resonator;
use super::stimulus::RateProfile;

/// B.1 / B.5: the ideal whole-angle precession θ(t) = θ0 − k·∫₀ᵗ Ω dt′ (rad).
pub fn precession_angle(r: &Resonator, theta0: f64, rate: &RateProfile, t: f64) -> f64 {
    theta0 - r.angular_gain * rate.angle(t)
}

/// The drift of the pendulum angle from damping asymmetry for a pendulum at θ with q = 0, from the
/// averaged equations: θ̇ = −kΩ + ½Δ(1/τ)·sin 2(θ − θτ) (rad/s; Annex B, B.7 averaged).
pub fn damping_drift(r: &Resonator, theta: f64) -> f64 {
    0.5 * r.delta_inverse_tau * (2.0 * (theta - r.theta_tau)).sin()
}

/// The free-decay rate (1/s) of a pendulum orbit at angle θ with q = 0: the averaged damping along
/// the orbit, 1/τ + ½Δ(1/τ)·cos 2(θ − θτ) (1/τx of B.17 at θ = 0).
pub fn decay_rate(r: &Resonator, theta: f64) -> f64 {
    r.inverse_tau + 0.5 * r.delta_inverse_tau * (2.0 * (theta - r.theta_tau)).cos()
}

/// Free decay of the amplitude: a(t) = a0·e^{−t/τ_eff} with 1/τ_eff = `decay_rate`.
pub fn free_decay_amplitude(r: &Resonator, a0: f64, theta: f64, t: f64) -> f64 {
    a0 * (-decay_rate(r, theta) * t).exp()
}

/// B.15: the force-rebalance scale factor SF = −1/(2k·ωx·cx0), rate per unit of the rebalance
/// force demodulated against sin ωx·t ((rad/s) per (m/s²) for cx0 in m).
pub fn force_rebalance_scale_factor(r: &Resonator, cx0: f64) -> f64 {
    -1.0 / (2.0 * r.angular_gain * r.omega_x_squared().sqrt() * cx0)
}

/// B.15: the force-rebalance bias B = Δ(1/τ)·sin 2θτ/(2k) (rad/s).
pub fn force_rebalance_bias(r: &Resonator) -> f64 {
    r.delta_inverse_tau * (2.0 * r.theta_tau).sin() / (2.0 * r.angular_gain)
}

/// B.19, B.20: steady amplitude cx0 and phase φx of the open-loop driven mode under
/// fx = −fx0·sin ωfx·t: cx0 = fx0·τx/(2ωfx·√(1 + (ωx − ωfx)²τx²)), tan φx = (ωx − ωfx)·τx.
pub fn open_loop_drive(r: &Resonator, forcing_frequency: f64, fx0: f64) -> (f64, f64) {
    let wx = r.omega_x_squared().sqrt();
    let d = wx - forcing_frequency;
    let itx = r.inverse_tau_x();
    (
        fx0 / (2.0 * forcing_frequency * (itx * itx + d * d).sqrt()),
        d.atan2(itx),
    )
}

/// B.23, B.25 (derived; illegible in the seed text): the open-loop readout sensitivity |cy0/Ω| =
/// k·cx0/√(1/τy² + (ωy − ωfx)²) (m per rad/s), in the approximation ωfx ≈ ωx ≈ ωy of B.21.
pub fn open_loop_sensitivity(r: &Resonator, forcing_frequency: f64, cx0: f64) -> f64 {
    let d = r.omega_y_squared().sqrt() - forcing_frequency;
    let ity = r.inverse_tau_y();
    r.angular_gain * cx0 / (ity * ity + d * d).sqrt()
}

/// The exact steady response of the linear oscillator (B.7) to a force Re(F·e^{iλt}) at constant
/// rate Ω: r = Re(R·e^{iλt}) with (K − λ²·I + iλ·(D + 2kΩ·J) − k′Ω²·I)·R = F. `None` at an exact
/// undamped resonance.
pub fn harmonic_response(r: &Resonator, lambda: f64, rate: f64, force: &CVec2) -> Option<CVec2> {
    let i = C::new(0.0, 1.0);
    let k = r.stiffness();
    let d = r.damping();
    let cor = 2.0 * r.angular_gain * rate;
    let cen = r.centrifugal_gain * rate * rate;
    let v = [[d[0][0], d[0][1] - cor], [d[1][0] + cor, d[1][1]]];
    let mut m: CMat2 = [[C::new(0.0, 0.0); 2]; 2];
    for a in 0..2 {
        for b in 0..2 {
            let diag = if a == b { lambda * lambda + cen } else { 0.0 };
            m[a][b] = C::new(k[a][b] - diag, 0.0) + i * (lambda * v[a][b]);
        }
    }
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    if det.norm() == 0.0 {
        return None;
    }
    Some([
        (m[1][1] * force[0] - m[0][1] * force[1]) / det,
        (m[0][0] * force[1] - m[1][0] * force[0]) / det,
    ])
}

/// The osculating envelope (what the ideal demodulator at ωr reads) of r = Re(R·e^{iλt}) at t:
/// Z = ½R(1 + λ/ωr)·e^{i(λ−ωr)t} + ½R̄(1 − λ/ωr)·e^{−i(λ+ωr)t}.
pub fn harmonic_envelope(response: &CVec2, lambda: f64, frame_frequency: f64, t: f64) -> CVec2 {
    let p = C::new(0.0, (lambda - frame_frequency) * t).exp();
    let m = C::new(0.0, -(lambda + frame_frequency) * t).exp();
    let (u, w) = (
        0.5 * (1.0 + lambda / frame_frequency),
        0.5 * (1.0 - lambda / frame_frequency),
    );
    [
        response[0] * p * u + response[0].conj() * m * w,
        response[1] * p * u + response[1].conj() * m * w,
    ]
}

/// B.26 (derived; illegible in the seed text): the open-loop readout envelope after a rate step
/// from 0 to Ω at t = 0, Y(t) = Y∞·(1 − e^{−(1/τy + i(ωy − ωfx))t}), as the fraction of the
/// steady value Y∞ reached (complex).
pub fn open_loop_step_fraction(r: &Resonator, forcing_frequency: f64, t: f64) -> C {
    let d = r.omega_y_squared().sqrt() - forcing_frequency;
    C::new(1.0, 0.0) - (C::new(-r.inverse_tau_y(), -d) * t).exp()
}

/// The force-rebalance rate loop (B.8 with the PI rebalance loop of Figure B.3) from input rate to
/// rate estimate: H(s) = (Kp·s + Ki)/(s² + (Kp + 1/τy)·s + Ki), the averaged readout equation
/// ċy = −k·cx0·Ω − cy/τy − u with u = Kp·cy + Ki·∫cy and Ω̂ = −u/(k·cx0).
pub fn force_rebalance_transfer(r: &Resonator, gains: &PiGains, s: C) -> C {
    (s * gains.proportional + gains.integral)
        / (s * s + s * (gains.proportional + r.inverse_tau_y()) + gains.integral)
}

/// The force-rebalance loop's response to a rate profile, in closed form for a linear
/// time-invariant loop: the rebalance state (cy, ∫cy) is propagated exactly between output times
/// with the input held at each interval's midpoint. Returns Ω̂ − B at each time of `times`.
pub fn force_rebalance_response(
    r: &Resonator,
    gains: &PiGains,
    rate: &RateProfile,
    times: &[f64],
    substep: f64,
) -> Vec<f64> {
    // Work in units of cx0 = 1: ċy = −kΩ − cy/τy − Kp·cy − Ki·I, İ = cy, Ω̂ = (Kp·cy + Ki·I)/(−k).
    let k = r.angular_gain;
    let a: CMat2 = [
        [
            C::new(-(gains.proportional + r.inverse_tau_y()), 0.0),
            C::new(-gains.integral, 0.0),
        ],
        [C::new(1.0, 0.0), C::new(0.0, 0.0)],
    ];
    // Start in the steady state of Ω(0): cy = 0, Ki·I = −kΩ(0).
    let mut z: CVec2 = [
        C::new(0.0, 0.0),
        C::new(-k * rate.rate(0.0) / gains.integral, 0.0),
    ];
    let mut t = 0.0;
    let mut out = Vec::with_capacity(times.len());
    let mut cache: Option<(f64, Propagator)> = None;
    for &target in times {
        while t < target - 1e-12 * target.abs().max(1.0) {
            let h = substep.min(target - t);
            let p = match &cache {
                Some((ch, p)) if *ch == h => *p,
                _ => {
                    let p = Propagator::new(&a, h);
                    cache = Some((h, p));
                    p
                }
            };
            let g = [C::new(-k * rate.rate(t + 0.5 * h), 0.0), C::new(0.0, 0.0)];
            z = p.apply(&z, &g);
            t += h;
        }
        out.push(-(gains.proportional * z[0].re + gains.integral * z[1].re) / k);
    }
    out
}
