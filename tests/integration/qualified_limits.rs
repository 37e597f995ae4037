//! Limits as datasheets state them (issue #15 item 2) and the decision rule (item 6): the qualified
//! form of a requirement's value — typical, one-sided maximum/minimum, statistic, scope, conditions,
//! verification, basis, decision rule — accepted, rejected at the key that is wrong, rendered in the
//! requirement's sentence and the matrix, reported in the JSON; analysis and inspection need no
//! test; a typical value alone is a release warning; a bias limit over a temperature condition is
//! budgeted over it. Expected texts are written by hand.

use serde_json::Value;

use super::common::{self, cvgspec};
use super::render::{clause_sections, render_into, unescape};

fn check_text(text: &str, extra: &[&str]) -> (common::Run, Value) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("spec.yaml");
    std::fs::write(&path, text).unwrap();
    let p = path.to_string_lossy().into_owned();
    let mut args = vec!["check", "--format", "json"];
    args.extend_from_slice(extra);
    args.push(&p);
    let run = cvgspec(&args);
    let v: Value = serde_json::from_str(&run.stdout).expect("check --format json prints JSON");
    (run, v)
}

fn diagnostics(v: &Value) -> Vec<Value> {
    v["files"][0]["diagnostics"].as_array().unwrap().clone()
}

fn find(diags: &[Value], code: &str, path: &str) -> Value {
    diags
        .iter()
        .find(|d| d["code"] == code && d["path"] == path)
        .unwrap_or_else(|| panic!("no {code} at {path}: {diags:#?}"))
        .clone()
}

fn errors(v: &Value) -> Vec<Value> {
    diagnostics(v)
        .into_iter()
        .filter(|d| d["severity"] == "error")
        .collect()
}

/// A bias limit as a datasheet gives it, with the weight as a one-sided limit verified by
/// inspection.
const QUALIFIED: &str = "\
document:
  title: Limits gyro
requirements:
  drift_rate:
    bias:
      limit:
        maximum: 9 deg/s
        typical: 3 deg/s
        statistic: 3-sigma
        scope: population
        conditions:
          temperature: -20 .. 60 degC
        basis: characterization
      sign: plus-minus
  mechanical:
    weight:
      value:
        maximum: 0.5 g
        verification: inspection
tests:
  drift_rate_series:
    classes: [acceptance]
    bias:
      classes: [acceptance]
";

#[test]
fn the_qualified_form_is_accepted_and_reported_in_the_json() {
    let (_, v) = check_text(QUALIFIED, &[]);
    assert!(errors(&v).is_empty(), "{:#?}", errors(&v));
    let values = v["files"][0]["limits"]["values"].as_array().unwrap();
    let bias = values
        .iter()
        .find(|x| x["path"] == "requirements.drift_rate.bias.limit")
        .expect("the bias limit is reported");
    assert_eq!(bias["clause"], "5.3.3.1.1");
    assert_eq!(bias["value"], "9 deg/s");
    assert_eq!(bias["maximum"], "9 deg/s");
    assert_eq!(bias["typical"], "3 deg/s");
    assert_eq!(bias["statistic"], "3-sigma");
    assert_eq!(bias["scope"], "population");
    assert_eq!(bias["basis"], "characterization");
    assert_eq!(bias["sense"], "upper");
    assert_eq!(bias["limited"], true);
    assert_eq!(bias["conditions"][0]["name"], "temperature");
    assert_eq!(bias["conditions"][0]["value"], "-20 .. 60 degC");
    let weight = values
        .iter()
        .find(|x| x["clause"] == "5.4.4")
        .expect("the weight is reported");
    assert_eq!(weight["maximum"], "0.5 g");
    assert_eq!(weight["verification"], "inspection");
    assert_eq!(weight["sense"], "neutral");
    // no decision rule stated: simple acceptance, reported as absent
    assert!(v["files"][0]["limits"]["decision_rule"].is_null());
}

#[test]
fn inspection_needs_no_test_but_an_unqualified_weight_does() {
    let (_, v) = check_text(QUALIFIED, &[]);
    let diags = diagnostics(&v);
    assert!(
        !diags
            .iter()
            .any(|d| d["code"] == "trace/requirement-not-verified"
                && d["message"].as_str().unwrap().starts_with("5.4.4")),
        "{diags:#?}"
    );
    let row = v["files"][0]["trace"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["requirement"] == "5.4.4")
        .expect("5.4.4 traced")
        .clone();
    assert_eq!(row["status"], "no-test-needed");
    let plain = QUALIFIED.replace(
        "      value:\n        maximum: 0.5 g\n        verification: inspection\n",
        "      value: 0.5 g ± 0.1 g\n",
    );
    let (_, v) = check_text(&plain, &[]);
    let d = diagnostics(&v)
        .into_iter()
        .find(|d| {
            d["code"] == "trace/requirement-not-verified"
                && d["message"].as_str().unwrap().starts_with("5.4.4")
        })
        .expect("without `verification` 5.4.4 still asks for its 6.6.1 test");
    assert_eq!(d["path"], "requirements.mechanical.weight");
    // analysis, too; a test or demonstration does not exempt
    let analysis = QUALIFIED.replace("verification: inspection", "verification: analysis");
    let (_, v) = check_text(&analysis, &[]);
    let row = v["files"][0]["trace"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["requirement"] == "5.4.4")
        .unwrap()
        .clone();
    assert_eq!(row["status"], "no-test-needed");
    let test = QUALIFIED.replace("verification: inspection", "verification: test");
    let (_, v) = check_text(&test, &[]);
    assert!(
        diagnostics(&v)
            .iter()
            .any(|d| d["code"] == "trace/requirement-not-verified"
                && d["message"].as_str().unwrap().starts_with("5.4.4"))
    );
}

#[test]
fn the_qualified_requirement_renders_in_its_sentence_and_its_matrix_row() {
    let dir = tempfile::tempdir().unwrap();
    let spec = dir.path().join("spec.yaml");
    std::fs::write(&spec, QUALIFIED).unwrap();
    let out = dir.path().join("out");
    let run = render_into(&spec.to_string_lossy(), &out, &["--draft"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let md = std::fs::read_to_string(out.join("specification.md")).unwrap();
    let sections = clause_sections(&md);
    let bias = unescape(&sections["5.3.3.1.1"]);
    assert!(
        bias.contains(
            "a) The bias shall stay within ±9 °/s over −20 °C to +60 °C (typical 3 °/s; 3σ of the population; established by characterization, not production tested)"
        ),
        "{bias}"
    );
    let weight = unescape(&sections["5.4.4"]);
    assert!(
        weight.contains("The gyro shall weigh at most 0.5 g (verified by inspection)."),
        "{weight}"
    );
    let clause6 = unescape(&sections["6"]);
    assert!(
        clause6.contains(
            "Decision rule, agreed before testing (ISO/IEC 17025 7.1.3): simple acceptance: a gyro conforms to a requirement where the measured value lies within its limit."
        ),
        "{clause6}"
    );
    let csv = std::fs::read_to_string(out.join("compliance-matrix.csv")).unwrap();
    let row = |id: &str| {
        csv.lines()
            .find(|l| l.starts_with(&format!("{id},")))
            .unwrap_or_else(|| panic!("no {id} row in {csv}"))
            .to_owned()
    };
    assert_eq!(
        row("5.3.3.1.1"),
        "5.3.3.1.1,\"Bias, DF\",\"bias: 9 °/s over −20 °C to +60 °C (typical 3 °/s; 3σ of the population; established by characterization, not production tested); sign of the bias limit: ±\",test,6.6.11.1,12.11.4.1.1,,characterization,\"by characterization, not in acceptance\",,,"
    );
    assert_eq!(
        row("5.4.4"),
        "5.4.4,Weight,weight: at most 0.5 g (verified by inspection),inspection,,,,no-test-needed,no test needed,,,"
    );
    let matrix = unescape(&std::fs::read_to_string(out.join("compliance-matrix.md")).unwrap());
    assert!(
        matrix.contains(
            "Decision rule (ISO/IEC 17025 7.1.3): simple acceptance, unless a row names its own."
        ),
        "{matrix}"
    );
}

#[test]
fn a_statistic_with_the_value_is_the_clauses_statistic_blank() {
    let text = "\
requirements:
  scale_factor:
    errors:
      repeatability:
        limit:
          value: 300 ppm
          statistic: 1-sigma
        conditions: a power cycle between periods
";
    let (_, v) = check_text(text, &["--release"]);
    assert!(
        !diagnostics(&v)
            .iter()
            .any(|d| d["path"] == "requirements.scale_factor.errors.repeatability.statistic"),
        "the statistic blank is filled by the qualifier: {:#?}",
        diagnostics(&v)
    );
    let dir = tempfile::tempdir().unwrap();
    let spec = dir.path().join("spec.yaml");
    std::fs::write(&spec, text).unwrap();
    let out = dir.path().join("out");
    let run = render_into(&spec.to_string_lossy(), &out, &["--draft"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let md = std::fs::read_to_string(out.join("specification.md")).unwrap();
    let section = unescape(&clause_sections(&md)["5.3.2.1.3"]);
    assert!(
        section.contains("the scale factor shall repeat within 300 ppm (1σ), the periods"),
        "printed once, in the clause's own place: {section}"
    );
    let both = text.replace(
        "        conditions: a power",
        "        statistic: maximum-spread\n        conditions: a power",
    );
    let (_, v) = check_text(&both, &[]);
    let d = find(
        &diagnostics(&v),
        "limits/conflicting-statistic",
        "requirements.scale_factor.errors.repeatability.limit.statistic",
    )
    .clone();
    assert_eq!(d["line"], 7);
    assert_eq!(d["column"], 22);
}

#[test]
fn every_bad_qualifier_is_reported_at_its_key_in_one_run() {
    let text = "\
requirements:
  drift_rate:
    bias:
      limit:
        maximum: 9 deg/s
        typical: 3 V
        statistic: 4-sigma
        scope: everyone
        conditions:
          temperature: -20 .. 60 V
          supplyy: 3.3 V
        verification: analyse
        basis: guessed
        decision_rule: {rule: guarded, guard_band: 9 deg/s}
      sign: plus-minus
  scale_factor:
    errors:
      asymmetry:
        limit:
          minimum: 200 ppm
  mechanical:
    weight:
      value:
        maximum: 0.5 g
        value: 0.4 g ± 0.1 g
quality:
  decision_rule: {rule: guarded, guard_band: -5 %}
";
    let (run, v) = check_text(text, &[]);
    assert_eq!(run.code, 1);
    let d = diagnostics(&v);
    let at = |code: &str, path: &str, line: u64, column: u64| {
        let x = find(&d, code, path);
        assert_eq!(
            (x["line"].as_u64(), x["column"].as_u64()),
            (Some(line), Some(column)),
            "{code} at {path}: {x:#}"
        );
        x.clone()
    };
    let base = "requirements.drift_rate.bias.limit";
    let typical = at("unit/wrong-dimension", &format!("{base}.typical"), 6, 18);
    assert_eq!(typical["clauses"][0], "5.3.3.1.1");
    at("schema/bad-choice", &format!("{base}.statistic"), 7, 20);
    at("schema/bad-choice", &format!("{base}.scope"), 8, 16);
    at(
        "unit/wrong-dimension",
        &format!("{base}.conditions.temperature"),
        10,
        24,
    );
    let unknown = at(
        "schema/unknown-key",
        &format!("{base}.conditions.supplyy"),
        11,
        11,
    );
    assert!(
        unknown["message"]
            .as_str()
            .unwrap()
            .contains("did you mean `supply`?")
    );
    let verification = at("schema/bad-choice", &format!("{base}.verification"), 12, 23);
    assert!(
        verification["message"]
            .as_str()
            .unwrap()
            .contains("did you mean `analysis`?")
    );
    at("schema/bad-choice", &format!("{base}.basis"), 13, 16);
    at(
        "decision/guard-band-exceeds-limit",
        &format!("{base}.decision_rule.guard_band"),
        14,
        52,
    );
    at(
        "limits/bound-against-sentence",
        "requirements.scale_factor.errors.asymmetry.limit.minimum",
        20,
        11,
    );
    at(
        "limits/conflicting-limit",
        "requirements.mechanical.weight.value.maximum",
        24,
        9,
    );
    at(
        "decision/negative-guard-band",
        "quality.decision_rule.guard_band",
        27,
        46,
    );
}

#[test]
fn decision_rules_are_validated_where_they_are_written() {
    let limit = |rule: &str| {
        format!(
            "requirements:\n  drift_rate:\n    bias:\n      limit:\n        maximum: 9 deg/s\n        decision_rule: {rule}\n      sign: plus-minus\n"
        )
    };
    let path = "requirements.drift_rate.bias.limit.decision_rule.guard_band";
    let cases = [
        ("{rule: guarded, guard_band: 0.5 deg/s}", None),
        ("{rule: guarded, guard_band: 10 %}", None),
        ("simple", None),
        (
            "{rule: guarded, guard_band: 2 V}",
            Some(("decision/guard-band-unit", path)),
        ),
        (
            "{rule: guarded, guard_band: 100 %}",
            Some(("decision/guard-band-exceeds-limit", path)),
        ),
        (
            "{rule: guarded, guard_band: 12 deg/s}",
            Some(("decision/guard-band-exceeds-limit", path)),
        ),
        (
            "{rule: simple, guard_band: 5 %}",
            Some(("decision/guard-band-without-guarded", path)),
        ),
        (
            "guarded",
            Some((
                "decision/missing-guard-band",
                "requirements.drift_rate.bias.limit.decision_rule",
            )),
        ),
        (
            "{rule: guardded, guard_band: 5 %}",
            Some((
                "schema/bad-choice",
                "requirements.drift_rate.bias.limit.decision_rule.rule",
            )),
        ),
    ];
    for (rule, expected) in cases {
        let (_, v) = check_text(&limit(rule), &[]);
        match expected {
            None => assert!(errors(&v).is_empty(), "{rule}: {:#?}", errors(&v)),
            Some((code, path)) => {
                let d = find(&diagnostics(&v), code, path).clone();
                assert_eq!(d["line"], 6, "{rule}: {d:#}");
                assert_eq!(d["severity"], "error");
            }
        }
    }
    // for every requirement a guard band is a fraction: an amount has no one unit
    let (_, v) = check_text(
        "quality:\n  decision_rule: {rule: guarded, guard_band: 1 deg/h}\n",
        &[],
    );
    let d = find(
        &diagnostics(&v),
        "decision/guard-band-unit",
        "quality.decision_rule.guard_band",
    );
    assert_eq!(
        (d["line"].as_u64(), d["column"].as_u64()),
        (Some(2), Some(46))
    );
    let (_, v) = check_text(
        "quality:\n  decision_rule: {rule: guarded, guard_band: 5 %}\n",
        &[],
    );
    assert!(errors(&v).is_empty(), "{:#?}", errors(&v));
    assert_eq!(v["files"][0]["limits"]["decision_rule"]["rule"], "guarded");
    assert_eq!(
        v["files"][0]["limits"]["decision_rule"]["guard_band"],
        "5 %"
    );
}

#[test]
fn the_decision_rule_renders_in_the_specification_and_is_named_in_the_matrix() {
    let text = QUALIFIED
        .replace(
            "        basis: characterization\n",
            "        basis: production-test\n        decision_rule: {rule: guarded, guard_band: 1 deg/s}\n",
        )
        + "quality:\n  decision_rule: {rule: guarded, guard_band: 5 %}\n";
    let dir = tempfile::tempdir().unwrap();
    let spec = dir.path().join("spec.yaml");
    std::fs::write(&spec, &text).unwrap();
    let out = dir.path().join("out");
    let run = render_into(&spec.to_string_lossy(), &out, &["--draft"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let md = std::fs::read_to_string(out.join("specification.md")).unwrap();
    let sections = clause_sections(&md);
    let clause6 = unescape(&sections["6"]);
    assert!(
        clause6.contains(
            "Decision rule, agreed before testing (ISO/IEC 17025 7.1.3): guarded acceptance: a gyro conforms to a requirement only where the measured value lies within its limit narrowed by a guard band of 5 % of the limit. A requirement that states its own decision rule follows that rule instead."
        ),
        "{clause6}"
    );
    // 9 °/s less the 1 °/s band
    let bias = unescape(&sections["5.3.3.1.1"]);
    assert!(
        bias.contains("production tested; guarded acceptance with a guard band of 1 °/s; acceptance limit 8 °/s)"),
        "{bias}"
    );
    let csv = std::fs::read_to_string(out.join("compliance-matrix.csv")).unwrap();
    let row = csv.lines().find(|l| l.starts_with("5.3.3.1.1,")).unwrap();
    assert!(
        row.contains(",\"test; guarded acceptance, guard band 1 °/s\",6.6.11.1,12.11.4.1.1,acceptance,test-assigned,"),
        "{row}"
    );
    let matrix = unescape(&std::fs::read_to_string(out.join("compliance-matrix.md")).unwrap());
    assert!(
        matrix.contains(
            "Decision rule (ISO/IEC 17025 7.1.3): guarded acceptance, guard band 5 % of the limit, unless a row names its own."
        ),
        "{matrix}"
    );
}

#[test]
fn a_typical_value_alone_is_a_release_warning() {
    let text = "\
requirements:
  drift_rate:
    bias:
      limit:
        typical: 3 deg/s
      sign: plus-minus
";
    let (_, draft) = check_text(text, &[]);
    assert!(
        !diagnostics(&draft)
            .iter()
            .any(|d| d["code"] == "limits/typical-only")
    );
    let (_, release) = check_text(text, &["--release"]);
    let d = find(
        &diagnostics(&release),
        "limits/typical-only",
        "requirements.drift_rate.bias.limit.typical",
    )
    .clone();
    assert_eq!(d["severity"], "warning");
    assert_eq!(
        (d["line"].as_u64(), d["column"].as_u64()),
        (Some(5), Some(18))
    );
    assert!(d["message"].as_str().unwrap().contains("3 deg/s"), "{d:#}");
    let limited = text.replace(
        "typical: 3 deg/s",
        "typical: 3 deg/s\n        maximum: 9 deg/s",
    );
    let (_, release) = check_text(&limited, &["--release"]);
    assert!(
        !diagnostics(&release)
            .iter()
            .any(|d| d["code"] == "limits/typical-only")
    );
    // a typical value beyond its limit cannot be typical of gyros that meet it
    let beyond = text.replace(
        "typical: 3 deg/s",
        "typical: 12 deg/s\n        maximum: 9 deg/s",
    );
    let (_, v) = check_text(&beyond, &[]);
    let d = find(
        &diagnostics(&v),
        "limits/typical-beyond-limit",
        "requirements.drift_rate.bias.limit.typical",
    );
    assert_eq!(d["severity"], "warning");
}

#[test]
fn a_bias_limit_over_a_temperature_condition_is_budgeted_over_it() {
    // DT 0.2 (°/h)/°C: over the operating −40..85 °C about its middle ΔT = 62.5 °C gives 12.5 °/h,
    // more than the 10 °/h limit; over −20..60 °C, ΔT = 40 °C gives 8 °/h, within it.
    let text = |limit: &str| {
        format!(
            "\
requirements:
  drift_rate:
    bias:
      limit: {limit}
      sign: plus-minus
    environmental:
      temperature:
        limit: 0.2 (deg/h)/degC
  environmental:
    environments:
      temperature:
        levels:
          - applies_to: operating
            range: -40 .. 85 degC
"
        )
    };
    let (_, v) = check_text(&text("10 deg/h"), &[]);
    let d = find(
        &diagnostics(&v),
        "consistency/bias-budget",
        "requirements.drift_rate.bias.limit",
    )
    .clone();
    assert!(
        d["message"].as_str().unwrap().contains("12.5 deg/h"),
        "{d:#}"
    );
    let (_, v) = check_text(
        &text("{maximum: 10 deg/h, conditions: {temperature: -20 .. 60 degC}}"),
        &[],
    );
    assert!(
        !diagnostics(&v)
            .iter()
            .any(|d| d["code"] == "consistency/bias-budget"),
        "{:#?}",
        diagnostics(&v)
    );
    // the narrower range still charges what it spans: 0.3 (°/h)/°C × 40 °C = 12 °/h
    let (_, v) = check_text(
        &text("{maximum: 10 deg/h, conditions: {temperature: -20 .. 60 degC}}")
            .replace("0.2 (deg/h)/degC", "0.3 (deg/h)/degC"),
        &[],
    );
    let d = find(
        &diagnostics(&v),
        "consistency/bias-budget",
        "requirements.drift_rate.bias.limit",
    );
    assert!(
        d["message"].as_str().unwrap().contains("12.0 deg/h"),
        "{d:#}"
    );
}

#[test]
fn a_scale_factor_tolerance_over_a_temperature_condition_is_budgeted_over_it() {
    // 5.3.2.2.1: 400 ppm over 0..45 °C about 22.5 °C (ΔT 22.5 °C). Scaled to the operating
    // −40..85 °C (ΔT 62.5 °C) it is 400 × 62.5/22.5 ≈ 1111 ppm, above the ±0.1 % tolerance; over
    // the tolerance's own condition −10..55 °C (ΔT 32.5 °C) it is 400 × 32.5/22.5 ≈ 578 ppm, within.
    let text = |nominal: &str| {
        format!(
            "\
requirements:
  scale_factor:
    ranges:
      - nominal: {nominal}
    sensitivities:
      temperature:
        limit: 400 ppm
        reference_temperature: 22.5 degC
        range: 0 .. 45 degC
  environmental:
    environments:
      temperature:
        levels:
          - applies_to: operating
            range: -40 .. 85 degC
"
        )
    };
    let (_, v) = check_text(&text("10 (deg/s)/V ± 0.1 %"), &[]);
    let d = find(
        &diagnostics(&v),
        "consistency/scale-factor-budget",
        "requirements.scale_factor.ranges.0.nominal",
    );
    assert!(
        d["message"].as_str().unwrap().contains("1.11e3 ppm")
            || d["message"].as_str().unwrap().contains("1110 ppm"),
        "{d:#}"
    );
    let (_, v) = check_text(
        &text("{value: 10 (deg/s)/V ± 0.1 %, conditions: {temperature: -10 .. 55 degC}}"),
        &[],
    );
    assert!(
        !diagnostics(&v)
            .iter()
            .any(|d| d["code"] == "consistency/scale-factor-budget"),
        "{:#?}",
        diagnostics(&v)
    );
}

#[test]
fn the_schema_takes_the_qualified_form_and_the_decision_rule() {
    let schema = cvgspec::schema::schema();
    let validator = jsonschema::validator_for(&schema).unwrap();
    let yaml = |text: &str| -> Value { serde_saphyr::from_str(text).expect("YAML") };
    let good = yaml(&format!(
        "{QUALIFIED}quality:\n  decision_rule: {{rule: guarded, guard_band: 5 %}}\n"
    ));
    let problems: Vec<String> = validator
        .iter_errors(&good)
        .map(|e| e.to_string())
        .collect();
    assert!(problems.is_empty(), "{problems:#?}");
    for (from, to) in [
        ("verification: inspection", "verification: analyse"),
        ("basis: characterization", "basis: guessed"),
        ("scope: population", "scope: everyone"),
        ("temperature: -20 .. 60 degC", "temperatur: -20 .. 60 degC"),
        ("typical: 3 deg/s", "typcal: 3 deg/s"),
    ] {
        assert!(QUALIFIED.contains(from), "{from}");
        let bad = yaml(&QUALIFIED.replace(from, to));
        assert!(!validator.is_valid(&bad), "the schema rejects {to}");
    }
    let bad = yaml("quality:\n  decision_rule: {rule: guardded}\n");
    assert!(!validator.is_valid(&bad));
}

#[test]
fn the_sense_of_a_blank_is_read_from_its_sentence() {
    use cvgspec::spec::Sense;
    use cvgspec::spec::qualifiers::sense;
    let cat = cvgspec::standard::catalog();
    let of = |clause: &str, key: &str| {
        let c = cat.clause(clause).unwrap();
        let b = c
            .blanks
            .iter()
            .find(|b| b.path.ends_with(key))
            .unwrap_or_else(|| panic!("{clause} has no blank {key}"));
        sense(c, b)
    };
    // "shall not exceed {limit}"
    assert_eq!(of("5.3.2.1.2", ".limit"), Sense::Upper);
    // "shall stay within {sign}{limit}": the sign between does not break the bound
    assert_eq!(of("5.3.3.1.1", "bias.limit"), Sense::Upper);
    // "not exceed[ {a} of full scale][ and {b} of output]"
    assert_eq!(of("5.3.2.1.1", ".of_output"), Sense::Upper);
    // "shall store at least {minimum}"
    assert_eq!(of("5.3.7.2", ".minimum"), Sense::Lower);
    // "The gyro shall weigh {value}"
    assert_eq!(of("5.4.4", ".value"), Sense::Neutral);
    // "from {negative} to {positive}"
    assert_eq!(of("5.3.1", ".positive"), Sense::Neutral);
}
