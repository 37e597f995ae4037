//! What the bench leaves out, and why: every limit a document states and verifies through a
//! data-producing Part II procedure is either simulated by a bench family or listed in
//! `not_simulated` with the reason given here, so that a document's bench report accounts for each
//! of its verified limits.

use super::NotSimulated;
use crate::spec::{BlankValue, Spec};
use crate::trace::{Status, TraceEntry};

/// The procedures whose results are reduced from gyro output data (the rest examine, expose or
/// inspect the unit and give no number the bench could simulate).
const DATA_PRODUCING: [&str; 10] = [
    "12.5", "12.6", "12.8.2", "12.9", "12.10", "12.11", "12.12", "12.13", "12.14", "12.15",
];

/// Requirement-specific reasons, most specific clause first.
const REASONS: [(&str, &str); 21] = [
    (
        "5.3.2.1.1",
        "only the linearity error of full scale is simulated: a limit relative to output needs a model of the residuals' shape that Part I does not give",
    ),
    (
        "5.3.2.1.3",
        "12.9.4.2.3 reduces the change between periods of operation, and the document has no place to state how many periods 12.9.3.1 is repeated over: the measurements per rate of 12.9.3.1 are taken in one period",
    ),
    (
        "5.3.2.1.4",
        "8.3 has no in-run scale factor drift beyond its temperature and acceleration terms",
    ),
    ("5.3.2.1.5", "8.3 has no scale factor hysteresis term"),
    (
        "5.3.2.2.3",
        "the further sensitivities (supply, vibration, fields) have no term in the simulator",
    ),
    (
        "5.3.3.1.2.a",
        "the drift runs of 12.11.3.3 state no acceleration or tilt",
    ),
    (
        "5.3.3.1.2.c",
        "the simulated mounting is isothermal: 12.11.3.3 states no temperature gradient",
    ),
    ("5.3.3.1.2.e", "8.3 has no drift hysteresis term"),
    (
        "5.3.3.1.2.f",
        "vibration is not simulated: the static drift runs of 12.11 apply none",
    ),
    (
        "5.3.3.1.2.g",
        "vibration is not simulated: the static drift runs of 12.11 apply none",
    ),
    (
        "5.3.3.1.2.h",
        "vibration is not simulated: the static drift runs of 12.11 apply none",
    ),
    (
        "5.3.3.1.2.i",
        "vibration is not simulated: the static drift runs of 12.11 apply none",
    ),
    (
        "5.3.3.1.2.j",
        "vibration is not simulated: the static drift runs of 12.11 apply none",
    ),
    (
        "5.3.3.1.2.k",
        "vibration is not simulated: the static drift runs of 12.11 apply none",
    ),
    (
        "5.3.3.1.2.l",
        "vibration is not simulated: the static drift runs of 12.11 apply none",
    ),
    (
        "5.3.3.1.2.m",
        "the further sensitivities (supply, ripple) have no term in the simulator",
    ),
    (
        "5.3.3.2.f",
        "the Allan fit of 12.11.4.1.2 b) has no Markov term to read qc and Tc from",
    ),
    (
        "5.3.4.2",
        "the repeatability bench needs a positive 5.3.4.2 limit",
    ),
    (
        "5.3.4.3",
        "the other alignment limits have no estimate in 12.12.4",
    ),
    (
        "5.3.6.1",
        "the turn-on bench needs the turn-on time of 5.3.6.1",
    ),
    (
        "5.3.6.2",
        "the warm-up transient is not modeled: 8.3 gives the output after warm-up only",
    ),
];

/// Reasons by procedure, for requirements without one of their own.
const PROCEDURE_REASONS: [(&str, &str); 3] = [
    (
        "12.8.2",
        "the operating temperature test checks the other limits at the range ends; their benches take the stated conditions",
    ),
    (
        "12.13",
        "angle storage depends on the resonator and its loops (Annex B), which the rate bench does not step; `cvgspec simulate resonator` simulates them",
    ),
    (
        "12.14",
        "the run-down time depends on the resonator (Annex B), which the rate bench does not step; consistency/resonator-run-down checks it from the stated resonator",
    ),
];

/// Whether the document states a numeric limit under `clause` (a value or a tolerance; a range
/// alone is an environment, which the benches use as conditions).
fn states_a_limit(spec: &Spec, clause: &str) -> bool {
    spec.values.iter().any(|f| {
        f.clause.id == clause
            && matches!(f.value, BlankValue::Quantity(_) | BlankValue::Tolerance(_))
    })
}

/// The verified, stated limits of `trace` whose procedures produce data and that no bench family
/// covered (`benched` holds the requirements the benches simulated or listed).
pub(super) fn uncovered(spec: &Spec, trace: &[TraceEntry], benched: &[&str]) -> Vec<NotSimulated> {
    let mut out = Vec::new();
    for entry in trace {
        let Some(requirement) = crate::standard::catalog().clause(&entry.requirement) else {
            continue;
        };
        let requirement = requirement.id.as_str();
        if entry.status != Status::Verified
            || benched.contains(&requirement)
            || !states_a_limit(spec, requirement)
        {
            continue;
        }
        let Some(procedure) = entry.procedures.iter().find_map(|p| {
            DATA_PRODUCING
                .iter()
                .find(|d| p == *d || p.strip_prefix(*d).is_some_and(|r| r.starts_with('.')))
        }) else {
            continue;
        };
        let reason = REASONS
            .iter()
            .find(|(r, _)| *r == entry.requirement)
            .or_else(|| PROCEDURE_REASONS.iter().find(|(p, _)| p == procedure))
            .map_or("no bench family simulates it", |(_, reason)| reason);
        out.push(NotSimulated {
            requirement,
            procedure,
            reason: reason.to_owned(),
        });
    }
    out
}
