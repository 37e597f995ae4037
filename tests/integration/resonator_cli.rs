//! `cvgspec simulate resonator …` run as a user would.

use std::process::Command;

fn cvgspec() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_cvgspec"));
    c.arg("simulate");
    c
}

#[test]
fn run_down_writes_csv_and_reports_the_pick() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run-down.csv");
    let o = cvgspec()
        .args([
            "resonator",
            "--scene",
            "run-down",
            "--frequency",
            "10kHz",
            "--quality-factor",
            "1e5",
        ])
        .args([
            "--split",
            "0.5Hz",
            "--duration",
            "20 ms",
            "--records",
            "10",
            "-o",
        ])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.contains("picked the"), "{stderr}");
    let csv = std::fs::read_to_string(&out).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time_s,cx_m,sx_m,cy_m,sy_m,a_m,q_m,theta_rad,phi_prime_rad"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert!(rows.len() >= 10);
    // Free decay over 20 ms with τ = 2Q/ω = 3.18 s: a/a0 = e^{−0.02/3.18} to the fidelity's accuracy
    // (the default 1e-4 of the amplitude).
    let last = rows.last().unwrap();
    let tau = 2.0 * 1e5 / (2.0 * std::f64::consts::PI * 10e3);
    let expected = 1e-6 * (-last[0] / tau).exp();
    assert!(
        (last[5].hypot(last[6]) - expected).abs() <= 1e-4 * 1e-6,
        "{last:?}"
    );
}

#[test]
fn forced_fidelity_and_raw_output() {
    let o = cvgspec()
        .args([
            "resonator",
            "--mode",
            "force-rebalance",
            "--scene",
            "rate-step",
            "--fidelity",
            "full",
        ])
        .args([
            "--frequency",
            "1kHz",
            "--duration",
            "50ms",
            "--format",
            "raw",
            "--records",
            "5",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // 10 columns of f64 per row.
    assert_eq!(o.stdout.len() % (10 * 8), 0);
    assert!(String::from_utf8_lossy(&o.stderr).contains("running the full fidelity as asked"));
}

#[test]
fn bad_arguments_exit_2_with_a_reason() {
    let o = cvgspec()
        .args(["resonator", "--scene", "run-down", "--frequency", "10 deg"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--frequency"));
    let o = cvgspec()
        .args([
            "resonator",
            "--scene",
            "long-precession",
            "--mode",
            "force-rebalance",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("whole-angle"));
    let o = cvgspec()
        .args([
            "resonator",
            "--scene",
            "sinusoidal-rate",
            "--mode",
            "open-loop",
            "--fidelity",
            "analytic",
        ])
        .args(["--frequency", "1kHz", "--quality-factor", "100"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("no closed form"));
}

/// Runs `simulate resonator --spec SPEC` with more arguments; returns (exit code, stdout, stderr).
fn from_spec(spec: &std::path::Path, args: &[&str]) -> (i32, String, String) {
    let o = cvgspec()
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["resonator", "--spec"])
        .arg(spec)
        .args(args)
        .output()
        .unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn table(csv: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = csv.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

fn column(header: &[String], name: &str) -> usize {
    header.iter().position(|h| h == name).unwrap()
}

const HRG: &str = "examples/navigation-hrg-whole-angle.yaml";

/// The HRG example states drive 4998 Hz and sense 4998.001 Hz (5.3.12), Q = 1e7, whole angle, a
/// 300 s run-down time (5.3.8) and 45° between drive and pickoff (5.3.12.4). The run-down scene
/// lasts the 5.3.8 time and decays with τ = 2Q/ω at the mean frequency 4998.0005 Hz; the run's
/// own accuracy (the default 1e-4 of the amplitude, which the picked fidelity's estimate meets)
/// bounds the difference from a0·e^{−t/τ}.
#[test]
fn hrg_example_gives_the_resonator_and_the_run_down_time() {
    let spec = std::path::Path::new(HRG);
    let (code, out, err) = from_spec(spec, &["--scene", "run-down", "--records", "20"]);
    assert_eq!(code, 0, "{err}");
    for needle in [
        "whole-angle (X.5.1.mode",
        "mean frequency 4998.000500 Hz (5.3.12.1",
        "split f1 − f2 0.00100000 Hz",
        "quality factor 10000000 (X.5.1.quality_factor",
        "duration 300 s (5.3.8",
        "45 deg (5.3.12.4",
    ] {
        assert!(err.contains(needle), "{needle:?} in {err}");
    }
    let (header, rows) = table(&out);
    let (a, q, theta, wave) = (
        column(&header, "a_m"),
        column(&header, "q_m"),
        column(&header, "theta_rad"),
        column(&header, "wave_angle_rad"),
    );
    let last = rows.last().unwrap();
    let tau = 2.0 * 1e7 / (2.0 * std::f64::consts::PI * 4998.0005);
    assert!(
        (last[0] - 300.0).abs() < 1e-3,
        "ends at the 5.3.8 time: {last:?}"
    );
    let expected = 1e-6 * (-last[0] / tau).exp();
    assert!(
        (last[a].hypot(last[q]) - expected).abs() <= 1e-4 * 1e-6,
        "{last:?}"
    );
    // 45° between the electrodes: the wave turns by half of θ (n = 2); exact by construction.
    for r in &rows {
        assert_eq!(r[wave], 0.5 * r[theta]);
    }
    // A flag overrides the specification: Q = 1e6 gives a ten times shorter τ.
    let (code, out, err) = from_spec(
        spec,
        &[
            "--scene",
            "run-down",
            "--records",
            "5",
            "--quality-factor",
            "1e6",
        ],
    );
    assert_eq!(code, 0, "{err}");
    assert!(!err.contains("X.5.1.quality_factor"), "{err}");
    let (header, rows) = table(&out);
    let last = rows.last().unwrap();
    let expected = 1e-6 * (-last[0] / (tau / 10.0)).exp();
    let amp = last[column(&header, "a_m")].hypot(last[column(&header, "q_m")]);
    assert!((amp - expected).abs() <= 1e-4 * 1e-6, "{last:?}");
}

/// The tactical example is force rebalance with a 200 Hz (−3 dB) bandwidth (X.5.3.11): the loop
/// gains are chosen so that the rate loop's gain at 200 Hz is 1/√2. The analytic fidelity gives the
/// continuous-time loop; the amplitude of Ω̂ is fitted at 200 Hz over the second half of the run (an
/// integer number of periods). Tolerance: the start transient left at the half, e^{−ζωL·T/2} ≈ 2e-5
/// (ζωL = 432 1/s, T/2 = 25 ms), doubled for overshoot, plus the closed form's midpoint rule,
/// (ν·h)²/24 ≈ 2e-5 with h = 0.01/ωL: 1e-4 of the amplitude.
#[test]
fn force_rebalance_example_loop_meets_its_stated_bandwidth() {
    let spec = std::path::Path::new("examples/tactical-mems-digital.yaml");
    let (code, out, err) = from_spec(
        spec,
        &[
            "--scene",
            "sinusoidal-rate",
            "--rate-frequency",
            "200 Hz",
            "--duration",
            "50 ms",
            "--cycles-per-update",
            "1",
            "--records",
            "100000",
            "--fidelity",
            "analytic",
        ],
    );
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("for a −3 dB rate bandwidth of 200 Hz (X.5.3.11.bandwidth"),
        "{err}"
    );
    let (header, rows) = table(&out);
    let est = column(&header, "rate_estimate_rad_per_s");
    let w = 2.0 * std::f64::consts::PI * 200.0;
    let half: Vec<&Vec<f64>> = rows.iter().filter(|r| r[0] >= 0.025).collect();
    // Least squares for Ω̂ = s·sin wt + c·cos wt over whole periods (normal equations).
    let (mut ss, mut cc, mut sc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for r in &half {
        let (s, c) = (w * r[0]).sin_cos();
        ss += s * s;
        cc += c * c;
        sc += s * c;
        ys += r[est] * s;
        yc += r[est] * c;
    }
    let det = ss * cc - sc * sc;
    let (a, b) = ((ys * cc - yc * sc) / det, (yc * ss - ys * sc) / det);
    let gain = a.hypot(b) / (10.0_f64.to_radians());
    assert!(
        (gain - std::f64::consts::FRAC_1_SQRT_2).abs() <= 1e-4,
        "gain {gain}"
    );
}

/// The open-loop example (drive 15 kHz, sense 16.2 kHz, Q = 2000): the forcing is at the drive
/// mode and the readout is free; the stated 90° pickoff separation makes the wave angle θ itself.
#[test]
fn open_loop_example_runs_from_its_specification() {
    let spec = std::path::Path::new("examples/automotive-open-loop-analog.yaml");
    let (code, out, err) = from_spec(spec, &["--scene", "rate-step", "--records", "5"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("open-loop (X.5.1.mode"), "{err}");
    assert!(err.contains("split f1 − f2 1200.00 Hz"), "{err}");
    assert!(err.contains("scene rate-step (open-loop)"), "{err}");
    let (header, rows) = table(&out);
    let (theta, wave) = (
        column(&header, "theta_rad"),
        column(&header, "wave_angle_rad"),
    );
    assert!(rows.iter().all(|r| r[wave] == r[theta]));
}

/// A specification without the quality factor: the run stops with the clause, the path and the
/// line of the block the value belongs in, and exit 1.
#[test]
fn a_missing_quality_factor_is_a_located_error() {
    let text = std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(HRG))
        .unwrap();
    let cut = text.replace("  quality_factor: 10000000\n", "");
    assert_ne!(cut, text);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("no-q.yaml");
    std::fs::write(&path, &cut).unwrap();
    let (code, _, err) = from_spec(&path, &["--scene", "run-down"]);
    assert_eq!(code, 1, "{err}");
    let line = cut
        .lines()
        .position(|l| l.starts_with("  bandwidth: 300 Hz"))
        .unwrap()
        + 1;
    let at = format!("no-q.yaml:{line}:");
    assert!(err.contains(&at), "{at} in {err}");
    assert!(
        err.contains("project.quality_factor (X.5.1.quality_factor Resonator quality factor)"),
        "{err}"
    );
    assert!(err.contains("--quality-factor"), "{err}");
    // With the flag the same document runs.
    let (code, _, err) = from_spec(
        &path,
        &[
            "--scene",
            "run-down",
            "--quality-factor",
            "1e7",
            "--records",
            "3",
        ],
    );
    assert_eq!(code, 0, "{err}");
}

/// Without the 5.3.12.1 drive frequency the error names the clause and points at the
/// `reference_constants` node, the enclosing node that is present.
#[test]
fn a_missing_drive_frequency_points_at_the_reference_constants() {
    let text = std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(HRG))
        .unwrap();
    let cut = text.replace("    drive_frequency:\n      nominal: 4998 Hz\n", "");
    assert_ne!(cut, text);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("no-drive.yaml");
    std::fs::write(&path, &cut).unwrap();
    let (code, _, err) = from_spec(&path, &["--scene", "run-down"]);
    assert_eq!(code, 1, "{err}");
    let line = cut
        .lines()
        .position(|l| l == "  reference_constants:")
        .unwrap()
        + 1;
    assert!(err.contains(&format!("no-drive.yaml:{line}:")), "{err}");
    assert!(
        err.contains(
            "requirements.reference_constants.drive_frequency.nominal (5.3.12.1 Drive frequency)"
        ),
        "{err}"
    );
    assert!(err.contains("--frequency"), "{err}");
}
