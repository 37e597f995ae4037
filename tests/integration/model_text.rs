//! Coefficients and inputs from `SYMBOL=quantity` text: units through the quantity module, dimension
//! checks, and the errors a user sees.

use cvgspec::model::text::{self, TextError};
use cvgspec::model::{Coefficients, OutputType};

const DEG: f64 = std::f64::consts::PI / 180.0;

/// Unit conversions are a product or quotient of a few exact factors: 4 ulp relative.
fn close(a: f64, b: f64) {
    assert!(
        (a - b).abs() <= 4.0 * f64::EPSILON * b.abs(),
        "{a:e} vs {b:e}"
    );
}

#[test]
fn coefficients_convert_to_si() {
    let mut c = Coefficients::ideal(OutputType::Rate, 1.0);
    text::apply_coefficients(
        &mut c,
        "DF=1 deg/h, ThetaY=0.5 mrad, epsK0=300 ppm, epsT=2 ppm/degC, DT=0.01 deg/h/degC, \
         Da=1 deg/h/g, Dc=0.1 (deg/h)/(g^2/Hz), N=0.15 deg/sqrt(h), qc=1e-4 rad/s/sqrt(s), Tc=100 s, \
         fn=200 Hz, zeta=0.7",
    )
    .unwrap();
    close(c.bias, DEG / 3600.0);
    close(c.misalignment_y, 0.5e-3);
    close(c.scale_factor_error, 300e-6);
    close(c.scale_factor_temperature, 2e-6);
    close(c.drift_temperature, 0.01 * DEG / 3600.0);
    close(c.drift_acceleration[0], DEG / 3600.0 / 9.80665);
    close(c.vibration.coning, 0.1 * DEG / 3600.0 / (9.80665 * 9.80665));
    close(c.noise.n, 0.15 * DEG / 60.0);
    assert_eq!(c.noise.markov.len(), 1);
    close(c.noise.markov[0].tc, 100.0);
    let bw = c.bandwidth.unwrap();
    close(bw.natural_frequency, 200.0);
    close(bw.damping, 0.7);
}

#[test]
fn scale_factor_dimension_follows_the_output_type() {
    close(
        text::scale_factor(&OutputType::Analog, "0.1 (deg/s)/V").unwrap(),
        0.1 * DEG,
    );
    close(
        text::scale_factor(&OutputType::WholeAngle { interval: 0.01 }, "1e-3 deg/LSB").unwrap(),
        1e-3 * DEG,
    );
    assert!(text::scale_factor(&OutputType::Digital, "0.1 (deg/s)/V").is_err());
}

#[test]
fn errors_name_the_symbol() {
    let mut c = Coefficients::ideal(OutputType::Rate, 1.0);
    let e = text::apply_coefficients(&mut c, "DF=1 deg/sqrt(h)").unwrap_err();
    assert!(
        matches!(&e, TextError::Quantity { symbol, .. } if symbol == "DF"),
        "{e}"
    );
    assert!(e.to_string().starts_with("DF: "), "{e}");
    let e = text::apply_noise(&mut c, "DF=1 deg/h").unwrap_err();
    assert!(matches!(e, TextError::UnknownSymbol { .. }));
    let e = text::apply_noise(&mut c, "qc=1e-4 rad/s/sqrt(s)").unwrap_err();
    assert_eq!(e, TextError::UnpairedMarkov);
    let e = text::apply_noise(&mut c, "N 0.1").unwrap_err();
    assert!(matches!(e, TextError::NoEquals { .. }));
    let e = text::inputs("rate=1 deg/s, rate=2 deg/s", 298.15).unwrap_err();
    assert!(matches!(e, TextError::Repeated { .. }));
}

#[test]
fn inputs_take_absolute_temperature_against_the_reference() {
    let x = text::inputs(
        "rate=10 deg/s, temperature=60 degC, accel=1 g, Vp=4.5 V",
        298.15,
    )
    .unwrap();
    close(x.omega[0], 10.0 * DEG);
    assert!((x.delta_temperature - 35.0).abs() < 1e-12);
    close(x.acceleration[0], 9.80665);
    assert_eq!(x.supply_voltage, Some(4.5));
}
