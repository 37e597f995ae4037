//! `cvgspec simulate` and `cvgspec eval` end to end: the real binary on real files.

use std::process::Command;

fn cvgspec(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_cvgspec"))
        .args(args)
        .output()
        .unwrap()
}

const DRIFT: &[&str] = &[
    "simulate",
    "--noise",
    "N=0.15 deg/sqrt(h), B=0.5 deg/h, K=0.01 deg/h/sqrt(h)",
    "--bias",
    "1 deg/h",
    "--sample-rate",
    "100Hz",
    "--duration",
    "2.5s",
    "--seed",
    "7",
];

#[test]
fn csv_and_raw_outputs_agree_and_are_reproducible() {
    let dir = tempfile::tempdir().unwrap();
    let path = |n: &str| dir.path().join(n).to_string_lossy().into_owned();
    let run = |file: &str, format: &str| {
        let mut a = DRIFT.to_vec();
        let p = path(file);
        a.extend(["-o", &p, "--output-format", format]);
        let out = cvgspec(&a);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::read(p).unwrap()
    };
    let csv = String::from_utf8(run("a.csv", "csv")).unwrap();
    assert_eq!(
        String::from_utf8(run("b.csv", "csv")).unwrap(),
        csv,
        "same seed, same bytes"
    );
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("time_s,rate,true_rate"));
    let rates: Vec<f64> = lines
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    // round(2.5 s × 100 Hz) = 250 samples.
    assert_eq!(rates.len(), 250);
    let f64s = run("a.f64", "f64le");
    assert_eq!(f64s.len(), 8 * 250);
    for (chunk, r) in f64s.chunks(8).zip(&rates) {
        assert_eq!(f64::from_le_bytes(chunk.try_into().unwrap()), *r);
    }
    let f32s = run("a.f32", "f32le");
    assert_eq!(f32s.len(), 4 * 250);
    for (chunk, r) in f32s.chunks(4).zip(&rates) {
        assert_eq!(f32::from_le_bytes(chunk.try_into().unwrap()), *r as f32);
    }
    // The mean is the 1 deg/h bias within the noise: the flicker and random walk over 2.5 s are
    // tiny, and the white part's mean has σ = N/√T = 0.15·60/√2.5 (deg/h) = 5.7 deg/h; 6σ bound.
    let mean_deg_h = rates.iter().sum::<f64>() / 250.0 * 3600.0;
    assert!(
        (mean_deg_h - 1.0).abs() < 6.0 * 5.7,
        "mean {mean_deg_h} deg/h"
    );
    let other_seed = {
        let mut a = DRIFT.to_vec();
        a[DRIFT.len() - 1] = "8";
        cvgspec(&a).stdout
    };
    assert_ne!(String::from_utf8(other_seed).unwrap(), csv);
}

#[test]
fn scene_columns_follow_the_scene() {
    let out = cvgspec(&[
        "simulate",
        "--scene",
        "misalignment",
        "--table-rate",
        "10 deg/s",
        "--coefficients",
        "ThetaX=1 mrad",
        "--output-type",
        "analog",
        "--scale-factor",
        "0.1 (deg/s)/V",
        "--sample-rate",
        "10",
        "--unit",
        "deg/h",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(
        text.lines().next(),
        Some("time_s,rate,output,true_rate,table_rate,segment,position,direction")
    );
    // Four segments of one turn at 10 deg/s: 36 s each at 10 Hz.
    assert_eq!(text.lines().count(), 1 + 4 * 360);
    let last = text.lines().last().unwrap();
    assert!(last.ends_with(",3,90,-"), "{last}");
    // The table rate column is in --unit: -10 deg/s = -36000 deg/h.
    assert_eq!(last.split(',').nth(4), Some("-36000"));
}

#[test]
fn bad_arguments_exit_2_and_leave_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("out.csv");
    let t = target.to_string_lossy().into_owned();
    for bad in [
        vec![
            "simulate",
            "--sample-rate",
            "100",
            "--duration",
            "1h",
            "--noise",
            "N=0.1 deg/h",
        ],
        vec![
            "simulate",
            "--sample-rate",
            "100",
            "--duration",
            "1h",
            "--noise",
            "Z=1",
        ],
        vec!["simulate", "--sample-rate", "-5", "--duration", "1h"],
        vec![
            "simulate",
            "--sample-rate",
            "100",
            "--scene",
            "scale-factor",
        ],
        vec![
            "simulate",
            "--sample-rate",
            "100",
            "--duration",
            "1h",
            "--output-type",
            "analog",
        ],
    ] {
        let mut a = bad.clone();
        a.extend(["-o", &t]);
        let out = cvgspec(&a);
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
        assert!(!String::from_utf8_lossy(&out.stderr).is_empty());
    }
    // Unwritable target directory: exit 2 and no temporary file anywhere.
    let missing = dir.path().join("no/such/dir/x.csv");
    let out = cvgspec(&[
        "simulate",
        "--sample-rate",
        "10",
        "--duration",
        "1",
        "-o",
        &missing.to_string_lossy(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "nothing left behind"
    );
}

#[test]
fn eval_prints_the_output_and_each_term() {
    let out = cvgspec(&[
        "eval",
        "--coefficients",
        "DF=1 deg/h, epsK0=250 ppm, DT=0.01 deg/h/degC, Da=2 deg/h/g",
        "--output-type",
        "digital",
        "--scale-factor",
        "0.01 (deg/s)/LSB",
        "--input",
        "rate=10 deg/s, temperature=65 degC, accel=1 g",
        "--format",
        "json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // I + D = 36000 + 1 + 0.01·40 + 2 = 36003.4 deg/h; ÷ (1 + 250e-6) ÷ 36 (deg/h)/LSB.
    let expected = 36003.4 / 1.00025 / 36.0;
    let output = v["output"]["value"].as_f64().unwrap();
    assert!(
        (output / expected - 1.0).abs() < 1e-12,
        "{output} vs {expected}"
    );
    assert_eq!(v["output"]["unit"], "LSB");
    let symbols: Vec<&str> = v["terms"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["symbol"].as_str().unwrap())
        .collect();
    assert_eq!(symbols, ["ωIRA", "DF", "DT·ΔT", "Da·a", "εK0"]);
    let eps = &v["terms"][4];
    assert_eq!(eps["unit"], "ppm");
    assert!((eps["value"].as_f64().unwrap() - 250.0).abs() < 1e-9);
}

#[test]
fn eval_worst_case_over_ranges() {
    let out = cvgspec(&[
        "eval",
        "--coefficients",
        "DF=1 deg/h, DT=0.01 deg/h/degC",
        "--range",
        "temperature=-40 .. 85 degC",
        "--format",
        "json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // Error = DF + DT·ΔT, largest at ΔT = 60 K (85 °C): 1 + 0.6 = 1.6 deg/h.
    let e = v["worst_case"]["error"]["value"].as_f64().unwrap();
    assert!((e - 1.6).abs() < 1e-12, "{e}");
    let corner = &v["worst_case"]["corner"][0];
    assert_eq!(corner["input"], "ΔT");
    assert_eq!(corner["unit"], "K");
    assert!((corner["value"].as_f64().unwrap() - 60.0).abs() < 1e-9);
}

#[test]
fn a_simulated_record_reads_back_through_analyze() {
    // simulate → file → analyze allan: the fitted N of white rate noise (N = 0.15 deg/sqrt(h),
    // 360 000 samples) must come back. Its short-τ Allan points have EDF ~ 10⁵, a relative standard
    // error of ~0.3 % in deviation; 2 % is a > 5σ bound.
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("drift.csv").to_string_lossy().into_owned();
    let out = cvgspec(&[
        "simulate",
        "--noise",
        "N=0.15 deg/sqrt(h)",
        "--sample-rate",
        "100",
        "--duration",
        "1h",
        "--seed",
        "3",
        "-o",
        &p,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = cvgspec(&["analyze", "allan", &p, "--format", "json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["samples"], 360_000);
    assert_eq!(v["fit"]["N"]["unit"], "deg/sqrt(h)");
    let n = v["fit"]["N"]["value"].as_f64().unwrap();
    assert!((n / 0.15 - 1.0).abs() < 0.02, "N = {n}");
}

/// `--scene temperature` from a specification takes the 12.11.3.3.2 ramp as stated: the automotive
/// example stabilizes 30 min at −40 °C, then ramps to 85 °C at 2 °C/min (62.5 min).
#[test]
fn temperature_scene_takes_the_stated_ramp() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("t.csv");
    let run = cvgspec(&[
        "simulate",
        "--spec",
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/examples/automotive-open-loop-analog.yaml"
        ),
        "--scene",
        "temperature",
        "--sample-rate",
        "1",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (t, temp) = (col("time_s"), col("temperature_c"));
    let rows: Vec<(f64, f64)> = lines
        .map(|l| {
            let v: Vec<&str> = l.split(',').collect();
            (v[t].parse().unwrap(), v[temp].parse().unwrap())
        })
        .collect();
    // (30 + 62.5) min at 1 Hz
    assert_eq!(rows.len(), 5550);
    for &(time, c) in &rows {
        // dwell, then 2 °C/min = 1/30 °C/s; values as printed, so compare to 1e-9 °C
        let expected = if time <= 1800.0 {
            -40.0
        } else {
            -40.0 + (time - 1800.0) / 30.0
        };
        assert!((c - expected).abs() < 1e-9, "t = {time}: {c} vs {expected}");
    }
}
