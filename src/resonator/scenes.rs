//! Scenes: what the resonator is put through (run-down, rate step, sinusoidal rate, long precession,
//! power interrupt, vibration), run at a chosen fidelity or at the cheapest one whose estimated
//! error meets the scene's accuracy (`fidelity`).

use std::fmt;

use super::analytic;
use super::averaged::AveragedModel;
use super::envelope::{C, CVec2, Pendulum};
use super::fidelity::{self, Choice, Fidelity};
use super::full::FullModel;
use super::mechanization::{Controller, Mechanization};
use super::parameters::Resonator;
use super::plant::Plant;
use super::stimulus::{RateProfile, Vibration};

/// The scenes of the resonator simulator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SceneKind {
    /// 5.3.8 / 12.14: loops off at t = 0, free decay of the vibration.
    RunDown,
    /// A step of input rate: the output's step response.
    RateStep,
    /// 5.3.11 / 12.15: a sinusoidal input rate for the transfer function.
    SinusoidalRate,
    /// Whole-angle precession under a constant rate for a long time (B.1).
    LongPrecession,
    /// 5.3.7.3 / 12.13.3: the loops' power interrupted for a while.
    PowerInterrupt,
    /// Linear vibration through the mass unbalance, at the drive or the difference frequency.
    Vibration,
}

impl SceneKind {
    /// Every scene, in command-line order.
    pub const ALL: [SceneKind; 6] = [
        SceneKind::RunDown,
        SceneKind::RateStep,
        SceneKind::SinusoidalRate,
        SceneKind::LongPrecession,
        SceneKind::PowerInterrupt,
        SceneKind::Vibration,
    ];

    /// The command-line name.
    pub fn name(&self) -> &'static str {
        match self {
            SceneKind::RunDown => "run-down",
            SceneKind::RateStep => "rate-step",
            SceneKind::SinusoidalRate => "sinusoidal-rate",
            SceneKind::LongPrecession => "long-precession",
            SceneKind::PowerInterrupt => "power-interrupt",
            SceneKind::Vibration => "vibration",
        }
    }
}

/// Which output a scene is judged on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PrimaryOutput {
    /// The vibration amplitude √(a² + q²) (m): the orbit's energy amplitude, which the split only
    /// moves between a and q.
    Amplitude,
    /// The pendulum angle θ (rad).
    Angle,
    /// The rate estimate Ω̂ (rad/s).
    RateEstimate,
}

impl PrimaryOutput {
    pub fn name(&self) -> &'static str {
        match self {
            PrimaryOutput::Amplitude => "vibration amplitude √(a² + q²) (m)",
            PrimaryOutput::Angle => "pendulum angle θ (rad)",
            PrimaryOutput::RateEstimate => "rate estimate Ω̂ (rad/s)",
        }
    }
}

/// A power interrupt: the loops' forces off from `start` for `length` (s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interrupt {
    pub start: f64,
    pub length: f64,
}

/// A scene fully stated in SI units.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub kind: SceneKind,
    pub resonator: Resonator,
    pub mechanization: Mechanization,
    pub rate: RateProfile,
    /// Simulated time, s.
    pub duration: f64,
    /// θ0, the pendulum angle at t = 0, rad.
    pub initial_angle: f64,
    pub interrupt: Option<Interrupt>,
    pub vibration: Option<Vibration>,
    /// Reference cycles per loop update (the loop interval is this many periods 2π/ωr).
    pub cycles_per_update: u32,
    /// Integration steps per reference cycle of the full model.
    pub steps_per_cycle: u32,
    /// Loop updates per output record.
    pub updates_per_record: u32,
    /// The accuracy the scene needs on its primary output, in that output's SI unit.
    pub accuracy: f64,
}

/// Why a scene cannot run.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneError {
    /// The scene does not apply to this mechanization.
    WrongMechanization {
        scene: &'static str,
        mechanization: &'static str,
        needs: &'static str,
    },
    /// The fidelity has no closed form for this scene.
    NoClosedForm {
        scene: &'static str,
        mechanization: &'static str,
    },
    /// A setting is outside its domain.
    OutOfRange {
        name: &'static str,
        value: f64,
        expected: &'static str,
    },
    /// The run would take more steps than the limit.
    TooLong { steps: f64, limit: f64 },
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SceneError::WrongMechanization {
                scene,
                mechanization,
                needs,
            } => write!(
                f,
                "the {scene} scene needs the {needs} mechanization; it cannot run {mechanization}"
            ),
            SceneError::NoClosedForm {
                scene,
                mechanization,
            } => write!(
                f,
                "Annex B gives no closed form for the {scene} scene in {mechanization}; use the \
                 averaged or full fidelity"
            ),
            SceneError::OutOfRange {
                name,
                value,
                expected,
            } => {
                write!(f, "the {name} is {value}, but it must be {expected}")
            }
            SceneError::TooLong { steps, limit } => write!(
                f,
                "this run needs {steps:.3e} integration steps, more than the limit of {limit:.0e}; \
                 shorten it or use a cheaper fidelity"
            ),
        }
    }
}

impl std::error::Error for SceneError {}

/// One output record.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Record {
    /// t, s.
    pub time: f64,
    /// The demodulated envelope in the reference frame (cx − i·sx, cy − i·sy).
    pub envelope: CVec2,
    /// The pendulum variables of that envelope.
    pub pendulum: Pendulum,
    /// Ω̂ (rad/s) where the mechanization gives one.
    pub rate_estimate: Option<f64>,
}

/// The result of running a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    pub fidelity: Fidelity,
    pub records: Vec<Record>,
    /// Integration steps (loop updates for the averaged model, output records for the analytic).
    pub steps: u64,
}

/// The most integration steps (or loop updates) one run may take: about a minute of wall time.
pub const STEP_LIMIT: f64 = 2e9;
/// The most output records one run may keep in memory.
pub const RECORD_LIMIT: f64 = 1e7;

impl Scene {
    /// The scene's primary output.
    pub fn primary(&self) -> PrimaryOutput {
        match (self.kind, self.mechanization) {
            (SceneKind::RunDown, _) => PrimaryOutput::Amplitude,
            (_, Mechanization::WholeAngle { .. }) => PrimaryOutput::Angle,
            _ => PrimaryOutput::RateEstimate,
        }
    }

    /// The reference frequency ωr, rad/s.
    pub fn reference_frequency(&self) -> f64 {
        self.mechanization.reference_frequency(&self.resonator)
    }

    /// The loop interval, s.
    pub fn loop_interval(&self) -> f64 {
        f64::from(self.cycles_per_update) * 2.0 * std::f64::consts::PI / self.reference_frequency()
    }

    /// The number of loop updates the scene takes.
    pub fn updates(&self) -> u64 {
        (self.duration / self.loop_interval()).round().max(1.0) as u64
    }

    /// The amplitude the scene starts with (m).
    pub fn amplitude(&self) -> f64 {
        self.initial_envelope()[0]
            .norm()
            .hypot(self.initial_envelope()[1].norm())
    }

    /// Checks the scene's settings against its mechanization.
    pub fn validate(&self) -> Result<(), SceneError> {
        let positive = |name: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(SceneError::OutOfRange {
                    name,
                    value: v,
                    expected: "a finite number greater than zero",
                })
            }
        };
        positive("duration", self.duration)?;
        positive("accuracy", self.accuracy)?;
        if self.cycles_per_update == 0
            || self.steps_per_cycle < 4
            || !self.steps_per_cycle.is_multiple_of(4)
            || self.updates_per_record == 0
        {
            return Err(SceneError::OutOfRange {
                name: "cycles per update / steps per cycle / updates per record",
                value: 0.0,
                expected: "at least 1, a multiple of 4 and at least 1",
            });
        }
        if let Mechanization::ForceRebalance { gains, .. }
        | Mechanization::WholeAngle { gains, .. } = self.mechanization
        {
            // The PI loops are updated every Δt; ωL·Δt must stay well inside the discrete loop's
            // stability region (about 2 for Kp·Δt) for the loop to behave like its design.
            let fastest = [gains.phase, gains.amplitude, gains.quadrature, gains.rate]
                .iter()
                .map(|g| g.proportional.max(g.integral.abs().sqrt()))
                .fold(0.0, f64::max);
            let product = fastest * self.loop_interval();
            if !(product.is_finite() && product <= 0.5) {
                return Err(SceneError::OutOfRange {
                    name: "loop gain × loop interval (Kp·Δt)",
                    value: product,
                    expected: "at most 0.5: lower the loop bandwidth or update the loops more often",
                });
            }
        }
        match (self.kind, self.interrupt, self.vibration) {
            (SceneKind::PowerInterrupt, None, _) | (SceneKind::Vibration, _, None) => {
                return Err(SceneError::OutOfRange {
                    name: "power interrupt or vibration of the scene",
                    value: 0.0,
                    expected: "given for the power-interrupt and vibration scenes",
                });
            }
            (SceneKind::PowerInterrupt, Some(i), _) => {
                positive("power interrupt length", i.length)?;
                if !(i.start.is_finite() && i.start >= 0.0) {
                    return Err(SceneError::OutOfRange {
                        name: "power interrupt start",
                        value: i.start,
                        expected: "zero or later",
                    });
                }
            }
            _ => {}
        }
        let records = self.updates() as f64 / f64::from(self.updates_per_record);
        if self.updates() as f64 > STEP_LIMIT || records > RECORD_LIMIT {
            return Err(SceneError::TooLong {
                steps: self.updates() as f64,
                limit: STEP_LIMIT,
            });
        }
        let needs = match self.kind {
            SceneKind::LongPrecession | SceneKind::PowerInterrupt => Some("whole-angle"),
            _ => None,
        };
        if let Some(needs) = needs
            && !matches!(self.mechanization, Mechanization::WholeAngle { .. })
        {
            return Err(SceneError::WrongMechanization {
                scene: self.kind.name(),
                mechanization: self.mechanization.name(),
                needs,
            });
        }
        Ok(())
    }

    /// The envelope at t = 0 (reference frame = nominal frame at t = 0): a steady pendulum of the set
    /// amplitude at θ0 for the closed loops, the exact steady forced response in open loop.
    pub fn initial_envelope(&self) -> CVec2 {
        match self.mechanization {
            // The rebalance loop holds the orbit on the x axis; θ0 applies to the whole angle.
            Mechanization::ForceRebalance { amplitude, .. } => Pendulum {
                a: amplitude,
                q: 0.0,
                theta: 0.0,
                phase: 0.0,
            }
            .envelope(),
            Mechanization::WholeAngle { amplitude, .. } => Pendulum {
                a: amplitude,
                q: 0.0,
                theta: self.initial_angle,
                phase: 0.0,
            }
            .envelope(),
            Mechanization::OpenLoop {
                forcing_frequency,
                force,
            } => {
                let f = [C::new(0.0, force), C::new(0.0, 0.0)];
                analytic::harmonic_response(
                    &self.resonator,
                    forcing_frequency,
                    self.rate.rate(0.0),
                    &f,
                )
                .unwrap_or(f)
            }
        }
    }

    /// Estimates each fidelity's error and cost and picks the cheapest that meets the accuracy.
    pub fn choose(&self) -> Choice {
        fidelity::choose(self)
    }

    /// Runs the scene at `fidelity`.
    pub fn run(&self, fidelity: Fidelity) -> Result<Run, SceneError> {
        self.validate()?;
        match fidelity {
            Fidelity::Analytic => self.run_analytic(),
            Fidelity::Averaged => {
                let plant = AveragedModel::new(
                    self.resonator,
                    self.reference_frequency(),
                    self.rate,
                    self.vibration,
                    self.initial_envelope(),
                );
                Ok(self.run_plant(plant, Fidelity::Averaged))
            }
            Fidelity::Full => {
                let steps = self.updates() as f64
                    * f64::from(self.cycles_per_update)
                    * f64::from(self.steps_per_cycle);
                if steps > STEP_LIMIT {
                    return Err(SceneError::TooLong {
                        steps,
                        limit: STEP_LIMIT,
                    });
                }
                let plant = FullModel::new(
                    self.resonator,
                    self.reference_frequency(),
                    self.rate,
                    self.vibration,
                    self.initial_envelope(),
                    self.steps_per_cycle,
                );
                Ok(self.run_plant(plant, Fidelity::Full))
            }
        }
    }

    fn powered(&self, t: f64) -> bool {
        match (self.kind, self.interrupt) {
            (SceneKind::RunDown, _) => false,
            (_, Some(i)) => !(t >= i.start && t < i.start + i.length),
            _ => true,
        }
    }

    fn run_plant(&self, mut plant: impl Plant, fidelity: Fidelity) -> Run {
        let mut ctl = Controller::new(self.mechanization, &self.resonator);
        let z0 = self.initial_envelope();
        ctl.preset(&self.resonator, &z0, self.rate.rate(0.0));
        let dt = self.loop_interval();
        let open_loop = OpenLoopReadout::new(self);
        let mut records = Vec::new();
        let updates = self.updates();
        for j in 0..updates {
            let t = j as f64 * dt;
            ctl.set_powered(self.powered(t));
            let z = plant.envelope();
            let out = ctl.update(&z, dt);
            if j % u64::from(self.updates_per_record) == 0 {
                records.push(self.record(t, &mut ctl, &z, out.rate_estimate, open_loop.as_ref()));
            }
            plant.advance(dt, &out.force);
        }
        let z = plant.envelope();
        let estimate = match self.mechanization {
            Mechanization::ForceRebalance { .. } => ctl.update(&z, 0.0).rate_estimate,
            _ => None,
        };
        records.push(self.record(
            updates as f64 * dt,
            &mut ctl,
            &z,
            estimate,
            open_loop.as_ref(),
        ));
        Run {
            fidelity,
            records,
            steps: plant.steps(),
        }
    }

    fn record(
        &self,
        t: f64,
        ctl: &mut Controller,
        z_nominal: &CVec2,
        estimate: Option<f64>,
        open_loop: Option<&OpenLoopReadout>,
    ) -> Record {
        let pendulum = ctl.pendulum(z_nominal);
        let envelope = ctl.to_reference(z_nominal);
        let rate_estimate = match open_loop {
            Some(o) => Some(o.estimate(&envelope)),
            None => estimate,
        };
        Record {
            time: t,
            envelope,
            pendulum,
            rate_estimate,
        }
    }

    /// The output record times of a run (the same for every fidelity).
    pub fn record_times(&self) -> Vec<f64> {
        let dt = self.loop_interval();
        let updates = self.updates();
        let mut times: Vec<f64> = (0..updates)
            .step_by(self.updates_per_record as usize)
            .map(|j| j as f64 * dt)
            .collect();
        times.push(updates as f64 * dt);
        times
    }

    fn run_analytic(&self) -> Result<Run, SceneError> {
        let r = &self.resonator;
        let times = self.record_times();
        let theta0 = self.initial_angle;
        let no_form = SceneError::NoClosedForm {
            scene: self.kind.name(),
            mechanization: self.mechanization.name(),
        };
        let pendulum_record = |t: f64, a: f64, theta: f64, estimate: Option<f64>| {
            let p = Pendulum {
                a,
                q: 0.0,
                theta,
                phase: 0.0,
            };
            Record {
                time: t,
                envelope: p.envelope(),
                pendulum: p,
                rate_estimate: estimate,
            }
        };
        let records: Vec<Record> = match (self.kind, self.mechanization) {
            (SceneKind::RunDown, _) => {
                let a0 = self.amplitude();
                let p0 = Pendulum::from_envelope(&self.initial_envelope(), theta0);
                times
                    .iter()
                    .map(|&t| {
                        let theta = analytic::precession_angle(r, p0.theta, &self.rate, t);
                        pendulum_record(
                            t,
                            analytic::free_decay_amplitude(r, a0, p0.theta, t),
                            theta,
                            None,
                        )
                    })
                    .collect()
            }
            (
                SceneKind::RateStep | SceneKind::SinusoidalRate,
                Mechanization::ForceRebalance { amplitude, gains },
            ) => {
                let substep = 0.01 / gains.rate.integral.sqrt().max(1e-300);
                let est =
                    analytic::force_rebalance_response(r, &gains.rate, &self.rate, &times, substep);
                let bias = analytic::force_rebalance_bias(r);
                times
                    .iter()
                    .zip(est)
                    .map(|(&t, e)| pendulum_record(t, amplitude, 0.0, Some(e + bias)))
                    .collect()
            }
            (
                SceneKind::RateStep | SceneKind::SinusoidalRate | SceneKind::LongPrecession,
                Mechanization::WholeAngle { amplitude, .. },
            ) => times
                .iter()
                .map(|&t| {
                    let theta = analytic::precession_angle(r, theta0, &self.rate, t)
                        + analytic::damping_drift(r, theta0) * t;
                    pendulum_record(t, amplitude, theta, None)
                })
                .collect(),
            (SceneKind::PowerInterrupt, Mechanization::WholeAngle { amplitude, .. }) => {
                let i = self.interrupt.ok_or(no_form.clone())?;
                // 5.3.7.3: the free run over the interrupt, from the angle reached at its start.
                let th_i = analytic::precession_angle(r, theta0, &self.rate, i.start);
                let jump = super::products::power_interrupt_angle_error(
                    r,
                    th_i,
                    self.rate.rate(i.start),
                    i.length,
                )
                .map_err(|_| SceneError::OutOfRange {
                    name: "power interrupt length",
                    value: i.length,
                    expected: "a finite number greater than zero",
                })?;
                times
                    .iter()
                    .map(|&t| {
                        let mut theta = analytic::precession_angle(r, theta0, &self.rate, t)
                            + analytic::damping_drift(r, theta0) * t;
                        if t >= i.start + i.length {
                            theta += jump - analytic::damping_drift(r, theta0) * i.length;
                        }
                        pendulum_record(t, amplitude, theta, None)
                    })
                    .collect()
            }
            (
                SceneKind::RateStep,
                Mechanization::OpenLoop {
                    forcing_frequency, ..
                },
            ) => {
                let o = OpenLoopReadout::new(self).ok_or(no_form.clone())?;
                let (before, after, at) = match self.rate {
                    RateProfile::Step { before, after, at } => (before, after, at),
                    RateProfile::Constant { rate } => (rate, rate, 0.0),
                    RateProfile::Sinusoid { .. } => return Err(no_form),
                };
                times
                    .iter()
                    .map(|&t| {
                        let frac = if t < at {
                            C::new(0.0, 0.0)
                        } else {
                            analytic::open_loop_step_fraction(r, forcing_frequency, t - at)
                        };
                        // Output of the readout demodulator: the steady part plus the step's share.
                        let y = o.zy_at_rest
                            + o.dzy_drate * (C::new(before, 0.0) + frac * (after - before));
                        let z = [o.zx, y];
                        Record {
                            time: t,
                            envelope: z,
                            pendulum: Pendulum::from_envelope(&z, theta0),
                            rate_estimate: Some(o.estimate(&z)),
                        }
                    })
                    .collect()
            }
            (
                SceneKind::Vibration,
                Mechanization::OpenLoop {
                    forcing_frequency, ..
                },
            ) => {
                let o = OpenLoopReadout::new(self).ok_or(no_form.clone())?;
                let v = self.vibration.ok_or(no_form.clone())?;
                let rate = self.rate.rate(0.0);
                let nu = v.angular_frequency();
                let resp = analytic::harmonic_response(r, nu, rate, &v.force).ok_or(no_form)?;
                let drive = self.initial_envelope();
                times
                    .iter()
                    .map(|&t| {
                        let e = analytic::harmonic_envelope(&resp, nu, forcing_frequency, t);
                        let z = [drive[0] + e[0], drive[1] + e[1]];
                        Record {
                            time: t,
                            envelope: z,
                            pendulum: Pendulum::from_envelope(&z, theta0),
                            rate_estimate: Some(o.estimate(&z)),
                        }
                    })
                    .collect()
            }
            _ => return Err(no_form),
        };
        let steps = records.len() as u64;
        Ok(Run {
            fidelity: Fidelity::Analytic,
            records,
            steps,
        })
    }

    /// The primary output of a record.
    pub fn primary_value(&self, rec: &Record) -> f64 {
        match self.primary() {
            PrimaryOutput::Amplitude => rec.pendulum.a.hypot(rec.pendulum.q),
            PrimaryOutput::Angle => rec.pendulum.theta,
            PrimaryOutput::RateEstimate => rec.rate_estimate.unwrap_or(f64::NAN),
        }
    }

    /// The error of `run` against `reference` on the primary output: the largest difference over
    /// the records in the second half of the scene (the first half lets start-up transients pass).
    pub fn error_against(&self, run: &Run, reference: &Run) -> f64 {
        run.records
            .iter()
            .zip(&reference.records)
            .filter(|(a, _)| a.time >= 0.5 * self.duration)
            .map(|(a, b)| (self.primary_value(a) - self.primary_value(b)).abs())
            .fold(0.0, f64::max)
    }
}

/// The open-loop readout (B.24): the y envelope demodulated at the phase of its response to rate,
/// scaled by its sensitivity, so Ω̂ = Re(ū·Zy)/|∂Zy/∂Ω| (the split's quadrature is rejected).
struct OpenLoopReadout {
    zx: C,
    zy_at_rest: C,
    dzy_drate: C,
}

impl OpenLoopReadout {
    fn new(scene: &Scene) -> Option<OpenLoopReadout> {
        let Mechanization::OpenLoop {
            forcing_frequency,
            force,
        } = scene.mechanization
        else {
            return None;
        };
        let f = [C::new(0.0, force), C::new(0.0, 0.0)];
        let r = &scene.resonator;
        let at_rest = analytic::harmonic_response(r, forcing_frequency, 0.0, &f)?;
        // The response is linear in Ω to first order; a central difference over ±h has relative
        // error (h·k/ω)² ≈ 1e-12 with h = 1e-6·ω/k.
        let h = 1e-6 * r.omega / r.angular_gain;
        let plus = analytic::harmonic_response(r, forcing_frequency, h, &f)?;
        let minus = analytic::harmonic_response(r, forcing_frequency, -h, &f)?;
        Some(OpenLoopReadout {
            zx: at_rest[0],
            zy_at_rest: at_rest[1],
            dzy_drate: (plus[1] - minus[1]) / (2.0 * h),
        })
    }

    fn estimate(&self, z: &CVec2) -> f64 {
        let n = self.dzy_drate.norm();
        (self.dzy_drate.conj() * z[1]).re / (n * n)
    }
}
