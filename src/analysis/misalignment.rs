//! 12.12.4.1 Alignment of the IA to the IRA: with the IRA perpendicular to the table axis, a tilt δ of
//! the input axis senses the table rate, so δ = (Ω_pos − Ω_neg)/(2 S θ̇) in each of the two fixture
//! positions (0° and 90° about the IRA) and α = asin √(δ1² + δ2²).

use std::fmt;

/// Mean outputs of one fixture position at the positive and negative table rates (output units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PositionOutputs {
    pub positive: f64,
    pub negative: f64,
}

/// The misalignment angles, rad. With the XRA (then the YRA) on the table axis, δ1 = Θy and δ2 = −Θx
/// of the model equation 8.3.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Misalignment {
    pub delta1: f64,
    pub delta2: f64,
    pub alpha: f64,
}

/// Why the misalignment could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum MisalignmentError {
    /// S·θ̇ is zero or not finite.
    NoTableRate { scale_factor: f64, table_rate: f64 },
    /// An output is not finite.
    NonFinite,
    /// √(δ1² + δ2²) exceeds 1: the outputs are not a misalignment of these S and θ̇.
    NotAnAngle { sine: f64 },
}

impl fmt::Display for MisalignmentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MisalignmentError::NoTableRate {
                scale_factor,
                table_rate,
            } => write!(
                f,
                "scale factor {scale_factor} times table rate {table_rate} rad/s must be a non-zero finite number"
            ),
            MisalignmentError::NonFinite => write!(f, "an output mean is not a finite number"),
            MisalignmentError::NotAnAngle { sine } => write!(
                f,
                "sqrt(delta1^2 + delta2^2) = {sine} exceeds 1: check the scale factor and table rate"
            ),
        }
    }
}

impl std::error::Error for MisalignmentError {}

/// 12.12.4.1 δ1, δ2 and α from the 0° and 90° positions, the scale factor S (output per rad/s) of
/// 12.9.4.1 and the table rate θ̇ (rad/s).
pub fn input_axis_misalignment(
    initial: PositionOutputs,
    rotated: PositionOutputs,
    scale_factor: f64,
    table_rate: f64,
) -> Result<Misalignment, MisalignmentError> {
    let st = scale_factor * table_rate;
    if !(st.is_finite() && st != 0.0) {
        return Err(MisalignmentError::NoTableRate {
            scale_factor,
            table_rate,
        });
    }
    let outs = [
        initial.positive,
        initial.negative,
        rotated.positive,
        rotated.negative,
    ];
    if outs.iter().any(|v| !v.is_finite()) {
        return Err(MisalignmentError::NonFinite);
    }
    let delta1 = (initial.positive - initial.negative) / (2.0 * st);
    let delta2 = (rotated.positive - rotated.negative) / (2.0 * st);
    let sine = delta1.hypot(delta2);
    if sine > 1.0 {
        return Err(MisalignmentError::NotAnAngle { sine });
    }
    Ok(Misalignment {
        delta1,
        delta2,
        alpha: sine.asin(),
    })
}
