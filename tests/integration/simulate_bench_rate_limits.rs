//! `check --simulate` of the input rate limits: 5.3.1 through 12.10 (the 12.9.3.1 series with the
//! limits among its rates, the 12.9.4.1 fit's linearity error against 5.3.2.1.1), and the
//! `not_simulated` entries of 5.3.1 and of the scale factor repeatability 5.3.2.1.3.
//!
//! Every run is seeded, and each pass probability asserted below rests on a residual far from the
//! linearity limit (derived at each assertion), so each assertion is always or never true for this
//! code.

use cvgspec::check::simulate::{
    self, BenchReport, FRACTIONS, NotSimulated, Settings, SimulatedReport,
};
use cvgspec::check::{self, Options};
use cvgspec::diagnostic::Severity;
use cvgspec::spec::{self, Limits};
use serde_json::Value;

use super::common::{cvgspec, root};
use super::simulate_support::{edit, result};

const RESOLVED: &str = "tests/integration/fixtures/simulate/rate-limits-resolved.yaml";

fn text() -> String {
    std::fs::read_to_string(root().join(RESOLVED)).unwrap()
}

/// `check --simulate` of `text` at 50 trials, as the library runs it.
fn checked(text: &str) -> SimulatedReport {
    simulate::check(
        "t.yaml",
        text.as_bytes(),
        Options::default(),
        Settings {
            trials: 50,
            ..Settings::default()
        },
    )
}

fn bench(text: &str) -> BenchReport {
    let spec = spec::load("t.yaml", text.as_bytes(), Limits::default())
        .spec
        .expect("the document binds");
    simulate::bench(
        &spec,
        Settings {
            trials: 50,
            ..Settings::default()
        },
    )
}

fn not_simulated<'a>(report: &'a BenchReport, requirement: &str) -> Option<&'a NotSimulated> {
    report
        .not_simulated
        .iter()
        .find(|n| n.requirement == requirement)
}

#[test]
fn rate_limits_among_the_tabulated_rates_are_resolved() {
    let run = cvgspec(&[
        "check",
        "--simulate",
        "--trials",
        "100",
        "--format",
        "json",
        RESOLVED,
    ]);
    let out: Value = serde_json::from_str(&run.stdout)
        .unwrap_or_else(|e| panic!("{e}: {} {}", run.stdout, run.stderr));
    let file = &out["files"][0];
    let results: Vec<&Value> = file["simulation"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["requirement"] == "5.3.1")
        .collect();
    assert_eq!(results.len(), 1, "{}", file["simulation"]);
    let r = results[0];
    assert_eq!(r["procedure"], "12.10");
    assert_eq!(r["symbol"], "input rate");
    assert_eq!(r["limit"], "300 deg/s");
    assert_eq!(r["trials"], 100);
    let fractions: Vec<f64> = serde_json::from_value(r["fractions"].clone()).unwrap();
    assert_eq!(fractions, FRACTIONS);
    // f ≤ 0.8: the device follows to 1.25 × the limits or more, and the fit's largest residual is
    // the 82 ppm even residual of the 300 ppm asymmetry (the fixture's header) plus noise of
    // N/√(12 s) ≈ 5e-5 deg/s, 0.2 ppm of full scale: below 300 ppm in every trial. f ≥ 1.25: the
    // output holds at 0.8 × the limits or less, a residual of at least 7.3 % of full scale (the
    // unit test's closed form): above 300 ppm in every trial.
    let p: Vec<f64> = serde_json::from_value(r["pass_probability"].clone()).unwrap();
    assert_eq!(p, [1.0, 1.0, 0.0, 0.0]);
    let se: Vec<f64> = serde_json::from_value(r["std_error"].clone()).unwrap();
    assert_eq!(se, [0.0; 4]);
    // A clean step between 0.8 and 1.25 resolves to the interpolation floor of these fractions.
    let floor = 1.0 / (0.8 * 1.5625f64.powf(0.05));
    let factor = r["resolution_factor"].as_f64().unwrap();
    assert!((factor - floor).abs() < 1e-12, "{factor}");
    let model = r["model"].as_str().unwrap();
    for part in [
        "output saturating at the stated limits ÷ f",
        "linearity error of full scale",
        "the tabulation measures both limits",
    ] {
        assert!(model.contains(part), "{model}");
    }
    assert!(
        file["diagnostics"]
            .as_array()
            .unwrap()
            .iter()
            .all(|d| !(d["code"] == simulate::CODE && d["clauses"][0] == "5.3.1")),
        "{}",
        file["diagnostics"]
    );
}

#[test]
fn a_linearity_limit_looser_than_the_saturation_leaves_the_limits_unresolved() {
    // Saturated at half the limits (f = 2), the output holds at 150 deg/s on the 300 deg/s points:
    // the least-squares slope is (300·150 + 100² + 10²)/(300² + 100² + 10²) = 0.550, the 100 deg/s
    // points are off the line by 100/0.550 − 100 = 81.7 deg/s, 27.2 % of full scale, and at
    // 0.8 × the limits by 7.3 %: a 40 % linearity limit passes every device, one that cannot follow
    // to the stated limits too.
    let text = edit(
        &text(),
        &[("of_full_scale: 300 ppm", "of_full_scale: 40 %")],
    );
    let report = checked(&text);
    let r = result(&report.simulation, "5.3.1");
    assert_eq!(r.pass_probability, [1.0; 4]);
    assert_eq!(r.resolution_factor, None);
    let found: Vec<_> = report
        .report
        .diagnostics
        .iter()
        .filter(|d| d.code == simulate::CODE && d.clauses.first().is_some_and(|c| c == "5.3.1"))
        .collect();
    assert_eq!(found.len(), 1, "{found:?}");
    let d = found[0];
    assert_eq!(d.severity, Severity::Error);
    assert_eq!(d.clauses, ["5.3.1", "12.10.3", "12.10.4", "5.3.2.1.1"]);
    // Located at the positive limit, line 12 of the fixture.
    assert_eq!(d.location.map(|l| l.line), Some(12));
    for part in [
        "input rate limit 300 deg/s (5.3.1, line 12)",
        "through the 12.10 procedure",
        "pass with p = 1.00, 1.00, 1.00, 1.00",
        "resolution factor r > 2",
    ] {
        assert!(d.message.contains(part), "{}", d.message);
    }
    let labels: Vec<&str> = d.related.iter().map(|r| r.label.as_str()).collect();
    assert_eq!(
        labels,
        [
            "negative input rate limit",
            "5.3.2.1.1 linearity limit",
            "12.9.3.1 rate table"
        ]
    );
    // The same document through `check` alone has no bench finding.
    let plain = check::check("t.yaml", text.as_bytes(), Options::default());
    assert!(plain.diagnostics.iter().all(|d| d.code != simulate::CODE));
}

#[test]
fn a_tabulation_short_of_the_limits_is_given_the_limit_points() {
    // Without its 300 deg/s lines the table stops at 100 deg/s; 12.10.3 adds ±300 deg/s measured
    // like the ±100 deg/s lines (3 measurements of 12 s: 10 revolutions each), which is the
    // fixture's own 300 deg/s line: the same points, so the same clean step.
    let text = edit(
        &text(),
        &[
            (
                "        - {input_rate: 300 deg/s, direction: positive, revolutions: 30, measurements: 3}\n",
                "",
            ),
            (
                "        - {input_rate: 300 deg/s, direction: negative, revolutions: 30, measurements: 3}\n",
                "",
            ),
        ],
    );
    let report = bench(&text);
    let r = result(&report.results, "5.3.1");
    assert!(
        r.model.contains(
            "12.10.3 adds the limit points 300 deg/s and -300 deg/s the tabulation lacks"
        ),
        "{}",
        r.model
    );
    assert_eq!(r.pass_probability, [1.0, 1.0, 0.0, 0.0]);
    assert!(r.resolution_factor.is_some_and(|r| r <= 1.25));
}

#[test]
fn rate_limits_without_what_12_10_needs_are_listed_not_run() {
    // No linearity limit to judge against.
    let report = bench(&edit(&text(), &[("        of_full_scale: 300 ppm\n", "")]));
    assert!(report.results.iter().all(|r| r.requirement != "5.3.1"));
    assert_eq!(
        not_simulated(&report, "5.3.1").map(|n| (n.procedure, n.reason.as_str())),
        Some((
            "12.10",
            "12.10.4 judges the linearity error against 5.3.2.1.1, which states no linearity limit"
        ))
    );
    // No rate tabulation to run.
    let text = text();
    let table = &text[text.find("    setup:\n      rates:").unwrap()..];
    let report = bench(&text.replace(table, ""));
    assert!(report.results.is_empty(), "{:?}", report.results);
    assert_eq!(
        not_simulated(&report, "5.3.1").map(|n| n.reason.as_str()),
        Some("12.10.3 runs the 12.9.3.1 tabulation, and the document states none")
    );
    // Not verified by 12.10: not on the bench and not listed.
    let report = bench(&edit(
        &text,
        &[("  input_rate_limits:\n    classes: [acceptance]\n", "")],
    ));
    assert!(report.results.iter().all(|r| r.requirement != "5.3.1"));
    assert!(not_simulated(&report, "5.3.1").is_none());
}

#[test]
fn scale_factor_repeatability_is_listed_with_its_reason() {
    let text = edit(
        &text(),
        &[
            (
                "      asymmetry:\n        limit: 300 ppm\n",
                "      asymmetry:\n        limit: 300 ppm\n      repeatability:\n        limit: 100 ppm\n        statistic: 1-sigma\n",
            ),
            (
                "      asymmetry:\n        classes: [acceptance]\n",
                "      asymmetry:\n        classes: [acceptance]\n      repeatability:\n        classes: [qualification]\n",
            ),
        ],
    );
    let report = bench(&text);
    let n = not_simulated(&report, "5.3.2.1.3").expect("5.3.2.1.3 listed");
    assert_eq!(n.procedure, "12.9");
    assert!(
        n.reason.contains("no place to state how many periods"),
        "{}",
        n.reason
    );
    // The other 12.9 limits are still on the bench.
    assert!(report.results.iter().any(|r| r.requirement == "5.3.1"));
}

#[test]
fn a_tabulation_beyond_the_limits_fails_devices_that_meet_them() {
    // The 300 deg/s lines moved to 400 deg/s, past the ±300 deg/s limits (12.10.3 adds ±300 deg/s
    // back). A device following to 2 × the limits passes on the asymmetry's residual alone; one
    // holding at 1.25 × the limits, 375 deg/s, leaves the line through its odd outputs at 400, 300,
    // 100 and 10 deg/s with slope (400·375 + 300² + 100² + 10²)/(400² + 300² + 100² + 10²) = 0.962,
    // and the 400 deg/s points 400 − 375/0.962 = 12 deg/s, 3.0 % of full scale, off it (the even
    // asymmetry residual and the noise are below 0.01 %): p = 1, 0, 0, 0. p crosses 0.95 a
    // twentieth of the way from 0.5 to 0.8 in log f, so r = 1/(0.5·1.6^0.05): a warning.
    let text = text();
    assert_eq!(text.matches("input_rate: 300 deg/s").count(), 2);
    let text = text.replace("input_rate: 300 deg/s", "input_rate: 400 deg/s");
    let report = checked(&text);
    let r = result(&report.simulation, "5.3.1");
    assert!(
        r.model
            .contains("12.10.3 adds the limit points 300 deg/s and -300 deg/s"),
        "{}",
        r.model
    );
    assert_eq!(r.pass_probability, [1.0, 0.0, 0.0, 0.0]);
    let expected = 1.0 / (0.5 * 1.6f64.powf(0.05));
    let factor = r.resolution_factor.expect("resolved within the fractions");
    assert!((factor - expected).abs() < 1e-12, "{factor}");
    let found: Vec<_> = report
        .report
        .diagnostics
        .iter()
        .filter(|d| d.code == simulate::CODE && d.clauses.first().is_some_and(|c| c == "5.3.1"))
        .collect();
    assert_eq!(found.len(), 1, "{found:?}");
    assert_eq!(found[0].severity, Severity::Warning);
    assert!(
        found[0]
            .message
            .contains("resolution factor r = 1.95 > 1.25"),
        "{}",
        found[0].message
    );
}
