//! `check --release` follows the catalog's `required` conditions: one test per kind, each with a
//! document where the blank is needed and one where the standard lets it stay empty.

use cvgspec::check::{Options, check};

/// The paths of the `schema/empty-blank` findings of a release check of `yaml` below `under`, with
/// their messages.
fn empty(yaml: &str, under: &str) -> Vec<(String, String)> {
    let report = check(
        "release.yaml",
        yaml.as_bytes(),
        Options {
            release: true,
            ..Options::default()
        },
    );
    let unexpected: Vec<_> = report
        .diagnostics
        .iter()
        .filter(|d| d.code.starts_with("schema/") && d.code != "schema/empty-blank")
        .map(|d| format!("{}: {}", d.code, d.message))
        .collect();
    assert!(unexpected.is_empty(), "{unexpected:#?}");
    report
        .diagnostics
        .iter()
        .filter(|d| d.code == "schema/empty-blank")
        .filter_map(|d| Some((d.path.clone()?, d.message.clone())))
        .filter(|(p, _)| p.starts_with(under))
        .collect()
}

fn paths(found: &[(String, String)]) -> Vec<&str> {
    found.iter().map(|(p, _)| p.as_str()).collect()
}

#[test]
fn always_a_blank_of_an_included_clause_is_needed() {
    let doc = "requirements:\n  input_rate_limits:\n    ranges:\n      - positive: 300 deg/s\n";
    let found = empty(doc, "requirements.input_rate_limits");
    assert_eq!(
        paths(&found),
        ["requirements.input_rate_limits.ranges.0.negative"]
    );
    let doc = "requirements:\n  input_rate_limits:\n    ranges:\n      - {positive: 300 deg/s, negative: -300 deg/s}\n";
    assert!(empty(doc, "requirements.input_rate_limits").is_empty());
}

#[test]
fn one_of_linearity_needs_one_figure_of_full_scale_and_or_of_output() {
    let linearity = "requirements:\n  scale_factor:\n    errors:\n      linearity:\n";
    let none = format!("{linearity}        statistic: maximum\n");
    let found = empty(&none, "requirements.scale_factor.errors.linearity");
    // One finding per empty blank of the group (as the draft renders a placeholder for each), each
    // naming the whole group.
    assert_eq!(found.len(), 2, "{found:#?}");
    assert!(
        found[0].1.contains("linearity error of full scale")
            && found[0].1.contains("linearity error of output")
            && found[0].1.contains("at least one"),
        "{}",
        found[0].1
    );
    for one in ["of_full_scale: 0.3 %", "of_output: 0.5 %"] {
        let doc = format!("{linearity}        {one}\n        statistic: maximum\n");
        let found = empty(&doc, "requirements.scale_factor.errors.linearity");
        assert!(found.is_empty(), "{one}: {found:#?}");
    }
}

const BIAS: &str = "requirements:\n  drift_rate:\n    bias:\n      limit: 25 deg/h\n      sign: plus-minus\n      repeatability: {limit: 5 deg/h, statistic: 1-sigma}\n";

#[test]
fn if_stated_the_trend_is_needed_only_once_the_writer_states_it() {
    // 5.3.3.1.1 a): with no trend the bias holds between calibrations; absent, empty or marked not
    // applicable, the trend needs nothing.
    for trend in [
        "",
        "      trend:\n",
        "      trend:\n        applicable: false\n",
        "      trend:\n        applicable: false\n        reason: The datasheet gives none.\n",
    ] {
        let doc = format!("{BIAS}{trend}");
        let found = empty(&doc, "requirements.drift_rate.bias");
        assert!(found.is_empty(), "{trend:?}: {found:#?}");
    }
    let doc = format!("{BIAS}      trend:\n        limit: 5 (deg/h)/h\n");
    let found = empty(&doc, "requirements.drift_rate.bias");
    assert_eq!(paths(&found), ["requirements.drift_rate.bias.trend.period"]);
    assert!(found[0].1.contains("belongs with trend"), "{}", found[0].1);
}

#[test]
fn applicable_on_the_trend_must_be_a_boolean() {
    let doc = format!("{BIAS}      trend:\n        applicable: no-trend\n");
    let report = check("t.yaml", doc.as_bytes(), Options::default());
    assert!(
        report
            .diagnostics
            .iter()
            .any(|d| d.code == "schema/wrong-type"
                && d.path.as_deref() == Some("requirements.drift_rate.bias.trend.applicable")),
        "{:#?}",
        report.diagnostics
    );
}

fn gyro(mode: &str, output: &str) -> String {
    format!("gyro:\n  resonator_structure: ring\n  mode: {mode}\n  output: {output}\n")
}

#[test]
fn when_the_figure_2_wave_shape_is_needed_only_for_pulse_type_outputs() {
    let signals = "requirements:\n  electrical:\n    output_signals:\n      wave_shape:\n";
    let under = "requirements.electrical.output_signals";
    for output in ["analog", "digital", "ratiometric"] {
        let doc = format!("{}{signals}", gyro("force-rebalance", output));
        assert!(empty(&doc, under).is_empty(), "{output}");
    }
    for output in ["incremental-angle", "frequency"] {
        let doc = format!("{}{signals}", gyro("force-rebalance", output));
        let found = empty(&doc, under);
        // Figure 2 has twenty blanks (5.5.6).
        assert_eq!(found.len(), 20, "{output}: {found:#?}");
        assert!(found[0].1.contains(output), "{}", found[0].1);
    }
}

#[test]
fn when_the_open_loop_items_are_needed_only_for_an_open_loop_gyro() {
    let env = "requirements:\n  drift_rate:\n    environmental:\n      difference_frequency:\n      drive_frequency:\n      pickoff_frequency:\n      eigenfrequencies:\n      pickoff_asymmetry:\n";
    let under = "requirements.drift_rate.environmental";
    let found = empty(&format!("{}{env}", gyro("open-loop", "analog")), under);
    assert_eq!(
        paths(&found),
        [
            "requirements.drift_rate.environmental.difference_frequency.limit",
            "requirements.drift_rate.environmental.drive_frequency.limit",
            "requirements.drift_rate.environmental.pickoff_frequency.limit",
            "requirements.drift_rate.environmental.eigenfrequencies.limit",
            "requirements.drift_rate.environmental.pickoff_asymmetry.open_loop.limit",
            "requirements.drift_rate.environmental.pickoff_asymmetry.open_loop.frequency_range",
        ]
    );
    let found = empty(
        &format!("{}{env}", gyro("force-rebalance", "digital")),
        under,
    );
    assert_eq!(
        paths(&found),
        ["requirements.drift_rate.environmental.eigenfrequencies.limit"]
    );
    let found = empty(&format!("{}{env}", gyro("whole-angle", "digital")), under);
    assert_eq!(
        paths(&found),
        [
            "requirements.drift_rate.environmental.eigenfrequencies.limit",
            "requirements.drift_rate.environmental.pickoff_asymmetry.whole_angle.limit",
            "requirements.drift_rate.environmental.pickoff_asymmetry.whole_angle.frequency_range",
        ]
    );
}

#[test]
fn when_q_is_needed_for_every_output_but_analog_and_ratiometric() {
    // 5.3.3.2: quantization noise is not present in an analog output.
    let q = "requirements:\n  drift_rate:\n    random:\n      quantization:\n";
    let under = "requirements.drift_rate.random.quantization";
    for output in ["analog", "ratiometric"] {
        assert!(
            empty(&format!("{}{q}", gyro("open-loop", output)), under).is_empty(),
            "{output}"
        );
    }
    for output in ["digital", "frequency", "incremental-angle"] {
        let found = empty(&format!("{}{q}", gyro("force-rebalance", output)), under);
        assert_eq!(paths(&found), [format!("{under}.limit")], "{output}");
    }
}

#[test]
fn when_an_undecided_condition_needs_the_blank_and_says_what_to_state() {
    let q = "requirements:\n  drift_rate:\n    random:\n      quantization:\n";
    let found = empty(q, "requirements.drift_rate.random.quantization");
    assert_eq!(found.len(), 1, "{found:#?}");
    assert!(
        found[0].1.contains("gyro.output is not stated"),
        "{}",
        found[0].1
    );
}

#[test]
fn when_stated_the_ramp_setup_is_needed_only_with_a_ramp_requirement() {
    // 12.11.3.3.2 serves the 5.3.3.1.2 d) requirement only; the 6.6.11.1.2 node also holds the
    // 12.11.3.3.1 temperature setup, which serves 5.3.3.1.2 b).
    let tests = "tests:\n  drift_rate_series:\n    bias:\n      sensitivities:\n        setup:\n          temperature:\n            first: 25 degC ± 1 degC\n            additional: [-40 degC ± 1 degC]\n";
    let under = "tests.drift_rate_series.bias.sensitivities.setup.ramp";
    let dt = "requirements:\n  drift_rate:\n    environmental:\n      temperature:\n        limit: 4 (deg/h)/degC\n";
    assert!(empty(&format!("{dt}{tests}"), under).is_empty());
    let ramp = "      temperature_ramp:\n        limit: 1800 (deg/h)/(degC/s)\n";
    let found = empty(&format!("{dt}{ramp}{tests}"), under);
    let mut found_paths = paths(&found);
    found_paths.sort_unstable();
    assert_eq!(
        found_paths,
        [
            "tests.drift_rate_series.bias.sensitivities.setup.ramp.end",
            "tests.drift_rate_series.bias.sensitivities.setup.ramp.rate",
            "tests.drift_rate_series.bias.sensitivities.setup.ramp.stabilization",
            "tests.drift_rate_series.bias.sensitivities.setup.ramp.start",
        ]
    );
    assert!(found[0].1.contains("5.3.3.1.2.d"), "{}", found[0].1);
}

#[test]
fn if_stated_a_project_parameter_is_never_needed() {
    let doc = "project:\n  word_length:\n  quality_factor:\n";
    assert!(empty(doc, "project").is_empty());
}

#[test]
fn the_catalog_json_shows_required_per_blank() {
    let run = crate::common::cvgspec(&["catalog", "--format", "json"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let json: serde_json::Value = serde_json::from_str(&run.stdout).expect("JSON");
    let blank = |path: &str| -> String {
        json["clauses"]
            .as_array()
            .into_iter()
            .flatten()
            .flat_map(|c| c["blanks"].as_array().into_iter().flatten())
            .find(|b| b["path"] == path)
            .map(|b| b["required"].as_str().unwrap_or_default().to_owned())
            .unwrap_or_default()
    };
    assert_eq!(
        blank("requirements.input_rate_limits.ranges.0.positive"),
        "always"
    );
    assert_eq!(
        blank("requirements.scale_factor.errors.linearity.of_output"),
        "one-of:linearity"
    );
    assert_eq!(
        blank("requirements.drift_rate.bias.trend.limit"),
        "if-stated"
    );
    assert_eq!(
        blank("requirements.electrical.output_signals.wave_shape.v1.maximum"),
        "when:gyro.output=incremental-angle|frequency"
    );
    assert_eq!(
        blank("tests.drift_rate_series.bias.sensitivities.setup.ramp.rate"),
        "when:stated:5.3.3.1.2.d"
    );
}
