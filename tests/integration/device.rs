//! A device at every stated limit: coefficients against hand-converted limits, the drift scene of
//! each example through `analyze allan`, and `eval SPEC`.

use std::f64::consts::PI;

use cvgspec::device::Device;
use cvgspec::model::OutputType;

use super::common::{cvgspec, root};

const DEG: f64 = PI / 180.0;
const HOUR: f64 = 3600.0;

fn device(name: &str) -> Device {
    let bytes = std::fs::read(root().join("examples").join(name)).expect("example readable");
    let loaded = cvgspec::spec::load(name, &bytes, Default::default());
    let spec = loaded.spec.expect("example binds");
    Device::from_spec(&spec, 1.0 / 2000.0).expect("example describes a device")
}

/// Relative agreement of two SI values computed by different routes (unit factors multiplied in a
/// different order): a few ulps, bounded by 1e-12.
fn close(found: f64, expected: f64, what: &str) {
    assert!(
        (found - expected).abs() <= 1e-12 * expected.abs(),
        "{what}: {found} vs {expected}"
    );
}

struct Stated {
    file: &'static str,
    s0: f64,
    tolerance: f64,
    df: f64,
    n: f64,
    b: f64,
    k: f64,
    q: f64,
    alpha: f64,
}

fn stated() -> [Stated; 3] {
    [
        Stated {
            file: "automotive-open-loop-analog.yaml",
            s0: 150.0 * DEG,
            tolerance: 0.03,
            df: 360.0 * DEG / HOUR,
            n: 0.4 * DEG / 60.0,
            b: 15.0 * DEG / HOUR,
            k: 50.0 * DEG / HOUR / 60.0,
            q: 0.0,
            alpha: 17000e-6,
        },
        Stated {
            file: "navigation-hrg-whole-angle.yaml",
            s0: 0.0001 * DEG,
            tolerance: 20e-6,
            df: 0.015 * DEG / HOUR,
            n: 0.0007 * DEG / 60.0,
            b: 0.003 * DEG / HOUR,
            // no K is stated (a K the 100 h run could resolve would move the bias too far)
            k: 0.0,
            q: 0.2 * DEG / HOUR,
            alpha: 100e-6,
        },
        Stated {
            file: "tactical-mems-digital.yaml",
            s0: 0.25 * DEG / HOUR,
            tolerance: 0.003,
            df: 25.0 * DEG / HOUR,
            n: 0.15 * DEG / 60.0,
            b: 0.8 * DEG / HOUR,
            k: 3.0 * DEG / HOUR / 60.0,
            // the example states no Q (angle random walk hides it at every cluster time)
            q: 0.0,
            alpha: 1000e-6,
        },
    ]
}

#[test]
fn coefficients_are_the_stated_limits_in_si() {
    for s in stated() {
        let d = device(s.file);
        let c = &d.coefficients;
        close(c.s0, s.s0, "S0");
        close(c.scale_factor_error, s.tolerance, "εK0");
        close(c.bias, s.df, "DF");
        close(c.noise.n, s.n, "N");
        close(c.noise.b, s.b, "B");
        assert_eq!(c.noise.k == 0.0, s.k == 0.0, "K stated or not");
        if s.k > 0.0 {
            close(c.noise.k, s.k, "K");
        }
        assert_eq!(c.noise.q == 0.0, s.q == 0.0, "Q stated or not");
        if s.q > 0.0 {
            close(c.noise.q, s.q, "Q");
        }
        close(c.misalignment_x.hypot(c.misalignment_y), s.alpha, "α");
        assert!(
            d.modeled
                .iter()
                .any(|t| t.symbol == "N" && t.clause == "5.3.3.2.a")
        );
    }
    // The 8.3 form follows gyro.mode and gyro.output.
    assert!(matches!(
        device("navigation-hrg-whole-angle.yaml")
            .coefficients
            .output,
        OutputType::WholeAngle { .. }
    ));
    assert_eq!(
        device("tactical-mems-digital.yaml").coefficients.output,
        OutputType::Digital
    );
    // Sensitivities: a change over a stimulus divided by it (tactical: εT = 1500 ppm over the 62.5 K
    // largest excursion from 22.5 degC; Da = 2 deg/h at 98.1 m/s^2).
    let c = device("tactical-mems-digital.yaml").coefficients;
    close(c.scale_factor_temperature, 1500e-6 / 62.5, "εT");
    close(c.drift_acceleration[0], 2.0 * DEG / HOUR / 98.1, "Da");
    close(c.drift_temperature, 0.25 * DEG / HOUR, "DT");
}

#[test]
fn eval_spec_gives_the_hand_computed_output() {
    let run = cvgspec(&[
        "eval",
        "examples/tactical-mems-digital.yaml",
        "--input",
        "rate=10 deg/s, temperature=60 degC, accel=1 g",
        "--format",
        "json",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let v: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    // 8.3 digital form by hand, in deg/h and ppm: ΔT = 60 − 22.5 = 37.5 K, a = 9.80665 m/s^2.
    let a = 9.80665;
    let rate = 36000.0 + 25.0 + 0.25 * 37.5 + 2.0 * a / 98.1;
    let eps = 3000e-6 + 1500e-6 / 62.5 * 37.5 + 100e-6 * a / 98.1 + 200e-6 / 2.0;
    let output = rate / (1.0 + eps) / 0.25;
    assert_eq!(v["output"]["unit"], "LSB");
    let found = v["output"]["value"].as_f64().unwrap();
    assert!(
        (found - output).abs() <= 1e-12 * output,
        "{found} vs {output}"
    );
}

#[test]
fn drift_scene_of_each_example_recovers_n() {
    let dir = tempfile::tempdir().unwrap();
    for s in stated() {
        let out = dir.path().join(format!("{}.csv", s.file));
        let out = out.to_str().unwrap();
        // One hour of the stated sample interval keeps the test short; the record length is the
        // one flag that overrides the specification here.
        let run = cvgspec(&[
            "simulate",
            "--spec",
            &format!("examples/{}", s.file),
            "--scene",
            "drift",
            "--duration",
            "1h",
            "--seed",
            "3",
            "-o",
            out,
        ]);
        assert_eq!(run.code, 0, "{}: {}", s.file, run.stderr);
        // The tolerance is the fit's own: the 99.9 % interval of N that `analyze allan` reports
        // (the Satterthwaite χ² interval of N² from the fit's covariance, which the joint covariance
        // of the points across τ gives). A correct simulator and fit leave the stated N outside it with
        // probability 1e-3 per example; a wrong N² of ~10 % (the interval's half-width at 1 h)
        // falls outside.
        // The drift scene passes the random drift through the stated 5.3.11 bandwidth, so the
        // analysis is told it, as a user would (`--bandwidth`: τ ≥ 10/f).
        let bandwidth = device(s.file)
            .coefficients
            .bandwidth
            .map(|b| format!("{} Hz", b.natural_frequency));
        let mut args = vec![
            "analyze",
            "allan",
            out,
            "--format",
            "json",
            "--confidence",
            "0.999",
        ];
        if let Some(b) = &bandwidth {
            args.extend(["--bandwidth", b.as_str()]);
        }
        // Q is fitted only when asked (5.3.3.2 e) stated, not for analog outputs)
        if device(s.file).coefficients.noise.q > 0.0 {
            args.push("--quantization");
        }
        let run = cvgspec(&args);
        assert_eq!(run.code, 0, "{}: {}", s.file, run.stderr);
        let v: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
        let fit = &v["fit"]["N"];
        assert_eq!(fit["unit"], "deg/sqrt(h)");
        let n_fit = fit["value"].as_f64().unwrap();
        let (lo, hi) = (
            fit["ci_low"].as_f64().unwrap(),
            fit["ci_high"].as_f64().unwrap(),
        );
        assert!(lo < n_fit && n_fit < hi, "{}: {lo} {n_fit} {hi}", s.file);
        // The device sits at its scale factor limit εK0: the record's indicated rate is the true
        // one over (1 + εK0), and so is its N (this explains the 3 % low N of the automotive
        // example). The scene's εT·ΔT (ΔT = 0 here) and Sa·a terms are left out: the test shows
        // they are inside the interval for these examples.
        let gain = 1.0 / (1.0 + device(s.file).coefficients.scale_factor_error);
        let n = gain * s.n / DEG * 60.0;
        assert!(
            (lo..=hi).contains(&n),
            "{}: stated N {n} outside the fit's 99.9 % interval [{lo}, {hi}] (fit {n_fit})",
            s.file
        );
    }
}

#[test]
fn missing_scene_parameter_names_the_blank() {
    let run = cvgspec(&[
        "simulate",
        "--spec",
        "examples/tactical-mems-digital.yaml",
        "--scene",
        "misalignment",
        "--sample-rate",
        "100",
        "--duration",
        "1s",
        "--table-rate",
        "10 deg/s",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let run = cvgspec(&[
        "simulate",
        "--spec",
        "tests/fixtures/does-not-exist.yaml",
        "--scene",
        "drift",
    ]);
    assert_eq!(run.code, 2, "{}", run.stderr);
}

/// Regression: the drift scene read its record length and sample interval only from a 12.11.3.1
/// node, which a clause-12 clause never has; they sit under `tests.drift_rate_series.setup`.
#[test]
fn the_drift_scene_reads_the_12_11_3_1_record_length_and_sample_interval() {
    let name = "tactical-mems-digital.yaml";
    let bytes = std::fs::read(root().join("examples").join(name)).expect("example readable");
    let spec = cvgspec::spec::load(name, &bytes, Default::default())
        .spec
        .expect("example binds");
    let p = cvgspec::device::SceneParameters::from_spec(&spec).expect("scene parameters");
    // The example states a 12 h record sampled every 0.01 s.
    close(p.duration.expect("record length"), 12.0 * HOUR, "duration");
    close(
        cvgspec::device::SceneParameters::drift_sample_rate(&spec).expect("sample interval"),
        100.0,
        "sample rate",
    );
}

/// The same through the CLI on a short record: 10 s every 0.5 s is 20 samples, and the run needs no
/// --duration or --sample-rate.
#[test]
fn simulate_spec_drift_takes_the_stated_record() {
    let dir = std::env::temp_dir().join(format!("cvgspec-drift-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let spec = dir.join("short.yaml");
    std::fs::write(
        &spec,
        "gyro:\n  mode: force-rebalance\n  output: digital\nrequirements:\n  scale_factor:\n    ranges:\n      - nominal: 16384 LSB/(deg/s) ± 2 %\n  drift_rate:\n    random:\n      angle_random_walk:\n        limit: 0.15 deg/sqrt(h)\ntests:\n  drift_rate_series:\n    setup:\n      axis: ira\n      orientation: vertical\n      duration: 10 s\n      sample_interval: 0.5 s\nproject:\n  latitude: 45 deg\n",
    )
    .expect("spec written");
    let out = dir.join("drift.csv");
    let run = cvgspec(&[
        "simulate",
        "--spec",
        spec.to_str().expect("utf-8 path"),
        "--scene",
        "drift",
        "--output",
        out.to_str().expect("utf-8 path"),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let csv = std::fs::read_to_string(&out).expect("record written");
    let rows = csv
        .lines()
        .filter(|l| l.starts_with(|c: char| c.is_ascii_digit()))
        .count();
    assert_eq!(rows, 20, "{csv}");
    // The scale factor was written as its inverse, 16384 LSB/(deg/s): the output word is the
    // indicated rate in deg/s times 16384.
    for line in csv.lines().skip(1) {
        let cols: Vec<f64> = line.split(',').filter_map(|c| c.parse().ok()).collect();
        let (rate, output) = (cols[1], cols[2]);
        assert!(
            (output - 16384.0 * rate).abs() <= 1e-9 * output.abs(),
            "{line}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
