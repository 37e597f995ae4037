//! Scenes: the kinematics of each Part II stimulus, the terms a scene models, and the simulated
//! record pushed through the matching analysis where one exists.

use cvgspec::analysis::misalignment::{PositionOutputs, input_axis_misalignment};
use cvgspec::model::{Bandwidth, Coefficients, OutputType, Term, TurnOnTransient};
use cvgspec::sim::{
    Conditions, EARTH_RATE, Orientation, Quantization, RateRun, STANDARD_GRAVITY, Sample, Scene,
    SimError, Simulation, TemperatureLeg,
};

fn samples(sim: &Simulation) -> Vec<Sample> {
    let mut out = Vec::new();
    sim.run(1, 0, 1000, |c| {
        out.extend_from_slice(c);
        Ok::<(), ()>(())
    })
    .unwrap();
    out
}

fn at_latitude(deg: f64) -> Conditions {
    Conditions {
        latitude: deg.to_radians(),
        ..Conditions::default()
    }
}

/// A few ulp of the largest term: the kinematics are a handful of products of unit vectors.
fn near(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 8.0 * f64::EPSILON * scale
}

#[test]
fn static_orientations_see_the_earth_rate_component_and_gravity() {
    let lat = 45f64.to_radians();
    let (s, c) = lat.sin_cos();
    let g = STANDARD_GRAVITY;
    for (orientation, rate, accel) in [
        (Orientation::IraUp, EARTH_RATE * s, g),
        (Orientation::IraDown, -EARTH_RATE * s, -g),
        (Orientation::IraNorth, EARTH_RATE * c, 0.0),
        (Orientation::IraSouth, -EARTH_RATE * c, 0.0),
        (Orientation::IraEast, 0.0, 0.0),
        (Orientation::IraPolar, EARTH_RATE, g * s),
    ] {
        let sim = Simulation::new(
            &Coefficients::ideal(OutputType::Rate, 1.0),
            &Scene::Drift {
                orientation,
                duration: 1.0,
            },
            &at_latitude(45.0),
            10.0,
            Quantization::WhiteAngleNoise,
        )
        .unwrap();
        let r = samples(&sim);
        assert_eq!(r.len(), 10);
        assert!(
            near(r[5].true_rate, rate, EARTH_RATE),
            "{orientation:?}: {}",
            r[5].true_rate
        );
        assert!(near(r[5].rate, rate, EARTH_RATE));
        assert!(
            near(r[5].accel_ms2, accel, g),
            "{orientation:?}: {}",
            r[5].accel_ms2
        );
    }
}

#[test]
fn a_drift_run_does_not_model_scale_factor_nonlinearity_but_a_rate_table_does() {
    let mut c = Coefficients::ideal(OutputType::Analog, 0.01);
    c.bias = 1e-5;
    c.scale_factor_nonlinearity = 1e-4;
    c.scale_factor_asymmetry = 1e-4;
    c.drift_temperature = 1e-7;
    let drift = Simulation::new(
        &c,
        &Scene::Drift {
            orientation: Orientation::IraUp,
            duration: 10.0,
        },
        &Conditions::default(),
        10.0,
        Quantization::WhiteAngleNoise,
    )
    .unwrap();
    assert_eq!(drift.modeled(), &[Term::InputRate, Term::Bias]);
    let table = Simulation::new(
        &c,
        &Scene::ScaleFactor {
            runs: [0.1, -0.1]
                .map(|rate| RateRun {
                    rate,
                    revolutions: 1.0,
                    measurements: 2,
                })
                .to_vec(),
            zero_rate_runs: 1,
            zero_rate_duration: 5.0,
            tilt: 0.0,
        },
        &Conditions::default(),
        10.0,
        Quantization::WhiteAngleNoise,
    )
    .unwrap();
    assert!(table.modeled().contains(&Term::ScaleFactorNonlinearity));
    assert!(table.modeled().contains(&Term::ScaleFactorAsymmetry));
    assert!(
        !table.modeled().contains(&Term::Temperature),
        "ΔT is zero in this scene"
    );
    // Segments: one zero-rate run, then 2 measurements at each of 2 rates, each one turn of 2π/0.1 s.
    let r = samples(&table);
    let turn = (std::f64::consts::TAU / 0.1 * 10.0).round() as usize;
    assert_eq!(r.len(), 50 + 4 * turn);
    assert_eq!(r.last().unwrap().segment, 4);
    assert_eq!(r[60].direction, Some('+'));
    assert_eq!(r.last().unwrap().direction, Some('-'));
    assert_eq!(r[0].table_rate, 0.0);
}

#[test]
fn misalignment_scene_recovers_theta_through_12_12_4_1() {
    let mut c = Coefficients::ideal(OutputType::Analog, 0.01);
    c.misalignment_x = 1e-3;
    c.misalignment_y = 2e-3;
    c.bias = 3e-6;
    let rate = 10f64.to_radians();
    let sim = Simulation::new(
        &c,
        &Scene::Misalignment {
            table_rate: rate,
            revolutions: 1.0,
        },
        &at_latitude(40.0),
        100.0,
        Quantization::WhiteAngleNoise,
    )
    .unwrap();
    let r = samples(&sim);
    let mean = |position: u16, direction: char| {
        let v: Vec<f64> = r
            .iter()
            .filter(|s| s.position == Some(position) && s.direction == Some(direction))
            .map(|s| s.output)
            .collect();
        v.iter().sum::<f64>() / v.len() as f64
    };
    let m = input_axis_misalignment(
        PositionOutputs {
            positive: mean(0, '+'),
            negative: mean(0, '-'),
        },
        PositionOutputs {
            positive: mean(90, '+'),
            negative: mean(90, '-'),
        },
        1.0 / 0.01,
        rate,
    )
    .unwrap();
    // One turn is exactly 3600 samples, so the horizontal earth rate on the turning IRA and YRA sums
    // to zero up to rounding (≈ 3600 terms of 5e-5 rad/s · 1e-16): far below 1e-12 of δ.
    assert!(
        (m.delta1 - 2e-3f64.sin()).abs() < 1e-12,
        "δ1 = {}",
        m.delta1
    );
    assert!(
        (m.delta2 + 1e-3f64.sin()).abs() < 1e-12,
        "δ2 = {}",
        m.delta2
    );
}

#[test]
fn temperature_ramp_drives_dt_and_dtdot_terms() {
    let mut c = Coefficients::ideal(OutputType::Rate, 1.0);
    c.drift_temperature = 1e-7;
    c.drift_temperature_rate = 1e-4;
    let sim = Simulation::new(
        &c,
        &Scene::Temperature {
            orientation: Orientation::IraEast,
            legs: vec![
                TemperatureLeg::Dwell { duration: 10.0 },
                TemperatureLeg::Ramp {
                    to_c: 85.0,
                    rate: 1.0 / 60.0,
                },
                TemperatureLeg::Step {
                    to_c: -40.0,
                    duration: 10.0,
                },
            ],
        },
        &Conditions::default(),
        1.0,
        Quantization::WhiteAngleNoise,
    )
    .unwrap();
    assert!(sim.modeled().contains(&Term::Temperature));
    assert!(sim.modeled().contains(&Term::TemperatureRate));
    let r = samples(&sim);
    assert_eq!(r.len(), 10 + 3600 + 10);
    for s in &r {
        let ramping = s.segment == 1;
        let expected = 1e-7 * (s.temperature_c - 25.0) + if ramping { 1e-4 / 60.0 } else { 0.0 };
        assert!((s.rate - expected).abs() <= 1e-20 + 8.0 * f64::EPSILON * expected.abs());
    }
    assert_eq!(r[10 + 1800].temperature_c, 55.0);
    assert_eq!(r.last().unwrap().temperature_c, -40.0);
}

#[test]
fn tilt_positions_resolve_gravity() {
    let tilts = [0.0, 30f64.to_radians(), 90f64.to_radians()];
    let sim = Simulation::new(
        &Coefficients::ideal(OutputType::Rate, 1.0),
        &Scene::Tilt {
            tilts: tilts.to_vec(),
            dwell: 1.0,
        },
        &Conditions::default(),
        4.0,
        Quantization::WhiteAngleNoise,
    )
    .unwrap();
    let r = samples(&sim);
    for (i, t) in tilts.iter().enumerate() {
        let a = r[4 * i + 1].accel_ms2;
        assert!(
            near(a, STANDARD_GRAVITY * t.cos(), STANDARD_GRAVITY),
            "tilt {t}: {a}"
        );
    }
}

#[test]
fn turn_on_has_no_output_before_turn_on_time_then_a_settling_bias() {
    let mut c = Coefficients::ideal(OutputType::Rate, 1.0);
    c.turn_on = Some(TurnOnTransient {
        turn_on_time: 0.5,
        bias_step: 1e-3,
        time_constant: 2.0,
    });
    let sim = Simulation::new(
        &c,
        &Scene::TurnOn {
            table_rate: 0.1,
            duration: 10.0,
        },
        &Conditions::default(),
        10.0,
        Quantization::WhiteAngleNoise,
    )
    .unwrap();
    let r = samples(&sim);
    assert!(r[..5].iter().all(|s| s.rate == 0.0));
    // At t = 2.5 s: the table rate (IRA along the table axis, latitude 0: no earth rate on it)
    // plus 1e-3·e^(−(2.5 − 0.5)/2).
    let expected = 0.1 + 1e-3 * (-1.0f64).exp();
    assert!((r[25].rate - expected).abs() < 1e-15, "{}", r[25].rate);
}

#[test]
fn transfer_function_scene_shows_the_bandwidth_model() {
    let (natural, damping) = (20.0, 0.6);
    let mut c = Coefficients::ideal(OutputType::Rate, 1.0);
    c.bandwidth = Some(Bandwidth {
        natural_frequency: natural,
        damping,
    });
    let fs = 2000.0;
    let frequencies = [2.0, 10.0, 20.0, 40.0];
    let sim = Simulation::new(
        &c,
        &Scene::TransferFunction {
            amplitude: 0.5,
            frequencies: frequencies.to_vec(),
            cycles: 40.0,
        },
        &Conditions::default(),
        fs,
        Quantization::WhiteAngleNoise,
    )
    .unwrap();
    assert!(sim.models_bandwidth());
    let r = samples(&sim);
    for (i, &f) in frequencies.iter().enumerate() {
        // Least-squares sin/cos fit over the second half of the segment (the start-up transient
        // decays as e^(−ζωn·t): below 1e-40 after 20 periods of 2 Hz).
        let seg: Vec<&Sample> = r.iter().filter(|s| s.segment == i as u32).collect();
        let tail = &seg[seg.len() / 2..];
        let t0 = seg[0].time_s;
        let w = std::f64::consts::TAU * f;
        let (mut ss, mut sc, mut cc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for s in tail {
            let (sn, cs) = (w * (s.time_s - t0)).sin_cos();
            ss += sn * sn;
            sc += sn * cs;
            cc += cs * cs;
            ys += s.rate * sn;
            yc += s.rate * cs;
        }
        let det = ss * cc - sc * sc;
        let a = (ys * cc - yc * sc) / det;
        let b = (yc * ss - ys * sc) / det;
        let gain = (a * a + b * b).sqrt() / 0.5;
        let phase = b.atan2(a);
        // H(jω) = ωn²/(ωn² − ω² + 2jζωnω).
        let wn = std::f64::consts::TAU * natural;
        let re = wn * wn - w * w;
        let im = 2.0 * damping * wn * w;
        let exact_gain = wn * wn / (re * re + im * im).sqrt();
        let exact_phase = -im.atan2(re);
        // First-order hold is exact for a piecewise-linear input; a sinusoid departs from its chords
        // by at most (ωΔt)²/8 of its amplitude, which bounds the gain and phase error.
        let tol = (w / fs).powi(2) / 8.0 + 1e-9;
        assert!(
            (gain / exact_gain - 1.0).abs() < tol,
            "{f} Hz: gain {gain} vs {exact_gain}"
        );
        assert!(
            (phase - exact_phase).abs() < tol,
            "{f} Hz: phase {phase} vs {exact_phase}"
        );
    }
}

#[test]
fn whole_angle_word_rounding_carries_the_residue() {
    let fs = 100.0;
    let lsb = 1e-5; // rad per LSB
    let c = Coefficients::ideal(OutputType::WholeAngle { interval: 1.0 / fs }, lsb);
    let sim = Simulation::new(
        &c,
        &Scene::TurnOn {
            table_rate: 0.0123,
            duration: 100.0,
        },
        &Conditions::default(),
        fs,
        Quantization::OutputWord,
    )
    .unwrap();
    let r = samples(&sim);
    let (mut emitted, mut exact) = (0.0, 0.0);
    for s in &r {
        assert_eq!(s.output, s.output.round(), "whole LSB only");
        emitted += s.output;
        exact += s.true_rate / fs / lsb;
        assert!(
            (emitted - exact).abs() <= 0.5 + 1e-9,
            "angle error beyond half an LSB"
        );
    }
    // Rounding is for words only: an analog output has none.
    let analog = Simulation::new(
        &Coefficients::ideal(OutputType::Analog, 1.0),
        &Scene::TurnOn {
            table_rate: 0.0,
            duration: 1.0,
        },
        &Conditions::default(),
        fs,
        Quantization::OutputWord,
    );
    assert!(matches!(analog, Err(SimError::NoOutputWord { .. })));
}

#[test]
fn a_record_without_samples_is_an_error() {
    let r = Simulation::new(
        &Coefficients::ideal(OutputType::Rate, 1.0),
        &Scene::Drift {
            orientation: Orientation::IraUp,
            duration: 0.001,
        },
        &Conditions::default(),
        100.0,
        Quantization::WhiteAngleNoise,
    );
    assert!(matches!(r, Err(SimError::Empty)));
}

/// 12.9.3.1 as one record: each line of the tabulation has its own revolutions and measurements,
/// and the random drift runs on across the segments (the ± runs of 12.9.4.2.2 see correlated drift).
#[test]
fn a_scale_factor_series_is_one_record_with_a_revolution_count_per_line() {
    let k = 1e-4;
    let mut c = Coefficients::ideal(OutputType::Rate, 1.0);
    c.noise.k = k;
    let scene = Scene::ScaleFactor {
        runs: vec![
            RateRun {
                rate: 0.5,
                revolutions: 2.0,
                measurements: 1,
            },
            RateRun {
                rate: -0.5,
                revolutions: 1.0,
                measurements: 2,
            },
        ],
        zero_rate_runs: 1,
        zero_rate_duration: 10.0,
        tilt: 0.0,
    };
    let sim = Simulation::new(
        &c,
        &scene,
        &Conditions::default(),
        10.0,
        Quantization::WhiteAngleNoise,
    )
    .unwrap();
    let r = samples(&sim);
    // 10 s at rest, one measurement of 2 turns at 0.5 rad/s (8π s), two of 1 turn at −0.5 rad/s.
    let turn =
        |revolutions: f64| (revolutions * std::f64::consts::TAU / 0.5 * 10.0).round() as usize;
    let lengths: Vec<usize> = (0..4)
        .map(|k| r.iter().filter(|s| s.segment == k).count())
        .collect();
    assert_eq!(lengths, [100, turn(2.0), turn(1.0), turn(1.0)]);
    assert_eq!(r.len(), lengths.iter().sum::<usize>());
    assert_eq!(r[100].table_rate, 0.5);
    assert_eq!(r.last().unwrap().table_rate, -0.5);
    // The ideal rate output is the true rate (latitude 0: no earth rate on the vertical IRA) plus
    // the rate random walk, which steps by K·√Δt·w per sample (w standard normal). At each segment
    // boundary it moves by one such step: more than 6 of them has probability 2e-9. It has wandered
    // far from zero by the last segment, so a walk restarted per segment would show a jump there.
    let drift: Vec<f64> = r.iter().map(|s| s.rate - s.true_rate).collect();
    let step = k * 0.1f64.sqrt();
    let mut start = 0;
    for n in &lengths[..3] {
        start += n;
        let jump = (drift[start] - drift[start - 1]).abs();
        assert!(jump <= 6.0 * step, "jump {jump} at sample {start}");
    }
    assert!(drift[start].abs() > 6.0 * step, "{}", drift[start]);
}
