//! The fidelity pick: each fidelity's error on a scene's primary output, estimated from the
//! fidelity's known error terms for the scene's parameters and duration, and its cost in steps.

use std::fmt;

use super::envelope::C;
use super::mechanization::Mechanization;
use super::scenes::{PrimaryOutput, Scene, SceneKind};
use super::stimulus::RateProfile;

/// The three fidelities, cheapest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Fidelity {
    Analytic,
    Averaged,
    Full,
}

impl Fidelity {
    pub const ALL: [Fidelity; 3] = [Fidelity::Analytic, Fidelity::Averaged, Fidelity::Full];

    pub fn name(&self) -> &'static str {
        match self {
            Fidelity::Analytic => "analytic",
            Fidelity::Averaged => "averaged",
            Fidelity::Full => "full",
        }
    }
}

/// One named contribution to an error estimate, in the primary output's unit.
#[derive(Clone, Debug, PartialEq)]
pub struct ErrorTerm {
    pub name: &'static str,
    pub value: f64,
}

/// A fidelity's estimated error (the sum of its terms) and cost for a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct ErrorEstimate {
    pub fidelity: Fidelity,
    /// False when the fidelity has no model of this scene (no closed form).
    pub available: bool,
    pub terms: Vec<ErrorTerm>,
    /// Estimated work in integration steps (matrix-vector products).
    pub cost: f64,
}

impl ErrorEstimate {
    pub fn error(&self) -> f64 {
        self.terms.iter().map(|t| t.value).sum()
    }
}

/// The pick and the estimates behind it.
#[derive(Clone, Debug, PartialEq)]
pub struct Choice {
    pub picked: Fidelity,
    pub estimates: Vec<ErrorEstimate>,
    /// The accuracy asked for, in the primary output's unit.
    pub accuracy: f64,
    /// True when the picked fidelity's estimate meets the accuracy.
    pub meets: bool,
}

impl fmt::Display for Choice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let e = self.estimates.iter().find(|e| e.fidelity == self.picked);
        let err = e.map(|e| e.error()).unwrap_or(f64::NAN);
        if self.meets {
            write!(
                f,
                "picked the {} fidelity: the cheapest whose estimated error {:.3e} is within the \
                 accuracy {:.3e}",
                self.picked.name(),
                err,
                self.accuracy
            )
        } else {
            write!(
                f,
                "picked the {} fidelity: no fidelity's estimated error is within the accuracy \
                 {:.3e}; this one's, {:.3e}, is the smallest",
                self.picked.name(),
                self.accuracy,
                err
            )
        }
    }
}

/// The scale of the scene's primary output and the conversion of a relative envelope error into it.
struct Scales {
    /// a0, m.
    amplitude: f64,
    /// A rate scale for the rate estimate: the largest rate or bias, rad/s.
    rate: f64,
    /// Output-unit error per unit relative envelope error.
    per_relative: f64,
    /// Output-unit error per radian of spurious pendulum angle.
    per_angle: f64,
}

fn scales(s: &Scene) -> Scales {
    let r = &s.resonator;
    let a0 = s.amplitude();
    let bias = super::products::bias_from_damping_asymmetry(r).abs();
    let rate = s.rate.max_rate().max(bias).max(1e-300);
    let bandwidth = loop_or_readout_bandwidth(s);
    match s.primary() {
        PrimaryOutput::Amplitude => Scales {
            amplitude: a0,
            rate,
            per_relative: a0,
            per_angle: 0.0,
        },
        PrimaryOutput::Angle => Scales {
            amplitude: a0,
            rate,
            per_relative: 1.0,
            per_angle: 1.0,
        },
        // A spurious readout angle δθ = δcy/cx0 reads as a rate δθ·bandwidth/k through the loop or the
        // open-loop readout. A relative error of the envelope dynamics misstates every force the
        // loops apply by that fraction, and the readout takes any in-phase force for rate: the
        // largest are the rate's own and the quadrature force ½|Δω|·a0, i.e. ½|Δω|/k of rate.
        PrimaryOutput::RateEstimate => Scales {
            amplitude: a0,
            rate,
            per_relative: rate + 0.5 * r.delta_omega.abs() / r.angular_gain,
            per_angle: bandwidth / r.angular_gain,
        },
    }
}

/// The rebalance loop bandwidth (rad/s), or in open loop the readout's 1/τy + |ωy − ωfx|.
fn loop_or_readout_bandwidth(s: &Scene) -> f64 {
    let r = &s.resonator;
    match s.mechanization {
        Mechanization::OpenLoop {
            forcing_frequency, ..
        } => r.inverse_tau_y() + (r.omega_y_squared().sqrt() - forcing_frequency).abs(),
        Mechanization::ForceRebalance { gains, .. } => gains.rate.integral.sqrt(),
        Mechanization::WholeAngle { gains, .. } => gains.quadrature.integral.sqrt(),
    }
}

/// Output error per radian of envelope error (an angle for θ, through the loop for a rate, a
/// fraction of a0 for the amplitude).
fn envelope_angle_to_output(s: &Scene, sc: &Scales) -> f64 {
    match s.primary() {
        PrimaryOutput::Amplitude => sc.amplitude,
        _ => sc.per_angle,
    }
}

/// ε: the averaging parameter for the scene (including a detuned reference in open loop). The loops'
/// forces in steady state are of the size of the terms they cancel, so they add nothing of their own.
pub fn averaging_parameter(s: &Scene) -> f64 {
    let r = &s.resonator;
    let detune = (r.omega - s.reference_frequency()).abs() / r.omega;
    r.averaging_parameter(s.rate.max_rate()).max(detune)
}

fn averaged_terms(s: &Scene, sc: &Scales) -> Vec<ErrorTerm> {
    let r = &s.resonator;
    let eps = averaging_parameter(s);
    let t = s.duration;
    // The dropped periodic terms are the slow rates divided by ω: a relative envelope error ε, which
    // is ε rad of pendulum angle and a relative error ε of a rate reading.
    let mut terms = vec![ErrorTerm {
        name: "periodic terms of relative size ε dropped by averaging",
        value: eps * sc.per_relative,
    }];
    if let Some(offset) = step_misalignment(s, s.loop_interval()) {
        terms.push(ErrorTerm {
            name: "rate step placed on the loop-interval grid",
            value: offset * step_sensitivity(s, sc),
        });
    }
    // Second-order averaging: the exact mode frequencies differ from the averaged ones by relative
    // terms of order ε² (from λ⁴ + (ω1² + ω2² + 4k²Ω²)λ² + ω1²ω2² = 0: the beat is
    // √(Δω² + 4k²Ω²)·(1 + O(ε²)), and exactly 2kΩ when isotropic). Only the anisotropy
    // |Δω| + |Δ(1/τ)| therefore turns into a secular angle error, (|Δω| + |Δ(1/τ)|)·ε²·T (the
    // expansion's 1/8 kept as margin); a rebalance loop holding θ reads that drift rate as a rate
    // error (÷k); the amplitude decays at a rate in error by ε²/τ.
    let anisotropy = r.delta_omega.abs() + r.delta_inverse_tau.abs();
    let secular = match s.primary() {
        PrimaryOutput::Angle => anisotropy * eps * eps * t,
        PrimaryOutput::Amplitude => sc.amplitude * eps * eps * r.inverse_tau * t,
        PrimaryOutput::RateEstimate => anisotropy * eps * eps / r.angular_gain,
    };
    terms.push(ErrorTerm {
        name: "second-order averaging terms (secular)",
        value: secular,
    });
    if s.rate.max_rate_derivative() > 0.0 {
        terms.push(ErrorTerm {
            name: "Ω(t) frozen over each loop interval",
            value: frozen_rate_error(s, sc),
        });
    }
    if let (PrimaryOutput::Angle, Mechanization::WholeAngle { gains, .. }) =
        (s.primary(), s.mechanization)
    {
        // The quadrature loop holds q/a ≈ |Δω|/(2ωL); the averaged model misstates it by the
        // relative ε, and θ̇ responds to q through the split: a drift |Δω|·ε·|Δω|/(2ωL).
        let wl = gains.quadrature.integral.sqrt();
        terms.push(ErrorTerm {
            name: "held quadrature misstated by ε, through the split",
            value: r.delta_omega.powi(2) * eps * t / (2.0 * wl),
        });
    }
    if let Some(v) = &s.vibration {
        // Averaging keeps the co-rotating part of a force at ν and drops the counter-rotating one,
        // whose envelope amplitude is |G|/(2ωr(ωr + ν)).
        let wr = s.reference_frequency();
        let dropped = v.peak_force() / (2.0 * wr * (wr + v.angular_frequency()));
        terms.push(ErrorTerm {
            name: "counter-rotating vibration response dropped by averaging",
            value: dropped / sc.amplitude * envelope_angle_to_output(s, sc),
        });
    }
    terms
}

/// The error of holding Ω(t) at each loop interval's middle (exponential midpoint over Δt) in the
/// averaged model. Each interval's local error is Δt³/12·‖[N, Ṅ]‖ + Δt³/24·‖N̈‖ with
/// ‖[N, Ṅ]‖ ≈ |Δω|·k|Ω̇| (the split does not commute with the Coriolis rotation) and ‖N̈‖ ≈ k|Ω̈|.
/// These local errors carry the sign of Ω̇ and Ω̈, so over a run their sum telescopes: Σ Ω̇·Δt =
/// Ω(t) − Ω(0) and Σ Ω̈·Δt = Ω̇(t) − Ω̇(0), bounded by the rate's excursions (`RateProfile`), not by
/// T·max|Ω̇| — for a sinusoid at ν the old T-proportional bound was νT/2 times too large.
/// - A free angle (whole angle) keeps the sum: δθ ≤ kΔt²·(ΔΩ̇/24 + |Δω|·ΔΩ/12), each excursion
///   capped by T times its rate of change for runs shorter than a rate period.
/// - A rate read through a loop sees the local errors as a disturbance rate e = local/Δt on θ̇: the
///   loop passes it with its gain |H(iν)| at the rate frequency (`analytic::force_rebalance_transfer`,
///   `products::open_loop_response`), and its proportional path Kp adds each interval's error before
///   the loop has answered: δΩ̂ ≤ (|H(iν)|/Δt + Kp)·local/k.
fn frozen_rate_error(s: &Scene, sc: &Scales) -> f64 {
    let r = &s.resonator;
    let k = r.angular_gain;
    let dt = s.loop_interval();
    let t = s.duration;
    let rate = &s.rate;
    match s.primary() {
        PrimaryOutput::RateEstimate => {
            let local = dt.powi(3)
                * k
                * (rate.max_rate_second_derivative() / 24.0
                    + r.delta_omega.abs() * rate.max_rate_derivative() / 12.0);
            let nu = rate.angular_frequency().unwrap_or(0.0);
            let (gain, kp) = match s.mechanization {
                Mechanization::ForceRebalance { gains, .. } => (
                    super::analytic::force_rebalance_transfer(r, &gains.rate, C::new(0.0, nu))
                        .norm(),
                    gains.rate.proportional,
                ),
                Mechanization::OpenLoop {
                    forcing_frequency, ..
                } => (
                    super::products::open_loop_response(r, forcing_frequency, nu).norm(),
                    0.0,
                ),
                Mechanization::WholeAngle { .. } => (1.0, 0.0),
            };
            (gain / dt + kp) * local / k
        }
        PrimaryOutput::Angle | PrimaryOutput::Amplitude => {
            let d_rate = rate.rate_excursion().min(t * rate.max_rate_derivative());
            let d_derivative = rate
                .rate_derivative_excursion()
                .min(t * rate.max_rate_second_derivative());
            let angle = k * dt * dt * (d_derivative / 24.0 + r.delta_omega.abs() * d_rate / 12.0);
            angle * envelope_angle_to_output(s, sc)
        }
    }
}

fn analytic_terms(s: &Scene, sc: &Scales) -> Option<Vec<ErrorTerm>> {
    let r = &s.resonator;
    let t = s.duration;
    let omega_max = s.rate.max_rate();
    let k = r.angular_gain;
    let mut terms = averaged_terms(s, sc);
    let mut add = |name: &'static str, value: f64| terms.push(ErrorTerm { name, value });
    match (s.kind, s.mechanization) {
        (SceneKind::RunDown, _) => {
            // The closed form keeps the damping axis fixed; rate and split turn the orbit through
            // the damping asymmetry's axes within (k|Ω| + |Δω|)·T.
            let turn = ((k * omega_max + r.delta_omega.abs()) * t).min(1.0);
            add(
                "orbit turned through the damping asymmetry",
                sc.amplitude * 0.5 * r.delta_inverse_tau.abs() * t * turn,
            );
        }
        (
            SceneKind::RateStep | SceneKind::SinusoidalRate,
            Mechanization::ForceRebalance { gains, .. },
        ) => {
            let wl = gains
                .quadrature
                .integral
                .sqrt()
                .min(gains.amplitude.integral.sqrt());
            add(
                "split coupling through the quadrature loop",
                sc.rate * (0.5 * r.delta_omega / wl).powi(2),
            );
            add(
                "Coriolis coupling into the amplitude loop",
                sc.rate * (k * omega_max / wl).powi(2),
            );
            // The closed form is the continuous-time loop; the loops update every Δt, which changes
            // the response by a relative O((ωL + ν)·Δt): for a step, on what is left of the transient
            // (overshoot factor 2) when the comparison window opens at T/2.
            let wr = gains.rate.integral.sqrt();
            let dt = s.loop_interval();
            let residual = match s.rate {
                RateProfile::Step { before, after, at } => {
                    let zeta = gains.rate.proportional / (2.0 * wr);
                    2.0 * (after - before).abs() * (-zeta * wr * (0.5 * t - at).max(0.0)).exp()
                }
                RateProfile::Sinusoid {
                    amplitude,
                    frequency_hz,
                    ..
                } => amplitude.abs() * (1.0 + 2.0 * std::f64::consts::PI * frequency_hz / wr),
                RateProfile::Constant { .. } => 0.0,
            };
            add(
                "loop updated every Δt, closed form in continuous time",
                residual * wr * dt,
            );
        }
        (
            SceneKind::RateStep | SceneKind::SinusoidalRate | SceneKind::LongPrecession,
            Mechanization::WholeAngle { gains, .. },
        ) => {
            let wl = gains.quadrature.integral.sqrt();
            let turn = (2.0 * k * omega_max * t).min(2.0);
            add(
                "damping-asymmetry drift as the orbit turns",
                0.5 * r.delta_inverse_tau.abs() * t * turn,
            );
            add(
                "split through the quadrature loop",
                r.delta_omega.powi(2) / (2.0 * wl) * t,
            );
        }
        (SceneKind::PowerInterrupt, Mechanization::WholeAngle { gains, .. }) => {
            let wl = gains.quadrature.integral.sqrt();
            let length = s.interrupt.map(|i| i.length).unwrap_or(0.0);
            let turn = (2.0 * k * omega_max * t).min(2.0);
            add(
                "damping-asymmetry drift as the orbit turns",
                0.5 * r.delta_inverse_tau.abs() * t * turn,
            );
            add(
                "split through the quadrature loop",
                r.delta_omega.powi(2) / (2.0 * wl) * t,
            );
            add(
                "loop re-acquisition after the interrupt",
                r.delta_omega.powi(2) * length / (2.0 * wl) + r.delta_inverse_tau.abs() * length,
            );
        }
        (SceneKind::RateStep, Mechanization::OpenLoop { .. }) => {
            if matches!(s.rate, RateProfile::Sinusoid { .. }) {
                return None;
            }
            let b = loop_or_readout_bandwidth(s);
            add(
                "back-reaction of the readout on the driven mode",
                sc.rate * (k * omega_max / b).powi(2),
            );
        }
        (SceneKind::Vibration, Mechanization::OpenLoop { .. }) => {
            // The closed form is the steady response; the start transient decays with τy over the
            // first half of the scene, before the comparison window.
            let v = s.vibration?;
            let response = v.peak_force() / (2.0 * r.omega * r.inverse_tau_y().max(1e-300));
            add(
                "vibration start transient",
                response / sc.amplitude * sc.per_angle * (-0.5 * t * r.inverse_tau_y()).exp(),
            );
        }
        _ => return None,
    }
    Some(terms)
}

fn full_terms(s: &Scene, sc: &Scales) -> Vec<ErrorTerm> {
    let r = &s.resonator;
    let wr = s.reference_frequency();
    let h = 2.0 * std::f64::consts::PI / (wr * f64::from(s.steps_per_cycle));
    let n = s.duration / h;
    let k = r.angular_gain;
    // Exponential midpoint rule: local error h³/12·‖[A, Ȧ]‖ + h³/24·‖Ä‖ with ‖[A, Ȧ]‖ ≈ 4ωk|Ω̇|
    // and ‖Ä‖ ≈ 2k|Ω̈|. Summed over the run they telescope as in `frozen_rate_error`: Σ Ω̇·h is at
    // most the rate's excursion and Σ Ω̈·h that of its derivative (each capped by T times its rate).
    let t = s.duration;
    let d_rate = s
        .rate
        .rate_excursion()
        .min(t * s.rate.max_rate_derivative());
    let d_derivative = s
        .rate
        .rate_derivative_excursion()
        .min(t * s.rate.max_rate_second_derivative());
    let magnus = h * h * k * (r.omega * d_rate / 3.0 + d_derivative / 12.0);
    // Each step's propagator is exact to a few ulps; over n steps the phase error adds up linearly.
    let roundoff = 16.0 * n * f64::EPSILON;
    let mut terms = vec![
        ErrorTerm {
            name: "exponential midpoint rule in Ω(t) (order 2)",
            value: magnus * sc.per_relative,
        },
        ErrorTerm {
            name: "roundoff over the steps",
            value: roundoff * sc.per_relative,
        },
    ];
    if let Some(offset) = step_misalignment(s, h) {
        terms.push(ErrorTerm {
            name: "rate step placed on the step grid",
            value: offset * step_sensitivity(s, sc),
        });
    }
    terms
}

/// How far (s) a rate step lies from the nearest boundary of a grid of spacing `h` whose steps
/// sample Ω at their midpoints (a step on a boundary is taken exactly).
fn step_misalignment(s: &Scene, h: f64) -> Option<f64> {
    let RateProfile::Step { at, .. } = s.rate else {
        return None;
    };
    let off = (at / h - (at / h).round()).abs() * h;
    (off > 1e-9 * h).then_some(off)
}

/// Output error per second of timing error of a rate step: an angle k·|ΔΩ|, a rate reading
/// |ΔΩ|·ωL through the loop, no amplitude.
fn step_sensitivity(s: &Scene, sc: &Scales) -> f64 {
    let RateProfile::Step { before, after, .. } = s.rate else {
        return 0.0;
    };
    let jump = (after - before).abs();
    match s.primary() {
        PrimaryOutput::Angle => s.resonator.angular_gain * jump,
        PrimaryOutput::RateEstimate => jump * sc.per_angle * s.resonator.angular_gain,
        PrimaryOutput::Amplitude => 0.0,
    }
}

/// Estimates every fidelity for the scene and picks the cheapest within the accuracy.
pub fn choose(s: &Scene) -> Choice {
    let sc = scales(s);
    let updates = s.updates() as f64;
    let full_steps = updates * f64::from(s.cycles_per_update) * f64::from(s.steps_per_cycle);
    let records = (updates / f64::from(s.updates_per_record)).ceil() + 1.0;
    // Cost in step equivalents: an analytic record is one evaluation, an averaged update a 2×2
    // complex propagation plus the loops (two), a full step one 4×4 propagation; the full model
    // also recomputes its 10×10 exponential (≈ 50 step-equivalents) at every step when Ω varies.
    let full_cost = if s.rate.max_rate_derivative() > 0.0 {
        50.0 * full_steps
    } else {
        full_steps
    };
    let analytic = analytic_terms(s, &sc);
    let estimates = vec![
        ErrorEstimate {
            fidelity: Fidelity::Analytic,
            available: analytic.is_some(),
            terms: analytic.unwrap_or_default(),
            cost: records,
        },
        ErrorEstimate {
            fidelity: Fidelity::Averaged,
            available: true,
            terms: averaged_terms(s, &sc),
            cost: 2.0 * updates,
        },
        ErrorEstimate {
            fidelity: Fidelity::Full,
            available: true,
            terms: full_terms(s, &sc),
            cost: full_cost,
        },
    ];
    let meeting = estimates
        .iter()
        .filter(|e| e.available && e.error() <= s.accuracy)
        .min_by(|a, b| a.cost.total_cmp(&b.cost));
    match meeting {
        Some(e) => Choice {
            picked: e.fidelity,
            accuracy: s.accuracy,
            meets: true,
            estimates: estimates.clone(),
        },
        None => {
            let best = estimates
                .iter()
                .filter(|e| e.available)
                .min_by(|a, b| a.error().total_cmp(&b.error()))
                .map(|e| e.fidelity)
                .unwrap_or(Fidelity::Full);
            Choice {
                picked: best,
                accuracy: s.accuracy,
                meets: false,
                estimates,
            }
        }
    }
}
