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
