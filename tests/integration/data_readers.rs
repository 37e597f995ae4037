//! `analyze` reads data files as test stations write them: quoted cells, `;` and tab separators,
//! comment lines, units in the header, a decimal comma when told, several channels with a frame
//! counter and a time channel, raw f32 files. The expected Allan deviations are written by hand from
//! 12.11.4.1.2 b): for M = 5 samples only n = 1 exists, with M − 1 = 4 terms, so
//! σ²(T0) = Σ (y_{k+1} − y_k)² / (2·4).

use std::path::{Path, PathBuf};

use serde_json::Value;

use super::common::cvgspec;

fn write(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

/// The ADEV points (deg/h) of `analyze allan --format json` with `args`.
fn adev(args: &[&str]) -> Vec<f64> {
    let mut all = vec!["analyze", "allan", "--format", "json"];
    all.extend(args);
    let run = cvgspec(&all);
    assert_eq!(run.code, 0, "{all:?}: {}", run.stderr);
    let v: Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(v["adev_unit"], "deg/h");
    v["adev"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn close(a: f64, b: f64) {
    // the reduction's rounding on five samples: a few ulps
    assert!((a - b).abs() <= 16.0 * f64::EPSILON * b.abs(), "{a} vs {b}");
}

/// Samples 1, 3, 2, 6, 4 deg/s: differences 2, −1, 4, −2, σ² = 25/8 (deg/s)², in deg/h.
const ONE_SEGMENT: f64 = 6363.961030678928; // √(25/8)·3600

#[test]
fn a_station_file_with_quotes_semicolons_units_and_a_decimal_comma() {
    let dir = tempfile::tempdir().unwrap();
    let text = "# rig 4, channel map v2\n\
                \"time [ms]\";\"gyro [deg/s]\";\"temp [degC]\";note\n\
                0;1,0;21,5;\"start; settled\"\n\
                10;3;21,5;\n\
                # operator paused the log here\n\
                20;2;21,6;\n\
                30;6,00;21,6;\"a \"\"quoted\"\" note\"\n\
                40;4;21,7;end\n";
    let p = write(dir.path(), "station.csv", text.as_bytes());
    let path = p.to_str().unwrap();
    let got = adev(&[path, "--decimal", ",", "--column", "gyro"]);
    assert_eq!(got.len(), 1);
    close(got[0], ONE_SEGMENT);
    // the header's deg/s is the unit: an explicit rad/s disagreeing with it is refused
    let clash = cvgspec(&[
        "analyze",
        "allan",
        path,
        "--decimal",
        ",",
        "--column",
        "gyro",
        "--unit",
        "rad/s",
    ]);
    assert_eq!(clash.code, 2, "{}", clash.stderr);
    assert!(clash.stderr.contains("disagrees"), "{}", clash.stderr);
    // without --decimal the first comma number is a located error with its fix
    let plain = cvgspec(&["analyze", "allan", path, "--column", "gyro"]);
    assert_eq!(plain.code, 1);
    assert!(
        plain
            .stderr
            .contains("line 3, column `gyro [deg/s]`: `1,0` has a decimal comma")
            && plain.stderr.contains("--decimal ,"),
        "{}",
        plain.stderr
    );
}

#[test]
fn a_tsv_and_a_raw_f32_file_give_the_same_hand_value() {
    let dir = tempfile::tempdir().unwrap();
    let tsv = write(
        dir.path(),
        "r.tsv",
        b"time_s\trate [deg/s]\n0\t1\n1\t3\n2\t2\n3\t6\n4\t4\n",
    );
    close(adev(&[tsv.to_str().unwrap()])[0], ONE_SEGMENT);
    let bytes: Vec<u8> = [1.0f32, 3.0, 2.0, 6.0, 4.0]
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    let raw = write(dir.path(), "r.f32", &bytes);
    close(
        adev(&[raw.to_str().unwrap(), "--sample-rate", "1"])[0],
        ONE_SEGMENT,
    );
}

/// A frame counter (wrapping at 16) with two frames dropped between 15 and 2 and one repeated.
const FRAMES: &str = "frame,time_s,rate [deg/s],status\n\
                      11,0,1,0\n12,1,3,0\n13,2,2,0\n14,3,6,0\n15,4,4,0\n\
                      2,7,5,0\n2,7,5,1\n3,8,5,0\n4,9,7,0\n5,10,1,0\n6,11,2,0\n";

#[test]
fn dropped_frames_are_an_error_or_split_or_filled() {
    let dir = tempfile::tempdir().unwrap();
    let p = write(dir.path(), "frames.csv", FRAMES.as_bytes());
    let path = p.to_str().unwrap();
    let base = ["--frame-counter", "frame", "--frame-modulus", "16"];
    let mut args = vec!["analyze", "allan", path];
    args.extend(base);
    let err = cvgspec(&args);
    assert_eq!(err.code, 1);
    assert!(
        err.stderr
            .contains("line 7, column `frame`: frame 2 follows frame 15: 2 frame(s) dropped"),
        "{}",
        err.stderr
    );
    // split: segments 1 3 2 6 4 and 5 5 7 1 2 (the repeat dropped); pooled n = 1:
    // (25 + (0 + 4 + 36 + 1)) / (2·(4 + 4)) = 66/16
    let mut split = vec![path];
    split.extend(base);
    split.extend(["--gaps", "split"]);
    let got = adev(&split);
    close(got[0], (66.0f64 / 16.0).sqrt() * 3600.0);
    // fill: 1 3 2 6 4 [4.333… 4.666…] 5 5 7 1 2, twelve samples; the first point n = 1 has 11
    // differences 2 −1 4 −2 1/3 1/3 1/3 0 2 −6 1: Σ² = 4+1+16+4+3·(1/9)+0+4+36+1 = 66 + 1/3
    let mut fill = vec![path];
    fill.extend(base);
    fill.extend(["--gaps", "fill"]);
    let got = adev(&fill);
    close(got[0], ((66.0f64 + 1.0 / 3.0) / 22.0).sqrt() * 3600.0);
}

#[test]
fn the_time_channel_must_increase_and_gives_the_rate() {
    let dir = tempfile::tempdir().unwrap();
    let back = write(
        dir.path(),
        "back.csv",
        b"time_s,rate\n0,1\n0.1,1\n0.1,2\n0.3,1\n0.4,1\n",
    );
    let out = cvgspec(&["analyze", "allan", back.to_str().unwrap()]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.contains(
            "line 4, column `time_s`: time 0.1 s after 0.1 s: the time channel must increase"
        ),
        "{}",
        out.stderr
    );
    // a time channel in ms with its unit in the header: 100 Hz
    let ms = write(
        dir.path(),
        "ms.csv",
        b"time [ms],rate\n0,1\n10,3\n20,2\n30,6\n40,4\n",
    );
    let run = cvgspec(&["analyze", "allan", ms.to_str().unwrap(), "--format", "json"]);
    let v: Value = serde_json::from_str(&run.stdout).unwrap();
    assert!((v["sample_rate_hz"].as_f64().unwrap() - 100.0).abs() <= 1e-12);
}
