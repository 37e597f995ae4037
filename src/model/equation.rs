//! 8.3 Model equation: forward evaluation, term contributions and the inverse.

use super::{Coefficients, Inputs, ModelError, OutputType};

/// One term of the 8.3 model equation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Term {
    /// ωIRA, the input rate along the IRA (part of I).
    InputRate,
    /// ωXRA·sinΘY (part of I).
    CrossAxisX,
    /// −ωYRA·sinΘX (part of I).
    CrossAxisY,
    /// DF, the bias.
    Bias,
    /// The harmonics of DF in pickoff angle (whole angle mode).
    BiasHarmonics,
    /// DR, the random drift.
    RandomDrift,
    /// DT·ΔT.
    Temperature,
    /// D∇T·∇T.
    TemperatureGradient,
    /// DṪ·Ṫ.
    TemperatureRate,
    /// Dc·aVR.
    Coning,
    /// DΔF·aVΔF.
    DifferenceFrequency,
    /// DD·aVD.
    DriveFrequency,
    /// DP·aVP.
    PickoffFrequency,
    /// DSR·aVSR.
    StructuralResonance,
    /// Da·a, summed over the three axes.
    Acceleration,
    /// DRI·aVOF·(ωXRA + ωYRA).
    CrossAxisVibration,
    /// DRBB·aVBB, scaled by √(mission time) or √(bandwidth).
    Broadband,
    /// The turn-on bias transient (12.5; an "other sensitivity" of 8.3).
    TurnOn,
    /// εK0, the scale factor error at nominal conditions.
    ScaleFactorError,
    /// εT·ΔT.
    ScaleFactorTemperature,
    /// Sa·a, summed over the three axes.
    ScaleFactorAcceleration,
    /// ±asymmetry/2 (sign of the input).
    ScaleFactorAsymmetry,
    /// nonlinearity·I².
    ScaleFactorNonlinearity,
}

impl Term {
    /// The term as 8.3 writes it.
    pub fn symbol(self) -> &'static str {
        match self {
            Term::InputRate => "ωIRA",
            Term::CrossAxisX => "ωXRA·sinΘY",
            Term::CrossAxisY => "−ωYRA·sinΘX",
            Term::Bias => "DF",
            Term::BiasHarmonics => "DF(θpickoff)",
            Term::RandomDrift => "DR",
            Term::Temperature => "DT·ΔT",
            Term::TemperatureGradient => "D∇T·∇T",
            Term::TemperatureRate => "DṪ·Ṫ",
            Term::Coning => "Dc·aVR",
            Term::DifferenceFrequency => "DΔF·aVΔF",
            Term::DriveFrequency => "DD·aVD",
            Term::PickoffFrequency => "DP·aVP",
            Term::StructuralResonance => "DSR·aVSR",
            Term::Acceleration => "Da·a",
            Term::CrossAxisVibration => "DRI·aVOF·(ωXRA+ωYRA)",
            Term::Broadband => "DRBB·aVBB",
            Term::TurnOn => "turn-on transient",
            Term::ScaleFactorError => "εK0",
            Term::ScaleFactorTemperature => "εT·ΔT",
            Term::ScaleFactorAcceleration => "Sa·a",
            Term::ScaleFactorAsymmetry => "scale factor asymmetry",
            Term::ScaleFactorNonlinearity => "scale factor nonlinearity",
        }
    }

    /// True for the terms of εK (dimensionless fractions); false for the rate terms of I + D (rad/s).
    pub fn is_scale_factor(self) -> bool {
        matches!(
            self,
            Term::ScaleFactorError
                | Term::ScaleFactorTemperature
                | Term::ScaleFactorAcceleration
                | Term::ScaleFactorAsymmetry
                | Term::ScaleFactorNonlinearity
        )
    }
}

/// One term's value: rad/s for a term of I + D, a fraction for a term of εK.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contribution {
    /// The term.
    pub term: Term,
    /// Its value in SI.
    pub value: f64,
}

/// The model equation at one operating point with DR left open (see
/// [`Coefficients::operating_point`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OperatingPoint {
    /// The sum of every rate term of I + D except DR (rad/s).
    pub deterministic: f64,
    /// Output per rad/s of I + D: the form's S0 factor over 1 + εK.
    pub gain: f64,
    /// Indicated rate per unit of output (nominal scale factor only).
    pub rate_per_output: f64,
}

impl OperatingPoint {
    /// The output for a random drift `dr` (rad/s).
    #[inline]
    pub fn output(&self, dr: f64) -> f64 {
        (self.deterministic + dr) * self.gain
    }
}

/// The result of one forward evaluation.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// The output in the output type's unit (V, LSB, Hz, LSB per Δt), before any rounding.
    pub output: f64,
    /// The indicated rate: the output converted with the nominal scale factor (rad/s).
    pub indicated_rate: f64,
    /// The non-zero terms, in the order of 8.3.
    pub terms: Vec<Contribution>,
}

const RATE_TERMS: usize = 18;
const SCALE_FACTOR_TERMS: usize = 5;

impl Coefficients {
    /// The terms of `I + D` (8.3), rad/s.
    fn rate_terms(&self, x: &Inputs) -> [(Term, f64); RATE_TERMS] {
        let v = &self.vibration;
        let harmonics: f64 = self
            .bias_harmonics
            .iter()
            .map(|h| {
                let a = f64::from(h.order) * x.pickoff_angle;
                h.sine * a.sin() + h.cosine * a.cos()
            })
            .sum();
        let da = &self.drift_acceleration;
        let a = &x.acceleration;
        [
            (Term::InputRate, x.omega[0]),
            (Term::CrossAxisX, x.omega[1] * self.misalignment_y.sin()),
            (Term::CrossAxisY, -x.omega[2] * self.misalignment_x.sin()),
            (Term::Bias, self.bias),
            (Term::BiasHarmonics, harmonics),
            (Term::RandomDrift, x.random_drift),
            (
                Term::Temperature,
                self.drift_temperature * x.delta_temperature,
            ),
            (
                Term::TemperatureGradient,
                self.drift_temperature_gradient * x.temperature_gradient,
            ),
            (
                Term::TemperatureRate,
                self.drift_temperature_rate * x.temperature_rate,
            ),
            (Term::Coning, v.coning * x.vibration.resonance),
            (
                Term::DifferenceFrequency,
                v.difference_frequency * x.vibration.difference_frequency,
            ),
            (Term::DriveFrequency, v.drive * x.vibration.drive),
            (Term::PickoffFrequency, v.pickoff * x.vibration.pickoff),
            (
                Term::StructuralResonance,
                v.structural_resonance * x.vibration.structural_resonance,
            ),
            (
                Term::Acceleration,
                da[0] * a[0] + da[1] * a[1] + da[2] * a[2],
            ),
            (
                Term::CrossAxisVibration,
                v.cross_axis * x.vibration.operating_frequency * (x.omega[1] + x.omega[2]),
            ),
            (
                Term::Broadband,
                v.broadband * x.vibration.broadband * x.broadband_scaling.factor(),
            ),
            (Term::TurnOn, x.turn_on_drift),
        ]
    }

    /// D of 8.3 with every rate at zero: the sum of the rate terms that depend on no rate (the
    /// worst case adds I and the cross-axis vibration term, which do).
    pub(crate) fn drift_without_rates(&self, x: &Inputs) -> f64 {
        let mut still = x.clone();
        still.omega = [0.0; 3];
        self.rate_terms(&still).iter().map(|t| t.1).sum()
    }

    /// 1 + εK0 + εT·ΔT + Sa·a: the part of 1 + εK (8.3) that depends on no rate.
    pub(crate) fn scale_factor_without_rates(&self, x: &Inputs) -> f64 {
        let terms = self.scale_factor_terms(x, 0.0);
        1.0 + terms[0].1 + terms[1].1 + terms[2].1
    }

    /// The indicated rate per unit of `[I + D][1 + εK]⁻¹`: 1 for every form but the ratiometric,
    /// whose `[1 + Kr·(Vref/Vp)]` the nominal scale factor does not remove.
    pub(crate) fn form_gain(&self, x: &Inputs) -> Result<f64, ModelError> {
        Ok(self.rate_per_output(x)? * self.output_per_rate(x)?)
    }

    /// The inertial input I = ωIRA + ωXRA·sinΘY − ωYRA·sinΘX (8.3).
    pub(crate) fn inertial_input(&self, x: &Inputs) -> f64 {
        x.omega[0] + x.omega[1] * self.misalignment_y.sin() - x.omega[2] * self.misalignment_x.sin()
    }

    /// The terms of εK = εK0 + εT·ΔT + Sa·a (8.3) and the asymmetry and nonlinearity terms, as
    /// fractions, at inertial input `i`.
    fn scale_factor_terms(&self, x: &Inputs, i: f64) -> [(Term, f64); SCALE_FACTOR_TERMS] {
        let sa = &self.scale_factor_acceleration;
        let a = &x.acceleration;
        let sign = if i > 0.0 {
            0.5
        } else if i < 0.0 {
            -0.5
        } else {
            0.0
        };
        [
            (Term::ScaleFactorError, self.scale_factor_error),
            (
                Term::ScaleFactorTemperature,
                self.scale_factor_temperature * x.delta_temperature,
            ),
            (
                Term::ScaleFactorAcceleration,
                sa[0] * a[0] + sa[1] * a[1] + sa[2] * a[2],
            ),
            (
                Term::ScaleFactorAsymmetry,
                self.scale_factor_asymmetry * sign,
            ),
            (
                Term::ScaleFactorNonlinearity,
                self.scale_factor_nonlinearity * i * i,
            ),
        ]
    }

    /// The factor `S0·output = rate_equivalent` of each form, i.e. the output per unit of
    /// `[I + D][1 + εK]⁻¹` (for the ratiometric form, including its `[1 + Kr·(Vref/Vp)]`).
    fn output_per_rate(&self, x: &Inputs) -> Result<f64, ModelError> {
        Ok(match self.output {
            OutputType::Analog | OutputType::Digital | OutputType::Frequency | OutputType::Rate => {
                1.0 / self.s0
            }
            OutputType::Ratiometric {
                reference_voltage,
                kr,
            } => {
                let ratio = reference_voltage / self.supply_voltage(x)?;
                (1.0 + kr * ratio) / (self.s0 * ratio)
            }
            OutputType::WholeAngle { interval } => interval / self.s0,
        })
    }

    fn supply_voltage(&self, x: &Inputs) -> Result<f64, ModelError> {
        let vp = x.supply_voltage.ok_or(ModelError::Missing {
            what: "Vp, the supply voltage of a ratiometric output",
        })?;
        if vp.is_finite() && vp > 0.0 {
            Ok(vp)
        } else {
            Err(ModelError::NotPositive {
                what: "Vp, the supply voltage",
                value: vp,
            })
        }
    }

    /// The parts of 8.3 at an operating point that do not depend on the random drift DR:
    /// `output = (deterministic + DR)·gain`. The simulator evaluates this once per constant stretch
    /// of a scene and then only adds DR, which is where the throughput comes from.
    pub fn operating_point(&self, x: &Inputs) -> Result<OperatingPoint, ModelError> {
        let deterministic: f64 = self
            .rate_terms(x)
            .iter()
            .filter(|t| t.0 != Term::RandomDrift)
            .map(|t| t.1)
            .sum();
        let eps: f64 = self
            .scale_factor_terms(x, self.inertial_input(x))
            .iter()
            .map(|t| t.1)
            .sum();
        let denominator = 1.0 + eps;
        if denominator <= 0.0 || !denominator.is_finite() {
            return Err(ModelError::ScaleFactorCollapsed { epsilon: eps });
        }
        Ok(OperatingPoint {
            deterministic,
            gain: self.output_per_rate(x)? / denominator,
            rate_per_output: self.rate_per_output(x)?,
        })
    }

    /// 8.3: the output for the inputs `x`, in the output type's unit, before any rounding of an
    /// output word: `[I + D][1 + εK]⁻¹` divided by the form's S0 factor.
    pub fn output(&self, x: &Inputs) -> Result<f64, ModelError> {
        Ok(self.operating_point(x)?.output(x.random_drift))
    }

    /// 8.3: the output and each non-zero term's contribution.
    pub fn evaluate(&self, x: &Inputs) -> Result<Evaluation, ModelError> {
        let output = self.output(x)?;
        let terms = self
            .rate_terms(x)
            .into_iter()
            .chain(self.scale_factor_terms(x, self.inertial_input(x)))
            .filter(|t| t.1 != 0.0)
            .map(|(term, value)| Contribution { term, value })
            .collect();
        Ok(Evaluation {
            output,
            indicated_rate: self.indicated_rate(output, x)?,
            terms,
        })
    }

    /// The indicated rate: an output converted with the nominal scale factor alone (rad/s), the
    /// left-hand side of the 8.3 form divided by the ratiometric `[1 + Kr·(Vref/Vp)]` being unknown to
    /// the user and therefore not removed.
    pub fn indicated_rate(&self, output: f64, x: &Inputs) -> Result<f64, ModelError> {
        Ok(output * self.rate_per_output(x)?)
    }

    /// The nominal conversion from output to indicated rate (the inverse of the form's S0 factor,
    /// without εK): S0, S0·(Vref/Vp) or S0/Δt.
    fn rate_per_output(&self, x: &Inputs) -> Result<f64, ModelError> {
        Ok(match self.output {
            OutputType::Ratiometric {
                reference_voltage, ..
            } => self.s0 * (reference_voltage / self.supply_voltage(x)?),
            OutputType::WholeAngle { interval } => self.s0 / interval,
            _ => self.s0,
        })
    }

    /// The inverse of 8.3: the rate estimate ωIRA from an output, given every other input
    /// (`x.omega[0]` is ignored). The equation is solved exactly when εK does not depend on the input;
    /// with asymmetry or nonlinearity it is solved by fixed-point iteration on
    /// `I = y·(1 + εK(I)) − D`, which contracts while `|2·y·nonlinearity·I| < 1`.
    pub fn rate_estimate(&self, output: f64, x: &Inputs) -> Result<f64, ModelError> {
        let y = output / self.output_per_rate(x)?;
        let mut probe = x.clone();
        probe.omega[0] = 0.0;
        // D: the rate terms other than I, evaluated with ωIRA = 0 (none of them depends on ωIRA).
        let d: f64 = self
            .rate_terms(&probe)
            .iter()
            .filter(|t| !matches!(t.0, Term::InputRate | Term::CrossAxisX | Term::CrossAxisY))
            .map(|t| t.1)
            .sum();
        let eps = |i: f64| -> f64 { self.scale_factor_terms(x, i).iter().map(|t| t.1).sum() };
        let mut i = y * (1.0 + eps(y)) - d;
        if self.scale_factor_asymmetry != 0.0 || self.scale_factor_nonlinearity != 0.0 {
            let mut converged = false;
            for _ in 0..200 {
                let next = y * (1.0 + eps(i)) - d;
                let change = (next - i).abs();
                i = next;
                if change <= 4.0 * f64::EPSILON * i.abs().max(d.abs()).max(y.abs()) {
                    converged = true;
                    break;
                }
            }
            if !converged || !i.is_finite() {
                return Err(ModelError::InverseDiverged { output });
            }
        }
        Ok(i - x.omega[1] * self.misalignment_y.sin() + x.omega[2] * self.misalignment_x.sin())
    }
}
