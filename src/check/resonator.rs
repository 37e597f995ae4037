//! `consistency/resonator-…`: requirements that the stated resonator (Annex B) cannot meet.
//!
//! A specification may state the resonator's reference constants (5.3.12.1 drive and 5.3.12.2 sense
//! frequency), its quality factor (X.5.1.quality_factor) and its damping mismatch
//! (X.5.3.12.damping_mismatch). From them the Annex B dynamics give the run-down time (5.3.8,
//! measured by 12.14), the amplitude and the wave angle left after a power interruption (5.3.7.3,
//! 12.13.3), the bias from damping asymmetry (5.3.3.1.1, B.15) and, in open loop, the bandwidth the
//! frequency split allows (5.3.11 with its numeric project parameter).
//!
//! The spec does not state the angular gain k; the checks use k = 1, the largest a vibrating
//! structure has (B.1: the pattern turns by at most the case angle), so every angle or rate they
//! derive by dividing by k is the least the resonator can give.

use crate::device::resonator::{Stated, StatedMode, StatedResonator};
use crate::diagnostic::{Diagnostic, Severity};
use crate::quantity::format_sig;
use crate::resonator::{Resonator, products};
use crate::spec::Spec;

/// The run-down threshold assumed when the document states none: 1 % of the operating amplitude,
/// a "small threshold" in the sense of 12.14.4 that a recorded amplitude signal resolves easily.
const ASSUMED_THRESHOLD: f64 = 0.01;

/// The stated resonator and where its defining values are.
struct Basis<'a> {
    stated: StatedResonator<'a>,
    r: Resonator,
    q: Stated<'a>,
    drive: Stated<'a>,
    /// Mean of drive and sense frequency (Hz).
    mean: f64,
    /// Sense − drive frequency (Hz).
    split: f64,
}

impl Basis<'_> {
    /// The run-down threshold, stated or assumed, and whether it was stated.
    fn threshold(&self) -> (f64, bool) {
        match self.stated.run_down_threshold {
            Some(t) => (t.value, true),
            None => (ASSUMED_THRESHOLD, false),
        }
    }

    /// The Q and drive frequency as related locations of a finding.
    fn related(&self, d: Diagnostic) -> Diagnostic {
        d.related(self.q.at.path.clone(), self.q.at.location, "quality factor")
            .related(
                self.drive.at.path.clone(),
                self.drive.at.location,
                "drive frequency",
            )
    }
}

/// Every resonator finding of a specification.
pub fn check(spec: &Spec) -> Vec<Diagnostic> {
    let stated = StatedResonator::of(spec);
    let (Some(q), Some(drive), Some((mean, split))) = (
        stated.quality_factor,
        stated.drive_frequency,
        stated.frequency_and_split(),
    ) else {
        return Vec::new();
    };
    // k = 1: see the module comment. The damping mismatch's axis is left at 45° to the drive
    // axis, where B.15 turns all of it into bias; the rules that depend on the axis say so.
    let Ok(r) = stated.resonator(spec, 1.0) else {
        return Vec::new();
    };
    let b = Basis {
        stated,
        r,
        q,
        drive,
        mean,
        split,
    };
    let mut out = Vec::new();
    out.extend(run_down(&b));
    out.extend(power_interrupt(&b));
    out.extend(angle_storage(&b));
    out.extend(damping_bias(&b));
    if b.stated.mode.map(|m| m.0) == Some(StatedMode::OpenLoop) {
        out.extend(open_loop_bandwidth(&b));
    }
    out
}

/// 5.3.8 against Annex B free decay: the amplitude falls as e^(−t/τ) with τ = 2Q/ω (B.7, with the
/// damping mismatch taken on its short axis), so it reaches a fraction ε of its start after
/// t = τ·ln(1/ε). A stated run-down time longer than that cannot be met.
fn run_down(b: &Basis) -> Option<Diagnostic> {
    let req = b.stated.run_down_time?;
    let (threshold, stated) = b.threshold();
    let available = products::run_down_time_worst(&b.r, 1.0, threshold).ok()?;
    if req.value <= available {
        return None;
    }
    let assumption = if stated {
        String::new()
    } else {
        format!(
            " (assuming the 12.14 threshold is {} % of the operating amplitude; state project.run_down_threshold to decide)",
            format_sig(ASSUMED_THRESHOLD * 100.0, 3)
        )
    };
    let message = format!(
        "run-down time greater than {} (5.3.8, line {}) cannot be met: with Q = {} (line {}) and a mean mode frequency of {} Hz (drive {}, 5.3.12.1, line {}) the time constant is τ = 2Q/ω = {} s, so the amplitude reaches {} % after τ·ln(1/ε) = {} s{assumption}",
        req.at.value_text(),
        req.at.location.line,
        format_sig(b.q.value, 4),
        b.q.at.location.line,
        format_sig(b.mean, 6),
        b.drive.at.value_text(),
        b.drive.at.location.line,
        format_sig(b.r.tau(), 4),
        format_sig(threshold * 100.0, 3),
        format_sig(available, 4),
    );
    let severity = if stated {
        Severity::Error
    } else {
        Severity::Warning
    };
    let d = Diagnostic::new("consistency/resonator-run-down", severity, message)
        .clauses(["5.3.8", "5.3.12.1", "12.14", "B.7"])
        .at(req.at.path.clone(), req.at.location);
    Some(with_threshold(b.related(d), b))
}

fn with_threshold(d: Diagnostic, b: &Basis) -> Diagnostic {
    match b.stated.run_down_threshold {
        Some(t) => d.related(t.at.path.clone(), t.at.location, "run-down threshold"),
        None => d,
    }
}

/// 5.3.7.3 against free decay: with the loops unpowered for the interruption time T the vibration
/// decays freely (B.7), to a(T)/a0 = e^(−T/τ_short) on the shorter damping axis. When that is below
/// the amplitude at which 12.14 counts the resonator as run down, the wave and the angle it stores
/// are gone when power returns, so no angle-error limit can be met.
fn power_interrupt(b: &Basis) -> Option<Diagnostic> {
    let t = b.stated.interruption?;
    let limit = b.stated.interrupt_angle_error?;
    let (threshold, stated) = b.threshold();
    // The free-decay rate on the short damping axis: 1/τ + ½|Δ(1/τ)| (`analytic::decay_rate`).
    let rate = b.r.inverse_tau + 0.5 * b.r.delta_inverse_tau.abs();
    let left = (-t.value * rate).exp();
    if left >= threshold {
        return None;
    }
    let assumption = if stated {
        String::new()
    } else {
        format!(
            " (assuming {} %, as no project.run_down_threshold is stated)",
            format_sig(ASSUMED_THRESHOLD * 100.0, 3)
        )
    };
    let message = format!(
        "angle error below {} across a power interruption of {} (5.3.7.3, line {}) cannot be met: the vibration decays freely while unpowered, and with the decay time 1/(1/τ + ½|Δ(1/τ)|) = {} s (τ = 2Q/ω, Q = {}, {} Hz) only {} % of its amplitude is left after the interruption, below the run-down threshold of {} %{assumption}, so the wave and its angle are lost",
        limit.at.value_text(),
        t.at.value_text(),
        t.at.location.line,
        format_sig(1.0 / rate, 4),
        format_sig(b.q.value, 4),
        format_sig(b.mean, 6),
        format_sig(left * 100.0, 3),
        format_sig(threshold * 100.0, 3),
    );
    let severity = if stated {
        Severity::Error
    } else {
        Severity::Warning
    };
    let d = Diagnostic::new("consistency/resonator-power-interrupt", severity, message)
        .clauses(["5.3.7.3", "5.3.8", "12.13.3", "12.14", "B.7"])
        .at(t.at.path.clone(), t.at.location)
        .related(
            limit.at.path.clone(),
            limit.at.location,
            "angle error limit",
        );
    Some(with_threshold(b.related(d), b))
}

/// 5.3.7.3 in whole angle against the frequency split: unpowered, the wave is a free orbit of the
/// averaged equations (B.7), and the split between the drive (x) and sense (y) modes of 5.3.12
/// turns a wave that is not on a mode axis into an ellipse and moves its angle. The angle error
/// θ(T) − θ0 (`products::power_interrupt_angle_error`) is taken at rest, where it does not depend
/// on k, at the worst wave angle θ0; as an input angle it is that divided by k ≤ 1, so at least the
/// modal error. Isotropic damping does not move the angle, and the damping mismatch is left out, so
/// the figure is the least error some wave angle shows.
fn angle_storage(b: &Basis) -> Option<Diagnostic> {
    if b.stated.mode.map(|m| m.0) != Some(StatedMode::WholeAngle) {
        return None;
    }
    let t = b.stated.interruption?;
    let limit = b.stated.interrupt_angle_error?;
    let sense = b.stated.sense_frequency?;
    let r = Resonator {
        delta_inverse_tau: 0.0,
        ..b.r
    };
    // The error is π-periodic in θ0 (the orbit at θ0 + π is the same line); 360 points resolve
    // its peak, a smooth function of 2θ0 and 4θ0, to a relative (2π/360)²/2 ≈ 1.5e-4.
    let mut worst: (f64, f64) = (0.0, 0.0);
    for i in 0..360 {
        let theta0 = std::f64::consts::PI * f64::from(i) / 360.0;
        let e = products::power_interrupt_angle_error(&r, theta0, 0.0, t.value).ok()?;
        if e.abs() > worst.0 {
            worst = (e.abs(), theta0);
        }
    }
    if worst.0 <= limit.value {
        return None;
    }
    let message = format!(
        "angle error below {} (5.3.7.3, line {}) across a {} interruption cannot be met in whole-angle mode: unpowered, the wave runs free, and the {} Hz split between the drive and sense modes (5.3.12.1, 5.3.12.2) moves a wave at θ0 = {} deg from the drive axis by {} deg at rest (the free orbit of B.7; as an input angle this is divided by the angular gain k ≤ 1, so at least this)",
        limit.at.value_text(),
        limit.at.location.line,
        t.at.value_text(),
        format_sig(b.split, 4),
        format_sig(worst.1.to_degrees(), 3),
        format_sig(worst.0.to_degrees(), 4),
    );
    let d = Diagnostic::error("consistency/resonator-angle-storage", message)
        .clauses(["5.3.7.3", "5.3.12.1", "5.3.12.2", "12.13.3", "B.7"])
        .at(limit.at.path.clone(), limit.at.location)
        .related(t.at.path.clone(), t.at.location, "interruption time")
        .related(
            b.drive.at.path.clone(),
            b.drive.at.location,
            "drive frequency",
        )
        .related(sense.at.path.clone(), sense.at.location, "sense frequency");
    Some(d)
}

/// 5.3.3.1.1 against the damping asymmetry: a damping mismatch Δ(1/τ) couples the two modes in
/// phase with the Coriolis force. In force rebalance and open loop it is a bias
/// Δ(1/τ)·sin 2θτ/(2k) (B.15), which depends on the unstated azimuth θτ of the damping axes: its
/// worst case, θτ = 45°, is assumed and the finding is a warning. In whole angle the wave visits
/// every angle, and the drift ½Δ(1/τ)·sin 2(θ − θτ) (B.7 averaged) reaches ½|Δ(1/τ)| whatever θτ
/// is: as an input rate at least that (k ≤ 1), an error unless the drift is compensated (5.3.3.1).
fn damping_bias(b: &Basis) -> Option<Diagnostic> {
    let mismatch = b.stated.damping_mismatch?;
    let limit = b.stated.bias_limit?;
    let bias = 0.5 * b.r.delta_inverse_tau.abs();
    if bias <= limit.value.abs() {
        return None;
    }
    let whole_angle = b.stated.mode.map(|m| m.0) == Some(StatedMode::WholeAngle);
    let compensated = matches!(b.stated.compensation, Some("internal" | "external"));
    let to_deg_h = |v: f64| v.to_degrees() * 3600.0;
    let (severity, assumption) = match (whole_angle, compensated) {
        (true, false) => (Severity::Error, String::new()),
        (true, true) => (
            Severity::Warning,
            format!(
                "; the limit holds only if the {} compensation (5.3.3.1) removes all but {} % of this angle-dependent drift",
                b.stated.compensation.unwrap_or_default(),
                format_sig(100.0 * limit.value.abs() / bias, 3)
            ),
        ),
        (false, _) => (
            Severity::Warning,
            "; this assumes the damping axes lie at 45° to the drive axis, where B.15 makes all of the mismatch a bias (along the drive axis it gives none)".to_owned(),
        ),
    };
    let message = format!(
        "bias limit {} (5.3.3.1.1, line {}) is below the drift from damping asymmetry: a damping mismatch of {} (line {}) with τ = 2Q/ω = {} s is Δ(1/τ) = {} 1/s, a drift of Δ(1/τ)/(2k) ≥ {} deg/h (k ≤ 1){assumption}",
        limit.at.value_text(),
        limit.at.location.line,
        mismatch.at.value_text(),
        mismatch.at.location.line,
        format_sig(b.r.tau(), 4),
        format_sig(b.r.delta_inverse_tau.abs(), 4),
        format_sig(to_deg_h(bias), 4),
    );
    let d = Diagnostic::new("consistency/resonator-damping-bias", severity, message)
        .clauses(["5.3.3.1.1", "5.3.3.1", "B.15", "B.7"])
        .at(limit.at.path.clone(), limit.at.location)
        .related(
            mismatch.at.path.clone(),
            mismatch.at.location,
            "damping mismatch",
        )
        .related(b.q.at.path.clone(), b.q.at.location, "quality factor");
    Some(d)
}

/// 5.3.11 in open loop: the readout responds to rate within a band set by the sense-mode damping
/// (1/τy) and the frequency split between drive and sense (B.21–B.26, `products::open_loop_bandwidth`).
/// A stated bandwidth beyond it cannot be met.
fn open_loop_bandwidth(b: &Basis) -> Option<Diagnostic> {
    let bw = b.stated.bandwidth?;
    let omega = 2.0 * std::f64::consts::PI * b.drive.value;
    let available = products::open_loop_bandwidth(&b.r, omega).ok()?;
    // The −3 dB point is found by bisection to a relative 1e-9; anything beyond is a real excess.
    if bw.value <= available * (1.0 + 1e-6) {
        return None;
    }
    let mut d = Diagnostic::error(
        "consistency/resonator-bandwidth",
        format!(
            "open-loop bandwidth {} (line {}) cannot be met: the stated resonator (drive {}, split {} Hz, Q = {}) gives a −3 dB bandwidth of {} Hz",
            bw.at.value_text(),
            bw.at.location.line,
            b.drive.at.value_text(),
            format_sig(b.split, 4),
            format_sig(b.r.quality_factor(), 4),
            format_sig(available, 4),
        ),
    )
    .clauses(["5.3.11", "5.3.12.1", "5.3.12.2", "B.25"])
    .at(bw.at.path.clone(), bw.at.location);
    d = b.related(d);
    if let Some(s) = b.stated.sense_frequency {
        d = d.related(s.at.path.clone(), s.at.location, "sense frequency");
    }
    Some(d)
}
