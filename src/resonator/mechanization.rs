//! The three mechanizations of Annex B (B.4–B.9) as loops acting on the demodulated envelope.
//!
//! Every loop is a proportional-plus-integral gain (Figure B.3). Each loop's control u is an envelope
//! rate (amplitude per second) applied through the force phasor F = 2i·ωr·u, which makes the
//! averaged forcing g = −i·F/(2ωr) equal to u. The reference phase generator is a numerically
//! controlled oscillator: the phase-locked loop's frequency correction δ is applied as a phase
//! advance δ·Δt at each loop update.
//!
//! - Open loop (B.9): the x axis is forced as fx = −fx0·sin(ωfx·t) (B.18); y is free.
//! - Force rebalance (B.5, B.8): PLL on sx, amplitude loop on cx − cx0, quadrature loop on sy and
//!   the rebalance (rate) loop on cy; the rate estimate is Ω̂ = −u_rate/(k·cx0) (B.14, B.15).
//! - Whole angle (B.6): the same amplitude, phase and quadrature loops, but acting in the frame of
//!   the pendulum angle θ; θ is free and is the output.

use super::envelope::{self, C, CVec2, Inputs, Pendulum};
use super::parameters::Resonator;

/// A proportional-plus-integral gain: u = Kp·e + Ki·∫e dt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PiGains {
    /// Kp, 1/s.
    pub proportional: f64,
    /// Ki, 1/s².
    pub integral: f64,
}

impl PiGains {
    /// The gains that give the loop s² + Kp·s + Ki = s² + 2ζωL·s + ωL² with ζ = 1/√2 for the first-order
    /// envelope plant ė = −u of every loop here, ωL = 2π·`bandwidth_hz`.
    pub fn for_bandwidth(bandwidth_hz: f64) -> PiGains {
        let w = 2.0 * std::f64::consts::PI * bandwidth_hz;
        PiGains {
            proportional: std::f64::consts::SQRT_2 * w,
            integral: w * w,
        }
    }
}

#[derive(Clone, Copy, Debug, Default)]
struct Pi {
    integral: f64,
}

impl Pi {
    fn update(&mut self, g: &PiGains, error: f64, dt: f64) -> f64 {
        self.integral += error * dt;
        g.proportional * error + g.integral * self.integral
    }
    fn preset(&mut self, g: &PiGains, output: f64) {
        self.integral = if g.integral != 0.0 {
            output / g.integral
        } else {
            0.0
        };
    }
}

/// The gains of the closed-loop mechanizations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoopGains {
    pub phase: PiGains,
    pub amplitude: PiGains,
    pub quadrature: PiGains,
    /// The rebalance loop (force rebalance only).
    pub rate: PiGains,
}

impl LoopGains {
    /// All loops designed for the same bandwidth (Hz).
    pub fn uniform(bandwidth_hz: f64) -> LoopGains {
        let g = PiGains::for_bandwidth(bandwidth_hz);
        LoopGains {
            phase: g,
            amplitude: g,
            quadrature: g,
            rate: g,
        }
    }
}

/// Which mechanization runs the resonator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mechanization {
    /// Open loop (B.9): x forced at ωfx with peak force per unit mass fx0 (m/s²); y free.
    OpenLoop { forcing_frequency: f64, force: f64 },
    /// Force rebalance (B.5, B.8) holding cx at `amplitude`.
    ForceRebalance { amplitude: f64, gains: LoopGains },
    /// Whole angle (B.6) holding a at `amplitude` and nulling q.
    WholeAngle { amplitude: f64, gains: LoopGains },
}

impl Mechanization {
    /// The name used on the command line.
    pub fn name(&self) -> &'static str {
        match self {
            Mechanization::OpenLoop { .. } => "open-loop",
            Mechanization::ForceRebalance { .. } => "force-rebalance",
            Mechanization::WholeAngle { .. } => "whole-angle",
        }
    }

    /// The reference frequency ωr the mechanization demodulates at (rad/s): the forcing frequency in
    /// open loop, ω otherwise (the PLL corrects the rest).
    pub fn reference_frequency(&self, r: &Resonator) -> f64 {
        match self {
            Mechanization::OpenLoop {
                forcing_frequency, ..
            } => *forcing_frequency,
            _ => r.omega,
        }
    }
}

/// What the loops output at one update.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoopOutput {
    /// The force phasor in the nominal frame (f = Re(F·e^{iωr·t})).
    pub force: CVec2,
    /// The rate estimate Ω̂ (force rebalance), rad/s.
    pub rate_estimate: Option<f64>,
}

/// The loop states of a mechanization.
#[derive(Clone, Debug)]
pub struct Controller {
    mechanization: Mechanization,
    angular_gain: f64,
    frame_frequency: f64,
    reference_phase: f64,
    theta: f64,
    phase_loop: Pi,
    amplitude_loop: Pi,
    quadrature_loop: Pi,
    rate_loop: Pi,
    powered: bool,
}

impl Controller {
    /// Loops at rest for the resonator `r`.
    pub fn new(mechanization: Mechanization, r: &Resonator) -> Controller {
        Controller {
            mechanization,
            angular_gain: r.angular_gain,
            frame_frequency: mechanization.reference_frequency(r),
            reference_phase: 0.0,
            theta: 0.0,
            phase_loop: Pi::default(),
            amplitude_loop: Pi::default(),
            quadrature_loop: Pi::default(),
            rate_loop: Pi::default(),
            powered: true,
        }
    }

    /// Presets the loop integrators to hold the steady orbit `z0` (a pendulum at angle θ0 with
    /// φ′ = 0, q = 0) under the constant rate `rate`: each integrator takes the value that cancels
    /// the averaged dynamics N·Z0 of `envelope`, so a scene starts without a settling transient.
    pub fn preset(&mut self, r: &Resonator, z0: &CVec2, rate: f64) {
        let wr = self.mechanization.reference_frequency(r);
        let n = envelope::averaged_matrix(
            r,
            wr,
            &Inputs {
                rate,
                rate_derivative: 0.0,
            },
        );
        let nz = [
            n[0][0] * z0[0] + n[0][1] * z0[1],
            n[1][0] * z0[0] + n[1][1] * z0[1],
        ];
        let p = Pendulum::from_envelope(z0, 0.0);
        self.theta = p.theta;
        let (s, c) = p.theta.sin_cos();
        // N·Z0 in the pendulum frame, divided by a.
        let px = (nz[0] * c + nz[1] * s) / p.a;
        let py = (-nz[0] * s + nz[1] * c) / p.a;
        match self.mechanization {
            Mechanization::OpenLoop { .. } => {}
            Mechanization::ForceRebalance { gains, .. } => {
                self.phase_loop.preset(&gains.phase, px.im);
                self.amplitude_loop.preset(&gains.amplitude, -px.re * p.a);
                self.quadrature_loop.preset(&gains.quadrature, -py.im * p.a);
                self.rate_loop.preset(&gains.rate, py.re * p.a);
            }
            Mechanization::WholeAngle { gains, .. } => {
                self.phase_loop.preset(&gains.phase, px.im);
                self.amplitude_loop.preset(&gains.amplitude, -px.re * p.a);
                self.quadrature_loop.preset(&gains.quadrature, -py.im * p.a);
            }
        }
    }

    /// Turns the loops' forcing off (power interrupt) or back on; the loop states are held.
    pub fn set_powered(&mut self, on: bool) {
        self.powered = on;
    }

    /// The reference phase ψ (rad) the PLL has advanced the reference by.
    pub fn reference_phase(&self) -> f64 {
        self.reference_phase
    }

    /// The pendulum variables of the envelope `z_nominal` seen in the reference frame; θ continuous.
    pub fn pendulum(&mut self, z_nominal: &CVec2) -> Pendulum {
        let z = self.to_reference(z_nominal);
        let p = Pendulum::from_envelope(&z, self.theta);
        self.theta = p.theta;
        p
    }

    /// The envelope in the reference frame: Z_ref = Z·e^{−iψ}.
    pub fn to_reference(&self, z_nominal: &CVec2) -> CVec2 {
        let e = C::new(0.0, -self.reference_phase).exp();
        [z_nominal[0] * e, z_nominal[1] * e]
    }

    /// One loop update from the demodulated envelope (nominal frame) over the interval `dt` (s).
    pub fn update(&mut self, z_nominal: &CVec2, dt: f64) -> LoopOutput {
        let i = C::new(0.0, 1.0);
        let zero = C::new(0.0, 0.0);
        match self.mechanization {
            Mechanization::OpenLoop { force, .. } => {
                // fx = −fx0·sin(ωfx·t) = Re(i·fx0·e^{iωfx·t}) (B.18).
                let f = if self.powered {
                    [i * force, zero]
                } else {
                    [zero, zero]
                };
                LoopOutput {
                    force: f,
                    rate_estimate: None,
                }
            }
            Mechanization::ForceRebalance { amplitude, gains } => {
                let z = self.to_reference(z_nominal);
                let (cx, sx) = (z[0].re, -z[0].im);
                let (cy, sy) = (z[1].re, -z[1].im);
                // Rebalance loop: ċy = … − u_rate (B.8); Ω̂ from B.15 with cx0 the set amplitude.
                let u_rate = self.rate_loop.update(&gains.rate, cy, dt);
                let estimate = -u_rate / (self.angular_gain * amplitude);
                if !self.powered {
                    return LoopOutput {
                        force: [zero, zero],
                        rate_estimate: Some(estimate),
                    };
                }
                let phase_error = (-sx).atan2(cx);
                let delta = self.phase_loop.update(&gains.phase, phase_error, dt);
                let u_amp = self
                    .amplitude_loop
                    .update(&gains.amplitude, amplitude - cx, dt);
                let u_quad = self.quadrature_loop.update(&gains.quadrature, sy, dt);
                // g = (u_amp, −u_rate + i·u_quad) in the reference frame.
                let g = [C::new(u_amp, 0.0), C::new(-u_rate, u_quad)];
                let force = self.to_force(&g, delta * dt);
                self.reference_phase += delta * dt;
                LoopOutput {
                    force,
                    rate_estimate: Some(estimate),
                }
            }
            Mechanization::WholeAngle { amplitude, gains } => {
                let p = self.pendulum(z_nominal);
                if !self.powered {
                    return LoopOutput {
                        force: [zero, zero],
                        rate_estimate: None,
                    };
                }
                let delta = self.phase_loop.update(&gains.phase, p.phase, dt);
                let u_amp = self
                    .amplitude_loop
                    .update(&gains.amplitude, amplitude - p.a, dt);
                let u_quad = self.quadrature_loop.update(&gains.quadrature, p.q, dt);
                // In the pendulum frame: ȧ ≈ Re(g′x), q̇ ≈ −Im(g′y); rotate by θ into x, y.
                let gp = [C::new(u_amp, 0.0), C::new(0.0, u_quad)];
                let (s, c) = p.theta.sin_cos();
                let g = [gp[0] * c - gp[1] * s, gp[0] * s + gp[1] * c];
                let force = self.to_force(&g, delta * dt);
                self.reference_phase += delta * dt;
                LoopOutput {
                    force,
                    rate_estimate: None,
                }
            }
        }
    }

    /// F_nominal = 2i·ωr·g·e^{i(ψ + Δψ/2)}: the force is held over the interval in which the
    /// reference advances by Δψ = δ·Δt, so it is phased at the interval's middle; a force held at
    /// the interval's start would lag the orbit it acts on by Δψ/2 and leak the quadrature force
    /// into the rebalance force (a rate error of (Δψ/2)·u_q/k).
    fn to_force(&self, g: &CVec2, advance: f64) -> CVec2 {
        let e = C::new(0.0, self.reference_phase + 0.5 * advance).exp()
            * C::new(0.0, 2.0 * self.frame_frequency);
        [g[0] * e, g[1] * e]
    }
}
