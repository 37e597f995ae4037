//! Tests of `cvgspec::quantity`: every unit family the blanks of IEEE 1431-2004 use, every error kind,
//! and properties (format → parse round trip, no panic on any input).
//!
//! Exact expectations: a unit's SI factor is computed by the same f64 operations, in the same order, as
//! the written expression (deg/h is (π/180)/3600), so where the expected value is written as that same
//! expression the comparison is bit-exact (`assert_eq!` on f64). Where two different operation orders
//! meet, the tolerance is a few units in the last place, derived in the comment at that test.

use std::f64::consts::PI;

use cvgspec::quantity::{
    Dimension, Number, Quantity, QuantityError, Range, Statistic, Tolerance, Unit, UnitError,
    format_shortest, format_sig,
};
use proptest::prelude::*;

const DEG: f64 = PI / 180.0;

fn unit(s: &str) -> Unit {
    Unit::parse(s).unwrap_or_else(|e| panic!("{s}: {e}"))
}

fn si_factor(s: &str) -> f64 {
    unit(s).si_factor()
}

/// |a - b| within `ulps` units in the last place of b.
fn close_ulps(a: f64, b: f64, ulps: f64) -> bool {
    (a - b).abs() <= ulps * f64::EPSILON * b.abs()
}

// ---------------------------------------------------------------- unit families

#[test]
fn every_spelling_the_contract_lists_parses() {
    // QUANTITY_CONTRACT.md, doc comment of Unit::parse, in its order.
    let listed = [
        "deg/s",
        "°/s",
        "deg/h",
        "(deg/h)/sqrt(Hz)",
        "(°/h)/√Hz",
        "°/√h",
        "deg/sqrt(h)",
        "(deg/s)/V",
        "(deg/h)/LSB",
        "ppm",
        "%",
        "ppm/degC",
        "ppm/°C",
        "(deg/h)/g",
        "(deg/h)/(m/s^2)",
        "(deg/h)/(m/s²)",
        "(deg/h)/((m/s^2)^2/Hz)",
        "(deg/h)/(g^2/Hz)",
        "degC",
        "°C",
        "K",
        "s",
        "min",
        "h",
        "days",
        "years",
        "Hz",
        "kHz",
        "V",
        "mV",
        "ohm",
        "Ω",
        "Mohm",
        "W",
        "Pa",
        "kPa",
        "m",
        "mm",
        "cm",
        "um",
        "µm",
        "nm",
        "kg",
        "g",
        "m/s^2",
        "rad",
        "mrad",
        "urad",
        "µrad",
        "\u{3bc}rad",
        "deg",
        "arcsec",
        "″",
        "\"",
        "rad/s^2",
        "cm^3/s",
        "J/kg",
        "rd(Si)",
        "(J/kg)/s",
        "mT",
        "G",
        "dB",
        "W/m^2",
        "kg/m^3",
        "m/s",
        "mm/h",
        "LSB",
        "pulse",
        "1",
    ];
    for s in listed {
        let u = Unit::parse(s).unwrap_or_else(|e| panic!("{s}: {e}"));
        assert!(u.canonical().is_ascii(), "{s} -> {}", u.canonical());
    }
    assert_eq!(unit("\u{3bc}rad"), unit("\u{b5}rad"));
}

#[test]
fn angular_rate_units_are_exact() {
    // 1 deg/h = π/180/3600 rad/s: the same f64 operations in the same order, so bit-identical.
    assert_eq!(si_factor("deg/h"), PI / 180.0 / 3600.0);
    assert_eq!(si_factor("°/h"), PI / 180.0 / 3600.0);
    assert_eq!(si_factor("deg/s"), PI / 180.0);
    assert_eq!(si_factor("º/s"), PI / 180.0);
    assert_eq!(si_factor("rad/s"), 1.0);
    assert_eq!(si_factor("deg/min"), PI / 180.0 / 60.0);
    for s in ["deg/s", "°/s", "deg/h", "rad/s", "mrad/s", "arcsec/s"] {
        assert_eq!(unit(s).dimension(), Dimension::ANGULAR_RATE, "{s}");
    }
    assert_eq!(unit("°/s").canonical(), "deg/s");
    assert_ne!(Dimension::ANGULAR_RATE, Dimension::FREQUENCY);
}

#[test]
fn noise_coefficients_have_half_exponents() {
    // 5.3.3.2 a) angle random walk N in °/√h; c) rate random walk K in (°/h)/√h.
    let arw = unit("°/√h");
    assert_eq!(arw.canonical(), "deg/sqrt(h)");
    assert_eq!(arw.dimension(), Dimension::ANGLE_RANDOM_WALK);
    // sqrt(3600) = 60 exactly, so (π/180)/60.
    assert_eq!(arw.si_factor(), DEG / 60.0);
    assert_eq!(unit("deg/sqrt(h)"), arw);
    assert_eq!(unit("deg/h^1/2").dimension(), Dimension::ANGLE_RANDOM_WALK);
    assert_eq!(unit("deg*h^-1/2").dimension(), Dimension::ANGLE_RANDOM_WALK);
    assert_eq!(unit("deg/h^0.5").dimension(), Dimension::ANGLE_RANDOM_WALK);
    let rrw = unit("(°/h)/√h");
    assert_eq!(rrw.canonical(), "(deg/h)/sqrt(h)");
    assert_eq!(rrw.dimension(), Dimension::RATE_RANDOM_WALK);
    assert_eq!(rrw.si_factor(), DEG / 3600.0 / 60.0);
    // A rate noise density per √Hz has the dimension of an angle random walk.
    let density = unit("(°/h)/√Hz");
    assert_eq!(density.canonical(), "(deg/h)/sqrt(Hz)");
    assert_eq!(density.dimension(), Dimension::ANGLE_RANDOM_WALK);
    assert_eq!(density.si_factor(), DEG / 3600.0);
    assert_eq!(Dimension::ANGLE_RANDOM_WALK.name(), "angle·time^-1/2");
    // (°/h)/h of the bias trend, 5.3.3.1.1 a), is an angular acceleration.
    assert_eq!(unit("(°/h)/h").dimension(), Dimension::ANGULAR_ACCELERATION);
}

#[test]
fn scale_factor_units_and_their_inverses() {
    // 5.3.2 and 8.3: (°/s)/V, (°/s)/Hz, (°/h)/LSB, °/LSB and the inverse forms.
    let per_volt = unit("(°/s)/V");
    assert_eq!(per_volt.canonical(), "(deg/s)/V");
    assert_eq!(per_volt.si_factor(), DEG);
    let inverse = unit("V/(deg/s)");
    assert_eq!(
        inverse.dimension(),
        Dimension::DIMENSIONLESS
            .checked_div(per_volt.dimension())
            .unwrap()
    );
    assert_eq!(unit("(deg/s)/Hz").dimension(), Dimension::ANGLE);
    assert_eq!(
        unit("Hz/(deg/s)").dimension(),
        Dimension::DIMENSIONLESS
            .checked_div(Dimension::ANGLE)
            .unwrap()
    );
    let lsb = unit("(°/h)/LSB");
    assert_eq!(lsb.canonical(), "(deg/h)/LSB");
    assert_eq!(lsb.si_factor(), DEG / 3600.0);
    assert_eq!(unit("°/LSB").canonical(), "deg/LSB");
    assert_eq!(
        unit("LSB/(deg/s)").dimension(),
        unit("pulse/(rad/s)").dimension()
    );
    assert_ne!(lsb.dimension(), Dimension::ANGULAR_RATE);
}

#[test]
fn ppm_and_percent_are_interchangeable_ratios() {
    assert_eq!(si_factor("ppm"), 1e-6);
    assert_eq!(si_factor("%"), 1e-2);
    assert_eq!(unit("ppm").dimension(), unit("%").dimension());
    assert_eq!(unit("%").dimension(), Dimension::DIMENSIONLESS);
    let q = Quantity::parse("500 ppm").unwrap();
    assert_eq!(q.si(), 500.0 * 1e-6);
    assert_eq!(Quantity::parse("0.05 %").unwrap().si(), 0.05 * 1e-2);
    // ppm/°C (5.3.2.2.1 as a sensitivity): degC is linear in a compound.
    let per_c = unit("ppm/°C");
    assert_eq!(per_c.canonical(), "ppm/degC");
    assert_eq!(per_c.si_factor(), 1e-6);
    assert_eq!(per_c.to_si(2.0), 2e-6);
    assert_eq!(unit("ppm/K").dimension(), per_c.dimension());
}

#[test]
fn drift_sensitivities_of_5_3_3_1_2() {
    // a) per acceleration, in g or in m/s².
    let per_g = unit("(°/h)/g");
    assert_eq!(per_g.si_factor(), DEG / 3600.0 / 9.80665);
    let per_ms2 = unit("(°/h)/(m/s²)");
    assert_eq!(per_ms2.canonical(), "(deg/h)/(m/s^2)");
    assert_eq!(per_ms2.dimension(), per_g.dimension());
    assert_eq!(unit("(deg/h)/(m/s^2)"), per_ms2);
    // b) per °C, c) per °C/m, d) per °C/s (the seed's "(°/h)/ °C" has a blank inside).
    assert_eq!(unit("(°/h)/ °C").canonical(), "(deg/h)/degC");
    assert_eq!(unit("(°/h)/(°C/m)").canonical(), "(deg/h)/(degC/m)");
    assert_eq!(unit("(°/h)/(°C/s)").canonical(), "(deg/h)/(degC/s)");
    assert_eq!(unit("(deg/h)/degC").si_factor(), DEG / 3600.0);
    // f) to k) vibration sensitivities per (m/s²)²/Hz or g²/Hz.
    let psd = unit("(°/h)/((m/s2)2/Hz)");
    assert_eq!(psd.canonical(), "(deg/h)/((m/s^2)^2/Hz)");
    let psd_g = unit("(°/h)/(g²/Hz)");
    assert_eq!(psd_g.canonical(), "(deg/h)/(g^2/Hz)");
    assert_eq!(psd.dimension(), psd_g.dimension());
    assert_eq!(psd_g.si_factor(), DEG / 3600.0 / (9.80665 * 9.80665 / 1.0));
    assert_eq!(unit("(deg/h)/((m/s^2)^2/Hz)"), psd);
    // l) per (m/s²)/√Hz.
    assert_eq!(
        unit("(°/√h)/((m/s²)/√Hz)").dimension(),
        unit("(deg/sqrt(h))/(g/sqrt(Hz))").dimension()
    );
}

#[test]
fn temperature_is_absolute_alone_and_linear_in_compounds() {
    let c = unit("°C");
    assert_eq!(c.canonical(), "degC");
    assert_eq!(unit("℃"), c);
    assert_eq!(c.to_si(-40.0), -40.0 + 273.15);
    assert_eq!(c.from_si(c.to_si(25.0)), 25.0);
    assert_eq!(unit("K").to_si(300.0), 300.0);
    let q = Quantity::parse("85 degC").unwrap();
    assert_eq!(q.si(), 85.0 + 273.15);
    // A temperature difference is not an absolute temperature.
    assert_eq!(q.si_difference(), 85.0);
    assert_eq!(unit("degC").dimension(), unit("K").dimension());
    assert_eq!(unit("V/°C").to_si(1.0), 1.0);
}

#[test]
fn time_frequency_and_electrical_units() {
    assert_eq!(si_factor("min"), 60.0);
    assert_eq!(si_factor("ms"), 1e-3);
    assert_eq!(si_factor("h"), 3600.0);
    assert_eq!(unit("hours").canonical(), "h");
    assert_eq!(si_factor("days"), 86400.0);
    assert_eq!(unit("day").canonical(), "days");
    // Julian year, 365.25 d (IAU); a month is a twelfth of it.
    assert_eq!(si_factor("years"), 365.25 * 86400.0);
    assert_eq!(si_factor("months"), 365.25 * 86400.0 / 12.0);
    assert_eq!(si_factor("kHz"), 1e3);
    assert_eq!(unit("Hz").dimension(), Dimension::FREQUENCY);
    assert_eq!(unit("V").dimension(), Dimension::VOLTAGE);
    assert_eq!(si_factor("mV"), 1e-3);
    assert_eq!(unit("Ω").canonical(), "ohm");
    assert_eq!(unit("\u{2126}").canonical(), "ohm");
    assert_eq!(si_factor("Mohm"), 1e6);
    assert_eq!(unit("MΩ").canonical(), "Mohm");
    assert_eq!(unit("ohm").dimension(), Dimension::RESISTANCE);
    assert_eq!(unit("V/A").dimension(), Dimension::RESISTANCE);
    assert_eq!(unit("W").dimension(), Dimension::POWER);
    assert_eq!(unit("V*A").dimension(), Dimension::POWER);
    assert_eq!(unit("µA").canonical(), "uA");
    assert_eq!(si_factor("nA"), 1e-9);
}

#[test]
fn mechanical_and_environmental_units() {
    assert_eq!(unit("Pa").dimension(), Dimension::PRESSURE);
    assert_eq!(si_factor("kPa"), 1e3);
    assert_eq!(si_factor("mm"), 1e-3);
    assert_eq!(si_factor("cm"), 1e-2);
    assert_eq!(unit("µm"), unit("um"));
    assert_eq!(unit("μm"), unit("um"));
    assert_eq!(si_factor("nm"), 1e-9);
    assert_eq!(unit("m/s^2").dimension(), Dimension::ACCELERATION);
    assert_eq!(unit("m/s²"), unit("m/s^2"));
    assert_eq!(unit("m/s2"), unit("m/s^2"));
    assert_eq!(unit("rad/s2").dimension(), Dimension::ANGULAR_ACCELERATION);
    assert_eq!(unit("m/s").dimension(), Dimension::VELOCITY);
    assert_eq!(unit("mm/h").dimension(), Dimension::VELOCITY);
    assert_eq!(unit("kg/m3").canonical(), "kg/m^3");
    assert_eq!(unit("kg/m^3").dimension(), Dimension::DENSITY);
    assert_eq!(unit("W/m2").dimension(), Dimension::IRRADIANCE);
    // Leak rate, cm³/s.
    let leak = unit("cm³/s");
    assert_eq!(leak.canonical(), "cm^3/s");
    assert_eq!(leak.dimension(), Dimension::VOLUME_FLOW);
    assert_eq!(leak.si_factor(), 1e-2 * 1e-2 * 1e-2);
    // Radiation: dose in J/kg or rd(Si) (1 rd = 0.01 Gy, NIST SP 811), dose rate, fluence per cm².
    assert_eq!(unit("rd(Si)").dimension(), Dimension::ABSORBED_DOSE);
    assert_eq!(unit("J/kg").dimension(), Dimension::ABSORBED_DOSE);
    assert_eq!(si_factor("rd(Si)"), 1e-2);
    assert_eq!(unit("rd(Si)/s").dimension(), Dimension::DOSE_RATE);
    assert_eq!(unit("(J/kg)/s").dimension(), Dimension::DOSE_RATE);
    assert_eq!(unit("/cm2").canonical(), "1/cm^2");
    assert_eq!(unit("1/cm^2").dimension(), Dimension::FLUENCE);
    assert_eq!(unit("MeV").dimension(), Dimension::ENERGY);
    // Magnetic field: mT and gauss (1 G = 1e-4 T).
    assert_eq!(si_factor("mT"), 1e-3);
    assert_eq!(si_factor("G"), 1e-4);
    assert_eq!(unit("G").dimension(), Dimension::MAGNETIC_FLUX_DENSITY);
    // Acoustic level in dB is its own dimension, never a ratio.
    assert_eq!(unit("dB").dimension(), Dimension::LEVEL);
    assert_ne!(unit("dB").dimension(), unit("%").dimension());
}

#[test]
fn g_is_gravity_or_gram_by_expected_dimension() {
    // Standard gravity, 9.80665 m/s² (3rd CGPM, 1901).
    assert_eq!(unit("g").si_factor(), 9.80665);
    assert_eq!(unit("g").dimension(), Dimension::ACCELERATION);
    let gram = Unit::parse_for("g", Dimension::MASS).unwrap();
    assert_eq!(gram.si_factor(), 1e-3);
    assert_eq!(gram.canonical(), "g");
    assert_eq!(
        Unit::parse_for("g", Dimension::ACCELERATION)
            .unwrap()
            .si_factor(),
        9.80665
    );
    assert_eq!(
        Quantity::parse_for("50 g", Dimension::MASS).unwrap().si(),
        50.0 * 1e-3
    );
    assert_eq!(
        Quantity::parse_for("50 g", Dimension::ACCELERATION)
            .unwrap()
            .si(),
        50.0 * 9.80665
    );
    assert_eq!(unit("kg").si_factor(), 1.0);
}

#[test]
fn angles() {
    assert_eq!(si_factor("deg"), DEG);
    assert_eq!(unit("°"), unit("deg"));
    assert_eq!(unit("″").canonical(), "arcsec");
    assert_eq!(unit("\"").canonical(), "arcsec");
    assert_eq!(unit("''").canonical(), "arcsec");
    assert_eq!(si_factor("arcsec"), DEG / 3600.0);
    assert_eq!(unit("'").canonical(), "arcmin");
    assert_eq!(si_factor("mrad"), 1e-3);
    assert_eq!(unit("µrad"), unit("urad"));
    assert_eq!(unit("μrad"), unit("urad"));
    assert_eq!(Quantity::parse("20\"").unwrap().to_string(), "20 arcsec");
    assert_eq!(Quantity::parse("5°").unwrap().to_string(), "5 deg");
}

#[test]
fn exponent_factors_are_exact() {
    // x^n is n-1 multiplications, x^(n/2) adds one correctly rounded sqrt, a negative power is 1/x^|n|:
    // the same operations written out below, so bit-identical.
    assert_eq!(si_factor("km^3"), 1e3 * 1e3 * 1e3);
    assert_eq!(si_factor("km^-2"), 1.0 / (1e3 * 1e3));
    assert_eq!(si_factor("km⁻²"), 1.0 / (1e3 * 1e3));
    assert_eq!(si_factor("h^-1/2"), 1.0 / 60.0);
    assert_eq!(si_factor("h^3/2"), 3600.0 * 60.0);
    assert_eq!(si_factor("min^1/2"), 60f64.sqrt());
    assert_eq!(si_factor("sqrt(kHz)"), 1e3f64.sqrt());
    assert_eq!(si_factor("√kHz"), 1e3f64.sqrt());
    assert_eq!(si_factor("g^2"), 9.80665 * 9.80665);
    assert_eq!(si_factor("1/h"), 1.0 / 3600.0);
    assert_eq!(si_factor("deg*h"), DEG * 3600.0);
}

#[test]
fn canonical_spelling_is_stable_and_keeps_the_writers_grouping() {
    let cases = [
        ("(°/h)/√Hz", "(deg/h)/sqrt(Hz)"),
        ("°/√h", "deg/sqrt(h)"),
        ("deg / s", "deg/s"),
        ("(deg/h)/((m/s²)²/Hz)", "(deg/h)/((m/s^2)^2/Hz)"),
        ("m·s⁻²", "m*s^-2"),
        ("deg*h^(-1/2)", "deg*h^-1/2"),
        ("√(Hz)", "sqrt(Hz)"),
        ("1/s", "1/s"),
        ("Hz^½", "Hz^1/2"),
    ];
    for (written, canonical) in cases {
        let u = match Unit::parse(written) {
            Ok(u) => u,
            Err(e) if written.contains('½') => {
                // "½" is not in the grammar: it must be a clear syntax error, not a panic.
                assert!(matches!(e, UnitError::Syntax { .. }), "{e}");
                continue;
            }
            Err(e) => panic!("{written}: {e}"),
        };
        assert_eq!(u.canonical(), canonical, "{written}");
        assert_eq!(
            unit(canonical).canonical(),
            canonical,
            "canonical of {written} is not stable"
        );
    }
}

#[test]
fn dimension_names_for_messages() {
    let name = |s: &str| unit(s).dimension().name();
    assert_eq!(name("deg/s"), "angular rate");
    assert_eq!(name("(deg/s)/V"), "angular rate per voltage");
    assert_eq!(name("(deg/h)/LSB"), "angular rate per count");
    assert_eq!(name("LSB/(deg/s)"), "count per angular rate");
    assert_eq!(name("(deg/h)/degC"), "angular rate per temperature");
    assert_eq!(
        name("(deg/h)/(degC/m)"),
        "angular rate per temperature gradient"
    );
    assert_eq!(
        name("(deg/h)/(degC/s)"),
        "angular rate per temperature rate"
    );
    assert_eq!(
        name("(deg/h)/(g^2/Hz)"),
        "angular rate per acceleration spectral density"
    );
    // (°/√h)/(g/√Hz) of 5.3.3.1.2 l) reduces to the dimension of (°/h)/g: angle·length^-1·time.
    assert_eq!(
        name("(deg/sqrt(h))/(g/sqrt(Hz))"),
        "angular rate per acceleration"
    );
    assert_eq!(
        name("(deg/h)/(g/sqrt(Hz))"),
        "angular rate per acceleration noise density"
    );
    assert_eq!(name("(deg/sqrt(h))/V"), "angle random walk per voltage");
    assert_eq!(name("ppm/degC"), "inverse temperature");
    assert_eq!(name("V/degC"), "voltage per temperature");
    assert_eq!(name("deg/sqrt(h)"), "angle·time^-1/2");
    // No named quotient: the formula over base dimensions, angle first.
    assert_eq!(name("deg*m^3"), "angle·length^3");
    assert_eq!(Dimension::ANGULAR_RATE.to_string(), "angular rate");
}

#[test]
fn unicode_notation_for_documents() {
    for (written, typographic) in [
        ("deg/sqrt(h)", "°/√h"),
        ("(deg/h)/sqrt(Hz)", "(°/h)/√Hz"),
        ("m/s^2", "m/s²"),
        ("urad", "µrad"),
        ("degC", "°C"),
        ("Mohm", "MΩ"),
        ("m*s^-2", "m·s⁻²"),
        ("(deg/h)/((m/s^2)^2/Hz)", "(°/h)/((m/s²)²/Hz)"),
        ("sqrt(h)^3", "(√h)³"),
        ("sqrt(m/s)", "√(m/s)"),
        ("deg*h^-1/2", "°·h^-1/2"),
        ("arcsec", "″"),
    ] {
        assert_eq!(unit(written).unicode(), typographic, "{written}");
        let back = unit(typographic);
        assert_eq!(back.si_factor(), unit(written).si_factor(), "{typographic}");
        assert_eq!(back.dimension(), unit(written).dimension(), "{typographic}");
    }
}

#[test]
fn same_unit_however_written() {
    assert!(unit("deg/s/V").same_as(&unit("(°/s)/V")));
    assert!(unit("(deg/h)/g").same_as(&unit("deg/(h*g)")));
    assert!(unit("deg/sqrt(h)").same_as(&unit("deg*h^-1/2")));
    assert!(unit("mbar").same_as(&unit("hPa")));
    assert!(!unit("ppm").same_as(&unit("%")));
    assert!(!unit("degC").same_as(&unit("K")));
    assert!(!unit("Hz").same_as(&unit("1/s*rad")));
}

// ---------------------------------------------------------------- numbers and quantities

#[test]
fn numbers_keep_the_writers_digits() {
    let n = Number::parse("0.30").unwrap();
    assert_eq!(n.text, "0.30");
    assert_eq!(n.value, 0.3);
    assert_eq!(Number::parse("1e-3").unwrap().value, 1e-3);
    assert_eq!(Number::parse("1.5E6").unwrap().value, 1.5e6);
    assert_eq!(Number::parse("-40").unwrap().value, -40.0);
    assert_eq!(Number::parse("+.5").unwrap().value, 0.5);
    assert_eq!(Number::parse("−40").unwrap().text, "-40");
    let q = Quantity::parse("0.30 deg/s").unwrap();
    assert_eq!(q.to_string(), "0.30 deg/s");
    assert_eq!(Quantity::parse("490 °/s").unwrap().to_string(), "490 deg/s");
    assert_eq!(Quantity::parse("1e-3 rad/s").unwrap().si(), 1e-3);
    assert_eq!(Quantity::parse("85°C").unwrap().to_string(), "85 degC");
    assert_eq!(Quantity::parse("0.5").unwrap().unit, Unit::one());
}

#[test]
fn quantity_si_and_back() {
    let q = Quantity::parse("0.15 deg/sqrt(h)").unwrap();
    assert_eq!(q.si(), 0.15 * (DEG / 60.0));
    assert_eq!(q.value(), 0.15);
    let back = Quantity::from_si(q.si(), q.unit.clone());
    // v·f/f is within one rounding of v: two correctly rounded operations, relative error ≤ 2·ε/2 = ε.
    assert!(close_ulps(back.value(), 0.15, 1.0));
    // A computed value prints with the shortest text that reads back exactly.
    let computed = Quantity::new(0.1 + 0.2, unit("deg/h"));
    assert_eq!(computed.number.text, "0.30000000000000004");
    assert_eq!(Quantity::parse(&computed.to_string()).unwrap(), computed);
    assert_eq!(format_sig(0.1 + 0.2, 2), "0.30");
    assert_eq!(format_shortest(1e-9), "1e-9");
}

#[test]
fn conversion_between_units_of_one_dimension() {
    let q = Quantity::parse("1 deg/s").unwrap();
    assert_eq!(
        q.to_unit(&unit("deg/h")).unwrap().value(),
        PI / 180.0 / (PI / 180.0 / 3600.0)
    );
    // 0 degC is 273.15 K: conversion between temperature scales is absolute.
    assert_eq!(
        Quantity::parse("0 degC")
            .unwrap()
            .to_unit(&unit("K"))
            .unwrap()
            .value(),
        273.15
    );
    assert!(matches!(
        q.to_unit(&unit("Hz")),
        Err(QuantityError::WrongDimension { .. })
    ));
}

#[test]
fn mapping_form_with_the_writers_number_text() {
    let q = Quantity::from_number_for(
        Number::parse("0.30").unwrap(),
        "°/h",
        Dimension::ANGULAR_RATE,
    )
    .unwrap();
    assert_eq!(q.to_string(), "0.30 deg/h");
    assert_eq!(q, Quantity::parse("0.30 deg/h").unwrap());
    assert!(matches!(
        Quantity::from_number_for(Number::parse("2").unwrap(), "Hz", Dimension::ANGULAR_RATE),
        Err(QuantityError::WrongDimension { .. })
    ));
    assert!(matches!(
        Quantity::from_number_for(Number::parse("2").unwrap(), "", Dimension::ANGULAR_RATE),
        Err(QuantityError::MissingUnit { .. })
    ));
}

#[test]
fn mapping_forms_equal_compact_forms() {
    assert_eq!(
        Quantity::from_parts(490.0, "deg/s").unwrap(),
        Quantity::parse("490 deg/s").unwrap()
    );
    assert_eq!(
        Quantity::from_parts_for(50.0, "g", Dimension::MASS)
            .unwrap()
            .si(),
        50.0 * 1e-3
    );
    assert_eq!(
        Range::from_parts(-40.0, 85.0, "degC").unwrap(),
        Range::parse("-40 .. 85 degC").unwrap()
    );
    assert_eq!(
        Tolerance::from_parts(0.0, 20.0, 20.0, "deg/h", None).unwrap(),
        Tolerance::parse("0 ± 20 deg/h").unwrap()
    );
    assert_eq!(
        Tolerance::from_parts_for(
            10.0,
            500.0,
            500.0,
            "(deg/s)/V",
            Some("ppm"),
            unit("(deg/s)/V").dimension()
        )
        .unwrap(),
        Tolerance::parse("10 (deg/s)/V ± 500 ppm").unwrap()
    );
}

// ---------------------------------------------------------------- ranges and tolerances

#[test]
fn ranges() {
    let r = Range::parse("-40 .. 85 degC").unwrap();
    assert_eq!(r.low.value(), -40.0);
    assert_eq!(r.high.value(), 85.0);
    assert_eq!(r.low.unit, unit("degC"));
    assert_eq!(r.to_string(), "-40 .. 85 degC");
    assert_eq!(Range::parse("-40 to 85 °C").unwrap(), r);
    assert_eq!(Range::parse("-40 degC .. 85 degC").unwrap(), r);
    let sym = Range::parse("±490 deg/s").unwrap();
    assert_eq!(sym.low.number.text, "-490");
    assert_eq!(sym.high.number.text, "490");
    assert_eq!(Range::parse("+-490 deg/s").unwrap(), sym);
    assert!(sym.contains(&Quantity::parse("8 rad/s").unwrap()));
    assert!(!sym.contains(&Quantity::parse("9 rad/s").unwrap()));
    // Ends in different units compare in SI: -40 degC (233.15 K) is below 300 K.
    let mixed = Range::parse("-40 degC .. 300 K").unwrap();
    assert_eq!(mixed.to_string(), "-40 degC .. 300 K");
    assert!(Range::parse_for("10 .. 100 Hz", Dimension::FREQUENCY).is_ok());
}

#[test]
fn tolerances() {
    let t = Tolerance::parse("0 ± 20 deg/h").unwrap();
    assert_eq!(t.nominal.unit, unit("deg/h"));
    assert_eq!(t.plus_si(), 20.0 * (DEG / 3600.0));
    assert_eq!(t.minus_si(), t.plus_si());
    assert_eq!(t.to_string(), "0 ± 20 deg/h");
    assert_eq!(Tolerance::parse("0 +- 20 deg/h").unwrap(), t);
    assert_eq!(Tolerance::parse("0 +/- 20 °/h").unwrap(), t);
    // Temperature tolerances are differences: 2 degC is 2 K, not 275.15 K.
    let asym = Tolerance::parse("23 +2/-1 degC").unwrap();
    assert_eq!(asym.plus_si(), 2.0);
    assert_eq!(asym.minus_si(), 1.0);
    assert_eq!(asym.nominal.si(), 23.0 + 273.15);
    assert_eq!(asym.to_string(), "23 +2/-1 degC");
    assert_eq!(asym.bounds_si(), (23.0 + 273.15 - 1.0, 23.0 + 273.15 + 2.0));
    // 5.3.2: a scale factor ± ppm is relative to the nominal.
    let sf = Tolerance::parse("10 (deg/s)/V ± 500 ppm").unwrap();
    assert!(sf.is_relative());
    assert_eq!(sf.plus_si(), 500.0 * 1e-6 * (10.0 * DEG));
    assert_eq!(sf.to_string(), "10 (deg/s)/V ± 500 ppm");
    let sf_dim = unit("(deg/s)/V").dimension();
    assert_eq!(
        Tolerance::parse_for("10 (°/s)/V ± 0.05 %", sf_dim)
            .unwrap()
            .plus
            .unit,
        unit("%")
    );
    // The 5.3.5 operating temperature "____ ± _____ °C".
    assert_eq!(
        Tolerance::parse_for("71 ± 2 °C", Dimension::TEMPERATURE)
            .unwrap()
            .plus_si(),
        2.0
    );
}

// ---------------------------------------------------------------- statistics

#[test]
fn statistics() {
    assert_eq!(Statistic::parse("maximum").unwrap(), Statistic::Maximum);
    assert_eq!(Statistic::parse("1σ").unwrap(), Statistic::OneSigma);
    assert_eq!(Statistic::parse("1 sigma").unwrap(), Statistic::OneSigma);
    assert_eq!(Statistic::parse("1-sigma").unwrap(), Statistic::OneSigma);
    assert_eq!(Statistic::parse("p-p").unwrap(), Statistic::PeakToPeak);
    assert_eq!(
        Statistic::parse("peak to peak").unwrap(),
        Statistic::PeakToPeak
    );
    assert_eq!(Statistic::parse("RMS").unwrap(), Statistic::Rms);
    assert_eq!(
        Statistic::parse("maximum spread").unwrap(),
        Statistic::MaximumSpread
    );
    for s in Statistic::all() {
        assert_eq!(Statistic::parse(s.canonical()).unwrap(), s);
    }
    assert_eq!(Statistic::OneSigma.canonical(), "1-sigma");
    assert_eq!(
        Statistic::parse("maximun"),
        Err(QuantityError::UnknownStatistic {
            found: "maximun".to_string(),
            suggestion: Some("maximum".to_string())
        })
    );
    assert!(matches!(
        Statistic::parse("whatever"),
        Err(QuantityError::UnknownStatistic {
            suggestion: None,
            ..
        })
    ));
}

// ---------------------------------------------------------------- every error kind

#[test]
fn unknown_units_suggest_the_closest_spelling() {
    let e = Unit::parse("degs/h").unwrap_err();
    assert_eq!(
        e,
        UnitError::Unknown {
            found: "degs".to_string(),
            suggestion: Some("deg".to_string())
        }
    );
    assert_eq!(
        e.to_string(),
        "unknown unit \"degs\"; did you mean \"deg\"?"
    );
    assert!(
        matches!(Unit::parse("hz"), Err(UnitError::Unknown { suggestion: Some(s), .. }) if s == "Hz")
    );
    assert!(
        matches!(Unit::parse("KHz"), Err(UnitError::Unknown { suggestion: Some(s), .. }) if s == "kHz")
    );
    assert!(matches!(
        Unit::parse("furlong"),
        Err(UnitError::Unknown {
            suggestion: None,
            ..
        })
    ));
    assert!(matches!(
        Quantity::parse("490 degs/s"),
        Err(QuantityError::Unit(UnitError::Unknown { .. }))
    ));
}

#[test]
fn malformed_units_are_syntax_errors() {
    for bad in [
        "",
        "deg/",
        "(deg/h",
        "deg/h)",
        "deg s",
        "m^",
        "m^1/3",
        "m^0",
        "2/s",
        "sqrt h",
        "m^99",
        "√",
        "deg**s",
        "s^1/4",
        "sqrt(sqrt(h))",
    ] {
        assert!(
            matches!(Unit::parse(bad), Err(UnitError::Syntax { .. })),
            "{bad:?} -> {:?}",
            Unit::parse(bad)
        );
    }
    let deep = format!("{}s{}", "(".repeat(100), ")".repeat(100));
    assert!(matches!(Unit::parse(&deep), Err(UnitError::Syntax { .. })));
}

#[test]
fn wrong_dimensions_name_both_dimensions() {
    let e = Quantity::parse_for("490 Hz", Dimension::ANGULAR_RATE).unwrap_err();
    assert_eq!(
        e,
        QuantityError::WrongDimension {
            found: "490 Hz".to_string(),
            found_dimension: Dimension::FREQUENCY,
            expected: Dimension::ANGULAR_RATE
        }
    );
    assert_eq!(
        e.to_string(),
        "\"490 Hz\" measures frequency, but a unit of angular rate is expected"
    );
    assert!(matches!(
        Unit::parse_for("deg/h", Dimension::ANGLE_RANDOM_WALK),
        Err(UnitError::WrongDimension { .. })
    ));
    assert_eq!(
        Quantity::parse_for("490", Dimension::ANGULAR_RATE),
        Err(QuantityError::MissingUnit {
            found: "490".to_string(),
            expected: Dimension::ANGULAR_RATE
        })
    );
    assert!(Quantity::parse_for("0.5", Dimension::DIMENSIONLESS).is_ok());
    assert!(matches!(
        Range::parse("0 Hz .. 5 deg/s"),
        Err(QuantityError::WrongDimension { .. })
    ));
    assert!(matches!(
        Tolerance::parse("0 deg/h ± 2 V"),
        Err(QuantityError::WrongDimension { .. })
    ));
    // A nominal without a unit cannot take one from a relative tolerance.
    assert_eq!(
        Tolerance::parse_for("10 ± 500 ppm", unit("(deg/s)/V").dimension()),
        Err(QuantityError::MissingUnit {
            found: "10".to_string(),
            expected: unit("(deg/s)/V").dimension()
        })
    );
    // A relative tolerance of an absolute temperature has no meaning.
    assert_eq!(
        Tolerance::parse("23 degC ± 1 %"),
        Err(QuantityError::RelativeTemperatureTolerance {
            found: "1 %".to_string()
        })
    );
}

#[test]
fn non_numbers_and_non_finite_values_are_rejected() {
    for bad in ["nan deg/s", "NaN", "inf deg/s", "-infinity", "1e999 deg/s"] {
        assert!(
            matches!(Quantity::parse(bad), Err(QuantityError::NotFinite { .. })),
            "{bad}"
        );
    }
    for bad in ["0x10 deg/s", "deg/s", "1,5 deg/s", "1.2.3 V", "abc"] {
        assert!(
            matches!(Quantity::parse(bad), Err(QuantityError::NotANumber { .. })),
            "{bad}"
        );
    }
    assert!(matches!(
        Quantity::from_parts(f64::NAN, "deg/s"),
        Err(QuantityError::NotFinite { .. })
    ));
    assert!(matches!(
        Range::from_parts(0.0, f64::INFINITY, "s"),
        Err(QuantityError::NotFinite { .. })
    ));
    assert!(matches!(
        Quantity::parse("  "),
        Err(QuantityError::Syntax { .. })
    ));
}

#[test]
fn reversed_ranges_and_negative_tolerances_are_rejected() {
    assert_eq!(
        Range::parse("85 .. -40 degC"),
        Err(QuantityError::Reversed {
            low: "85 degC".to_string(),
            high: "-40 degC".to_string()
        })
    );
    // Reversal is judged in SI: 300 K is above 0 degC.
    assert!(matches!(
        Range::parse("300 K .. 0 degC"),
        Err(QuantityError::Reversed { .. })
    ));
    assert!(matches!(
        Range::from_parts(2.0, 1.0, "s"),
        Err(QuantityError::Reversed { .. })
    ));
    assert!(matches!(
        Range::parse("40 degC"),
        Err(QuantityError::Syntax { .. })
    ));
    assert!(matches!(
        Tolerance::parse("0 ± -20 deg/h"),
        Err(QuantityError::NegativeTolerance { .. })
    ));
    assert!(matches!(
        Tolerance::from_parts(0.0, 1.0, -1.0, "deg/h", None),
        Err(QuantityError::NegativeTolerance { .. })
    ));
    assert!(matches!(
        Tolerance::parse("23 degC"),
        Err(QuantityError::Syntax { .. })
    ));
    assert!(matches!(
        Tolerance::parse("23 +2 degC"),
        Err(QuantityError::Syntax { .. })
    ));
}

// ---------------------------------------------------------------- properties

/// Units to draw from in the properties: one per family, with Unicode spellings among them.
const UNITS: &[&str] = &[
    "deg/s",
    "°/h",
    "rad/s",
    "(°/s)/V",
    "(deg/h)/LSB",
    "ppm",
    "%",
    "ppm/°C",
    "°/√h",
    "(°/h)/√Hz",
    "(°/h)/g",
    "(deg/h)/((m/s^2)^2/Hz)",
    "degC",
    "K",
    "s",
    "min",
    "h",
    "days",
    "Hz",
    "kHz",
    "V",
    "Mohm",
    "W",
    "kPa",
    "mm",
    "µm",
    "kg",
    "m/s²",
    "g",
    "arcsec",
    "µrad",
    "mrad",
    "cm^3/s",
    "rd(Si)",
    "(J/kg)/s",
    "mT",
    "dB",
    "W/m^2",
    "1/cm^2",
    "LSB",
    "1",
];

fn unit_strategy() -> impl Strategy<Value = Unit> {
    proptest::sample::select(UNITS).prop_map(unit)
}

/// Finite doubles of every magnitude, and short decimals as a writer types them.
fn value_strategy() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>().prop_filter("finite", |v| v.is_finite()),
        (-100_000i64..100_000, 0u32..6).prop_map(|(m, e)| m as f64 / 10f64.powi(e as i32)),
    ]
}

proptest! {
    #[test]
    fn quantity_format_then_parse_is_identity(v in value_strategy(), u in unit_strategy()) {
        let q = Quantity::new(v, u);
        let back = Quantity::parse_for(&q.to_string(), q.dimension()).unwrap();
        // Same text, same unit, and the value bit-identical (the text is shortest round-trip).
        prop_assert_eq!(back.value().to_bits(), q.value().to_bits());
        prop_assert_eq!(&back, &q);
    }

    #[test]
    fn written_numbers_keep_their_text(m in -1_000_000i64..1_000_000, e in 0usize..7, u in unit_strategy()) {
        let digits = format!("{:0>width$}", m.unsigned_abs(), width = e + 1);
        let (int, frac) = digits.split_at(digits.len() - e);
        let sign = if m < 0 { "-" } else { "" };
        let text = if e == 0 { format!("{sign}{int}") } else { format!("{sign}{int}.{frac}") };
        let q = Quantity::parse(&format!("{text} {}", u.canonical())).unwrap();
        prop_assert_eq!(&q.number.text, &text);
        let again = Quantity::parse_for(&q.to_string(), u.dimension()).unwrap();
        prop_assert_eq!(again, q);
    }

    #[test]
    fn range_format_then_parse_is_identity(a in value_strategy(), b in value_strategy(), u in unit_strategy()) {
        let (low, high) = if u.to_si(a) <= u.to_si(b) { (a, b) } else { (b, a) };
        let r = Range::from_numbers(Number::from_value(low), Number::from_value(high), u.clone()).unwrap();
        prop_assert_eq!(Range::parse_for(&r.to_string(), u.dimension()).unwrap(), r);
    }

    #[test]
    fn tolerance_format_then_parse_is_identity(
        n in value_strategy(),
        p in 0.0f64..1e6,
        m in 0.0f64..1e6,
        u in unit_strategy(),
        relative in any::<bool>(),
    ) {
        let tol_unit = if relative && !u.is_absolute_temperature() { Some(unit("ppm")) } else { None };
        let t = Tolerance::from_numbers(
            Number::from_value(n), Number::from_value(p), Number::from_value(m), u.clone(), tol_unit,
        ).unwrap();
        prop_assert_eq!(Tolerance::parse_for(&t.to_string(), u.dimension()).unwrap(), t);
    }

    #[test]
    fn mixed_unit_texts_round_trip(
        a in value_strategy(),
        b in value_strategy(),
        p in 0.0f64..1e6,
        m in 0.0f64..1e6,
        pair in proptest::sample::select(&[
            ("1", "ppm"), ("ppm", "1"), ("%", "ppm"), ("degC", "K"), ("deg/s", "rad/s"), ("g", "m/s^2"),
        ][..]),
    ) {
        // Ends or parts in two units of one dimension: each keeps its own unit through text.
        let (u, v) = (unit(pair.0), unit(pair.1));
        let (qa, qb) = (Quantity::new(a, u.clone()), Quantity::new(b, v.clone()));
        let (low, high) = if qa.si() <= qb.si() { (qa, qb) } else { (qb, qa) };
        let r = Range::from_quantities(low, high).unwrap();
        prop_assert_eq!(Range::parse_for(&r.to_string(), u.dimension()).unwrap(), r);
        let t = Tolerance::from_quantities(
            Quantity::new(a, u.clone()), Quantity::new(p, v.clone()), Quantity::new(m, v.clone()),
        ).unwrap();
        prop_assert_eq!(Tolerance::parse_for(&t.to_string(), u.dimension()).unwrap(), t);
        let t = Tolerance::from_quantities(
            Quantity::new(a, u.clone()), Quantity::new(p, v.clone()), Quantity::new(m, u.clone()),
        ).unwrap();
        prop_assert_eq!(Tolerance::parse_for(&t.to_string(), u.dimension()).unwrap(), t);
    }

    #[test]
    fn unicode_spelling_reads_back_as_the_same_unit(u in unit_strategy()) {
        let again = Unit::parse_for(u.unicode(), u.dimension()).unwrap();
        prop_assert_eq!(again.si_factor().to_bits(), u.si_factor().to_bits());
        prop_assert_eq!(again.to_si(1.0).to_bits(), u.to_si(1.0).to_bits());
        prop_assert_eq!(again.canonical(), u.canonical());
    }

    #[test]
    fn canonical_units_are_fixed_points(u in unit_strategy()) {
        let again = Unit::parse_for(u.canonical(), u.dimension()).unwrap();
        prop_assert_eq!(again, u);
    }

    #[test]
    fn parsing_never_panics(s in "\\PC{0,40}") {
        let _ = Unit::parse(&s);
        let _ = Quantity::parse(&s);
        let _ = Range::parse(&s);
        let _ = Tolerance::parse(&s);
        let _ = Statistic::parse(&s);
    }

    #[test]
    fn parsing_unit_like_text_never_panics(s in "[-+ ()*/^.0-9a-zµ°√²³⁻·±%\"'″]{0,30}") {
        let _ = Unit::parse(&s);
        let _ = Unit::parse_for(&s, Dimension::MASS);
        let _ = Quantity::parse(&format!("1 {s}"));
        let _ = Range::parse(&format!("1 .. 2 {s}"));
        let _ = Tolerance::parse(&format!("1 +2/-3 {s}"));
    }
}

#[test]
fn huge_and_deep_inputs_are_rejected_quickly() {
    // Budgets, not timers: unit texts over 256 bytes and expressions over 64 nodes are refused before
    // any recursion, so these return errors at once instead of exhausting the stack.
    let long_unit = "s*".repeat(500_000) + "s";
    assert!(matches!(
        Unit::parse(&long_unit),
        Err(UnitError::Syntax { .. })
    ));
    let chain = "s*".repeat(100) + "s";
    assert!(matches!(Unit::parse(&chain), Err(UnitError::Syntax { .. })));
    let roots = "√".repeat(80) + "h";
    assert!(matches!(Unit::parse(&roots), Err(UnitError::Syntax { .. })));
    let digits = "9".repeat(1_000_000);
    assert!(matches!(
        Quantity::parse(&digits),
        Err(QuantityError::NotFinite { .. })
    ));
    assert!(Range::parse(&format!("1 .. {long_unit}")).is_err());
    assert!(Tolerance::parse(&format!("1 ± 2 {long_unit}")).is_err());
    assert!(Statistic::parse(&"x".repeat(1_000_000)).is_err());
}

#[test]
fn error_messages_read_as_sentences() {
    // One line per bad input: what the writer wrote and the sentence they get. A wording change shows
    // in review as a snapshot diff.
    let sf = unit("(deg/s)/V").dimension();
    let cases: Vec<(&str, String)> = vec![
        (
            "unit degs/h",
            Unit::parse("degs/h").unwrap_err().to_string(),
        ),
        (
            "unit furlong",
            Unit::parse("furlong").unwrap_err().to_string(),
        ),
        ("unit ppm/C", Unit::parse("ppm/C").unwrap_err().to_string()),
        ("unit deg/", Unit::parse("deg/").unwrap_err().to_string()),
        (
            "unit (deg/h",
            Unit::parse("(deg/h").unwrap_err().to_string(),
        ),
        ("unit deg C", Unit::parse("deg C").unwrap_err().to_string()),
        ("unit m^1/3", Unit::parse("m^1/3").unwrap_err().to_string()),
        ("unit 2/s", Unit::parse("2/s").unwrap_err().to_string()),
        (
            "unit Hz for angular rate",
            Unit::parse_for("Hz", Dimension::ANGULAR_RATE)
                .unwrap_err()
                .to_string(),
        ),
        (
            "quantity 490 Hz for angular rate",
            Quantity::parse_for("490 Hz", Dimension::ANGULAR_RATE)
                .unwrap_err()
                .to_string(),
        ),
        (
            "quantity 0.1 deg/h for scale factor",
            Quantity::parse_for("0.1 deg/h", sf)
                .unwrap_err()
                .to_string(),
        ),
        (
            "quantity 490 for angular rate",
            Quantity::parse_for("490", Dimension::ANGULAR_RATE)
                .unwrap_err()
                .to_string(),
        ),
        (
            "quantity nan deg/s",
            Quantity::parse("nan deg/s").unwrap_err().to_string(),
        ),
        (
            "quantity 1e999 deg/s",
            Quantity::parse("1e999 deg/s").unwrap_err().to_string(),
        ),
        (
            "quantity 0x10 deg/s",
            Quantity::parse("0x10 deg/s").unwrap_err().to_string(),
        ),
        (
            "quantity empty",
            Quantity::parse("").unwrap_err().to_string(),
        ),
        (
            "range 85 .. -40 degC",
            Range::parse("85 .. -40 degC").unwrap_err().to_string(),
        ),
        (
            "range 40 degC",
            Range::parse("40 degC").unwrap_err().to_string(),
        ),
        (
            "tolerance 0 ± -20 deg/h",
            Tolerance::parse("0 ± -20 deg/h").unwrap_err().to_string(),
        ),
        (
            "tolerance 23 degC",
            Tolerance::parse("23 degC").unwrap_err().to_string(),
        ),
        (
            "tolerance 10 ± 500 ppm for scale factor",
            Tolerance::parse_for("10 ± 500 ppm", sf)
                .unwrap_err()
                .to_string(),
        ),
        (
            "tolerance 23 degC ± 1 %",
            Tolerance::parse("23 degC ± 1 %").unwrap_err().to_string(),
        ),
        (
            "statistic maximun",
            Statistic::parse("maximun").unwrap_err().to_string(),
        ),
        (
            "statistic whatever",
            Statistic::parse("whatever").unwrap_err().to_string(),
        ),
    ];
    let text: String = cases
        .iter()
        .map(|(input, message)| format!("{input}\n    {message}\n"))
        .collect();
    insta::assert_snapshot!(text);
}
