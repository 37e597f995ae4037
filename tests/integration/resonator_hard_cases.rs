//! Hard cases of issue 7: each fidelity's error against the full model stays within the error the
//! fidelity estimates for itself (the tolerance is that estimate, derived from the fidelity's known
//! error terms: averaging's ε and ε² terms, the closed forms' neglected couplings, the integrator's
//! order and roundoff), across Q, Δω/ω, large rates, rate steps, power interrupts and zero damping.

use crate::resonator_support;

use cvgspec::resonator::fidelity::Fidelity;
use cvgspec::resonator::full::{FullModel, rk4_free};
use cvgspec::resonator::plant::Plant;
use cvgspec::resonator::scenes::{Interrupt, SceneKind};
use cvgspec::resonator::stimulus::RateProfile;
use cvgspec::resonator::{Resonator, envelope::C};
use resonator_support::*;

fn assert_within_estimate(s: &cvgspec::resonator::scenes::Scene, fidelity: Fidelity) {
    let (measured, estimated) = measured_and_estimated(s, fidelity);
    assert!(
        measured <= estimated,
        "{} {} with Q = {:.1e}, Δω/ω = {:.1e}: measured {measured:.3e} > estimated {estimated:.3e}",
        s.kind.name(),
        fidelity.name(),
        s.resonator.quality_factor(),
        s.resonator.delta_omega / s.resonator.omega
    );
}

#[test]
fn run_down_across_quality_factors() {
    // Q from 1e2 to 1e7 at 1 kHz: τ = Q/(πf) from 32 ms to about an hour. Each run covers 2τ (capped
    // to keep the full model's step count small) so the decay is large.
    for q in [1e2, 1e4, 1e7] {
        let r = resonator(1000.0, 0.01, q)
            .with_damping_mismatch(0.1 * 1000.0 * std::f64::consts::PI / q, 0.5)
            .unwrap();
        let duration = (2.0 * r.tau()).min(20.0);
        let s = scene(
            SceneKind::RunDown,
            whole_angle(5.0),
            r,
            RateProfile::Constant { rate: 0.0 },
            duration,
        );
        for f in Fidelity::ALL {
            assert_within_estimate(&s, f);
        }
    }
}

#[test]
fn long_precession_across_splits() {
    // Δω/ω from 1e-7 (nearly degenerate) to 1e-2.
    for split in [1e-4, 1.0, 10.0] {
        let r = resonator(1000.0, split, 1e5);
        let s = scene(
            SceneKind::LongPrecession,
            whole_angle(5.0),
            r,
            RateProfile::Constant { rate: 0.5 },
            2.0,
        );
        for f in Fidelity::ALL {
            assert_within_estimate(&s, f);
        }
    }
}

#[test]
fn large_input_rates() {
    // Input rates of 1 % and 3 % of ω (k = 0.8): the averaged model's ε is then kΩ/ω.
    for fraction in [0.01, 0.03] {
        let r = resonator(1000.0, 0.1, 1e5);
        let rate = fraction * r.omega;
        let s = scene(
            SceneKind::LongPrecession,
            whole_angle(5.0),
            r,
            RateProfile::Constant { rate },
            0.5,
        );
        for f in [Fidelity::Averaged, Fidelity::Analytic] {
            assert_within_estimate(&s, f);
        }
    }
}

#[test]
fn rate_steps_in_force_rebalance() {
    for split in [1e-4, 1.0] {
        let r = resonator(1000.0, split, 1e4)
            .with_damping_mismatch(1e-3, 0.4)
            .unwrap();
        // The step at 0.2 s lies on the 4 ms loop grid.
        let rate = RateProfile::Step {
            before: 0.0,
            after: 0.2,
            at: 0.2,
        };
        let mut s = scene(SceneKind::RateStep, force_rebalance(5.0), r, rate, 1.0);
        s.accuracy = 1e-4;
        for f in Fidelity::ALL {
            assert_within_estimate(&s, f);
        }
    }
}

#[test]
fn power_interrupts() {
    let r = resonator(1000.0, 0.5, 1e4)
        .with_damping_mismatch(2e-2, 0.7)
        .unwrap();
    let mut s = scene(
        SceneKind::PowerInterrupt,
        whole_angle(5.0),
        r,
        RateProfile::Constant { rate: 1.0 },
        2.0,
    );
    s.interrupt = Some(Interrupt {
        start: 0.5,
        length: 0.05,
    });
    for f in Fidelity::ALL {
        assert_within_estimate(&s, f);
    }
}

#[test]
fn zero_damping() {
    let r = Resonator::from_frequency_split_q(1000.0, 0.2, f64::INFINITY, 0.8).unwrap();
    assert_eq!(r.inverse_tau, 0.0);
    let s = scene(
        SceneKind::LongPrecession,
        whole_angle(5.0),
        r,
        RateProfile::Constant { rate: 0.5 },
        2.0,
    );
    for f in Fidelity::ALL {
        assert_within_estimate(&s, f);
    }
    // Free and undamped, the averaged amplitude is kept exactly: |Z| is invariant (the averaged
    // matrix is anti-Hermitian), so the tolerance is roundoff over 500 steps.
    let free = scene(
        SceneKind::RunDown,
        whole_angle(5.0),
        r,
        RateProfile::Constant { rate: 0.5 },
        2.0,
    );
    let run = free.run(Fidelity::Averaged).unwrap();
    let last = run.records.last().unwrap();
    let a = last.envelope[0].norm().hypot(last.envelope[1].norm());
    assert!((a / A0 - 1.0).abs() < 500.0 * 4.0 * f64::EPSILON, "{a}");
}

/// 10⁶ carrier cycles of the undamped isotropic oscillator: the exact state after a whole number
/// of cycles equals the initial one, so the phase error is measured directly. The exponential
/// propagator's error is roundoff only; the bound 16·n·ε (n steps) is what the fidelity estimate
/// uses. A plain RK4 at the same step loses amplitude by exactly |R(iωh)|ⁿ with R its stability
/// polynomial 1 + z + z²/2 + z³/6 + z⁴/24.
#[test]
fn million_cycles_phase_error() {
    let r = Resonator::from_frequency_split_q(1000.0, 0.0, f64::INFINITY, 1.0).unwrap();
    let cycles: u64 = 1_000_000;
    let per_cycle = 16u32;
    let z0 = [C::new(A0, 0.0), C::new(0.0, 0.0)];
    let mut m = FullModel::new(
        r,
        r.omega,
        RateProfile::Constant { rate: 0.0 },
        None,
        z0,
        per_cycle,
    );
    let zero = [C::new(0.0, 0.0), C::new(0.0, 0.0)];
    m.advance(cycles as f64 / 1000.0, &zero);
    let n = m.steps() as f64;
    assert_eq!(m.steps(), cycles * u64::from(per_cycle));
    let s = m.state();
    let phase = (-s[2] / r.omega).atan2(s[0]);
    let amplitude = s[0].hypot(s[2] / r.omega) / A0;
    let bound = 16.0 * n * f64::EPSILON;
    println!(
        "1e6 cycles: phase error {phase:.3e} rad, amplitude error {:.3e}, bound {bound:.3e}",
        amplitude - 1.0
    );
    assert!(phase.abs() <= bound, "phase error {phase:e} > {bound:e}");
    assert!((amplitude - 1.0).abs() <= bound);

    // RK4 over 10³ cycles at the same step.
    let h = 2.0 * std::f64::consts::PI / (r.omega * f64::from(per_cycle));
    let steps = 1000 * u64::from(per_cycle);
    let end = rk4_free(&r, 0.0, [A0, 0.0, 0.0, 0.0], h, steps);
    let z = r.omega * h;
    let growth = C::new(1.0 - z * z / 2.0 + z.powi(4) / 24.0, z - z.powi(3) / 6.0);
    let expected = growth.norm().powi(steps as i32);
    let got = end[0].hypot(end[2] / r.omega) / A0;
    println!("RK4, 1e3 cycles at 16 steps/cycle: amplitude {got:.6} (predicted {expected:.6})");
    // The prediction is exact for the linear system; the tolerance is roundoff over the steps.
    assert!((got - expected).abs() <= 16.0 * steps as f64 * f64::EPSILON);
    assert!(got < 0.7, "RK4 should visibly lose energy: {got}");
}

/// The full model converges at order 2 when Ω(t) varies within a step: the error against a
/// reference at 1024 steps per cycle falls by 4 per halving of h. The next term of the error
/// expansion is O(h²) relative to the leading one, with (ωh)² ≤ 0.04 at 32 steps per cycle, so
/// the ratio is 4 within 10 %.
#[test]
fn full_model_converges_at_order_two() {
    let r = resonator(1000.0, 0.0, f64::INFINITY);
    let rate = RateProfile::Sinusoid {
        offset: 0.0,
        amplitude: 0.05 * r.omega,
        frequency_hz: 50.0,
    };
    let z0 = [C::new(A0, 0.0), C::new(0.0, 0.0)];
    let zero = [C::new(0.0, 0.0), C::new(0.0, 0.0)];
    let theta = |per_cycle: u32| {
        let mut m = FullModel::new(r, r.omega, rate, None, z0, per_cycle);
        m.advance(0.05, &zero);
        let z = m.osculating();
        cvgspec::resonator::envelope::Pendulum::from_envelope(&z, 0.0).theta
    };
    let reference = theta(1024);
    let errors: Vec<f64> = [32, 64, 128]
        .iter()
        .map(|&n| (theta(n) - reference).abs())
        .collect();
    println!("order check: errors {errors:?}");
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!((3.6..=4.4).contains(&ratio), "ratio {ratio}");
    }
}

#[test]
fn vibration_at_the_drive_and_difference_frequencies() {
    use cvgspec::resonator::mechanization::Mechanization;
    use cvgspec::resonator::stimulus::Vibration;
    // Open loop at Q = 1e3 with 1 g through a mass unbalance of 1e-3, at the drive frequency (the
    // averaged model keeps it) and at the split (0.1 Hz, far off resonance: the averaged model keeps
    // only its co-rotating part and its estimate must say so).
    let r = resonator(1000.0, 0.1, 1e3);
    let wx = r.omega_x_squared().sqrt();
    let mech = Mechanization::OpenLoop {
        forcing_frequency: wx,
        force: 2.0 * wx * A0 * r.inverse_tau_x(),
    };
    for nu_hz in [wx / (2.0 * std::f64::consts::PI), 0.1] {
        let mut s = scene(
            SceneKind::Vibration,
            mech,
            r,
            RateProfile::Constant { rate: 0.0 },
            2.0,
        );
        s.vibration = Some(Vibration::along(nu_hz, 9.80665, 0.4, [1e-3, 1e-3]));
        for f in Fidelity::ALL {
            assert_within_estimate(&s, f);
        }
    }
}

/// A scene under Ω = 0.1 rad/s·sin(2π·ν·t) for 1 s at 1 kHz with a record at every loop update
/// (records at whole periods of the rate would fall where the errors that oscillate with it vanish).
fn sinusoid_scene(
    mech: cvgspec::resonator::mechanization::Mechanization,
    nu: f64,
    split: f64,
) -> cvgspec::resonator::scenes::Scene {
    let rate = RateProfile::Sinusoid {
        offset: 0.0,
        amplitude: 0.1,
        frequency_hz: nu,
    };
    let mut s = scene(
        SceneKind::SinusoidalRate,
        mech,
        resonator(1000.0, split, 1e5),
        rate,
        1.0,
    );
    s.updates_per_record = 1;
    s
}

/// Time-varying rates: each fidelity's error stays within its estimate, whose frozen-rate and
/// midpoint-rule terms are bounded by the rate's excursions (the local errors carry the sign of Ω̇
/// and Ω̈ and telescope) instead of growing with T. The reference is the full model at 64 steps per
/// cycle: order 2, so its error is 16 times below the 16-step model's own estimate.
#[test]
fn sinusoidal_rates_within_the_estimate() {
    for (mech, nu, split) in [
        (force_rebalance(5.0), 1.0, 0.1),
        (force_rebalance(5.0), 50.0, 0.1),
        (whole_angle(5.0), 10.0, 0.1),
        (whole_angle(5.0), 50.0, 0.01),
    ] {
        let s = sinusoid_scene(mech, nu, split);
        let mut reference = s.clone();
        reference.steps_per_cycle = 64;
        let refrun = reference.run(Fidelity::Full).unwrap();
        let choice = s.choose();
        for f in Fidelity::ALL {
            let Ok(run) = s.run(f) else { continue };
            let measured = s.error_against(&run, &refrun);
            let estimate = choice.estimates.iter().find(|e| e.fidelity == f).unwrap();
            assert!(
                measured <= estimate.error(),
                "{} at {nu} Hz, split {split} Hz, {}: measured {measured:.3e} > estimated {:.3e}",
                s.mechanization.name(),
                f.name(),
                estimate.error()
            );
        }
    }
}

/// A 1 Hz rate in force rebalance asked to 1e-3 of its amplitude: with the frozen-rate error bounded
/// through the loop the averaged model's estimate meets it (the T-proportional bound did not, and
/// the pick fell to the full model), and its measured error does too.
#[test]
fn a_slow_sinusoid_is_left_to_the_averaged_model() {
    let mut s = sinusoid_scene(force_rebalance(5.0), 1.0, 0.1);
    s.accuracy = 1e-4;
    let choice = s.choose();
    assert_eq!(choice.picked, Fidelity::Averaged, "{choice}");
    let mut reference = s.clone();
    reference.steps_per_cycle = 64;
    let refrun = reference.run(Fidelity::Full).unwrap();
    let run = s.run(Fidelity::Averaged).unwrap();
    assert!(s.error_against(&run, &refrun) <= s.accuracy);
}
