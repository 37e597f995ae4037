//! Coefficients and inputs of the 8.3 model equation from text, `SYMBOL=quantity` pairs separated by
//! commas (`"DF=1 deg/h, N=0.15 deg/sqrt(h), epsK0=300 ppm"`), each quantity checked against the
//! dimension of its symbol and converted to SI by the `quantity` module.

use std::fmt;

use super::{BroadbandScaling, Coefficients, Inputs, Markov};
use crate::quantity::{Dimension, Quantity, QuantityError};

/// A malformed `SYMBOL=quantity` list.
#[derive(Clone, Debug, PartialEq)]
pub enum TextError {
    /// An item has no `=`.
    NoEquals { item: String },
    /// The symbol is not one this list accepts.
    UnknownSymbol {
        symbol: String,
        expected: &'static str,
    },
    /// The quantity did not parse or has the wrong dimension.
    Quantity {
        symbol: String,
        error: QuantityError,
    },
    /// A dimension could not be formed (not expected).
    Dimension { symbol: String },
    /// A Markov `qc` without its `Tc`, or the reverse.
    UnpairedMarkov,
    /// An input appears twice.
    Repeated { symbol: String },
}

impl fmt::Display for TextError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TextError::NoEquals { item } => {
                write!(f, "`{item}` is not of the form SYMBOL=VALUE UNIT")
            }
            TextError::UnknownSymbol { symbol, expected } => {
                write!(f, "unknown symbol `{symbol}`; expected one of {expected}")
            }
            TextError::Quantity { symbol, error } => write!(f, "{symbol}: {error}"),
            TextError::Dimension { symbol } => write!(f, "{symbol}: no dimension for this symbol"),
            TextError::UnpairedMarkov => {
                f.write_str("each Markov term needs both qc and Tc, given in pairs (qc=…, Tc=…)")
            }
            TextError::Repeated { symbol } => write!(f, "{symbol} is given twice"),
        }
    }
}

impl std::error::Error for TextError {}

fn items(text: &str) -> Result<Vec<(String, String)>, TextError> {
    text.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|item| {
            let (k, v) = item.split_once('=').ok_or_else(|| TextError::NoEquals {
                item: item.to_string(),
            })?;
            Ok((k.trim().to_string(), v.trim().to_string()))
        })
        .collect()
}

fn div(a: Dimension, b: Dimension) -> Option<Dimension> {
    a.checked_div(b)
}

fn sqrt(a: Dimension) -> Option<Dimension> {
    a.checked_pow_halves(1)
}

/// Parses `value` against `dimension`, returning the SI value (a linear conversion: a coefficient
/// per °C is per kelvin of difference).
fn si(symbol: &str, value: &str, dimension: Option<Dimension>) -> Result<f64, TextError> {
    let d = dimension.ok_or_else(|| TextError::Dimension {
        symbol: symbol.to_string(),
    })?;
    let q = Quantity::parse_for(value, d).map_err(|error| TextError::Quantity {
        symbol: symbol.to_string(),
        error,
    })?;
    Ok(q.si_difference())
}

const NOISE_SYMBOLS: &str = "N, B, K, R, Q, qc, Tc";

const COEFFICIENT_SYMBOLS: &str = "DF, N, B, K, R, Q, qc, Tc, ThetaX (ΘX), ThetaY (ΘY), epsK0 (εK0), epsT (εT), \
Sa, Sa_XRA, Sa_YRA, asymmetry, nonlinearity, DT, DgradT (D∇T), DTdot (DṪ), Da, Da_XRA, Da_YRA, Dc, DdF (DΔF), DD, \
DP, DSR, DRI, DRBB, fn, zeta (ζ), t_on, warmup_bias, warmup_tau";

/// Applies the random drift coefficients N, B, K, R, Q and Markov pairs (qc, Tc) of `text` to
/// `coefficients`.
pub fn apply_noise(coefficients: &mut Coefficients, text: &str) -> Result<(), TextError> {
    apply(coefficients, text, true)
}

/// Applies every coefficient of `text` (the noise terms, DF, misalignments, scale factor errors,
/// drift sensitivities, bandwidth and turn-on) to `coefficients`.
pub fn apply_coefficients(coefficients: &mut Coefficients, text: &str) -> Result<(), TextError> {
    apply(coefficients, text, false)
}

fn apply(c: &mut Coefficients, text: &str, noise_only: bool) -> Result<(), TextError> {
    use Dimension as D;
    let rate = D::ANGULAR_RATE;
    let accel_psd = D::ACCELERATION_SPECTRAL_DENSITY;
    let mut qcs = Vec::new();
    let mut tcs = Vec::new();
    for (symbol, value) in items(text)? {
        let v = |d: Option<Dimension>| si(&symbol, &value, d);
        let noise_symbol = matches!(symbol.as_str(), "N" | "B" | "K" | "R" | "Q" | "qc" | "Tc");
        if noise_only && !noise_symbol {
            return Err(TextError::UnknownSymbol {
                symbol,
                expected: NOISE_SYMBOLS,
            });
        }
        match symbol.as_str() {
            "N" => c.noise.n = v(Some(D::ANGLE_RANDOM_WALK))?,
            "B" => c.noise.b = v(Some(rate))?,
            "K" => c.noise.k = v(Some(D::RATE_RANDOM_WALK))?,
            "R" => c.noise.r = v(Some(D::ANGULAR_ACCELERATION))?,
            "Q" => c.noise.q = v(Some(D::ANGLE))?,
            "qc" => qcs.push(v(Some(D::RATE_RANDOM_WALK))?),
            "Tc" => tcs.push(v(Some(D::TIME))?),
            "DF" | "bias" => c.bias = v(Some(rate))?,
            "ThetaX" | "ΘX" => c.misalignment_x = v(Some(D::ANGLE))?,
            "ThetaY" | "ΘY" => c.misalignment_y = v(Some(D::ANGLE))?,
            "epsK0" | "εK0" => c.scale_factor_error = v(Some(D::DIMENSIONLESS))?,
            "epsT" | "εT" => {
                c.scale_factor_temperature = v(div(D::DIMENSIONLESS, D::TEMPERATURE))?
            }
            "Sa" | "Sa_IRA" => {
                c.scale_factor_acceleration[0] = v(div(D::DIMENSIONLESS, D::ACCELERATION))?
            }
            "Sa_XRA" => c.scale_factor_acceleration[1] = v(div(D::DIMENSIONLESS, D::ACCELERATION))?,
            "Sa_YRA" => c.scale_factor_acceleration[2] = v(div(D::DIMENSIONLESS, D::ACCELERATION))?,
            "asymmetry" => c.scale_factor_asymmetry = v(Some(D::DIMENSIONLESS))?,
            "nonlinearity" => {
                c.scale_factor_nonlinearity = v(rate
                    .checked_mul(rate)
                    .and_then(|r2| div(D::DIMENSIONLESS, r2)))?
            }
            "DT" => c.drift_temperature = v(div(rate, D::TEMPERATURE))?,
            "DgradT" | "D∇T" => {
                c.drift_temperature_gradient = v(div(rate, D::TEMPERATURE_GRADIENT))?
            }
            "DTdot" | "DṪ" => c.drift_temperature_rate = v(div(rate, D::TEMPERATURE_RATE))?,
            "Da" | "Da_IRA" => c.drift_acceleration[0] = v(div(rate, D::ACCELERATION))?,
            "Da_XRA" => c.drift_acceleration[1] = v(div(rate, D::ACCELERATION))?,
            "Da_YRA" => c.drift_acceleration[2] = v(div(rate, D::ACCELERATION))?,
            "Dc" => c.vibration.coning = v(div(rate, accel_psd))?,
            "DdF" | "DΔF" => c.vibration.difference_frequency = v(div(rate, accel_psd))?,
            "DD" => c.vibration.drive = v(div(rate, accel_psd))?,
            "DP" => c.vibration.pickoff = v(div(rate, accel_psd))?,
            "DSR" => c.vibration.structural_resonance = v(div(rate, accel_psd))?,
            "DRI" => c.vibration.cross_axis = v(div(D::DIMENSIONLESS, accel_psd))?,
            // DRBB·aVBB is scaled by √(mission time) or √(bandwidth) before it is a rate (8.3): the
            // coefficient is a rate per PSD level per √s, or per √Hz.
            "DRBB" => {
                let per_psd = div(rate, accel_psd);
                let time = per_psd.and_then(|d| sqrt(D::TIME).and_then(|s| div(d, s)));
                let band = per_psd.and_then(|d| sqrt(D::FREQUENCY).and_then(|s| div(d, s)));
                c.vibration.broadband = v(time).or_else(|_| v(band))?;
            }
            "fn" => bandwidth(c).natural_frequency = v(Some(D::FREQUENCY))?,
            "zeta" | "ζ" => bandwidth(c).damping = v(Some(D::DIMENSIONLESS))?,
            "t_on" => turn_on(c).turn_on_time = v(Some(D::TIME))?,
            "warmup_bias" => turn_on(c).bias_step = v(Some(rate))?,
            "warmup_tau" => turn_on(c).time_constant = v(Some(D::TIME))?,
            _ => {
                return Err(TextError::UnknownSymbol {
                    symbol,
                    expected: if noise_only {
                        NOISE_SYMBOLS
                    } else {
                        COEFFICIENT_SYMBOLS
                    },
                });
            }
        }
    }
    if qcs.len() != tcs.len() {
        return Err(TextError::UnpairedMarkov);
    }
    c.noise
        .markov
        .extend(qcs.into_iter().zip(tcs).map(|(qc, tc)| Markov { qc, tc }));
    Ok(())
}

fn bandwidth(c: &mut Coefficients) -> &mut super::Bandwidth {
    c.bandwidth.get_or_insert(super::Bandwidth {
        natural_frequency: f64::INFINITY,
        damping: std::f64::consts::FRAC_1_SQRT_2,
    })
}

fn turn_on(c: &mut Coefficients) -> &mut super::TurnOnTransient {
    c.turn_on.get_or_insert(super::TurnOnTransient {
        turn_on_time: 0.0,
        bias_step: 0.0,
        time_constant: 1.0,
    })
}

const INPUT_SYMBOLS: &str = "rate, rate_XRA, rate_YRA, temperature, delta_T, gradient, temperature_rate, \
accel, accel_XRA, accel_YRA, aVR, aVdF, aVD, aVP, aVSR, aVOF, aVBB, mission_time, bandwidth, Vp, angle, DR";

/// The inputs of `text` (`"rate=10 deg/s, temperature=60 degC, accel=1 g"`); `temperature` is
/// absolute and gives ΔT from `reference_temperature_k` (K).
pub fn inputs(text: &str, reference_temperature_k: f64) -> Result<Inputs, TextError> {
    use Dimension as D;
    let mut x = Inputs::default();
    let mut seen: Vec<String> = Vec::new();
    for (symbol, value) in items(text)? {
        if seen.contains(&symbol) {
            return Err(TextError::Repeated { symbol });
        }
        seen.push(symbol.clone());
        let v = |d: Dimension| si(&symbol, &value, Some(d));
        let psd = D::ACCELERATION_SPECTRAL_DENSITY;
        match symbol.as_str() {
            "rate" => x.omega[0] = v(D::ANGULAR_RATE)?,
            "rate_XRA" => x.omega[1] = v(D::ANGULAR_RATE)?,
            "rate_YRA" => x.omega[2] = v(D::ANGULAR_RATE)?,
            "temperature" => {
                let q = Quantity::parse_for(&value, D::TEMPERATURE).map_err(|error| {
                    TextError::Quantity {
                        symbol: symbol.clone(),
                        error,
                    }
                })?;
                x.delta_temperature = q.si() - reference_temperature_k;
            }
            "delta_T" => x.delta_temperature = v(D::TEMPERATURE)?,
            "gradient" => x.temperature_gradient = v(D::TEMPERATURE_GRADIENT)?,
            "temperature_rate" => x.temperature_rate = v(D::TEMPERATURE_RATE)?,
            "accel" | "accel_IRA" => x.acceleration[0] = v(D::ACCELERATION)?,
            "accel_XRA" => x.acceleration[1] = v(D::ACCELERATION)?,
            "accel_YRA" => x.acceleration[2] = v(D::ACCELERATION)?,
            "aVR" => x.vibration.resonance = v(psd)?,
            "aVdF" | "aVΔF" => x.vibration.difference_frequency = v(psd)?,
            "aVD" => x.vibration.drive = v(psd)?,
            "aVP" => x.vibration.pickoff = v(psd)?,
            "aVSR" => x.vibration.structural_resonance = v(psd)?,
            "aVOF" => x.vibration.operating_frequency = v(psd)?,
            "aVBB" => x.vibration.broadband = v(psd)?,
            "mission_time" => x.broadband_scaling = BroadbandScaling::MissionTime(v(D::TIME)?),
            "bandwidth" => x.broadband_scaling = BroadbandScaling::Bandwidth(v(D::FREQUENCY)?),
            "Vp" => x.supply_voltage = Some(v(D::VOLTAGE)?),
            "angle" => x.pickoff_angle = v(D::ANGLE)?,
            "DR" => x.random_drift = v(D::ANGULAR_RATE)?,
            _ => {
                return Err(TextError::UnknownSymbol {
                    symbol,
                    expected: INPUT_SYMBOLS,
                });
            }
        }
    }
    Ok(x)
}

/// S0, the nominal scale factor of `output` from text, in SI: (rad/s)/V for analog and
/// ratiometric, (rad/s)/LSB digital, (rad/s)/Hz frequency, rad/LSB (or rad/pulse) whole angle; or
/// its inverse as 5.3.2 allows ("7 mV/(deg/s)", "16384 LSB/(deg/s)"), inverted.
pub fn scale_factor(output: &super::OutputType, text: &str) -> Result<f64, TextError> {
    use super::OutputType as O;
    use Dimension as D;
    let d = match output {
        O::Analog | O::Ratiometric { .. } => div(D::ANGULAR_RATE, D::VOLTAGE),
        O::Digital => div(D::ANGULAR_RATE, D::COUNT),
        O::Frequency => div(D::ANGULAR_RATE, D::FREQUENCY),
        O::WholeAngle { .. } => div(D::ANGLE, D::COUNT),
        O::Rate => Some(D::DIMENSIONLESS),
    };
    // 5.3.2: the scale factor may be written as its inverse ("16384 LSB/(deg/s)").
    let inverse = d.and_then(|d| D::DIMENSIONLESS.checked_div(d));
    si("S0", text, d).or_else(|e| match si("S0", text, inverse) {
        Ok(x) if x != 0.0 && d != Some(D::DIMENSIONLESS) => Ok(1.0 / x),
        _ => Err(e),
    })
}
