//! `consistency/resonator-…`: requirements that the stated resonator (Annex B) cannot meet.
//!
//! A specification may state the resonator's reference constants (5.3.12.1 drive and 5.3.12.2 sense
//! frequency) and its quality factor (project parameter X.5.1.quality_factor). From them the Annex B
//! dynamics give the run-down time (5.3.8, measured by 12.14) and, in open loop, the bandwidth the
//! frequency split allows (5.3.11 with its numeric project parameter).

use crate::diagnostic::{Diagnostic, Severity};
use crate::quantity::format_sig;
use crate::resonator::{Resonator, products};
use crate::spec::{Filled, Spec};

/// The run-down threshold assumed when the document states none: 1 % of the operating amplitude,
/// a "small threshold" in the sense of 12.14.4 that a recorded amplitude signal resolves easily.
const ASSUMED_THRESHOLD: f64 = 0.01;

fn filled<'a>(spec: &'a Spec, clause: &'a str, blank: &'a str) -> Option<(&'a Filled, f64)> {
    let f = spec.values_of(clause, blank).next()?;
    if !spec.clauses.get(clause).is_none_or(|n| n.applicable) {
        return None;
    }
    let v = match &f.value {
        crate::spec::BlankValue::Quantity(q) => q.si(),
        crate::spec::BlankValue::Number(v, _) => *v,
        _ => return None,
    };
    Some((f, v))
}

/// Every resonator finding of a specification.
pub fn check(spec: &Spec) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let Some((q_at, q)) = filled(spec, "X.5.1.quality_factor", "quality factor") else {
        return out;
    };
    let Some((drive_at, drive)) = filled(spec, "5.3.12.1", "nominal drive frequency") else {
        return out;
    };
    let sense = filled(spec, "5.3.12.2", "nominal sense frequency");
    // Annex B's split is through the squares with ωy² − ωx² = 2ωΔω (B.10, B.12): the readout
    // (sense, y) mode above the driven (x) mode is a positive split.
    let split = sense.map_or(0.0, |(_, s)| s - drive);
    let mean = sense.map_or(drive, |(_, s)| (drive + s) / 2.0);
    let Ok(r) = Resonator::from_frequency_split_q(mean, split, q, 1.0) else {
        return out;
    };
    out.extend(run_down(spec, &r, (q_at, q), drive_at, mean));
    if spec.text_at("gyro.mode") == Some("open-loop") {
        let at = Stated {
            q: q_at,
            drive: drive_at,
            sense: sense.map(|s| s.0),
        };
        out.extend(open_loop_bandwidth(spec, &r, drive, split, &at));
    }
    out
}

/// 5.3.8 against Annex B free decay: the amplitude falls as e^(−t/τ) with τ = 2Q/ω (B.7, with the
/// damping mismatch taken on its short axis), so it reaches a fraction ε of its start after
/// t = τ·ln(1/ε). A stated run-down time longer than that cannot be met.
fn run_down(
    spec: &Spec,
    r: &Resonator,
    (q_at, q): (&Filled, f64),
    drive_at: &Filled,
    mean: f64,
) -> Option<Diagnostic> {
    let (req_at, required) = filled(spec, "5.3.8", "run-down time")?;
    let stated = filled(spec, "X.5.3.8.threshold", "run-down threshold");
    let threshold = stated.map_or(ASSUMED_THRESHOLD, |(_, t)| t);
    let available = products::run_down_time_worst(r, 1.0, threshold).ok()?;
    if required <= available {
        return None;
    }
    let tau = r.tau();
    let assumption = match stated {
        Some(_) => String::new(),
        None => format!(
            " (assuming the 12.14 threshold is {} % of the operating amplitude; state project.run_down_threshold to decide)",
            format_sig(ASSUMED_THRESHOLD * 100.0, 3)
        ),
    };
    let message = format!(
        "run-down time greater than {} (5.3.8, line {}) cannot be met: with Q = {} (line {}) and a mean mode frequency of {} Hz (drive {}, 5.3.12.1, line {}) the time constant is τ = 2Q/ω = {} s, so the amplitude reaches {} % after τ·ln(1/ε) = {} s{assumption}",
        req_at.value_text(),
        req_at.location.line,
        format_sig(q, 4),
        q_at.location.line,
        format_sig(mean, 6),
        drive_at.value_text(),
        drive_at.location.line,
        format_sig(tau, 4),
        format_sig(threshold * 100.0, 3),
        format_sig(available, 4),
    );
    let severity = if stated.is_some() {
        Severity::Error
    } else {
        Severity::Warning
    };
    let mut d = Diagnostic::new("consistency/resonator-run-down", severity, message)
        .clauses(["5.3.8", "5.3.12.1", "12.14", "B.7"])
        .at(req_at.path.clone(), req_at.location)
        .related(q_at.path.clone(), q_at.location, "quality factor")
        .related(drive_at.path.clone(), drive_at.location, "drive frequency");
    if let Some((t_at, _)) = stated {
        d = d.related(t_at.path.clone(), t_at.location, "run-down threshold");
    }
    Some(d)
}

/// 5.3.11 in open loop: the readout responds to rate within a band set by the sense-mode damping
/// (1/τy) and the frequency split between drive and sense (B.21–B.26, `products::open_loop_bandwidth`).
/// A stated bandwidth beyond it cannot be met.
/// Where the resonator's parameters were stated.
struct Stated<'a> {
    q: &'a Filled,
    drive: &'a Filled,
    sense: Option<&'a Filled>,
}

fn open_loop_bandwidth(
    spec: &Spec,
    r: &Resonator,
    drive: f64,
    split: f64,
    at: &Stated,
) -> Option<Diagnostic> {
    let (q_at, drive_at, sense_at) = (at.q, at.drive, at.sense);
    let (bw_at, stated) = filled(spec, "X.5.3.11.bandwidth", "bandwidth")?;
    let omega = 2.0 * std::f64::consts::PI * drive;
    let available = products::open_loop_bandwidth(r, omega).ok()?;
    // The −3 dB point is found by bisection to a relative 1e-9; anything beyond is a real excess.
    if stated <= available * (1.0 + 1e-6) {
        return None;
    }
    let mut d = Diagnostic::error(
        "consistency/resonator-bandwidth",
        format!(
            "open-loop bandwidth {} (line {}) cannot be met: the stated resonator (drive {}, split {} Hz, Q = {}) gives a −3 dB bandwidth of {} Hz",
            bw_at.value_text(),
            bw_at.location.line,
            drive_at.value_text(),
            format_sig(split, 4),
            format_sig(r.quality_factor(), 4),
            format_sig(available, 4),
        ),
    )
    .clauses(["5.3.11", "5.3.12.1", "5.3.12.2", "B.25"])
    .at(bw_at.path.clone(), bw_at.location)
    .related(drive_at.path.clone(), drive_at.location, "drive frequency")
    .related(q_at.path.clone(), q_at.location, "quality factor");
    if let Some(s) = sense_at {
        d = d.related(s.path.clone(), s.location, "sense frequency");
    }
    Some(d)
}
