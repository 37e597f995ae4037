//! Speed against error for the Annex B resonator at its three fidelities.
//!
//! `cargo bench --bench resonator` first prints the tables of BENCHMARKS.md (one run each, wall time
//! from `Instant`), then criterion times one loop interval of each model.

use std::f64::consts::PI;
use std::time::Instant;

use criterion::{Criterion, criterion_group};
use cvgspec::resonator::Resonator;
use cvgspec::resonator::averaged::AveragedModel;
use cvgspec::resonator::envelope::{C, Pendulum};
use cvgspec::resonator::fidelity::Fidelity;
use cvgspec::resonator::full::{FullModel, rk4_free};
use cvgspec::resonator::mechanization::{LoopGains, Mechanization};
use cvgspec::resonator::plant::Plant;
use cvgspec::resonator::scenes::{Interrupt, Scene, SceneKind};
use cvgspec::resonator::stimulus::{RateProfile, Vibration};

const A0: f64 = 1e-6;

fn resonator(q: f64, split: f64) -> Resonator {
    Resonator::from_frequency_split_q(1000.0, split, q, 0.8)
        .unwrap()
        .with_split_azimuth(0.2)
        .unwrap()
        .with_damping_mismatch(1e-4 * 1e5 / q, 0.5)
        .unwrap()
}

fn scene(
    kind: SceneKind,
    mech: Mechanization,
    r: Resonator,
    rate: RateProfile,
    duration: f64,
) -> Scene {
    Scene {
        kind,
        resonator: r,
        mechanization: mech,
        rate,
        duration,
        initial_angle: 0.3,
        interrupt: None,
        vibration: None,
        cycles_per_update: 4,
        steps_per_cycle: 16,
        updates_per_record: 25,
        accuracy: 1e-6,
    }
}

fn scenes() -> Vec<(&'static str, Scene)> {
    let r = resonator(1e5, 0.1);
    let g = LoopGains::uniform(5.0);
    let wa = Mechanization::WholeAngle {
        amplitude: A0,
        gains: g,
    };
    let fr = Mechanization::ForceRebalance {
        amplitude: A0,
        gains: g,
    };
    let low_q = resonator(1e3, 0.1);
    let wx = low_q.omega_x_squared().sqrt();
    let ol = Mechanization::OpenLoop {
        forcing_frequency: wx,
        force: 2.0 * wx * A0 * low_q.inverse_tau_x(),
    };
    let mut interrupt = scene(
        SceneKind::PowerInterrupt,
        wa,
        r,
        RateProfile::Constant { rate: 0.5 },
        2.0,
    );
    interrupt.interrupt = Some(Interrupt {
        start: 0.5,
        length: 0.05,
    });
    let mut drive = scene(
        SceneKind::Vibration,
        ol,
        low_q,
        RateProfile::Constant { rate: 0.0 },
        2.0,
    );
    drive.vibration = Some(Vibration::along(
        wx / (2.0 * PI),
        9.80665,
        0.4,
        [1e-3, 1e-3],
    ));
    let mut difference = drive.clone();
    difference.vibration = Some(Vibration::along(0.1, 9.80665, 0.4, [1e-3, 1e-3]));
    vec![
        (
            "run-down, whole angle, 2 s",
            scene(
                SceneKind::RunDown,
                wa,
                r,
                RateProfile::Constant { rate: 0.0 },
                2.0,
            ),
        ),
        (
            "rate step 0.2 rad/s, force rebalance",
            scene(
                SceneKind::RateStep,
                fr,
                r,
                RateProfile::Step {
                    before: 0.0,
                    after: 0.2,
                    at: 0.2,
                },
                1.0,
            ),
        ),
        (
            "sinusoidal rate 10 Hz, force rebalance",
            scene(
                SceneKind::SinusoidalRate,
                fr,
                r,
                RateProfile::Sinusoid {
                    offset: 0.0,
                    amplitude: 0.1,
                    frequency_hz: 10.0,
                },
                1.0,
            ),
        ),
        (
            "long precession, 10^6 cycles",
            scene(
                SceneKind::LongPrecession,
                wa,
                r,
                RateProfile::Constant { rate: 0.5 },
                1000.0,
            ),
        ),
        ("power interrupt 50 ms, whole angle", interrupt),
        ("vibration at the drive frequency, open loop", drive),
        ("vibration at 0.1 Hz (the split), open loop", difference),
    ]
}

fn timed(s: &Scene, f: Fidelity) -> Option<(cvgspec::resonator::scenes::Run, f64)> {
    let t = Instant::now();
    let run = s.run(f).ok()?;
    Some((run, t.elapsed().as_secs_f64()))
}

fn scene_table() {
    println!("## Scenes × fidelities (1 kHz, Q = 1e5 unless noted, split 0.1 Hz, k = 0.8)");
    println!(
        "| scene | fidelity | simulated s | wall s | steps | estimated error | error vs reference | picked |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for (name, s) in scenes() {
        let mut reference = s.clone();
        reference.steps_per_cycle = 64;
        let Some((refrun, _)) = timed(&reference, Fidelity::Full) else {
            continue;
        };
        let choice = s.choose();
        for f in Fidelity::ALL {
            let est = choice.estimates.iter().find(|e| e.fidelity == f).unwrap();
            match timed(&s, f) {
                Some((run, wall)) => println!(
                    "| {name} | {} | {} | {wall:.3e} | {} | {:.2e} | {:.2e} | {} |",
                    f.name(),
                    s.duration,
                    run.steps,
                    est.error(),
                    s.error_against(&run, &refrun),
                    if choice.picked == f { "yes" } else { "" }
                ),
                None => println!(
                    "| {name} | {} | — | — | — | — | no closed form | |",
                    f.name()
                ),
            }
        }
    }
}

fn convergence_table() {
    let r = Resonator::from_frequency_split_q(1000.0, 0.0, f64::INFINITY, 0.8).unwrap();
    let rate = RateProfile::Sinusoid {
        offset: 0.0,
        amplitude: 0.05 * r.omega,
        frequency_hz: 50.0,
    };
    let z0 = [C::new(A0, 0.0), C::new(0.0, 0.0)];
    let zero = [C::new(0.0, 0.0); 2];
    let theta = |n: u32| {
        let mut m = FullModel::new(r, r.omega, rate, None, z0, n);
        m.advance(0.05, &zero);
        Pendulum::from_envelope(&m.osculating(), 0.0).theta
    };
    let reference = theta(2048);
    println!(
        "\n## Full model: error against step size (Ω = 0.05ω·sin(2π·50 Hz·t), 50 cycles, θ error)"
    );
    println!("| steps per cycle | θ error (rad) | ratio to next |");
    println!("|---|---|---|");
    let ns = [8u32, 16, 32, 64, 128, 256];
    let errs: Vec<f64> = ns.iter().map(|&n| (theta(n) - reference).abs()).collect();
    for (i, n) in ns.iter().enumerate() {
        let ratio = errs
            .get(i + 1)
            .map(|e| format!("{:.2}", errs[i] / e))
            .unwrap_or_default();
        println!("| {n} | {:.3e} | {ratio} |", errs[i]);
    }
    println!("\n## Undamped oscillator: exponential integrator against plain RK4 (same step)");
    println!("| integrator | steps per cycle | cycles | amplitude error | phase error (rad) |");
    println!("|---|---|---|---|---|");
    for n in [16u32, 64] {
        for cycles in [1_000u64, 1_000_000] {
            let mut m =
                FullModel::new(r, r.omega, RateProfile::Constant { rate: 0.0 }, None, z0, n);
            m.advance(cycles as f64 / 1000.0, &zero);
            let s = m.state();
            println!(
                "| exponential | {n} | {cycles} | {:.2e} | {:.2e} |",
                s[0].hypot(s[2] / r.omega) / A0 - 1.0,
                (-s[2] / r.omega).atan2(s[0])
            );
            let h = 2.0 * PI / (r.omega * f64::from(n));
            let e = rk4_free(&r, 0.0, [A0, 0.0, 0.0, 0.0], h, cycles * u64::from(n));
            println!(
                "| RK4 | {n} | {cycles} | {:.2e} | {:.2e} |",
                e[0].hypot(e[2] / r.omega) / A0 - 1.0,
                (-e[2] / r.omega).atan2(e[0])
            );
        }
    }
}

fn averaging_table() {
    println!(
        "\n## Averaged model: error against Δω/ω and 1/(ωτ) (free orbit, 1 s, vs the full model)"
    );
    println!("| Δω/ω | 1/(ωτ) | ε | θ error (rad) | amplitude error / a0 | θ error / ε |");
    println!("|---|---|---|---|---|---|");
    let cases: Vec<(f64, f64)> = vec![
        (1e-6, 1e-7),
        (1e-5, 1e-7),
        (1e-4, 1e-7),
        (1e-3, 1e-7),
        (1e-2, 1e-7),
        (1e-7, 1e-6),
        (1e-7, 1e-5),
        (1e-7, 1e-4),
        (1e-7, 1e-3),
        (1e-7, 1e-2),
    ];
    for (split_ratio, inv) in cases {
        let f = 1000.0;
        let r = Resonator::from_frequency_split_q(f, split_ratio * f, 1.0 / (2.0 * inv), 0.8)
            .unwrap()
            .with_split_azimuth(0.2)
            .unwrap();
        let z0 = Pendulum {
            a: A0,
            q: 0.0,
            theta: 0.5,
            phase: 0.0,
        }
        .envelope();
        let zero = [C::new(0.0, 0.0); 2];
        let rate = RateProfile::Constant { rate: 0.0 };
        let mut avg = AveragedModel::new(r, r.omega, rate, None, z0);
        let mut full = FullModel::new(r, r.omega, rate, None, z0, 64);
        let mut worst_theta: f64 = 0.0;
        let mut worst_a: f64 = 0.0;
        // Sample every 1.125 carrier cycles so the 2ω ripple of the osculating components is seen at
        // every phase (whole-cycle samples would always catch it at the same phase).
        for _ in 0..889 {
            avg.advance(1.125e-3, &zero);
            full.advance(1.125e-3, &zero);
            let pa = Pendulum::from_envelope(&avg.envelope(), 0.5);
            let pf = Pendulum::from_envelope(&full.osculating(), pa.theta);
            worst_theta = worst_theta.max((pa.theta - pf.theta).abs());
            worst_a = worst_a.max((pa.a.hypot(pa.q) - pf.a.hypot(pf.q)).abs() / A0);
        }
        let eps = r.averaging_parameter(0.0);
        println!(
            "| {split_ratio:.0e} | {inv:.0e} | {eps:.1e} | {worst_theta:.2e} | {worst_a:.2e} | {:.2} |",
            worst_theta / eps
        );
    }
}

/// Time-varying rates: the estimate of each fidelity beside its measured error for sinusoidal rates
/// of several frequencies, splits and loop bandwidths (1 kHz, Q = 1e5, k = 0.8, 1 s).
fn time_varying_table() {
    println!(
        "\n## Sinusoidal rates: estimated against measured error (1 kHz, Q = 1e5, k = 0.8, 1 s, amplitude 0.1 rad/s; accuracy 1e-4 rad/s or 1e-5 rad)"
    );
    println!(
        "| mechanization | rate Hz | split Hz | loops Hz | fidelity | estimated error | error vs reference | picked |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let cases = [
        ("force rebalance", 1.0, 0.1, 5.0),
        ("force rebalance", 10.0, 0.1, 5.0),
        ("force rebalance", 50.0, 0.1, 5.0),
        ("force rebalance", 10.0, 1.0, 5.0),
        ("force rebalance", 10.0, 0.1, 10.0),
        ("whole angle", 1.0, 0.1, 5.0),
        ("whole angle", 10.0, 0.1, 5.0),
        ("whole angle", 50.0, 1.0, 5.0),
        ("whole angle", 50.0, 0.01, 5.0),
    ];
    for (mech, nu, split, loops) in cases {
        let r = resonator(1e5, split);
        let g = LoopGains::uniform(loops);
        let m = if mech == "whole angle" {
            Mechanization::WholeAngle {
                amplitude: A0,
                gains: g,
            }
        } else {
            Mechanization::ForceRebalance {
                amplitude: A0,
                gains: g,
            }
        };
        let s = scene(
            SceneKind::SinusoidalRate,
            m,
            r,
            RateProfile::Sinusoid {
                offset: 0.0,
                amplitude: 0.1,
                frequency_hz: nu,
            },
            1.0,
        );
        // The accuracy asked: 1e-3 of the rate amplitude, or 10 µrad of angle.
        let mut s = s;
        s.accuracy = if mech == "whole angle" { 1e-5 } else { 1e-4 };
        // A record at every loop update: records 0.1 s apart would fall on whole periods of the
        // 10 and 50 Hz rates, where the errors that oscillate with the rate happen to vanish.
        s.updates_per_record = 1;
        let mut reference = s.clone();
        reference.steps_per_cycle = 64;
        let Some((refrun, _)) = timed(&reference, Fidelity::Full) else {
            continue;
        };
        let choice = s.choose();
        for f in Fidelity::ALL {
            let est = choice.estimates.iter().find(|e| e.fidelity == f).unwrap();
            if let Some((run, _)) = timed(&s, f) {
                println!(
                    "| {mech} | {nu} | {split} | {loops} | {} | {:.2e} | {:.2e} | {} |",
                    f.name(),
                    est.error(),
                    s.error_against(&run, &refrun),
                    if choice.picked == f { "yes" } else { "" }
                );
            }
        }
    }
}

fn bench_models(c: &mut Criterion) {
    let r = resonator(1e5, 0.1);
    let z0 = Pendulum {
        a: A0,
        q: 0.0,
        theta: 0.3,
        phase: 0.0,
    }
    .envelope();
    let rate = RateProfile::Constant { rate: 0.5 };
    let force = [C::new(0.0, 1e-9), C::new(0.0, 0.0)];
    let dt = 4e-3;
    let mut avg = AveragedModel::new(r, r.omega, rate, None, z0);
    c.bench_function("averaged: one 4-cycle loop interval", |b| {
        b.iter(|| avg.advance(dt, &force))
    });
    let mut full = FullModel::new(r, r.omega, rate, None, z0, 16);
    c.bench_function("full: one 4-cycle loop interval (64 steps)", |b| {
        b.iter(|| full.advance(dt, &force))
    });
}

criterion_group!(benches, bench_models);

fn main() {
    scene_table();
    convergence_table();
    averaging_table();
    time_varying_table();
    benches();
    Criterion::default().configure_from_args().final_summary();
}
