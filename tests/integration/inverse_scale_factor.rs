//! 5.3.2: a scale factor written as its inverse ("16384 LSB/(deg/s)", "7 mV/(deg/s)") is taken
//! wherever the scale factor is read, and printed as written.

use std::f64::consts::PI;

use cvgspec::check::{Options, check};
use cvgspec::device::Device;
use cvgspec::spec::BlankValue;

const DEG: f64 = PI / 180.0;

fn spec(output: &str, nominal: &str) -> String {
    format!(
        "gyro:\n  mode: force-rebalance\n  output: {output}\nrequirements:\n  scale_factor:\n    ranges:\n      - nominal: {nominal}\n"
    )
}

fn unit_findings(yaml: &str) -> Vec<String> {
    check("s.yaml", yaml.as_bytes(), Options::default())
        .diagnostics
        .iter()
        .filter(|d| d.code.starts_with("unit/"))
        .map(|d| format!("{}: {}", d.code, d.message))
        .collect()
}

#[test]
fn inverse_scale_factors_check_clean() {
    for (output, nominal) in [
        ("digital", "16384 LSB/(deg/s) ± 2 %"),
        ("analog", "7 mV/(deg/s) ± 5 %"),
        ("digital", "0.0000610 (deg/s)/LSB ± 2 %"),
    ] {
        let found = unit_findings(&spec(output, nominal));
        assert!(found.is_empty(), "{nominal}: {found:#?}");
    }
}

#[test]
fn the_inverse_is_inverted_on_load_and_printed_as_written() {
    let yaml = spec("digital", "16384 LSB/(deg/s) ± 2 %");
    let spec = cvgspec::spec::load("s.yaml", yaml.as_bytes(), Default::default())
        .spec
        .expect("binds");
    let f = spec
        .values_of("5.3.2", "scale factor")
        .next()
        .expect("filled");
    assert_eq!(f.value_text(), "16384 LSB/(deg/s) ± 2 %");
    let BlankValue::Tolerance(t) = &f.value else {
        panic!("a tolerance");
    };
    // By hand: S0 = 1/16384 (deg/s)/LSB; ±2 % on 1/S0 is −2/1.02 %, +2/0.98 % on S0.
    let s0 = DEG / 16384.0;
    let (lo, hi) = t.bounds_si();
    assert!((t.nominal.si_difference() - s0).abs() <= 1e-12 * s0);
    assert!((lo - DEG / (16384.0 * 1.02)).abs() <= 1e-12 * s0);
    assert!((hi - DEG / (16384.0 * 0.98)).abs() <= 1e-12 * s0);
    // The device (eval SPEC, simulate --spec, check --simulate) takes S0 and its upper tolerance.
    let device = Device::from_spec(&spec, 1.0 / 1000.0).expect("device");
    let c = &device.coefficients;
    assert!((c.s0 - s0).abs() <= 1e-12 * s0, "{}", c.s0);
    assert!((c.scale_factor_error - 0.02 / 0.98).abs() <= 1e-12);
}

#[test]
fn the_unit_error_lists_every_accepted_form_inverses_included() {
    let found = unit_findings(&spec("digital", "16384 LSB ± 2 %"));
    let message = found
        .iter()
        .find(|m| m.starts_with("unit/wrong-dimension"))
        .unwrap_or_else(|| panic!("{found:#?}"));
    for form in [
        "(deg/s)/V",
        "(deg/s)/Hz",
        "(deg/h)/LSB",
        "deg/LSB",
        "V/(deg/s)",
        "Hz/(deg/s)",
        "LSB/(deg/h)",
        "LSB/deg",
    ] {
        assert!(message.contains(form), "{form} in {message}");
    }
}

#[test]
fn eval_takes_an_inverse_scale_factor_flag() {
    // --scale-factor of an explicit device: 7 mV/(deg/s) is S0 = 1/7 (deg/s)/mV; a rate of 70 deg/s
    // then reads 490 mV.
    let run = crate::common::cvgspec(&[
        "eval",
        "--output-type",
        "analog",
        "--scale-factor",
        "7 mV/(deg/s)",
        "--input",
        "rate=70 deg/s",
        "--coefficients",
        "DF=0 deg/h",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(run.stdout.contains("0.490000000 V"), "{}", run.stdout);
}
