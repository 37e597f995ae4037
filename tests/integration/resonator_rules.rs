//! `consistency/resonator-…`: requirements the stated Annex B resonator cannot meet.

use cvgspec::check::{self, Options};
use cvgspec::diagnostic::{Diagnostic, Severity};

fn spec(run_down: &str, threshold: Option<&str>, bandwidth: &str) -> String {
    let threshold = threshold.map_or(String::new(), |t| format!("  run_down_threshold: {t}\n"));
    format!(
        "gyro:\n  mode: open-loop\nrequirements:\n  run_down_time:\n    minimum: {run_down}\n  reference_constants:\n    drive_frequency:\n      nominal: 10000 Hz\n    sense_frequency:\n      nominal: 10020 Hz\nproject:\n  quality_factor: 1000\n  bandwidth: {bandwidth}\n{threshold}"
    )
}

fn findings(text: &str, code: &str) -> Vec<Diagnostic> {
    check::check("r.yaml", text.as_bytes(), Options::default())
        .diagnostics
        .into_iter()
        .filter(|d| d.code == code)
        .collect()
}

/// τ = 2Q/ω with ω the mean of the 10 000 and 10 020 Hz modes: 2·1000/(2π·10 010 Hz) = 31.80 ms; to
/// 1 % of the amplitude τ·ln 100 = 146.4 ms; to 10 %, τ·ln 10 = 73.22 ms.
#[test]
fn run_down_longer_than_the_decay_allows_is_flagged_with_the_numbers() {
    let d = findings(
        &spec("5 s", None, "10 Hz"),
        "consistency/resonator-run-down",
    );
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].severity, Severity::Warning, "the threshold is assumed");
    assert!(d[0].message.contains("0.03180 s"), "{}", d[0].message);
    assert!(d[0].message.contains("0.1464 s"), "{}", d[0].message);
    assert_eq!(d[0].location.map(|l| l.line), Some(5));
    assert_eq!(d[0].related.len(), 2);
    let stated = findings(
        &spec("5 s", Some("10 %"), "10 Hz"),
        "consistency/resonator-run-down",
    );
    assert_eq!(
        stated[0].severity,
        Severity::Error,
        "a stated threshold makes it a contradiction"
    );
    assert!(
        stated[0].message.contains("0.07322 s"),
        "{}",
        stated[0].message
    );
}

#[test]
fn run_down_within_the_decay_passes() {
    assert!(
        findings(
            &spec("0.1 s", None, "10 Hz"),
            "consistency/resonator-run-down"
        )
        .is_empty()
    );
}

/// Sense 20 Hz above drive with 1/τy = ω/(2Q) ≈ 5 Hz: the open-loop band is a few tens of hertz.
#[test]
fn open_loop_bandwidth_beyond_the_split_is_an_error() {
    let d = findings(
        &spec("0.1 s", None, "500 Hz"),
        "consistency/resonator-bandwidth",
    );
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].severity, Severity::Error);
    assert!(
        findings(
            &spec("0.1 s", None, "10 Hz"),
            "consistency/resonator-bandwidth"
        )
        .is_empty()
    );
}

/// A minimal document: `mode`, drive and sense frequency, Q, and the extra requirement and project
/// lines given (each a complete YAML block at its indentation).
fn resonator_spec(
    mode: &str,
    sense_hz: &str,
    q: &str,
    requirements: &str,
    project: &str,
) -> String {
    format!(
        "gyro:\n  mode: {mode}\nrequirements:\n{requirements}  reference_constants:\n    drive_frequency:\n      nominal: 10000 Hz\n    sense_frequency:\n      nominal: {sense_hz} Hz\nproject:\n  quality_factor: {q}\n{project}"
    )
}

fn interruption(length: &str, limit: &str) -> String {
    format!(
        "  angle_storage:\n    power_interrupt:\n      interruption: {length}\n      limit: {limit}\n"
    )
}

/// τ = 2Q/ω = 2·1000/(2π·10 000 Hz) = 31.83 ms (matched modes): after 200 ms e^(−200/31.83) =
/// 0.187 % of the amplitude is left, below a 1 % threshold (assumed: a warning; stated: an error)
/// but above a stated 0.1 %; after 50 ms, 20.8 % is left.
#[test]
fn power_interrupt_longer_than_the_decay_loses_the_angle() {
    let code = "consistency/resonator-power-interrupt";
    let d = findings(
        &resonator_spec(
            "whole-angle",
            "10000",
            "1000",
            &interruption("200 ms", "1 deg"),
            "",
        ),
        code,
    );
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].severity, Severity::Warning, "the threshold is assumed");
    assert!(d[0].message.contains("0.187 %"), "{}", d[0].message);
    assert!(d[0].message.contains("0.03183 s"), "{}", d[0].message);
    let stated = findings(
        &resonator_spec(
            "force-rebalance",
            "10000",
            "1000",
            &interruption("200 ms", "1 deg"),
            "  run_down_threshold: 1 %\n",
        ),
        code,
    );
    assert_eq!(stated.len(), 1);
    assert_eq!(stated[0].severity, Severity::Error);
    let lower = resonator_spec(
        "whole-angle",
        "10000",
        "1000",
        &interruption("200 ms", "1 deg"),
        "  run_down_threshold: 0.1 %\n",
    );
    assert!(findings(&lower, code).is_empty());
    let short = resonator_spec(
        "whole-angle",
        "10000",
        "1000",
        &interruption("50 ms", "1 deg"),
        "",
    );
    assert!(findings(&short, code).is_empty());
}

/// A 0.5 Hz split (sense above drive) over a 100 ms interruption: the modal components of a free
/// wave at θ0 from the drive axis drift apart in phase by φ = Δω·T = 2π·0.5 Hz·0.1 s, and the
/// orbit's major axis ψ obeys tan 2ψ = tan 2θ0·cos φ (equal-frequency ellipse geometry). The
/// largest |ψ − θ0| over θ0 is the reference; the rule scans θ0 on 360 points (peak resolved to
/// 1.5e-4 relative), the averaged orbit is exact to Δω/ω = 5e-5, and the message has 4 digits:
/// agreement to 1e-3 relative.
#[test]
fn whole_angle_interrupt_error_below_the_split_drift_is_an_error() {
    let code = "consistency/resonator-angle-storage";
    let phi = 2.0 * std::f64::consts::PI * 0.5 * 0.1;
    let expected = (0..100_000)
        .map(|i| {
            let t0 = std::f64::consts::FRAC_PI_2 * f64::from(i) / 100_000.0;
            let psi = 0.5 * ((2.0 * t0).sin() * phi.cos()).atan2((2.0 * t0).cos());
            (psi - t0).abs()
        })
        .fold(0.0, f64::max)
        .to_degrees();
    let d = findings(
        &resonator_spec(
            "whole-angle",
            "10000.5",
            "1e6",
            &interruption("100 ms", "0.1 deg"),
            "",
        ),
        code,
    );
    assert_eq!(d.len(), 1, "{d:?}");
    assert_eq!(d[0].severity, Severity::Error);
    let m = &d[0].message;
    let stated: f64 = m
        .split(" deg from the drive axis by ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("a drift figure in {m}"));
    assert!(
        (stated - expected).abs() <= 1e-3 * expected,
        "{stated} vs {expected}: {m}"
    );
    // A limit above the drift, or another mode, passes.
    let above = format!("{} deg", expected * 1.01);
    let ok = resonator_spec(
        "whole-angle",
        "10000.5",
        "1e6",
        &interruption("100 ms", &above),
        "",
    );
    assert!(findings(&ok, code).is_empty());
    let fr = resonator_spec(
        "force-rebalance",
        "10000.5",
        "1e6",
        &interruption("100 ms", "0.1 deg"),
        "",
    );
    assert!(findings(&fr, code).is_empty());
}

fn bias(limit: &str, compensation: Option<&str>) -> String {
    let comp = compensation.map_or(String::new(), |c| {
        format!("    systematic:\n      compensation: {c}\n")
    });
    format!("  drift_rate:\n{comp}    bias:\n      limit: {limit}\n")
}

/// Q = 1e5 at 10 kHz: 1/τ = ω/(2Q) = 0.31416 1/s; a 1 % damping mismatch is Δ(1/τ) =
/// 3.1416e-3 1/s, and ½Δ(1/τ) = 1.5708e-3 rad/s = 324.0 deg/h.
#[test]
fn damping_mismatch_drift_above_the_bias_limit() {
    let code = "consistency/resonator-damping-bias";
    let mismatch = "  damping_mismatch: 1 %\n";
    let wa = findings(
        &resonator_spec(
            "whole-angle",
            "10000",
            "1e5",
            &bias("100 deg/h", None),
            mismatch,
        ),
        code,
    );
    assert_eq!(wa.len(), 1);
    assert_eq!(wa[0].severity, Severity::Error, "uncompensated whole angle");
    assert!(wa[0].message.contains("324.0 deg/h"), "{}", wa[0].message);
    let comp = findings(
        &resonator_spec(
            "whole-angle",
            "10000",
            "1e5",
            &bias("100 deg/h", Some("internal")),
            mismatch,
        ),
        code,
    );
    assert_eq!(comp[0].severity, Severity::Warning);
    // 100/324.0 of the drift may remain.
    assert!(
        comp[0].message.contains("all but 30.9 %"),
        "{}",
        comp[0].message
    );
    let fr = findings(
        &resonator_spec(
            "force-rebalance",
            "10000",
            "1e5",
            &bias("100 deg/h", None),
            mismatch,
        ),
        code,
    );
    assert_eq!(
        fr[0].severity,
        Severity::Warning,
        "depends on the damping axis"
    );
    assert!(fr[0].message.contains("45°"), "{}", fr[0].message);
    let within = resonator_spec(
        "whole-angle",
        "10000",
        "1e5",
        &bias("400 deg/h", None),
        mismatch,
    );
    assert!(findings(&within, code).is_empty());
    let unstated = resonator_spec("whole-angle", "10000", "1e5", &bias("100 deg/h", None), "");
    assert!(
        findings(&unstated, code).is_empty(),
        "no mismatch stated, nothing to check"
    );
}
