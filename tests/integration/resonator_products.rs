//! The resonator products the checks use, against closed forms and the simulators.

use crate::resonator_support;

use std::f64::consts::{FRAC_PI_4, PI};

use cvgspec::resonator::Resonator;
use cvgspec::resonator::envelope::{C, Pendulum};
use cvgspec::resonator::fidelity::Fidelity;
use cvgspec::resonator::full::FullModel;
use cvgspec::resonator::mechanization::{LoopGains, Mechanization, PiGains};
use cvgspec::resonator::plant::Plant;
use cvgspec::resonator::products;
use cvgspec::resonator::scenes::SceneKind;
use cvgspec::resonator::stimulus::RateProfile;
use resonator_support::*;

#[test]
fn split_is_f1_minus_f2() {
    // --split is f1 − f2; B.7's Δω is defined through the squares. ω1 − ω2 must come back to
    // 2π·split and (ω1² + ω2²)/2 to ω², both to rounding (1e-12 relative).
    let r = Resonator::from_frequency_split_q(10e3, 0.5, 1e5, 1.0).unwrap();
    let (w1, w2) = r.natural_frequencies();
    assert!(((w1 - w2) / (2.0 * PI * 0.5) - 1.0).abs() < 1e-9);
    assert!(((w1 * w1 + w2 * w2) / 2.0 / (r.omega * r.omega) - 1.0).abs() < 1e-12);
    assert!((r.tau() - 2.0 * 1e5 / r.omega).abs() < 1e-9 * r.tau());
    // B.10 and B.12 with θω = 0: the x axis is the ω2 axis.
    assert!((r.omega_x_squared().sqrt() - w2).abs() < 1e-9 * w2);
    assert!((r.omega_y_squared().sqrt() - w1).abs() < 1e-9 * w1);
    assert!(Resonator::from_frequency_split_q(10.0, 25.0, 1e5, 1.0).is_err());
}

#[test]
fn run_down_time_matches_the_simulated_decay() {
    // With no split the orbit stays on the τ1 axis and decays at 1/τ1 = 1/τ + ½Δ(1/τ).
    let r = resonator(1000.0, 0.0, 1e3)
        .with_damping_mismatch(0.5, 0.3)
        .unwrap();
    let t = products::run_down_time(&r, A0, 0.1 * A0, 0.3).unwrap();
    let expected = (10.0f64).ln() / (r.inverse_tau + 0.25);
    assert!((t - expected).abs() < 1e-12 * expected);
    let mut s = scene(
        SceneKind::RunDown,
        whole_angle(5.0),
        r,
        RateProfile::Constant { rate: 0.0 },
        t,
    );
    s.updates_per_record = 1;
    let run = s.run(Fidelity::Full).unwrap();
    let last = run.records.last().unwrap();
    let a = last.pendulum.a.hypot(last.pendulum.q);
    // The run ends on the loop grid within half a loop interval of t: the amplitude there differs by
    // at most 0.1·A0·(Δt/2)/τ_eff; the model's own error is the full estimate (roundoff).
    let slack = 0.1 * A0 * 0.5 * s.loop_interval() * (r.inverse_tau + 0.25) + 1e-12 * A0;
    assert!((a - 0.1 * A0).abs() <= slack, "{a:e}");
    assert_eq!(
        products::run_down_time(&resonator(1000.0, 0.0, f64::INFINITY), A0, 0.5 * A0, 0.0),
        Err(products::ProductError::NoDecay)
    );
}

#[test]
fn angle_storage_of_a_rate_step() {
    // Undamped readout, PI loop with ζ = 1/√2: θ(t) = −kΩ0·e^{−ζωt}·sin(ωd·t)/ωd, whose peak is at
    // ωd·t = π/4 and equals kΩ0·e^{−π/4}/ωL. The product samples 200 points per loop period, so
    // its peak is low by at most (2π/200)²/2·(ωd/ωL)² < 3e-4 relative.
    let r = resonator(1000.0, 0.0, f64::INFINITY);
    let gains = PiGains::for_bandwidth(5.0);
    let wl = 2.0 * PI * 5.0;
    let rate = RateProfile::Step {
        before: 0.0,
        after: 0.1,
        at: 1e-12,
    };
    let peak = products::angle_storage(&r, &gains, &rate, 1.0).unwrap();
    let expected = r.angular_gain * 0.1 * (-FRAC_PI_4).exp() / wl;
    assert!((peak / expected - 1.0).abs() < 3e-4, "{peak} vs {expected}");
}

#[test]
fn force_rebalance_bandwidth_of_the_pi_loop() {
    // With 1/τy = 0 and ζ = 1/√2: |H|² = 1/2 at ν⁴ − 4ωL²ν² − ωL⁴ = 0, ν = ωL·√(2 + √5).
    let r = resonator(1000.0, 0.0, f64::INFINITY);
    let gains = PiGains::for_bandwidth(5.0);
    let (bw, phase) = products::force_rebalance_bandwidth(&r, &gains).unwrap();
    assert!(
        (bw / (5.0 * (2.0 + 5f64.sqrt()).sqrt()) - 1.0).abs() < 1e-8,
        "{bw}"
    );
    assert!(phase.is_none());
}

#[test]
fn force_rebalance_transfer_function_matches_the_loop() {
    // A sinusoidal rate through the averaged force-rebalance loop: the in-phase and quadrature parts
    // of Ω̂ over the last whole periods give H(iν). The loop updates every Δt while H is the
    // continuous-time loop: they differ by a relative O((ωL + ν)·Δt) = 6e-3 here; averaging adds ε.
    let r = resonator(10e3, 0.0, 1e6);
    let gains = LoopGains::uniform(5.0);
    let mech = Mechanization::ForceRebalance {
        amplitude: A0,
        gains,
    };
    let nu_hz = 5.0;
    let rate = RateProfile::Sinusoid {
        offset: 0.0,
        amplitude: 0.1,
        frequency_hz: nu_hz,
    };
    let mut s = scene(SceneKind::SinusoidalRate, mech, r, rate, 4.0);
    s.cycles_per_update = 1;
    s.updates_per_record = 1;
    let run = s.run(Fidelity::Averaged).unwrap();
    let w = 2.0 * PI * nu_hz;
    let (mut si, mut co, mut n) = (0.0, 0.0, 0.0);
    for rec in run.records.iter().filter(|r| r.time >= 2.0 && r.time < 4.0) {
        let e = rec.rate_estimate.unwrap();
        si += e * (w * rec.time).sin();
        co += e * (w * rec.time).cos();
        n += 1.0;
    }
    let measured = C::new(2.0 * si / n, 2.0 * co / n) / 0.1;
    let h = products::force_rebalance_transfer_function(&r, &gains.rate, nu_hz);
    let tol = (2.0 * PI * 5.0 + w) * s.loop_interval();
    assert!((measured - h).norm() <= tol * h.norm(), "{measured} vs {h}");
}

#[test]
fn open_loop_bandwidth_limits() {
    // Tuned readout: H = 1/(1 + iν·τy), −3 dB at 1/τy exactly.
    let r = resonator(1000.0, 0.0, 1e4);
    let bw = products::open_loop_bandwidth(&r, r.omega).unwrap();
    assert!((bw * 2.0 * PI * r.tau() - 1.0).abs() < 1e-8, "{bw}");
    // Split-dominated (1/τy ≪ Δ): |H| = Δ²/|Δ² − ν²|, −3 dB above the resonance at
    // ν = Δ·√(1 + √2); the damping corrects it by O(1/(τΔ)) = 5e-8.
    let r = resonator(1000.0, 10.0, 1e9)
        .with_split_azimuth(0.0)
        .unwrap();
    let wx = r.omega_x_squared().sqrt();
    let d = r.omega_y_squared().sqrt() - wx;
    let bw = products::open_loop_bandwidth(&r, wx).unwrap();
    let expected = d * (1.0 + 2f64.sqrt()).sqrt() / (2.0 * PI);
    assert!((bw / expected - 1.0).abs() < 1e-6, "{bw} vs {expected}");
    // The scale factor trade-off of B.25: a larger split means less output per unit rate.
    assert!(
        products::open_loop_scale_factor(&r, wx, A0)
            < products::open_loop_scale_factor(&resonator(1000.0, 0.0, 1e9), 2.0 * PI * 1000.0, A0)
    );
}

#[test]
fn bias_from_damping_asymmetry_in_force_rebalance() {
    // B.15: B = Δ(1/τ)·sin 2θτ/(2k). The averaged force-rebalance loop at Ω = 0 must read it within
    // the averaged fidelity's own error estimate.
    let r = resonator(1000.0, 0.0, 1e4)
        .with_damping_mismatch(0.02, 0.3)
        .unwrap();
    let b = products::bias_from_damping_asymmetry(&r);
    assert!((b - 0.02 * 0.6f64.sin() / 1.6).abs() < 1e-15);
    let s = scene(
        SceneKind::RateStep,
        force_rebalance(5.0),
        r,
        RateProfile::Constant { rate: 0.0 },
        1.0,
    );
    let run = s.run(Fidelity::Averaged).unwrap();
    let est = s.choose().estimates[1].error();
    let got = run.records.last().unwrap().rate_estimate.unwrap();
    assert!((got - b).abs() <= est, "{got} vs {b} (±{est})");
}

#[test]
fn power_interrupt_error_matches_the_free_oscillator() {
    // The product propagates the averaged equations over the interrupt; the full oscillator run free
    // over the same time must agree within averaging's error for the angle: ε + (|Δω| + |Δ(1/τ)|)ε²T.
    let r = resonator(1000.0, 0.5, 1e4)
        .with_damping_mismatch(0.05, 0.7)
        .unwrap();
    let (theta0, rate, length) = (0.4, 2.0, 0.2);
    let err = products::power_interrupt_angle_error(&r, theta0, rate, length).unwrap();
    let z0 = Pendulum {
        a: A0,
        q: 0.0,
        theta: theta0,
        phase: 0.0,
    }
    .envelope();
    let mut m = FullModel::new(r, r.omega, RateProfile::Constant { rate }, None, z0, 16);
    m.advance(length, &[C::new(0.0, 0.0); 2]);
    let ideal = theta0 - r.angular_gain * rate * length;
    let got = Pendulum::from_envelope(&m.envelope(), ideal).theta - ideal;
    let eps = r.averaging_parameter(rate);
    let tol = eps + (r.delta_omega.abs() + r.delta_inverse_tau.abs()) * eps * eps * length;
    assert!(
        err.abs() > 10.0 * tol,
        "the interrupt must cause a measurable error: {err}"
    );
    assert!((got - err).abs() <= tol, "{got} vs {err} (±{tol})");
}

#[test]
fn the_pick_follows_q_and_the_split() {
    // Run-down needing 1e-4 of the amplitude: at Q = 1e2 averaging's ε = 1/(2Q) = 5e-3 is too coarse
    // and the full model is picked; at Q = 1e6 the closed form is good enough.
    let pick = |q: f64| {
        let r = resonator(1000.0, 0.0, q);
        let mut s = scene(
            SceneKind::RunDown,
            whole_angle(5.0),
            r,
            RateProfile::Constant { rate: 0.0 },
            0.05,
        );
        s.accuracy = 1e-4 * A0;
        s.choose().picked
    };
    assert_eq!(pick(1e2), Fidelity::Full);
    assert_eq!(pick(1e6), Fidelity::Analytic);
    // Long precession needing 1 µrad at Q = 1e7: nearly degenerate (Δω/ω = 1e-7) the closed form B.1
    // holds; at
    // Δω/ω = 1e-2 the split's quadrature coupling and the averaging's ε need the full model.
    let pick = |split: f64| {
        let r = resonator(1000.0, split, 1e7);
        let s = scene(
            SceneKind::LongPrecession,
            whole_angle(5.0),
            r,
            RateProfile::Constant { rate: 1e-3 },
            1.0,
        );
        s.choose().picked
    };
    assert_eq!(pick(1e-4), Fidelity::Analytic);
    assert_eq!(pick(10.0), Fidelity::Full);
}

/// The rebalance gains for a stated −3 dB bandwidth give that bandwidth back (to the 1e-10 of the
/// crossing search); without damping the loop frequency is bandwidth/√(2 + √5) exactly.
#[test]
fn rebalance_gains_meet_the_stated_bandwidth() {
    let r = Resonator::from_frequency_split_q(21510.0, 20.0, 2e4, 0.8).unwrap();
    let g = products::rebalance_gains_for_bandwidth(&r, 200.0).unwrap();
    let (bw, _) = products::force_rebalance_bandwidth(&r, &g).unwrap();
    assert!((bw - 200.0).abs() <= 1e-8 * 200.0, "{bw}");
    let undamped = Resonator::from_frequency_split_q(21510.0, 0.0, f64::INFINITY, 1.0).unwrap();
    let g = products::rebalance_gains_for_bandwidth(&undamped, 200.0).unwrap();
    let loop_hz = g.integral.sqrt() / (2.0 * std::f64::consts::PI);
    let x = (2.0 + 5.0_f64.sqrt()).sqrt();
    assert!((loop_hz - 200.0 / x).abs() <= 1e-8 * loop_hz, "{loop_hz}");
}
