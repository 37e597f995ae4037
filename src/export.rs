//! IMU noise exports: the gyro noise block that a robotics tool reads, from the 12.11.4.1.2 b)
//! coefficients N (angle random walk) and K (rate random walk) of the Allan variance fit.
//!
//! The coefficients are continuous-time densities (IEEE Std 952-1997 Annex C, the Allan variance
//! model 12.11.4.1.2 refers to): σ²(τ) = N²/τ for the white rate noise and K²·τ/3 for the rate random
//! walk, so N in rad/√s is the white-noise density in rad/s/√Hz and K in rad/s^(3/2) the random-walk
//! density in rad/s²/√Hz. Each tool's convention, and where it comes from:
//!
//! - Kalibr `imu.yaml` (ethz-asl/kalibr wiki, "IMU Noise Model"): `gyroscope_noise_density` σ_g in
//!   rad/s/√Hz and `gyroscope_random_walk` σ_bg in rad/s²/√Hz, both continuous-time; `update_rate` in
//!   Hz.
//! - OpenVINS `kalibr_imu_chain.yaml` (its documentation reads Kalibr's IMU file): the same keys and
//!   units under `imu0`.
//! - ORB-SLAM3 settings (`IMU.NoiseGyro`, `IMU.GyroWalk`, `IMU.Frequency`): continuous-time
//!   densities as Kalibr's (its EuRoC settings carry Kalibr's EuRoC values); the program turns them
//!   into per-sample values with `IMU.Frequency` itself.
//! - Gazebo SDF `<noise type="gaussian">` of an `<imu>` sensor's `<angular_velocity>` axes: `<stddev>`
//!   is the standard deviation of the Gaussian noise added to each output sample (rad/s), so it is
//!   the discrete σ_d = N·√fs of the record's sample rate fs (Kalibr wiki: σ_d = σ_c/√Δt). The SDF
//!   bias elements describe a turn-on bias and a Gauss–Markov bias, not a random walk, and are not
//!   written.
//!
//! Only the gyro keys are written: the accelerometer keys these files also hold come from an
//! accelerometer's own analysis.

use std::fmt::{self, Write as _};

/// A tool whose noise block is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportFormat {
    Kalibr,
    OpenVins,
    OrbSlam3,
    Gazebo,
}

/// The gyro noise of a record, continuous-time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GyroNoise {
    /// White rate noise density N, rad/s/√Hz (= rad/√s).
    pub noise_density: f64,
    /// Rate random walk density K, rad/s²/√Hz (= rad/s^(3/2)).
    pub random_walk: f64,
    /// The record's sample rate fs, Hz.
    pub sample_rate: f64,
}

/// Why a noise block cannot be written.
#[derive(Clone, Debug, PartialEq)]
pub enum ExportError {
    /// A value the format needs is zero, negative or not finite.
    NotPositive { what: &'static str, value: f64 },
}

impl fmt::Display for ExportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExportError::NotPositive { what, value } => write!(
                f,
                "{what} is {value}: the export needs a positive value (a longer record resolves the term)"
            ),
        }
    }
}

impl std::error::Error for ExportError {}

impl GyroNoise {
    /// The per-sample standard deviation of the white rate noise, σ_d = N·√fs (rad/s).
    pub fn discrete_noise(&self) -> f64 {
        self.noise_density * self.sample_rate.sqrt()
    }

    fn check(&self, format: ExportFormat) -> Result<(), ExportError> {
        let mut needed = vec![
            ("N, the white rate noise density", self.noise_density),
            ("the sample rate", self.sample_rate),
        ];
        if format != ExportFormat::Gazebo {
            needed.push(("K, the rate random walk density", self.random_walk));
        }
        for (what, value) in needed {
            if !(value.is_finite() && value > 0.0) {
                return Err(ExportError::NotPositive { what, value });
            }
        }
        Ok(())
    }
}

/// Shortest round-trip decimal of a value (the same bits when read back).
fn num(v: f64) -> String {
    format!("{v:e}")
}

/// The noise block of `format` for `noise`.
pub fn export(noise: &GyroNoise, format: ExportFormat) -> Result<String, ExportError> {
    noise.check(format)?;
    let (nd, rw, fs) = (
        num(noise.noise_density),
        num(noise.random_walk),
        num(noise.sample_rate),
    );
    let mut s = String::new();
    match format {
        ExportFormat::Kalibr => {
            let _ = writeln!(
                s,
                "# Kalibr imu.yaml, gyro keys (continuous-time densities)"
            );
            let _ = writeln!(s, "gyroscope_noise_density: {nd}  # [ rad / s / sqrt(Hz) ]");
            let _ = writeln!(s, "gyroscope_random_walk: {rw}  # [ rad / s^2 / sqrt(Hz) ]");
            let _ = writeln!(s, "update_rate: {fs}  # [ Hz ]");
        }
        ExportFormat::OpenVins => {
            let _ = writeln!(
                s,
                "# OpenVINS kalibr_imu_chain.yaml, gyro keys (continuous-time densities)"
            );
            let _ = writeln!(s, "imu0:");
            let _ = writeln!(
                s,
                "  gyroscope_noise_density: {nd}  # [ rad / s / sqrt(Hz) ]"
            );
            let _ = writeln!(
                s,
                "  gyroscope_random_walk: {rw}  # [ rad / s^2 / sqrt(Hz) ]"
            );
            let _ = writeln!(s, "  update_rate: {fs}  # [ Hz ]");
        }
        ExportFormat::OrbSlam3 => {
            let _ = writeln!(
                s,
                "# ORB-SLAM3 settings, gyro keys (continuous-time densities)"
            );
            let _ = writeln!(s, "IMU.NoiseGyro: {nd}  # [ rad / s / sqrt(Hz) ]");
            let _ = writeln!(s, "IMU.GyroWalk: {rw}  # [ rad / s^2 / sqrt(Hz) ]");
            let _ = writeln!(s, "IMU.Frequency: {fs}  # [ Hz ]");
        }
        ExportFormat::Gazebo => {
            let sd = num(noise.discrete_noise());
            let _ = writeln!(
                s,
                "<!-- Gazebo SDF imu sensor: per-sample white noise at {fs} Hz (rad/s) -->"
            );
            let _ = writeln!(s, "<angular_velocity>");
            for axis in ["x", "y", "z"] {
                let _ = writeln!(s, "  <{axis}>");
                let _ = writeln!(s, "    <noise type=\"gaussian\">");
                let _ = writeln!(s, "      <mean>0</mean>");
                let _ = writeln!(s, "      <stddev>{sd}</stddev>");
                let _ = writeln!(s, "    </noise>");
                let _ = writeln!(s, "  </{axis}>");
            }
            let _ = writeln!(s, "</angular_velocity>");
        }
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 0.15 deg/√h and 0.02 (deg/h)/√h at 200 Hz, by hand: N = 0.15 · (π/180) / 60 rad/√s
    /// = 4.363323e−5, K = 0.02 · (π/180) / 3600 / 60 rad/s^(3/2) = 1.616046e−9,
    /// σ_d = N · √200 = 6.170671e−4 rad/s.
    fn noise() -> GyroNoise {
        GyroNoise {
            noise_density: 0.15 * std::f64::consts::PI / 180.0 / 60.0,
            random_walk: 0.02 * std::f64::consts::PI / 180.0 / 3600.0 / 60.0,
            sample_rate: 200.0,
        }
    }

    fn value(text: &str, key: &str) -> f64 {
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with(key))
            .unwrap_or_else(|| panic!("no {key} in {text}"));
        let v = line.trim_start()[key.len()..]
            .trim_start_matches(':')
            .split_whitespace()
            .next()
            .unwrap();
        v.parse().unwrap()
    }

    /// Agreement to the 7 digits the expected values are written with.
    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 5e-7 * b
    }

    #[test]
    fn continuous_densities_for_kalibr_openvins_and_orb_slam3() {
        let k = export(&noise(), ExportFormat::Kalibr).unwrap();
        assert!(
            close(value(&k, "gyroscope_noise_density"), 4.363323e-5),
            "{k}"
        );
        assert!(
            close(value(&k, "gyroscope_random_walk"), 1.616046e-9),
            "{k}"
        );
        assert_eq!(value(&k, "update_rate"), 200.0);
        let o = export(&noise(), ExportFormat::OpenVins).unwrap();
        assert!(o.starts_with("# OpenVINS") && o.contains("\nimu0:\n  gyroscope_noise_density: "));
        assert!(
            close(value(&o, "gyroscope_noise_density"), 4.363323e-5),
            "{o}"
        );
        let s = export(&noise(), ExportFormat::OrbSlam3).unwrap();
        assert!(close(value(&s, "IMU.NoiseGyro"), 4.363323e-5), "{s}");
        assert!(close(value(&s, "IMU.GyroWalk"), 1.616046e-9), "{s}");
        assert_eq!(value(&s, "IMU.Frequency"), 200.0);
    }

    #[test]
    fn per_sample_sigma_for_gazebo() {
        let g = export(&noise(), ExportFormat::Gazebo).unwrap();
        let sd: Vec<f64> = g
            .lines()
            .filter_map(|l| l.trim().strip_prefix("<stddev>"))
            .map(|l| l.trim_end_matches("</stddev>").parse().unwrap())
            .collect();
        assert_eq!(sd.len(), 3);
        assert!(sd.iter().all(|&v| close(v, 6.170671e-4)), "{g}");
    }

    #[test]
    fn a_zero_term_is_an_error_not_a_zero() {
        let mut n = noise();
        n.random_walk = 0.0;
        assert!(matches!(
            export(&n, ExportFormat::Kalibr),
            Err(ExportError::NotPositive { .. })
        ));
        // Gazebo needs no random walk
        assert!(export(&n, ExportFormat::Gazebo).is_ok());
        n.noise_density = f64::NAN;
        assert!(export(&n, ExportFormat::Gazebo).is_err());
    }
}
