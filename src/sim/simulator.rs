//! A simulation run: a scene's stimulus through the 8.3 model equation, sample by sample, with the
//! random drift of one seeded trial.

use super::SimError;
use super::bandwidth::SecondOrder;
use super::flicker::{self, FlickerFilter};
use super::markov_flicker::MarkovFlicker;
use super::noise::{FlickerDesign, RandomDrift};
use super::scene::{Conditions, Scene, Segment, Stimulus};
use crate::model::{Coefficients, Inputs, OperatingPoint, OutputType, Term};

/// Most samples one record may have (2^40: about 3.5 years at 10 kHz).
pub const MAX_SAMPLES: usize = 1 << 40;

/// How quantization enters a simulated record.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantization {
    /// Only as the Q coefficient's white angle noise (if Q is given): the standard's statistical model.
    WhiteAngleNoise,
    /// Also round the output word to whole LSB: a digital rate word is rounded sample by sample
    /// (its error is a white *rate* error of variance LSB²/12, i.e. angle random walk, not Q); a
    /// whole-angle or pulse output accumulates the exact angle and emits the whole LSB crossed, the
    /// residue carried, so the angle error stays within one LSB (this is the case Q = LSB/√12 models).
    OutputWord,
}

/// How the bias instability (flicker) term is generated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FlickerMethod {
    /// The default for every scene: a multirate sum of Markov processes whose exact Allan
    /// deviation is within 0.1 % of 0.664·B from m = 16 to the record's largest cluster size,
    /// at under one normal deviate per sample ([`super::markov_flicker`]).
    MarkovSum,
    /// Kasdin's fractional differencing: a true 1/f spectrum down to 1/(L·Δt) and the aliased 1/f
    /// variance at short τ (for PSD work and m < 16), its plateau within 1 % for 8 ≤ m ≤ L/64, at
    /// two FFTs of 2L points per L samples ([`super::flicker`]).
    Kasdin,
}

impl FlickerMethod {
    /// The method's name as the command line spells it.
    pub fn name(self) -> &'static str {
        match self {
            FlickerMethod::MarkovSum => "markov",
            FlickerMethod::Kasdin => "kasdin",
        }
    }
}

/// One simulated sample (SI, temperatures in °C).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Time from the start of the record (s).
    pub time_s: f64,
    /// The indicated rate: the output converted with the nominal scale factor (rad/s).
    pub rate: f64,
    /// The raw output (V, LSB, Hz or LSB per interval).
    pub output: f64,
    /// The true input rate along the IRA (rad/s).
    pub true_rate: f64,
    /// The table rate (rad/s).
    pub table_rate: f64,
    /// Temperature (°C).
    pub temperature_c: f64,
    /// Specific force along the IRA (m/s²).
    pub accel_ms2: f64,
    /// The segment index (0-based).
    pub segment: u32,
    /// The misalignment position (0 or 90), where the scene has one.
    pub position: Option<u16>,
    /// The table rate direction (`+`, `-`), where the table turns at a constant rate.
    pub direction: Option<char>,
}

/// A simulation ready to run: coefficients reduced to the terms the scene excites.
pub struct Simulation {
    coefficients: Coefficients,
    conditions: Conditions,
    scene: Scene,
    segments: Vec<(Segment, usize)>,
    sample_rate: f64,
    quantization: Quantization,
    modeled: Vec<Term>,
    bandwidth: bool,
    /// The random drift passes through the bandwidth model (the drift scene of a band-limited gyro).
    filtered_drift: bool,
    turn_on: bool,
    harmonics: bool,
    /// The flicker generator, planned once for every trial (when B is given).
    flicker: Option<FlickerDesign>,
}

/// The stimulus at five points of every segment (at 13 %, 32 %, 51 %, 70 % and 89 % of it), enough
/// to see what it excites: each component is a constant plus sinusoids of the table angle, and five
/// unevenly spaced points of a turn cannot all fall on its zeros unless the component is zero.
fn probes(segments: &[(Segment, usize)], conditions: &Conditions) -> Vec<Stimulus> {
    let mut out = Vec::new();
    for (s, _) in segments {
        for k in 0..5 {
            out.push(s.stimulus(s.duration * (0.13 + 0.19 * k as f64), conditions));
        }
    }
    out
}

/// `v` turned by the rotation vector `r` (axis r/|r|, angle |r|): Rodrigues' formula
/// v·cos θ + (k × v)·sin θ + k·(k·v)·(1 − cos θ).
fn rotate(v: [f64; 3], r: [f64; 3]) -> [f64; 3] {
    let angle = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
    if angle == 0.0 {
        return v;
    }
    let k = r.map(|c| c / angle);
    let (sin, cos) = angle.sin_cos();
    let cross = [
        k[1] * v[2] - k[2] * v[1],
        k[2] * v[0] - k[0] * v[2],
        k[0] * v[1] - k[1] * v[0],
    ];
    let along = (k[0] * v[0] + k[1] * v[1] + k[2] * v[2]) * (1.0 - cos);
    [0, 1, 2].map(|i| v[i] * cos + cross[i] * sin + k[i] * along)
}

impl Simulation {
    /// Builds a simulation of `scene` for a device with `coefficients`, sampled at `sample_rate` Hz.
    pub fn new(
        coefficients: &Coefficients,
        scene: &Scene,
        conditions: &Conditions,
        sample_rate: f64,
        quantization: Quantization,
    ) -> Result<Simulation, SimError> {
        Simulation::misaligned(
            coefficients,
            scene,
            conditions,
            sample_rate,
            quantization,
            [0.0; 3],
        )
    }

    /// Like [`Simulation::new`], with the test fixture turned from its stated mounting by the
    /// rotation vector `rotation` (rad, in ENU): the mounting error within the orientation tolerance
    /// of a setup (12.11.3.1). Every axis of every segment's table base turns by it (Rodrigues'
    /// rotation formula), so the gyro senses the earth rate and gravity of the turned mounting.
    pub fn misaligned(
        coefficients: &Coefficients,
        scene: &Scene,
        conditions: &Conditions,
        sample_rate: f64,
        quantization: Quantization,
        rotation: [f64; 3],
    ) -> Result<Simulation, SimError> {
        Simulation::planned(
            coefficients,
            scene,
            conditions,
            sample_rate,
            quantization,
            rotation,
            None,
        )
    }

    /// A simulation of `coefficients` in `scene` under `conditions` at this one's sample rate and
    /// quantization, reusing this one's flicker generator where the record has as many samples (the
    /// generator's plan depends on the record length alone): a Part II test repeated at other set
    /// points (12.9.3.2) without planning the generator again.
    pub fn alike(
        &self,
        coefficients: &Coefficients,
        scene: &Scene,
        conditions: &Conditions,
    ) -> Result<Simulation, SimError> {
        Simulation::planned(
            coefficients,
            scene,
            conditions,
            self.sample_rate,
            self.quantization,
            [0.0; 3],
            Some(self),
        )
    }

    fn planned(
        coefficients: &Coefficients,
        scene: &Scene,
        conditions: &Conditions,
        sample_rate: f64,
        quantization: Quantization,
        rotation: [f64; 3],
        plan: Option<&Simulation>,
    ) -> Result<Simulation, SimError> {
        coefficients.validate()?;
        if !rotation.iter().all(|v| v.is_finite()) {
            return Err(SimError::Invalid {
                what: "the mounting error must be finite",
            });
        }
        if !(sample_rate.is_finite() && sample_rate > 0.0) {
            return Err(SimError::SampleRate { found: sample_rate });
        }
        if !(conditions.latitude.is_finite()
            && conditions.gravity.is_finite()
            && conditions.reference_temperature_c.is_finite()
            && conditions.temperature_c.is_finite())
        {
            return Err(SimError::Invalid {
                what: "the latitude, gravity and temperatures must be finite",
            });
        }
        if quantization == Quantization::OutputWord {
            let name = match coefficients.output {
                OutputType::Analog => Some("analog"),
                OutputType::Frequency => Some("frequency"),
                OutputType::Ratiometric { .. } => Some("ratiometric"),
                OutputType::Rate => Some("ideal rate"),
                OutputType::Digital | OutputType::WholeAngle { .. } => None,
            };
            if let Some(output) = name {
                return Err(SimError::NoOutputWord { output });
            }
        }
        let segments: Vec<(Segment, usize)> = scene
            .segments(conditions)?
            .into_iter()
            .map(|mut s| {
                s.table = s.table.map(|axis| rotate(axis, rotation));
                let n = (s.duration * sample_rate).round();
                (s, n)
            })
            .map(|(s, n)| {
                if n.is_finite() && n <= MAX_SAMPLES as f64 {
                    Ok((s, n as usize))
                } else {
                    Err(SimError::Invalid {
                        what: "a record may have at most 2^40 samples (duration × sample rate)",
                    })
                }
            })
            .collect::<Result<_, _>>()?;
        if segments.iter().map(|s| s.1).sum::<usize>() > MAX_SAMPLES {
            return Err(SimError::Invalid {
                what: "a record may have at most 2^40 samples (duration × sample rate)",
            });
        }
        if segments.iter().all(|s| s.1 == 0) {
            return Err(SimError::Empty);
        }
        let probe = probes(&segments, conditions);
        let any = |f: &dyn Fn(&Stimulus) -> bool| probe.iter().any(f);
        let delta_t = any(&|s| s.temperature_c != conditions.reference_temperature_c);
        let temperature_rate = any(&|s| s.temperature_rate != 0.0);
        let accel = |i: usize| any(&|s| s.acceleration[i] != 0.0);
        let rate_x = any(&|s| s.omega[1] != 0.0);
        let rate_y = any(&|s| s.omega[2] != 0.0);
        let rate_i = any(&|s| s.omega[0] != 0.0);

        let mut c = coefficients.clone();
        let mut modeled = vec![Term::InputRate];
        let keep = |given: bool, excited: bool, term: Term, modeled: &mut Vec<Term>| {
            let on = given && excited;
            if on {
                modeled.push(term);
            }
            on
        };
        if !keep(
            c.misalignment_y != 0.0,
            rate_x,
            Term::CrossAxisX,
            &mut modeled,
        ) {
            c.misalignment_y = 0.0;
        }
        if !keep(
            c.misalignment_x != 0.0,
            rate_y,
            Term::CrossAxisY,
            &mut modeled,
        ) {
            c.misalignment_x = 0.0;
        }
        keep(c.bias != 0.0, true, Term::Bias, &mut modeled);
        let harmonics = keep(
            !c.bias_harmonics.is_empty() && matches!(c.output, OutputType::WholeAngle { .. }),
            rate_i,
            Term::BiasHarmonics,
            &mut modeled,
        );
        if !harmonics {
            c.bias_harmonics.clear();
        }
        keep(!c.noise.is_empty(), true, Term::RandomDrift, &mut modeled);
        if !keep(
            c.drift_temperature != 0.0,
            delta_t,
            Term::Temperature,
            &mut modeled,
        ) {
            c.drift_temperature = 0.0;
        }
        // No scene imposes a temperature gradient or vibration: those terms are never excited.
        c.drift_temperature_gradient = 0.0;
        c.vibration = Default::default();
        if !keep(
            c.drift_temperature_rate != 0.0,
            temperature_rate,
            Term::TemperatureRate,
            &mut modeled,
        ) {
            c.drift_temperature_rate = 0.0;
        }
        for (i, (da, sa)) in c
            .drift_acceleration
            .iter_mut()
            .zip(c.scale_factor_acceleration.iter_mut())
            .enumerate()
        {
            if !accel(i) {
                *da = 0.0;
                *sa = 0.0;
            }
        }
        keep(
            c.drift_acceleration.iter().any(|v| *v != 0.0),
            true,
            Term::Acceleration,
            &mut modeled,
        );
        let turn_on = keep(
            c.turn_on.is_some(),
            matches!(scene, Scene::TurnOn { .. }),
            Term::TurnOn,
            &mut modeled,
        );
        // The scale factor terms multiply the input: excited when there is any input rate.
        keep(
            c.scale_factor_error != 0.0,
            true,
            Term::ScaleFactorError,
            &mut modeled,
        );
        if !keep(
            c.scale_factor_temperature != 0.0,
            delta_t,
            Term::ScaleFactorTemperature,
            &mut modeled,
        ) {
            c.scale_factor_temperature = 0.0;
        }
        keep(
            c.scale_factor_acceleration.iter().any(|v| *v != 0.0),
            true,
            Term::ScaleFactorAcceleration,
            &mut modeled,
        );
        // Asymmetry and nonlinearity are measured by rate-table tests; a static run's earth rate
        // would not show them.
        let rate_table = matches!(
            scene,
            Scene::ScaleFactor { .. }
                | Scene::Misalignment { .. }
                | Scene::TurnOn { .. }
                | Scene::TransferFunction { .. }
        );
        if !keep(
            c.scale_factor_asymmetry != 0.0,
            rate_table,
            Term::ScaleFactorAsymmetry,
            &mut modeled,
        ) {
            c.scale_factor_asymmetry = 0.0;
        }
        if !keep(
            c.scale_factor_nonlinearity != 0.0,
            rate_table,
            Term::ScaleFactorNonlinearity,
            &mut modeled,
        ) {
            c.scale_factor_nonlinearity = 0.0;
        }
        let bandwidth = c.bandwidth.is_some() && matches!(scene, Scene::TransferFunction { .. });
        // 5.3.11: the sensor's own noise leaves through the same dynamics as its rate signal, so a
        // drift run of a band-limited gyro sees its random drift low-pass filtered
        let filtered_drift =
            c.bandwidth.is_some() && !c.noise.is_empty() && matches!(scene, Scene::Drift { .. });
        let samples: usize = segments.iter().map(|s| s.1).sum();
        let planned = plan
            .filter(|p| p.samples() == samples)
            .and_then(|p| p.flicker.clone());
        let flicker = if c.noise.b > 0.0 {
            Some(match planned {
                Some(design) => design,
                None => FlickerDesign::MarkovSum(MarkovFlicker::for_record(samples)?),
            })
        } else {
            None
        };
        Ok(Simulation {
            flicker,
            coefficients: c,
            conditions: conditions.clone(),
            scene: scene.clone(),
            segments,
            sample_rate,
            quantization,
            modeled,
            bandwidth,
            filtered_drift,
            turn_on,
            harmonics,
        })
    }

    /// Generates the flicker term by `method` (the default is [`FlickerMethod::MarkovSum`]); Kasdin's
    /// filter has the record length rounded up to a power of two as its length.
    pub fn with_flicker(mut self, method: FlickerMethod) -> Result<Simulation, SimError> {
        if self.flicker.is_some() {
            let samples = self.samples();
            self.flicker = Some(match method {
                FlickerMethod::MarkovSum => {
                    FlickerDesign::MarkovSum(MarkovFlicker::for_record(samples)?)
                }
                FlickerMethod::Kasdin => {
                    FlickerDesign::Kasdin(FlickerFilter::new(flicker::filter_length(samples))?)
                }
            });
        }
        Ok(self)
    }

    /// Generates the flicker term by Kasdin's filter with `length` taps (a power of two): shorter is
    /// faster (cost ∝ log L per sample) and narrows the τ range of the plateau to m ≤ L/64 (see
    /// [`super::flicker`]).
    pub fn with_flicker_filter_length(mut self, length: usize) -> Result<Simulation, SimError> {
        if self.flicker.is_some() {
            self.flicker = Some(FlickerDesign::Kasdin(FlickerFilter::new(length)?));
        }
        Ok(self)
    }

    /// How the flicker term is generated, when B is modeled.
    pub fn flicker_method(&self) -> Option<FlickerMethod> {
        self.flicker.as_ref().map(|f| match f {
            FlickerDesign::Kasdin(_) => FlickerMethod::Kasdin,
            FlickerDesign::MarkovSum(_) => FlickerMethod::MarkovSum,
        })
    }

    /// The flicker generator's plateau: the cluster sizes m (τ = m/sample rate) over which its
    /// exact Allan deviation is within its stated tolerance of 0.664·B (0.1 % for the Markov sum,
    /// 1 % for Kasdin's filter).
    pub fn flicker_plateau(&self) -> Option<(usize, usize)> {
        self.flicker.as_ref().map(|f| match f {
            FlickerDesign::Kasdin(filter) => flicker::plateau_range(filter.length()),
            FlickerDesign::MarkovSum(sum) => sum.range(),
        })
    }

    /// The terms of 8.3 this simulation models, in the order of 8.3.
    pub fn modeled(&self) -> &[Term] {
        &self.modeled
    }

    /// True when the bandwidth model is applied: to the input (12.15), or to the random drift of
    /// a drift run (5.3.11).
    pub fn models_bandwidth(&self) -> bool {
        self.bandwidth || self.filtered_drift
    }

    /// The scene.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The coefficients actually used (the given ones with unexcited terms removed).
    pub fn coefficients(&self) -> &Coefficients {
        &self.coefficients
    }

    /// The number of samples: the sum over segments of round(duration × sample rate).
    pub fn samples(&self) -> usize {
        self.segments.iter().map(|s| s.1).sum()
    }

    /// Runs trial `trial` of seed `seed`, handing the samples to `sink` in chunks of at most
    /// `chunk` samples, in order. The record does not depend on `chunk`.
    pub fn run<E>(
        &self,
        seed: u64,
        trial: u64,
        chunk: usize,
        mut sink: impl FnMut(&[Sample]) -> Result<(), E>,
    ) -> Result<(), RunError<E>> {
        let chunk = chunk.max(1);
        let dt = 1.0 / self.sample_rate;
        let c = &self.coefficients;
        let mut drift = RandomDrift::new(&c.noise, dt, self.flicker.as_ref(), seed, trial)
            .map_err(RunError::Sim)?;
        let mut dr = vec![0.0; chunk];
        let mut out: Vec<Sample> = Vec::with_capacity(chunk);
        let mut global = 0usize;
        let mut carried_total = 0.0f64;
        let mut emitted_total = 0.0f64;
        let mut pickoff = 0.0f64;
        let mut filter: Option<SecondOrder> = None;
        let mut drift_filter = match (self.filtered_drift, &c.bandwidth) {
            (true, Some(bw)) => Some(SecondOrder::new(bw, dt, 0.0)),
            _ => None,
        };
        // The simulated supply of a ratiometric output is at its reference voltage: no Part II scene
        // varies it.
        let mut x = Inputs {
            supply_voltage: match c.output {
                OutputType::Ratiometric {
                    reference_voltage, ..
                } => Some(reference_voltage),
                _ => None,
            },
            ..Inputs::default()
        };
        let sim_err = |e: crate::model::ModelError| RunError::Sim(e.into());
        for (index, (segment, n)) in self.segments.iter().enumerate() {
            // A constant stretch (static, constant temperature, no time-dependent terms) evaluates the
            // model once; each sample then only adds its DR: output = (deterministic + DR)·gain.
            let fixed =
                (segment.is_constant() && !self.harmonics && !self.turn_on && !self.bandwidth)
                    .then(|| {
                        let s = segment.stimulus(0.0, &self.conditions);
                        self.set_stimulus(&mut x, &s);
                        c.operating_point(&x).map(|op| (s, op))
                    })
                    .transpose()
                    .map_err(sim_err)?;
            let direction = segment.direction();
            let sample = |time_s: f64, output: f64, s: &Stimulus, op: &OperatingPoint| Sample {
                time_s,
                rate: output * op.rate_per_output,
                output,
                true_rate: s.omega[0],
                table_rate: s.table_rate,
                temperature_c: s.temperature_c,
                accel_ms2: s.acceleration[0],
                segment: index as u32,
                position: segment.position,
                direction,
            };
            let mut i = 0usize;
            while i < *n {
                let take = chunk.min(n - i);
                dr[..take].iter_mut().for_each(|v| *v = 0.0);
                drift.add_to(&mut dr[..take]).map_err(RunError::Sim)?;
                if let Some(f) = &mut drift_filter {
                    // each sample held over its interval
                    for v in &mut dr[..take] {
                        f.step(*v, *v);
                        *v = f.output();
                    }
                }
                out.clear();
                if let (Some((s, op)), false) =
                    (&fixed, self.quantization == Quantization::OutputWord)
                {
                    // the common case in one tight loop: a constant stretch, no output word
                    out.extend(dr[..take].iter().enumerate().map(|(k, random)| {
                        sample((global + k) as f64 * dt, op.output(*random), s, op)
                    }));
                    sink(&out).map_err(RunError::Sink)?;
                    i += take;
                    global += take;
                    continue;
                }
                for (k, random) in dr[..take].iter().enumerate() {
                    let time_s = (global + k) as f64 * dt;
                    let (s, op, powered) = match &fixed {
                        Some((s, op)) => (*s, *op, true),
                        None => {
                            let local = (i + k) as f64 * dt;
                            let s = segment.stimulus(local, &self.conditions);
                            self.set_stimulus(&mut x, &s);
                            x.pickoff_angle = pickoff;
                            if self.harmonics {
                                pickoff += s.omega[0] * dt;
                            }
                            if let (true, Some(bw)) = (self.bandwidth, &c.bandwidth) {
                                let next = segment.stimulus(local + dt, &self.conditions).omega[0];
                                let f = filter
                                    .get_or_insert_with(|| SecondOrder::new(bw, dt, s.omega[0]));
                                x.omega[0] = f.output();
                                f.step(s.omega[0], next);
                            }
                            let mut powered = true;
                            if let (true, Some(t)) = (self.turn_on, &c.turn_on) {
                                powered = time_s >= t.turn_on_time;
                                x.turn_on_drift = t.bias_step
                                    * (-(time_s - t.turn_on_time) / t.time_constant).exp();
                            }
                            (s, c.operating_point(&x).map_err(sim_err)?, powered)
                        }
                    };
                    let mut output = if powered { op.output(*random) } else { 0.0 };
                    if self.quantization == Quantization::OutputWord {
                        output = match c.output {
                            OutputType::WholeAngle { .. } => {
                                carried_total += output;
                                let total = carried_total.round();
                                let word = total - emitted_total;
                                emitted_total = total;
                                word
                            }
                            _ => output.round(),
                        };
                    }
                    out.push(sample(time_s, output, &s, &op));
                }
                sink(&out).map_err(RunError::Sink)?;
                i += take;
                global += take;
            }
        }
        Ok(())
    }

    fn set_stimulus(&self, x: &mut Inputs, s: &Stimulus) {
        x.omega = s.omega;
        x.acceleration = s.acceleration;
        x.delta_temperature = s.temperature_c - self.conditions.reference_temperature_c;
        x.temperature_rate = s.temperature_rate;
    }

    /// The indicated rates (rad/s) of trial `trial` of seed `seed`.
    pub fn rates(&self, seed: u64, trial: u64) -> Result<Vec<f64>, SimError> {
        let mut rates = Vec::new();
        self.run(seed, trial, 4096, |chunk| {
            rates.extend(chunk.iter().map(|s| s.rate));
            Ok::<(), std::convert::Infallible>(())
        })
        .map_err(|e| match e {
            RunError::Sim(e) => e,
            RunError::Sink(never) => match never {},
        })?;
        Ok(rates)
    }
}

/// A failure of a run: the simulation's own, or the sink's.
#[derive(Debug)]
pub enum RunError<E> {
    /// The simulation failed.
    Sim(SimError),
    /// The sink failed (e.g. a write error).
    Sink(E),
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::NoiseCoefficients;
    use crate::sim::Orientation;

    fn record(sim: &Simulation) -> Vec<Sample> {
        let mut out = Vec::new();
        sim.run(3, 7, 256, |chunk| {
            out.extend_from_slice(chunk);
            Ok::<(), std::convert::Infallible>(())
        })
        .map_err(|_| ())
        .unwrap();
        out
    }

    #[test]
    fn alike_gives_the_record_new_gives() {
        let mut c = Coefficients::ideal(OutputType::Rate, 1.0);
        c.noise = NoiseCoefficients {
            n: 1e-4,
            b: 1e-5,
            ..NoiseCoefficients::default()
        };
        c.scale_factor_temperature = 1e-5;
        let at = |temperature_c| Conditions {
            temperature_c,
            ..Conditions::default()
        };
        let scene = |duration| Scene::Drift {
            orientation: Orientation::IraUp,
            duration,
        };
        let template = Simulation::new(
            &c,
            &scene(100.0),
            &at(25.0),
            10.0,
            Quantization::WhiteAngleNoise,
        )
        .unwrap();
        // Another temperature, the same length: the reused flicker plan is the one new() makes.
        // Another length: alike plans its own.
        for (duration, temperature) in [(100.0, 60.0), (250.0, -10.0)] {
            let fresh = Simulation::new(
                &c,
                &scene(duration),
                &at(temperature),
                10.0,
                Quantization::WhiteAngleNoise,
            )
            .unwrap();
            let alike = template
                .alike(&c, &scene(duration), &at(temperature))
                .unwrap();
            assert_eq!(alike.modeled(), fresh.modeled());
            assert_eq!(record(&alike), record(&fresh));
        }
    }
}
