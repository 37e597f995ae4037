//! `check --simulate` of the scale factor sensitivities: 5.3.2.2.1 through the 12.9.3.1 series
//! repeated at the 12.9.3.2.1 test temperatures, 5.3.2.2.2 through it repeated at the 12.9.3.2.2
//! tilts, both reduced by 12.9.4.3.
//!
//! Every run is seeded, so each assertion is always or never true for this code; the pass
//! probabilities the verdicts rest on are stated with their distance from the 95 % / 5 % thresholds.

use cvgspec::check::simulate::{self, BenchReport, Settings, SimulationResult};
use serde_json::Value;

use super::common::cvgspec;
use super::simulate_support::{bench, edit, parse, text};

const UNRESOLVED: &str = "tests/integration/fixtures/simulate/sensitivity-unresolved.yaml";
const RESOLVED: &str = "tests/integration/fixtures/simulate/sensitivity-resolved.yaml";

fn result<'a>(report: &'a BenchReport, requirement: &str) -> &'a SimulationResult {
    report
        .results
        .iter()
        .find(|r| r.requirement == requirement)
        .unwrap_or_else(|| panic!("{requirement} in {:?}", report.results))
}

fn json(args: &[&str]) -> Value {
    let run = cvgspec(args);
    serde_json::from_str(&run.stdout).unwrap_or_else(|e| panic!("{e}: {}", run.stdout))
}

fn strings(v: &Value) -> Vec<&str> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect()
}

/// The set points of the unresolved fixture moved to the ends of what the requirements span.
const SPANNING: [(&str, &str); 3] = [
    ("- 20 degC ± 2 degC", "- -40 degC ± 2 degC"),
    ("- 30 degC ± 2 degC", "- 85 degC ± 2 degC"),
    ("tilts: [80 deg, 100 deg]", "tilts: [0 deg, 180 deg]"),
];

#[test]
fn set_points_spanning_a_fraction_of_the_requirement_leave_both_changes_unresolved() {
    let out = json(&[
        "check",
        "--simulate",
        "--trials",
        "100",
        "--format",
        "json",
        UNRESOLVED,
    ]);
    let file = &out["files"][0];
    let found: Vec<&Value> = file["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|d| d["code"] == simulate::CODE)
        .collect();
    assert_eq!(found.len(), 2, "{found:?}");
    // Located at the limits: line 17 (5.3.2.2.1) and line 21 (5.3.2.2.2) of the fixture.
    let expected = [
        (
            17,
            ["5.3.2.2.1", "12.9.3.2.1", "12.9.4.3.1"],
            [
                "εT·ΔT limit 300 ppm (5.3.2.2.1, line 17)",
                "repeated at 2 set points",
                "span of 10.0 degC times 65.0 degC",
                "resolution factor r > 2",
            ],
        ),
        (
            21,
            ["5.3.2.2.2", "12.9.3.2.2", "12.9.4.3.2"],
            [
                "Sa·a limit 150 ppm (5.3.2.2.2, line 21)",
                "within ±5 mrad of its nominal",
                "spanning 0.347 g times 9.8 m/s^2",
                "resolution factor r > 2",
            ],
        ),
    ];
    for (d, (line, clauses, texts)) in found.iter().zip(expected) {
        assert_eq!(d["severity"], "error");
        assert_eq!(d["line"], line);
        assert_eq!(strings(&d["clauses"]), clauses);
        let message = d["message"].as_str().unwrap();
        for text in texts {
            assert!(message.contains(text), "{text} in {message}");
        }
    }
    // The analytic rules see the same narrow spans.
    let codes: Vec<&str> = file["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|d| d["severity"] == "error")
        .map(|d| d["code"].as_str().unwrap())
        .collect();
    for code in [
        "testability/scale-factor-temperature-span",
        "testability/scale-factor-tilt-acceleration",
    ] {
        assert!(codes.contains(&code), "{code} in {codes:?}");
    }
    let simulation = file["simulation"].as_array().unwrap();
    let simulated: Vec<&str> = simulation
        .iter()
        .map(|s| s["requirement"].as_str().unwrap())
        .collect();
    assert_eq!(simulated, ["5.3.2.2.1", "5.3.2.2.2"]);
    for s in simulation {
        assert_eq!(s["procedure"], "12.9");
        assert!(s["resolution_factor"].is_null(), "{s}");
        // The extrapolated estimates scatter by 170 and 75 ppm (the fixture's header) about half
        // their 300 and 150 ppm limits: half-limit devices pass about 80 % of the time (standard
        // error 0.04), far below the 95 % a resolution factor of 2 needs.
        assert!(s["pass_probability"][0].as_f64().unwrap() < 0.9, "{s}");
    }
}

#[test]
fn the_same_gyro_resolves_both_changes_when_the_set_points_span_the_requirement() {
    let spec = parse("spanning.yaml", &edit(&text(UNRESOLVED), &SPANNING));
    let report = bench(&spec, 100);
    assert!(report.diagnostics.is_empty(), "{:?}", report.diagnostics);
    for requirement in ["5.3.2.2.1", "5.3.2.2.2"] {
        let r = result(&report, requirement);
        // Lever 65/125 °C and 9.8 m/s² / 2 g instead of 6.5 and 2.9: the estimates scatter by
        // 14 ppm about 150 ppm (of 300) and by 13 ppm about 75 ppm (of 150), over 10σ and 5σ from
        // the limit, so the half-limit device passes and the double-limit device fails every time.
        assert_eq!(r.pass_probability[0], 1.0, "{r:?}");
        assert_eq!(r.pass_probability[3], 0.0, "{r:?}");
        assert!(r.resolution_factor.is_some_and(|f| f <= 1.25), "{r:?}");
    }
}

#[test]
fn a_well_designed_document_passes_and_lists_both_in_the_json_simulation() {
    let report = bench(&parse(RESOLVED, &text(RESOLVED)), 100);
    assert!(report.diagnostics.is_empty(), "{:?}", report.diagnostics);
    assert!(
        report.not_simulated.is_empty(),
        "{:?}",
        report.not_simulated
    );
    let simulated: Vec<&str> = report.results.iter().map(|r| r.requirement).collect();
    assert_eq!(simulated, ["5.3.2.2.1", "5.3.2.2.2"]);
    for r in &report.results {
        // Each scale factor to a fraction of a ppm (fixture header), set point errors under 1 %
        // of the change: every estimate is within a few % of f × the limit, so the interpolation
        // floor of these fractions, r = 1.22.
        assert!(r.pass_probability[0] >= 0.95 && r.pass_probability[3] <= 0.05);
        assert!(r.resolution_factor.is_some_and(|f| f <= 1.25), "{r:?}");
    }
    let out = json(&[
        "check",
        "--simulate",
        "--trials",
        "20",
        "--format",
        "json",
        RESOLVED,
    ]);
    let simulation = out["files"][0]["simulation"].as_array().unwrap();
    let listed: Vec<(&str, &str)> = simulation
        .iter()
        .map(|s| {
            (
                s["requirement"].as_str().unwrap(),
                s["procedure"].as_str().unwrap(),
            )
        })
        .collect();
    assert_eq!(listed, [("5.3.2.2.1", "12.9"), ("5.3.2.2.2", "12.9")]);
    for s in simulation {
        assert_eq!(s["trials"], 20);
        assert!(s["resolution_factor"].as_f64().is_some(), "{s}");
    }
    assert_eq!(out["files"][0]["not_simulated"], Value::Array(Vec::new()));
}

#[test]
fn an_acceleration_beyond_one_g_is_listed_not_simulated_as_the_analytic_rule_warns() {
    let text = edit(
        &text(RESOLVED),
        &[("acceleration: 9.8 m/s^2", "acceleration: 49 m/s^2")],
    );
    let file = tempfile::Builder::new().suffix(".yaml").tempfile().unwrap();
    std::fs::write(file.path(), &text).unwrap();
    let out = json(&[
        "check",
        "--simulate",
        "--trials",
        "20",
        "--format",
        "json",
        file.path().to_str().unwrap(),
    ]);
    let file = &out["files"][0];
    let not = file["not_simulated"].as_array().unwrap();
    assert_eq!(not.len(), 1, "{not:?}");
    assert_eq!(not[0]["requirement"], "5.3.2.2.2");
    assert_eq!(not[0]["procedure"], "12.9");
    let reason = not[0]["reason"].as_str().unwrap();
    for text in ["49 m/s^2", "1 g", "centrifuge"] {
        assert!(reason.contains(text), "{text} in {reason}");
    }
    let simulated: Vec<&str> = file["simulation"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["requirement"].as_str().unwrap())
        .collect();
    assert_eq!(simulated, ["5.3.2.2.1"]);
    let warned = file["diagnostics"].as_array().unwrap().iter().any(|d| {
        d["code"] == "testability/scale-factor-tilt-acceleration" && d["severity"] == "warning"
    });
    assert!(warned, "{}", file["diagnostics"]);
}

#[test]
fn set_points_without_a_range_are_listed_not_simulated() {
    let text = edit(
        &text(RESOLVED),
        &[
            (
                "            - -40 degC ± 0.5 degC\n            - 25 degC ± 0.5 degC\n",
                "",
            ),
            (
                "tilts: [0 deg, 90 deg, 180 deg]",
                "tilts: [90 deg, 270 deg]",
            ),
        ],
    );
    let report = bench(&parse("one-point.yaml", &text), 2);
    assert!(report.results.is_empty(), "{:?}", report.results);
    let reasons: Vec<(&str, &str)> = report
        .not_simulated
        .iter()
        .map(|n| (n.requirement, n.reason.as_str()))
        .collect();
    assert_eq!(reasons.len(), 2, "{reasons:?}");
    assert_eq!(reasons[0].0, "5.3.2.2.1");
    assert!(
        reasons[0]
            .1
            .contains("fewer than two different test temperatures"),
        "{}",
        reasons[0].1
    );
    // 90 and 270 deg both put 0 g along the IRA.
    assert_eq!(reasons[1].0, "5.3.2.2.2");
    assert!(
        reasons[1]
            .1
            .contains("fewer than two tilts with different accelerations"),
        "{}",
        reasons[1].1
    );
}

#[test]
fn the_sensitivity_benches_are_reproducible_on_any_number_of_threads() {
    let spec = parse(UNRESOLVED, &text(UNRESOLVED));
    let settings = Settings {
        trials: 40,
        seed: 11,
    };
    let with = |threads: usize, settings: Settings| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| simulate::bench(&spec, settings))
    };
    let strip = |r: &BenchReport| -> Vec<SimulationResult> {
        r.results
            .iter()
            .map(|r| SimulationResult {
                seconds: 0.0,
                ..r.clone()
            })
            .collect()
    };
    let one = with(1, settings);
    let two = with(2, settings);
    assert_eq!(strip(&one), strip(&two));
    assert_eq!(one.diagnostics, two.diagnostics);
    // Pass probabilities between 0.1 and 0.9 here: 40 trials of another seed move them.
    let other = with(
        2,
        Settings {
            seed: 12,
            ..settings
        },
    );
    assert_ne!(strip(&one), strip(&other));
}
