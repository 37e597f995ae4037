//! `cvgspec analyze` end to end on real files: results in the printed units, located data errors with
//! exit 1, unusable arguments with exit 2.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cvgspec"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn json(out: &Output) -> Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn nbs_csv() -> String {
    let mut n: u64 = 1_234_567_890;
    let mut s = String::from("time_s,rate\n");
    for k in 0..1000 {
        s.push_str(&format!("{k},{}\n", n as f64 / 2_147_483_647.0));
        n = 16_807 * n % 2_147_483_647;
    }
    s
}

/// The NBS set given in deg/h at 1 Hz (rate from `time_s`) prints the published ADEV in deg/h (to the
/// 7 digits published: ≤ 1e-6 relative, see analysis_allan.rs), with its terms and intervals.
#[test]
fn allan_json_reproduces_reference_in_printed_unit() {
    let dir = tempfile::tempdir().unwrap();
    let p = write(dir.path(), "nbs.csv", &nbs_csv());
    let v = json(&run(&[
        "analyze",
        "allan",
        p.to_str().unwrap(),
        "--unit",
        "deg/h",
        "--taus",
        "1,10,100",
        "--format",
        "json",
    ]));
    assert_eq!(v["samples"], 1000);
    assert_eq!(v["sample_rate_hz"], 1.0);
    assert_eq!(v["adev_unit"], "deg/h");
    let adev: Vec<f64> = serde_json::from_value(v["adev"].clone()).unwrap();
    for (a, want) in adev.iter().zip([2.922319e-1, 9.159953e-2, 3.241343e-2]) {
        assert!(((a - want) / want).abs() <= 1e-6, "{a} vs {want}");
    }
    assert_eq!(v["terms"], serde_json::json!([999, 981, 801]));
    let lo: Vec<f64> = serde_json::from_value(v["ci_low"].clone()).unwrap();
    let hi: Vec<f64> = serde_json::from_value(v["ci_high"].clone()).unwrap();
    for i in 0..3 {
        assert!(lo[i] < adev[i] && adev[i] < hi[i]);
    }
    assert_eq!(v["fit"]["N"]["unit"], "deg/sqrt(h)");
    assert_eq!(v["fit"]["K"]["unit"], "(deg/h)/sqrt(h)");
    // the same record in rad/s gives the same deviations in deg/h, scaled by the unit ratio
    let rad = nbs_csv()
        .lines()
        .skip(1)
        .map(|l| {
            let (t, r) = l.split_once(',').unwrap();
            let r: f64 = r.parse().unwrap();
            format!("{t},{}\n", r * std::f64::consts::PI / 180.0 / 3600.0)
        })
        .collect::<String>();
    let p = write(dir.path(), "rad.csv", &format!("time_s,rate\n{rad}"));
    let v = json(&run(&[
        "analyze",
        "allan",
        p.to_str().unwrap(),
        "--unit",
        "rad/s",
        "--taus",
        "1",
        "--format",
        "json",
    ]));
    let a = v["adev"][0].as_f64().unwrap();
    assert!(((a - 2.922319e-1) / 2.922319e-1).abs() <= 1e-6);
}

/// A raw f32 file of constant samples: exact zeros (not NaN) in every field.
#[test]
fn raw_f32_constant_record_gives_zeros() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("c.f32");
    let bytes: Vec<u8> = (0..5000).flat_map(|_| 0.25f32.to_le_bytes()).collect();
    std::fs::write(&p, bytes).unwrap();
    let v = json(&run(&[
        "analyze",
        "allan",
        p.to_str().unwrap(),
        "--sample-rate",
        "100Hz",
        "--format",
        "json",
    ]));
    assert_eq!(v["samples"], 5000);
    for key in ["adev", "ci_low", "ci_high"] {
        assert!(v[key].as_array().unwrap().iter().all(|x| x == 0.0), "{key}");
    }
    assert_eq!(v["fit"]["N"]["value"], 0.0);
}

#[test]
fn bad_records_exit_one_with_their_location() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (
            "empty.csv",
            "time_s,rate\n",
            "the `time_s` column has fewer than two times",
        ),
        ("one.csv", "rate\n1.0\n", "1 sample"),
        (
            "nan.csv",
            "time_s,rate\n0,1\n0.01,NaN\n0.02,1\n",
            "line 3, column `rate`",
        ),
        (
            "text.csv",
            "time_s,rate\n0,1\n0.01,x\n0.02,1\n",
            "line 3, column `rate`: `x`",
        ),
        (
            "gap.csv",
            "time_s,rate\n0,1\n0.01,,\n0.02,1\n",
            "line 3, column `rate`: the cell is empty",
        ),
        (
            "time.csv",
            "time_s,rate\n0,1\n0.01,1\n0.02,1\n0.05,1\n0.06,1\n",
            "line 5, column `time_s`",
        ),
    ];
    for (name, text, message) in cases {
        let p = write(dir.path(), name, text);
        // the time column gives the sample rate (and its gaps); without one, --sample-rate does
        let mut args = vec!["analyze", "allan", p.to_str().unwrap()];
        if !text.starts_with("time_s") {
            args.extend(["--sample-rate", "100"]);
        }
        let out = run(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{name}: {err}");
        assert!(err.contains(message), "{name}: {err}");
    }
    // a raw file with a NaN names the sample
    let p = dir.path().join("nan.f64");
    let bytes: Vec<u8> = [1.0f64, 2.0, f64::NAN, 3.0, 4.0]
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    std::fs::write(&p, bytes).unwrap();
    let out = run(&["analyze", "psd", p.to_str().unwrap(), "--sample-rate", "1"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("sample 2"));
}

#[test]
fn unusable_arguments_exit_two() {
    let dir = tempfile::tempdir().unwrap();
    let p = write(dir.path(), "r.csv", "rate\n1\n2\n3\n4\n5\n");
    let missing = dir.path().join("missing.csv");
    for args in [
        vec![
            "analyze",
            "allan",
            missing.to_str().unwrap(),
            "--sample-rate",
            "1",
        ],
        vec!["analyze", "allan", p.to_str().unwrap()], // no time_s, no --sample-rate
        vec![
            "analyze",
            "allan",
            p.to_str().unwrap(),
            "--sample-rate",
            "1",
            "--unit",
            "furlong",
        ],
        vec![
            "analyze",
            "allan",
            p.to_str().unwrap(),
            "--sample-rate",
            "1",
            "--unit",
            "V",
        ],
        vec![
            "analyze",
            "bias",
            p.to_str().unwrap(),
            "--orientation",
            "up",
        ], // no latitude
    ] {
        let out = run(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
    }
}

/// Bias in deg/h of a record at 1 deg/h plus the earth rate sensed pointing north at 60° latitude.
#[test]
fn bias_removes_the_earth_rate() {
    let dir = tempfile::tempdir().unwrap();
    let earth = 7.292_115e-5 * (60f64.to_radians()).cos(); // rad/s
    let rate_deg_h = 1.0 + earth.to_degrees() * 3600.0;
    let text: String = std::iter::once("rate\n".to_string())
        .chain((0..100).map(|_| format!("{rate_deg_h}\n")))
        .collect();
    let p = write(dir.path(), "b.csv", &text);
    let v = json(&run(&[
        "analyze",
        "bias",
        p.to_str().unwrap(),
        "--unit",
        "deg/h",
        "--orientation",
        "north",
        "--latitude",
        "60 deg",
        "--format",
        "json",
    ]));
    assert_eq!(v["bias"]["unit"], "deg/h");
    assert!((v["bias"]["value"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    assert!((v["earth_rate_removed"]["value"].as_f64().unwrap() - 7.52).abs() < 0.01);
}

/// Segments are averaged; S = 0.01 V/(deg/s) exactly on linear data; ±rates give zero asymmetry.
#[test]
fn scale_factor_from_segmented_csv() {
    let dir = tempfile::tempdir().unwrap();
    let mut text = String::from("segment,table_rate,output\n");
    for (seg, rate) in [
        (0, 0.0),
        (1, 10.0),
        (2, -10.0),
        (3, 100.0),
        (4, -100.0),
        (5, 0.0),
    ] {
        for j in 0..3 {
            let noise = [-1e-6, 0.0, 1e-6][j];
            text.push_str(&format!("{seg},{rate},{}\n", 0.05 + 0.01 * rate + noise));
        }
    }
    let p = write(dir.path(), "sf.csv", &text);
    let v = json(&run(&[
        "analyze",
        "scale-factor",
        p.to_str().unwrap(),
        "--output-unit",
        "V",
        "--format",
        "json",
    ]));
    assert_eq!(v["scale_factor"]["unit"], "V/(deg/s)");
    // the outputs are decimal strings of f64 sums: a few ulps of 1 V over a 200 deg/s spread
    assert!((v["scale_factor"]["value"].as_f64().unwrap() - 0.01).abs() < 1e-14);
    assert_eq!(v["linearity"]["residuals"].as_array().unwrap().len(), 4);
    assert!(v["asymmetry"]["max"]["value"].as_f64().unwrap().abs() < 1e-6);
    assert_eq!(v["zero_rate_output"]["unit"], "V");
}

/// Hand-computed 12.12.4.1 case (see analysis_scale_factor.rs) through the command line.
#[test]
fn misalignment_from_csv() {
    let dir = tempfile::tempdir().unwrap();
    let text = "position,direction,output\n0,+,0.52\n0,-,0.48\n90,+,0.4925\n90,-,0.5075\n";
    let p = write(dir.path(), "m.csv", text);
    let v = json(&run(&[
        "analyze",
        "misalignment",
        p.to_str().unwrap(),
        "--table-rate",
        "0.1 rad/s",
        "--scale-factor",
        "2 V/(rad/s)",
        "--output-unit",
        "V",
        "--format",
        "json",
    ]));
    assert_eq!(v["alpha"]["unit"], "mrad");
    assert!((v["delta1"]["value"].as_f64().unwrap() - 100.0).abs() < 1e-9);
    assert!((v["delta2"]["value"].as_f64().unwrap() + 37.5).abs() < 1e-9);
    let bad = write(dir.path(), "bad.csv", "position,direction,output\n45,+,1\n");
    let out = run(&[
        "analyze",
        "misalignment",
        bad.to_str().unwrap(),
        "--table-rate",
        "1 deg/s",
        "--scale-factor",
        "1",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("line 2, column `position`"));
}

/// White noise of variance σ² at f_s: the two-sided density is σ²/f_s on average over the bins.
/// The mean over K bins of a Welch estimate from S segments has relative standard error at most about
/// 1/√((K/2)·(S/2)), counting Hann-windowed neighbour bins and 50 %-overlapping segments as half
/// independent; with K = 1023, S = 31 that is 1.1 %, so 5 % is 4.4 standard errors.
#[test]
fn psd_of_white_noise_has_the_stated_level_and_sidedness() {
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("w.f64");
    let bytes: Vec<u8> = (0..32768)
        .flat_map(|_| {
            let z: f64 = StandardNormal.sample(&mut rng);
            (3.0 * z).to_le_bytes()
        })
        .collect();
    std::fs::write(&p, bytes).unwrap();
    let get = |sided: &str| {
        json(&run(&[
            "analyze",
            "psd",
            p.to_str().unwrap(),
            "--input-format",
            "f64le",
            "--sample-rate",
            "50",
            "--unit",
            "deg/h",
            "--segment",
            "2048",
            "--sided",
            sided,
            "--format",
            "json",
        ]))
    };
    let two = get("two");
    assert_eq!(two["psd_unit"], "(deg/h)^2/Hz");
    assert_eq!(two["sided"], "two");
    let v: Vec<f64> = serde_json::from_value(two["psd"].clone()).unwrap();
    let mean = v[1..v.len() - 1].iter().sum::<f64>() / (v.len() - 2) as f64;
    assert!((mean / (9.0 / 50.0) - 1.0).abs() < 0.05, "{mean}");
    let one = get("one");
    let w: Vec<f64> = serde_json::from_value(one["psd"].clone()).unwrap();
    assert!((w[10] / v[10] - 2.0).abs() < 1e-12);
    assert!((w[0] / v[0] - 1.0).abs() < 1e-12);
}

/// A white-noise record through a 10 Hz bandwidth (`simulate --filter`): the low pass lowers σ² at
/// τ0 (a second-order Butterworth passes white noise in an equivalent band of 1.11·f = 11 Hz of the
/// 50 Hz Nyquist band, so σ²(τ0) ≤ 0.22·N²/τ0, checked against half), and `analyze allan
/// --bandwidth 10Hz` reads τ ≥ 1 s and says why; `--terms N` fits N alone, and the stated N is inside
/// its 99.9 % interval.
#[test]
fn bandwidth_sets_the_tau_range_and_terms_fix_the_set() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("w.f64");
    let p = p.to_str().unwrap();
    let sim = run(&[
        "simulate",
        "--noise",
        "N=0.15 deg/sqrt(h)",
        "--filter",
        "10 Hz",
        "--sample-rate",
        "100",
        "--duration",
        "30min",
        "--seed",
        "4",
        "--output-format",
        "f64le",
        "-o",
        p,
    ]);
    assert!(
        sim.status.success(),
        "{}",
        String::from_utf8_lossy(&sim.stderr)
    );
    assert!(String::from_utf8_lossy(&sim.stdout).contains("bandwidth"));
    let v = json(&run(&[
        "analyze",
        "allan",
        p,
        "--sample-rate",
        "100",
        "--bandwidth",
        "10 Hz",
        "--terms",
        "N",
        "--confidence",
        "0.999",
        "--format",
        "json",
    ]));
    let n_deg_h = 0.15 * 60.0; // deg/h·√s
    let white_at_tau0 = n_deg_h * n_deg_h / 0.01;
    let a0 = v["adev"][0].as_f64().unwrap();
    assert!(a0 * a0 < 0.5 * white_at_tau0, "{a0}");
    assert_eq!(v["noise"]["tau_min_s"], 1.0);
    assert!(
        v["noise"]["tau_rule"]
            .as_str()
            .unwrap()
            .contains("bandwidth")
    );
    assert_eq!(v["noise"]["terms_fitted"], serde_json::json!(["N"]));
    let n = &v["fit"]["N"];
    let (lo, hi) = (
        n["ci_low"].as_f64().unwrap(),
        n["ci_high"].as_f64().unwrap(),
    );
    assert!(lo <= 0.15 && 0.15 <= hi, "[{lo}, {hi}]");
    let bad = run(&[
        "analyze",
        "allan",
        p,
        "--sample-rate",
        "100",
        "--terms",
        "N,X",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--terms"));
}
