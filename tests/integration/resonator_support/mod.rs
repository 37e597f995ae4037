//! Shared scene builders for the resonator tests.
#![allow(dead_code)]

use cvgspec::resonator::Resonator;
use cvgspec::resonator::fidelity::Fidelity;
use cvgspec::resonator::mechanization::{LoopGains, Mechanization};
use cvgspec::resonator::scenes::{Scene, SceneKind};
use cvgspec::resonator::stimulus::RateProfile;

pub const A0: f64 = 1e-6;

pub fn resonator(f: f64, split: f64, q: f64) -> Resonator {
    Resonator::from_frequency_split_q(f, split, q, 0.8)
        .unwrap()
        .with_split_azimuth(0.2)
        .unwrap()
}

pub fn whole_angle(bandwidth: f64) -> Mechanization {
    Mechanization::WholeAngle {
        amplitude: A0,
        gains: LoopGains::uniform(bandwidth),
    }
}

pub fn force_rebalance(bandwidth: f64) -> Mechanization {
    Mechanization::ForceRebalance {
        amplitude: A0,
        gains: LoopGains::uniform(bandwidth),
    }
}

pub fn scene(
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
        updates_per_record: 10,
        accuracy: 1e-6,
    }
}

/// Runs `fidelity` and the full model, and returns (measured error, estimated error).
pub fn measured_and_estimated(s: &Scene, fidelity: Fidelity) -> (f64, f64) {
    let full = s.run(Fidelity::Full).unwrap();
    let run = s.run(fidelity).unwrap();
    let est = s
        .choose()
        .estimates
        .iter()
        .find(|e| e.fidelity == fidelity)
        .unwrap()
        .error();
    (s.error_against(&run, &full), est)
}
