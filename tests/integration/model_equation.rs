//! 8.3 model equation: hand-computed cases for each output type, forward∘inverse = identity, and the
//! worst case over an environment against a brute-force grid.
//!
//! Tolerances: the hand cases use binary-exact inputs (0.5, 0.25, 0.125, …) so each result is exact
//! up to the rounding of a handful of operations; 8 ulp relative covers any order of evaluation.

use cvgspec::model::{
    AngleHarmonic, BroadbandScaling, Coefficients, EnvironmentRange, Inputs, ModelError,
    OutputType, Term, Variable, worst_case,
};
use proptest::prelude::*;

fn close(found: f64, expected: f64, ulps: f64) {
    let tol = ulps * f64::EPSILON * expected.abs().max(f64::MIN_POSITIVE);
    assert!(
        (found - expected).abs() <= tol,
        "found {found:e}, expected {expected:e} (tolerance {tol:e})"
    );
}

/// ω = 0.5 rad/s, DF = 0.25 rad/s, εK0 = 0.5: `[I + D][1 + εK]⁻¹ = 0.75 / 1.5 = 0.5` rad/s.
fn basic(output: OutputType, s0: f64) -> (Coefficients, Inputs) {
    let mut c = Coefficients::ideal(output, s0);
    c.bias = 0.25;
    c.scale_factor_error = 0.5;
    let x = Inputs {
        omega: [0.5, 0.0, 0.0],
        supply_voltage: Some(4.0),
        ..Inputs::default()
    };
    (c, x)
}

#[test]
fn analog_digital_frequency_divide_by_s0() {
    for output in [
        OutputType::Analog,
        OutputType::Digital,
        OutputType::Frequency,
    ] {
        let (c, x) = basic(output, 0.125);
        // 0.5 rad/s / 0.125 (rad/s)/unit = 4 units.
        close(c.output(&x).unwrap(), 4.0, 8.0);
        close(c.evaluate(&x).unwrap().indicated_rate, 0.5, 8.0);
    }
}

#[test]
fn ratiometric_applies_vref_over_vp_and_kr() {
    let (c, x) = basic(
        OutputType::Ratiometric {
            reference_voltage: 5.0,
            kr: 0.6,
        },
        0.125,
    );
    // Vref/Vp = 1.25; Vo = 0.5·(1 + 0.6·1.25)/(0.125·1.25) = 0.875/0.15625 = 5.6.
    close(c.output(&x).unwrap(), 5.6, 8.0);
    // The indicated rate S0·(Vref/Vp)·Vo keeps the unremoved [1 + Kr·Vref/Vp] = 1.75.
    close(c.evaluate(&x).unwrap().indicated_rate, 0.875, 8.0);
    let no_vp = Inputs {
        supply_voltage: None,
        ..x
    };
    assert!(matches!(c.output(&no_vp), Err(ModelError::Missing { .. })));
}

#[test]
fn whole_angle_counts_lsb_per_interval() {
    let (c, x) = basic(OutputType::WholeAngle { interval: 0.0625 }, 0.001953125);
    // Δθ = 0.5 rad/s · 0.0625 s / 2^-9 rad/LSB = 16 LSB.
    close(c.output(&x).unwrap(), 16.0, 8.0);
    close(c.evaluate(&x).unwrap().indicated_rate, 0.5, 8.0);
}

#[test]
fn whole_angle_bias_harmonics_follow_pickoff_angle() {
    let mut c = Coefficients::ideal(OutputType::WholeAngle { interval: 1.0 }, 1.0);
    c.bias_harmonics = vec![AngleHarmonic {
        order: 2,
        sine: 0.5,
        cosine: 0.25,
    }];
    let x = Inputs {
        pickoff_angle: std::f64::consts::FRAC_PI_4,
        ..Inputs::default()
    };
    // sin(π/2)·0.5 + cos(π/2)·0.25 = 0.5 (cos(π/2) is 6e-17 in f64: absolute tolerance 1e-16).
    assert!((c.output(&x).unwrap() - 0.5).abs() < 1e-16);
}

#[test]
fn inertial_input_and_every_environmental_term() {
    let mut c = Coefficients::ideal(OutputType::Analog, 1.0);
    c.misalignment_y = (0.5f64).asin();
    c.misalignment_x = (0.25f64).asin();
    c.drift_temperature = 0.5;
    c.drift_temperature_gradient = 0.25;
    c.drift_temperature_rate = 2.0;
    c.drift_acceleration = [0.5, 0.25, 0.125];
    c.vibration.coning = 1.0;
    c.vibration.difference_frequency = 2.0;
    c.vibration.drive = 4.0;
    c.vibration.pickoff = 8.0;
    c.vibration.structural_resonance = 16.0;
    c.vibration.cross_axis = 0.5;
    c.vibration.broadband = 0.25;
    c.scale_factor_temperature = 0.125;
    c.scale_factor_acceleration = [0.0625, 0.0, 0.0];
    let mut x = Inputs {
        omega: [1.0, 2.0, 4.0],
        delta_temperature: 2.0,
        temperature_gradient: 4.0,
        temperature_rate: 0.5,
        acceleration: [2.0, 4.0, 8.0],
        broadband_scaling: BroadbandScaling::MissionTime(16.0),
        random_drift: 0.125,
        ..Inputs::default()
    };
    x.vibration.resonance = 1.0;
    x.vibration.difference_frequency = 1.0;
    x.vibration.drive = 1.0;
    x.vibration.pickoff = 1.0;
    x.vibration.structural_resonance = 1.0;
    x.vibration.operating_frequency = 0.5;
    x.vibration.broadband = 2.0;
    // I = 1 + 2·0.5 − 4·0.25 = 1.
    // D = DR 0.125 + DT·ΔT 1 + D∇T·∇T 1 + DṪ·Ṫ 1 + (1+2+4+8+16) + Da·a (1+1+1)
    //     + DRI·aVOF·(2+4) = 1.5 + DRBB·aVBB·√16 = 2  → D = 40.625, I + D = 41.625.
    // εK = εT·ΔT 0.25 + Sa·a 0.125 = 0.375 → output = 41.625/1.375.
    let e = c.evaluate(&x).unwrap();
    close(e.output, 41.625 / 1.375, 16.0);
    let value = |t: Term| e.terms.iter().find(|c| c.term == t).map(|c| c.value);
    close(value(Term::CrossAxisX).unwrap(), 1.0, 4.0);
    close(value(Term::CrossAxisY).unwrap(), -1.0, 4.0);
    assert_eq!(value(Term::Broadband), Some(2.0));
    assert_eq!(value(Term::CrossAxisVibration), Some(1.5));
    assert_eq!(value(Term::Acceleration), Some(3.0));
    assert_eq!(value(Term::ScaleFactorTemperature), Some(0.25));
    assert_eq!(value(Term::Bias), None, "a zero term is not listed");
    // The bandwidth scaling of the whole-angle mode uses √(bandwidth) instead.
    x.broadband_scaling = BroadbandScaling::Bandwidth(4.0);
    close(c.output(&x).unwrap(), 40.625 / 1.375, 16.0);
}

#[test]
fn asymmetry_and_nonlinearity_enter_scale_factor_error() {
    let mut c = Coefficients::ideal(OutputType::Analog, 1.0);
    c.scale_factor_asymmetry = 0.5;
    c.scale_factor_nonlinearity = 0.25;
    let at = |w: f64| {
        c.output(&Inputs {
            omega: [w, 0.0, 0.0],
            ..Inputs::default()
        })
        .unwrap()
    };
    // +2: εK = 0.25 + 0.25·4 = 1.25 → 2/2.25;  −2: εK = −0.25 + 1 = 0.75 → −2/1.75.
    close(at(2.0), 2.0 / 2.25, 8.0);
    close(at(-2.0), -2.0 / 1.75, 8.0);
}

#[test]
fn collapsed_scale_factor_is_an_error() {
    let mut c = Coefficients::ideal(OutputType::Analog, 1.0);
    c.scale_factor_error = -1.0;
    assert!(matches!(
        c.output(&Inputs::default()),
        Err(ModelError::ScaleFactorCollapsed { .. })
    ));
}

fn output_type() -> impl Strategy<Value = OutputType> {
    prop_oneof![
        Just(OutputType::Analog),
        Just(OutputType::Digital),
        Just(OutputType::Frequency),
        (1.0f64..10.0, -0.01f64..0.01).prop_map(|(v, kr)| OutputType::Ratiometric {
            reference_voltage: v,
            kr
        }),
        (1e-4f64..1.0).prop_map(|dt| OutputType::WholeAngle { interval: dt }),
    ]
}

proptest! {
    /// forward∘inverse = identity. The inverse repeats the forward arithmetic in reverse, so the
    /// round trip loses a few ulp of the largest magnitude in the sum I + D (rate, bias, cross-axis
    /// terms) divided by 1 + εK; 64 ulp of that magnitude bounds it with margin, and the fixed-point
    /// iteration (nonlinear εK) stops at 4 ulp.
    #[test]
    fn forward_then_inverse_is_identity(
        output in output_type(),
        s0 in 1e-6f64..1e3,
        w in -20.0f64..20.0,
        cross in prop::array::uniform2(-5.0f64..5.0),
        bias in -1e-3f64..1e-3,
        eps in -1e-3f64..1e-3,
        theta in prop::array::uniform2(-1e-2f64..1e-2),
        dt_temp in -60.0f64..60.0,
        accel in prop::array::uniform3(-100.0f64..100.0),
        asym in -1e-3f64..1e-3,
        nonlin in -1e-6f64..1e-6,
        vp in 3.0f64..6.0,
    ) {
        let mut c = Coefficients::ideal(output, s0);
        c.bias = bias;
        c.scale_factor_error = eps;
        c.misalignment_x = theta[0];
        c.misalignment_y = theta[1];
        c.scale_factor_temperature = 1e-5;
        c.drift_temperature = 1e-6;
        c.drift_acceleration = [1e-5, 2e-5, -1e-5];
        c.scale_factor_acceleration = [1e-6, 0.0, 1e-6];
        c.scale_factor_asymmetry = asym;
        c.scale_factor_nonlinearity = nonlin;
        let x = Inputs {
            omega: [w, cross[0], cross[1]],
            delta_temperature: dt_temp,
            acceleration: accel,
            supply_voltage: Some(vp),
            ..Inputs::default()
        };
        let out = c.output(&x).unwrap();
        let back = c.rate_estimate(out, &x).unwrap();
        let scale = w.abs().max(cross[0].abs()).max(cross[1].abs()).max(1e-3);
        prop_assert!((back - w).abs() <= 64.0 * f64::EPSILON * scale, "{back} vs {w}");
    }
}

#[test]
fn worst_case_matches_a_brute_force_grid() {
    let mut c = Coefficients::ideal(OutputType::Analog, 0.01);
    c.bias = 1e-5;
    c.scale_factor_error = 300e-6;
    c.scale_factor_temperature = -2e-6;
    c.drift_temperature = 3e-7;
    c.drift_acceleration = [2e-6, -1e-6, 0.0];
    c.scale_factor_nonlinearity = 1e-5;
    c.misalignment_y = 1e-3;
    let ranges = [
        EnvironmentRange {
            variable: Variable::Rate(0),
            low: -8.0,
            high: 8.0,
        },
        EnvironmentRange {
            variable: Variable::Rate(1),
            low: -1.0,
            high: 1.0,
        },
        EnvironmentRange {
            variable: Variable::DeltaTemperature,
            low: -65.0,
            high: 60.0,
        },
        EnvironmentRange {
            variable: Variable::Acceleration(0),
            low: -98.0,
            high: 98.0,
        },
    ];
    let base = Inputs::default();
    let wc = worst_case(&c, &base, &ranges).unwrap();
    // Brute force: 41 points per range. Its maximum cannot exceed the worst case (which the
    // monotonicity argument makes the true maximum), and the grid contains the corners, so it
    // reaches it; the first-order stationary points of ωIRA are not on the grid but for these
    // coefficients (εK0 and nonlinearity of the same sign) there are none.
    let mut grid_max: f64 = 0.0;
    let mut x = base.clone();
    let steps = 40;
    let at = |r: &EnvironmentRange, i: usize| r.low + (r.high - r.low) * i as f64 / steps as f64;
    for i in 0..=steps {
        for j in 0..=steps {
            for k in 0..=steps {
                for l in 0..=steps {
                    x.omega = [at(&ranges[0], i), at(&ranges[1], j), 0.0];
                    x.delta_temperature = at(&ranges[2], k);
                    x.acceleration = [at(&ranges[3], l), 0.0, 0.0];
                    let out = c.output(&x).unwrap();
                    let err = c.indicated_rate(out, &x).unwrap() - x.omega[0];
                    grid_max = grid_max.max(err.abs());
                }
            }
        }
    }
    close(wc.error.abs(), grid_max, 8.0);
    assert_eq!(wc.corner.len(), 4);
    assert!(
        wc.corner
            .iter()
            .any(|(v, value)| *v == Variable::Rate(0) && value.abs() == 8.0)
    );
}

#[test]
fn worst_case_finds_an_interior_stationary_point_of_the_rate() {
    // εK0 = −3e-4 and nonlinearity 1e-5 give error ≈ 3e-4·ω − 1e-5·ω³, stationary at ω = √10.
    let mut c = Coefficients::ideal(OutputType::Analog, 1.0);
    c.scale_factor_error = -3e-4;
    c.scale_factor_nonlinearity = 1e-5;
    let r = [EnvironmentRange {
        variable: Variable::Rate(0),
        low: 0.0,
        high: 4.0,
    }];
    let wc = worst_case(&c, &Inputs::default(), &r).unwrap();
    let mut grid_max: f64 = 0.0;
    for i in 0..=4000 {
        let w = 4.0 * i as f64 / 4000.0;
        let err = w / (1.0 - 3e-4 + 1e-5 * w * w) - w;
        grid_max = grid_max.max(err.abs());
    }
    // The first-order stationary point is within O(ε²) of the exact one; the grid (step 1e-3) and
    // the stationary point both miss the exact maximum by ≤ 1e-6 relative (curvature × step²).
    assert!(
        wc.error.abs() >= grid_max * (1.0 - 1e-6),
        "{} < {}",
        wc.error,
        grid_max
    );
}

#[test]
fn worst_case_rejects_reversed_and_too_many_ranges() {
    let c = Coefficients::ideal(OutputType::Analog, 1.0);
    let bad = [EnvironmentRange {
        variable: Variable::DeltaTemperature,
        low: 1.0,
        high: -1.0,
    }];
    assert!(matches!(
        worst_case(&c, &Inputs::default(), &bad),
        Err(ModelError::BadRange { .. })
    ));
    let many = vec![
        EnvironmentRange {
            variable: Variable::DeltaTemperature,
            low: 0.0,
            high: 1.0
        };
        17
    ];
    assert!(matches!(
        worst_case(&c, &Inputs::default(), &many),
        Err(ModelError::TooManyRanges { .. })
    ));
}
