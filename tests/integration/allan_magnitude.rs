//! Issue 17, item 2 for the Allan deviation: a record scaled by 10^p reduces to the same curve scaled
//! by 10^p wherever σ² is a normal f64, and is a located error naming the limit beyond, never a
//! silent 0, ∞ or `null`; and `analyze allan --export` writes the fitted N and K in each tool's
//! convention.

use cvgspec::analysis::allan::{
    AllanError, MAX_DEVIATION, MIN_DEVIATION, TauSet, overlapping_allan_variance,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde_json::Value;

use super::common::cvgspec;

fn record(n: usize) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let mut walk = 0.0;
    (0..n)
        .map(|_| {
            let w: f64 = StandardNormal.sample(&mut rng);
            let k: f64 = StandardNormal.sample(&mut rng);
            walk += 1e-3 * k;
            3.0 + w + walk
        })
        .collect()
}

#[test]
fn any_magnitude_gives_the_scaled_curve_or_names_the_limit() {
    let base = record(4096);
    let reference = overlapping_allan_variance(&base, 0.01, &TauSet::Octave).unwrap();
    for p in (-300..=300).step_by(25) {
        let f = 10f64.powi(p);
        let scaled: Vec<f64> = base.iter().map(|v| v * f).collect();
        match overlapping_allan_variance(&scaled, 0.01, &TauSet::Octave) {
            Ok(got) => {
                for (g, r) in got.points.iter().zip(&reference.points) {
                    let want = r.adev() * f;
                    // each scaled sample is rounded once (ε relative), which moves σ by at most
                    // a few ε relative; the reduction's own rounding is the same for both
                    assert!(
                        (g.adev() - want).abs() <= 1e-12 * want,
                        "10^{p}, tau {}: {} vs {want}",
                        g.tau,
                        g.adev()
                    );
                    assert!(g.avar.is_normal());
                }
            }
            Err(AllanError::OutOfRange { tau, adev }) => {
                // refused only where some σ is truly outside the normal range of its variance
                let largest = reference
                    .points
                    .iter()
                    .map(|r| r.adev())
                    .fold(0.0, f64::max)
                    * f;
                let smallest = reference
                    .points
                    .iter()
                    .map(|r| r.adev())
                    .fold(f64::INFINITY, f64::min)
                    * f;
                assert!(
                    largest > MAX_DEVIATION || smallest < MIN_DEVIATION,
                    "10^{p}: refused at tau {tau} (σ ≈ {adev:e}) though every σ is representable"
                );
                let message = AllanError::OutOfRange { tau, adev }.to_string();
                assert!(
                    message.contains("outside") && message.contains("1.34"),
                    "{message}"
                );
            }
            Err(e) => panic!("10^{p}: {e}"),
        }
    }
}

#[test]
fn a_record_beyond_the_range_is_an_error_not_a_null() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("tiny.f64");
    let bytes: Vec<u8> = record(1024)
        .iter()
        .flat_map(|v| (v * 1e-300).to_le_bytes())
        .collect();
    std::fs::write(&p, bytes).unwrap();
    let run = cvgspec(&[
        "analyze",
        "allan",
        p.to_str().unwrap(),
        "--sample-rate",
        "100",
        "--format",
        "json",
    ]);
    assert_eq!(run.code, 1, "{}", run.stdout);
    assert!(run.stdout.is_empty());
    assert!(run.stderr.contains("outside"), "{}", run.stderr);
}

/// The exported densities are the fit's N and K converted by hand: N [deg/√h] · (π/180)/60 in
/// rad/s/√Hz, K [(deg/h)/√h] · (π/180)/3600/60 in rad/s²/√Hz, σ_d = N·√fs for Gazebo.
#[test]
fn exports_carry_the_fit_in_each_convention() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("gyro.f64");
    let bytes: Vec<u8> = record(1 << 17)
        .iter()
        .flat_map(|v| (v * 1e-3).to_le_bytes())
        .collect();
    std::fs::write(&p, bytes).unwrap();
    let path = p.to_str().unwrap();
    let base = [
        "analyze",
        "allan",
        path,
        "--sample-rate",
        "200",
        "--unit",
        "rad/s",
    ];
    let mut json = base.to_vec();
    json.extend(["--format", "json"]);
    let run = cvgspec(&json);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let v: Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(v["fit"]["N"]["unit"], "deg/sqrt(h)");
    assert_eq!(v["fit"]["K"]["unit"], "(deg/h)/sqrt(h)");
    let deg = std::f64::consts::PI / 180.0;
    let n = v["fit"]["N"]["value"].as_f64().unwrap() * deg / 60.0;
    let k = v["fit"]["K"]["value"].as_f64().unwrap() * deg / 3600.0 / 60.0;
    let value = |format: &str, key: &str| -> f64 {
        let mut args = base.to_vec();
        args.extend(["--export", format]);
        let run = cvgspec(&args);
        assert_eq!(run.code, 0, "{format}: {}", run.stderr);
        let line = run
            .stdout
            .lines()
            .find(|l| l.trim_start().starts_with(key))
            .unwrap_or_else(|| panic!("{format}: no {key} in {}", run.stdout));
        let rest = line.trim_start()[key.len()..].trim_start_matches([':', '>', ' ']);
        rest.split(['<', ' ']).next().unwrap().parse().unwrap()
    };
    // the JSON prints the coefficients to 17 digits, the exports their shortest round trip
    let close = |a: f64, b: f64| (a - b).abs() <= 8.0 * f64::EPSILON * b.abs();
    assert!(n > 0.0 && k > 0.0, "the record resolves N and K: {n} {k}");
    assert!(close(value("kalibr", "gyroscope_noise_density"), n));
    assert!(close(value("kalibr", "gyroscope_random_walk"), k));
    assert!(close(value("openvins", "gyroscope_random_walk"), k));
    assert!(close(value("orb-slam3", "IMU.NoiseGyro"), n));
    assert!(close(value("orb-slam3", "IMU.GyroWalk"), k));
    assert!(close(value("gazebo", "<stddev"), n * 200f64.sqrt()));
}
