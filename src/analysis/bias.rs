//! 12.11.4.1.1 Bias, DF: the mean indicated rate of a static drift run (12.11.3.1) with the component of
//! earth rate along the input axis removed.

use std::fmt;

use super::Sample;
use super::compensated::CompensatedSum;

pub use crate::quantity::EARTH_RATE;

/// Direction of the input reference axis in a static run (12.11.3.1: vertical, horizontal, polar).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Orientation {
    /// Vertical, pointing up: senses Ω_E sin φ.
    Up,
    /// Vertical, pointing down: −Ω_E sin φ.
    Down,
    /// Horizontal, pointing north: Ω_E cos φ.
    North,
    /// Horizontal, pointing south: −Ω_E cos φ.
    South,
    /// Horizontal, pointing east: no earth rate.
    East,
    /// Horizontal, pointing west: no earth rate.
    West,
    /// Parallel to the earth's axis, pointing north: Ω_E.
    Polar,
}

impl Orientation {
    /// Every orientation with its command-line name.
    pub const ALL: [(&'static str, Orientation); 7] = [
        ("up", Orientation::Up),
        ("down", Orientation::Down),
        ("north", Orientation::North),
        ("south", Orientation::South),
        ("east", Orientation::East),
        ("west", Orientation::West),
        ("polar", Orientation::Polar),
    ];
}

/// The earth-rate component along the input axis, rad/s, at geodetic latitude `latitude` (rad).
pub fn earth_rate_along(orientation: Orientation, latitude: f64) -> f64 {
    match orientation {
        Orientation::Up => EARTH_RATE * latitude.sin(),
        Orientation::Down => -EARTH_RATE * latitude.sin(),
        Orientation::North => EARTH_RATE * latitude.cos(),
        Orientation::South => -EARTH_RATE * latitude.cos(),
        Orientation::East | Orientation::West => 0.0,
        Orientation::Polar => EARTH_RATE,
    }
}

/// The bias of a static run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriftBias {
    /// DF, rad/s: the mean rate less the earth-rate component.
    pub bias: f64,
    /// The earth-rate component removed, rad/s.
    pub earth_rate_removed: f64,
}

/// Why a bias could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum BiasError {
    Empty,
    NonFinite { index: usize },
    BadLatitude { latitude_deg: f64 },
}

impl fmt::Display for BiasError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BiasError::Empty => write!(f, "the record is empty: a bias needs samples"),
            BiasError::NonFinite { index } => write!(f, "sample {index} is not a finite number"),
            BiasError::BadLatitude { latitude_deg } => {
                write!(f, "latitude {latitude_deg} deg is outside -90 .. 90 deg")
            }
        }
    }
}

impl std::error::Error for BiasError {}

/// 12.11.4.1.1 DF from indicated-rate samples (rad/s), compensated mean.
pub fn drift_bias<T: Sample>(
    rate: &[T],
    orientation: Orientation,
    latitude: f64,
) -> Result<DriftBias, BiasError> {
    if rate.is_empty() {
        return Err(BiasError::Empty);
    }
    if !(latitude.is_finite() && latitude.abs() <= std::f64::consts::FRAC_PI_2) {
        return Err(BiasError::BadLatitude {
            latitude_deg: latitude.to_degrees(),
        });
    }
    let mut acc = CompensatedSum::default();
    for (index, v) in rate.iter().enumerate() {
        let v = v.to_f64();
        if !v.is_finite() {
            return Err(BiasError::NonFinite { index });
        }
        acc.add(v);
    }
    let earth = earth_rate_along(orientation, latitude);
    let (hi, lo) = acc.pair();
    let n = rate.len() as f64;
    Ok(DriftBias {
        bias: hi / n - earth + lo / n,
        earth_rate_removed: earth,
    })
}
