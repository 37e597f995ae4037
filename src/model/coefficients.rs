//! The coefficients of the 8.3 model equation, in SI.

use super::ModelError;

/// The output type, which picks the form of the 8.3 model equation.
///
/// Each variant fixes what `S0` relates: the rate-equivalent `S0·output` is the left-hand side of the
/// equation. `S0` is always in SI per output unit: (rad/s)/V, (rad/s)/LSB, (rad/s)/Hz, or rad/LSB for
/// the whole-angle form.
#[derive(Clone, Debug, PartialEq)]
pub enum OutputType {
    /// 8.3, analog output (force-rebalance or open loop): `S0·Vo = [I + D][1 + εK]⁻¹`, Vo in V.
    Analog,
    /// 8.3, digital output: `S0·Vd = [I + D][1 + εK]⁻¹`, Vd in LSB of a rate word.
    Digital,
    /// 8.3, frequency output: `S0·F = [I + D][1 + εK]⁻¹`, F in Hz.
    Frequency,
    /// 8.3, ratiometric output: `S0·(Vref/Vp)·Vo = [I + D][1 + εK]⁻¹[1 + Kr·(Vref/Vp)]`.
    /// The supply voltage Vp is an input ([`super::Inputs::supply_voltage`]).
    Ratiometric {
        /// Vref, the supply voltage at which the nominal scale factor is determined (V).
        reference_voltage: f64,
        /// Kr, the ratiometric error coefficient (dimensionless), applied as 8.3 writes it.
        kr: f64,
    },
    /// 8.3, whole angle mode: `S0·(Δθpickoff/Δt) = [I + D][1 + εK]⁻¹`, S0 in rad/LSB and the output
    /// the pickoff angle change Δθpickoff in LSB over the data interval Δt.
    ///
    /// An incremental-angle (pulse) output uses this form too: each pulse is a fixed angle, so S0 is
    /// the angle per pulse and the output the number of pulses in Δt. The frequency form would instead
    /// describe the pulse *rate* in Hz; the two agree (S0_frequency = S0_angle) only when the pulse
    /// count is divided by Δt, and the count per interval is what such a device delivers and what 12.9.3.1
    /// records ("the delta angle recorded over one sample interval"), so the angle form is the one
    /// that keeps the output's unit.
    WholeAngle {
        /// Δt, the time between output data words (s).
        interval: f64,
    },
    /// Not an 8.3 form: an ideal rate output whose value is the model's rate itself (S0 = 1,
    /// dimensionless), for simulations given noise coefficients but no output stage.
    Rate,
}

impl OutputType {
    /// The output type named in a command line or specification: `analog`, `digital`, `frequency`,
    /// `ratiometric`, `whole-angle`, `incremental-angle` (the whole-angle form, see
    /// [`OutputType::WholeAngle`]) or `rate`. The parameters of the ratiometric and angle forms are
    /// filled from `reference_voltage`, `kr` and `interval`.
    pub fn from_name(
        name: &str,
        reference_voltage: Option<f64>,
        kr: f64,
        interval: f64,
    ) -> Result<OutputType, ModelError> {
        match name {
            "analog" => Ok(OutputType::Analog),
            "digital" => Ok(OutputType::Digital),
            "frequency" => Ok(OutputType::Frequency),
            "ratiometric" => Ok(OutputType::Ratiometric {
                reference_voltage: reference_voltage.ok_or(ModelError::Missing {
                    what: "Vref, the reference voltage of a ratiometric output",
                })?,
                kr,
            }),
            "whole-angle" | "incremental-angle" => Ok(OutputType::WholeAngle { interval }),
            "rate" => Ok(OutputType::Rate),
            _ => Err(ModelError::UnknownOutputType {
                found: name.to_string(),
            }),
        }
    }

    /// The name of the output's own unit, for column headers: V, LSB, Hz, or none for [`OutputType::Rate`].
    pub fn output_unit(&self) -> Option<&'static str> {
        match self {
            OutputType::Analog | OutputType::Ratiometric { .. } => Some("V"),
            OutputType::Digital | OutputType::WholeAngle { .. } => Some("LSB"),
            OutputType::Frequency => Some("Hz"),
            OutputType::Rate => None,
        }
    }
}

/// A harmonic of the whole-angle bias as a function of pickoff angle (8.3, whole angle mode):
/// `DF(θ) = DF + sine·sin(order·θ) + cosine·cos(order·θ)`, amplitudes in rad/s.
#[derive(Clone, Debug, PartialEq)]
pub struct AngleHarmonic {
    /// The harmonic number (1, 2, 4, …).
    pub order: u32,
    /// Amplitude of the sine term (rad/s).
    pub sine: f64,
    /// Amplitude of the cosine term (rad/s).
    pub cosine: f64,
}

/// The vibration sensitivities of the environmentally sensitive drift E (8.3), each in
/// (rad/s) per ((m/s²)²/Hz) of the corresponding vibration level, except `cross_axis` (DRI, per
/// ((m/s²)²/Hz), multiplied by a rate) and `broadband` (DRBB, whose product with aVBB is scaled by
/// √(mission time) or √(bandwidth), see [`super::BroadbandScaling`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VibrationSensitivities {
    /// Dc, vibration-induced coning around a resonance (aVR).
    pub coning: f64,
    /// DΔF, random vibration around the difference frequency (aVΔF), open loop.
    pub difference_frequency: f64,
    /// DD, random vibration around the drive frequency (aVD), open loop.
    pub drive: f64,
    /// DP, random vibration around the pickoff frequency (aVP), open loop.
    pub pickoff: f64,
    /// DSR, random vibration around a structural resonance (aVSR).
    pub structural_resonance: f64,
    /// DRI, cross-axis vibration around the operating frequency (aVOF) with a rate about an axis
    /// orthogonal to the IA: `DRI·aVOF·(ωXRA + ωYRA)`.
    pub cross_axis: f64,
    /// DRBB, broadband vibration (aVBB) with pickoff asymmetry.
    pub broadband: f64,
}

/// First-order Gauss–Markov (correlated) drift: two-sided PSD `(qc·Tc)²/(1 + (2πf·Tc)²)`, so its
/// variance is `qc²·Tc/2` (IEEE Std 952-1997 Annex C, correlated noise, referred to by 12.11.4.1.2).
#[derive(Clone, Debug, PartialEq)]
pub struct Markov {
    /// qc, the noise amplitude (rad/s/√s).
    pub qc: f64,
    /// Tc, the correlation time (s).
    pub tc: f64,
}

/// The random drift coefficients of DR = DRN + DRB + DRK + DRR + DRM + DRQ (8.3), in SI.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NoiseCoefficients {
    /// N, angle random walk (rad/√s).
    pub n: f64,
    /// B, bias instability (rad/s).
    pub b: f64,
    /// K, rate random walk (rad/s/√s).
    pub k: f64,
    /// R, rate ramp (rad/s²).
    pub r: f64,
    /// Q, angle quantization noise (rad).
    pub q: f64,
    /// DRM, Markov noise terms.
    pub markov: Vec<Markov>,
}

impl NoiseCoefficients {
    /// True when no random drift term is given.
    pub fn is_empty(&self) -> bool {
        self.n == 0.0
            && self.b == 0.0
            && self.k == 0.0
            && self.r == 0.0
            && self.q == 0.0
            && self.markov.is_empty()
    }

    /// The symbols of the Allan-variance coefficients that are given, in the order N, B, K, R, Q.
    pub fn given_symbols(&self) -> Vec<&'static str> {
        [
            ("N", self.n),
            ("B", self.b),
            ("K", self.k),
            ("R", self.r),
            ("Q", self.q),
        ]
        .into_iter()
        .filter(|(_, v)| *v > 0.0)
        .map(|(s, _)| s)
        .collect()
    }
}

/// The dynamic response of the gyro to input rate, used by the transfer function test (12.15):
/// a second-order low pass `ωn²/(s² + 2ζωn·s + ωn²)`. Not an 8.3 term; 12.15 measures it.
#[derive(Clone, Debug, PartialEq)]
pub struct Bandwidth {
    /// Natural frequency fn (Hz).
    pub natural_frequency: f64,
    /// Damping ratio ζ.
    pub damping: f64,
}

/// The start-up behaviour measured by the turn-on time test (12.5), one of the "other sensitivities"
/// 8.3 allows: no usable output before `turn_on_time`, then a bias transient
/// `bias_step·e^(−(t − turn_on_time)/time_constant)` that settles to DF.
#[derive(Clone, Debug, PartialEq)]
pub struct TurnOnTransient {
    /// Time from the application of power to the first usable output (s).
    pub turn_on_time: f64,
    /// Initial bias excess at the turn-on time (rad/s).
    pub bias_step: f64,
    /// Settling time constant of the bias excess (s).
    pub time_constant: f64,
}

/// The coefficients of the 8.3 model equation, in SI. A zero coefficient is a term that is not given.
#[derive(Clone, Debug, PartialEq)]
pub struct Coefficients {
    /// The output type (picks the form of the equation).
    pub output: OutputType,
    /// S0, the nominal scale factor, in SI per output unit (see [`OutputType`]).
    pub s0: f64,
    /// DF, the bias (rad/s).
    pub bias: f64,
    /// Harmonics of DF in pickoff angle (whole angle mode only).
    pub bias_harmonics: Vec<AngleHarmonic>,
    /// ΘX, misalignment of the IA about the XRA (rad).
    pub misalignment_x: f64,
    /// ΘY, misalignment of the IA about the YRA (rad).
    pub misalignment_y: f64,
    /// εK0, scale factor error at nominal conditions (fraction; 8.3 writes it in ppm).
    pub scale_factor_error: f64,
    /// εT, scale factor temperature sensitivity (1/K).
    pub scale_factor_temperature: f64,
    /// Sa, scale factor acceleration sensitivity along IRA, XRA, YRA (1/(m/s²)).
    pub scale_factor_acceleration: [f64; 3],
    /// Scale factor asymmetry (5.3.2.1.2, measured by 12.9.4.2.2), an "other" term of εK:
    /// `+asymmetry/2` for positive and `−asymmetry/2` for negative input, so the positive and
    /// negative rates per output S0(1 + εK ± asymmetry/2) differ by `asymmetry` relative to S0, and
    /// by `asymmetry/(1 + εK)` relative to their mean as 5.3.2.1.2 measures it (fraction).
    pub scale_factor_asymmetry: f64,
    /// Quadratic scale factor nonlinearity (5.3.2.1.1, measured by 12.9.4.2.1), an "other" term of εK:
    /// `nonlinearity·I²` (1/(rad/s)²).
    pub scale_factor_nonlinearity: f64,
    /// DT, drift rate temperature sensitivity ((rad/s)/K).
    pub drift_temperature: f64,
    /// D∇T, drift rate temperature gradient sensitivity ((rad/s)/(K/m)).
    pub drift_temperature_gradient: f64,
    /// DṪ, drift rate sensitivity to the time rate of change of temperature ((rad/s)/(K/s)).
    pub drift_temperature_rate: f64,
    /// Da, drift rate acceleration sensitivity along IRA, XRA, YRA ((rad/s)/(m/s²)).
    pub drift_acceleration: [f64; 3],
    /// The vibration sensitivities of E.
    pub vibration: VibrationSensitivities,
    /// The random drift coefficients of DR.
    pub noise: NoiseCoefficients,
    /// The gyro's dynamic response (12.15), if given.
    pub bandwidth: Option<Bandwidth>,
    /// The turn-on transient (12.5), if given.
    pub turn_on: Option<TurnOnTransient>,
}

impl Coefficients {
    /// Coefficients of an ideal gyro with the given output type and nominal scale factor: every error
    /// term zero.
    pub fn ideal(output: OutputType, s0: f64) -> Coefficients {
        Coefficients {
            output,
            s0,
            bias: 0.0,
            bias_harmonics: Vec::new(),
            misalignment_x: 0.0,
            misalignment_y: 0.0,
            scale_factor_error: 0.0,
            scale_factor_temperature: 0.0,
            scale_factor_acceleration: [0.0; 3],
            scale_factor_asymmetry: 0.0,
            scale_factor_nonlinearity: 0.0,
            drift_temperature: 0.0,
            drift_temperature_gradient: 0.0,
            drift_temperature_rate: 0.0,
            drift_acceleration: [0.0; 3],
            vibration: VibrationSensitivities::default(),
            noise: NoiseCoefficients::default(),
            bandwidth: None,
            turn_on: None,
        }
    }

    /// Checks what the equation needs: a finite, non-zero S0, finite coefficients, positive Δt, Vref
    /// and Markov correlation times, a positive bandwidth.
    pub fn validate(&self) -> Result<(), ModelError> {
        let finite = |name: &'static str, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(ModelError::NotFinite {
                    what: name,
                    value: v,
                })
            }
        };
        let positive = |name: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(ModelError::NotPositive {
                    what: name,
                    value: v,
                })
            }
        };
        if !(self.s0.is_finite() && self.s0 != 0.0) {
            return Err(ModelError::NotPositive {
                what: "S0, the nominal scale factor",
                value: self.s0,
            });
        }
        match self.output {
            OutputType::Ratiometric {
                reference_voltage,
                kr,
            } => {
                positive("Vref, the ratiometric reference voltage", reference_voltage)?;
                finite("Kr, the ratiometric error coefficient", kr)?;
            }
            OutputType::WholeAngle { interval } => {
                positive("Δt, the time between output data words", interval)?;
            }
            _ => {}
        }
        for (name, v) in [
            ("DF", self.bias),
            ("ΘX", self.misalignment_x),
            ("ΘY", self.misalignment_y),
            ("εK0", self.scale_factor_error),
            ("εT", self.scale_factor_temperature),
            ("scale factor asymmetry", self.scale_factor_asymmetry),
            ("scale factor nonlinearity", self.scale_factor_nonlinearity),
            ("DT", self.drift_temperature),
            ("D∇T", self.drift_temperature_gradient),
            ("DṪ", self.drift_temperature_rate),
            ("Dc", self.vibration.coning),
            ("DΔF", self.vibration.difference_frequency),
            ("DD", self.vibration.drive),
            ("DP", self.vibration.pickoff),
            ("DSR", self.vibration.structural_resonance),
            ("DRI", self.vibration.cross_axis),
            ("DRBB", self.vibration.broadband),
            ("R", self.noise.r),
        ] {
            finite(name, v)?;
        }
        for v in self
            .scale_factor_acceleration
            .iter()
            .chain(&self.drift_acceleration)
        {
            finite("an acceleration sensitivity (Sa or Da)", *v)?;
        }
        for h in &self.bias_harmonics {
            finite("a bias harmonic amplitude", h.sine)?;
            finite("a bias harmonic amplitude", h.cosine)?;
        }
        for (name, v) in [
            ("N", self.noise.n),
            ("B", self.noise.b),
            ("K", self.noise.k),
            ("Q", self.noise.q),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ModelError::Negative {
                    what: name,
                    value: v,
                });
            }
        }
        for m in &self.noise.markov {
            if !(m.qc.is_finite() && m.qc >= 0.0) {
                return Err(ModelError::Negative {
                    what: "qc, the Markov noise amplitude",
                    value: m.qc,
                });
            }
            positive("Tc, the Markov correlation time", m.tc)?;
        }
        if let Some(bw) = &self.bandwidth {
            positive(
                "the natural frequency of the bandwidth model",
                bw.natural_frequency,
            )?;
            positive("the damping ratio of the bandwidth model", bw.damping)?;
        }
        if let Some(t) = &self.turn_on {
            if !(t.turn_on_time.is_finite() && t.turn_on_time >= 0.0) {
                return Err(ModelError::Negative {
                    what: "the turn-on time",
                    value: t.turn_on_time,
                });
            }
            finite("the turn-on bias step", t.bias_step)?;
            positive("the warm-up time constant", t.time_constant)?;
        }
        Ok(())
    }
}
