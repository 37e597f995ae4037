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
