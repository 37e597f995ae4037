//! The estimators of the Part II results subclauses (12.9.4, 12.11.4, 12.12.4): pure functions on
//! samples in SI units (rad/s, s) that return typed results and typed errors.

pub mod allan;
pub mod allan_covariance;
pub mod allan_fit;
pub mod bias;
pub(crate) mod compensated;
pub mod confidence;
pub mod line;
pub mod misalignment;
pub mod psd;
pub mod random_drift;
pub mod scale_factor;
pub mod sensitivity;

/// A sample type the estimators read without copying the record: f64, or f32 for long records.
pub trait Sample: Copy + Send + Sync {
    fn to_f64(self) -> f64;
}

impl Sample for f64 {
    #[inline]
    fn to_f64(self) -> f64 {
        self
    }
}

impl Sample for f32 {
    #[inline]
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
}
