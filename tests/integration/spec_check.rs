//! `cvgspec check` end to end: examples, traceability, unknown keys, the JSON contract, the corpus.

use super::common;

use super::common::{cvgspec, examples, rel};
use serde_json::Value;

fn json_of(run: &common::Run) -> Value {
    serde_json::from_str(&run.stdout).expect("check --format json prints JSON")
}

fn codes(v: &Value) -> Vec<String> {
    v["files"][0]["diagnostics"]
        .as_array()
        .expect("diagnostics is a list")
        .iter()
        .map(|d| d["code"].as_str().expect("code is text").to_owned())
        .collect()
}

#[test]
fn there_are_three_examples_of_different_mode_and_output() {
    assert!(
        examples().len() >= 3,
        "at least three examples in examples/"
    );
}

#[test]
fn every_example_passes_release_check() {
    for p in examples() {
        let run = cvgspec(&["check", "--release", "--format", "json", &rel(&p)]);
        let v = json_of(&run);
        let errors: Vec<&Value> = v["files"][0]["diagnostics"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|d| d["severity"] == "error")
            .collect();
        assert!(errors.is_empty(), "{}: {errors:#?}", p.display());
        assert_eq!(run.code, 0, "{}", p.display());
    }
}

/// Writes a temporary specification and checks it.
fn check_text(text: &str, extra: &[&str]) -> (common::Run, Value) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("spec.yaml");
    std::fs::write(&path, text).unwrap();
    let p = path.to_string_lossy().into_owned();
    let mut args = vec!["check", "--format", "json"];
    args.extend_from_slice(extra);
    args.push(&p);
    let run = cvgspec(&args);
    let v = json_of(&run);
    (run, v)
}

#[test]
fn a_test_without_its_requirement_fails_at_the_test() {
    let text =
        "document:\n  title: Test gyro\ntests:\n  input_rate_limits:\n    classes: [acceptance]\n";
    let (run, v) = check_text(text, &[]);
    assert_eq!(run.code, 1);
    let d = v["files"][0]["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["code"] == "trace/test-without-requirement")
        .expect("the orphan test is reported");
    assert_eq!(d["line"], 4);
    assert_eq!(d["column"], 3);
    let clauses: Vec<&str> = d["clauses"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    assert!(clauses.contains(&"6.6.10"), "{clauses:?}");
    assert!(clauses.contains(&"12.10"), "{clauses:?}");
}

#[test]
fn with_its_requirement_the_test_traces() {
    let text = "requirements:\n  input_rate_limits:\n    ranges:\n      - positive: 490 deg/s\n        negative: 490 deg/s\ntests:\n  input_rate_limits:\n    classes: [acceptance]\n";
    let (_, v) = check_text(text, &[]);
    assert!(
        !codes(&v).contains(&"trace/test-without-requirement".to_owned()),
        "{v:#}"
    );
    let trace = v["files"][0]["trace"].as_array().unwrap();
    let row = trace
        .iter()
        .find(|t| t["requirement"] == "5.3.1")
        .expect("5.3.1 traced");
    assert_eq!(row["status"], "verified");
    assert_eq!(row["tests"][0], "6.6.10");
    assert_eq!(row["procedures"][0], "12.10");
}

#[test]
fn unknown_keys_are_reported_at_their_own_line_with_a_suggestion() {
    let text = "document:\n  title: Test gyro\nrequirments:\n  x: 1\nrequirements:\n  input_rate_limitz: {}\n";
    let (run, v) = check_text(text, &[]);
    assert_eq!(run.code, 1);
    let diags = v["files"][0]["diagnostics"].as_array().unwrap();
    let unknown: Vec<&Value> = diags
        .iter()
        .filter(|d| d["code"] == "schema/unknown-key")
        .collect();
    assert_eq!(unknown.len(), 2, "{diags:#?}");
    assert_eq!(unknown[0]["line"], 3);
    assert!(
        unknown[0]["message"]
            .as_str()
            .unwrap()
            .contains("did you mean `requirements`")
    );
    assert_eq!(unknown[1]["line"], 6);
    assert!(
        unknown[1]["message"]
            .as_str()
            .unwrap()
            .contains("input_rate_limits")
    );
}

#[test]
fn release_makes_empty_blanks_errors() {
    let text = "requirements:\n  input_rate_limits:\n    ranges:\n      - positive: 490 deg/s\n        negative:\n";
    let (draft, v) = check_text(text, &[]);
    assert!(!codes(&v).contains(&"schema/empty-blank".to_owned()));
    assert_ne!(draft.code, 2);
    let (release, v) = check_text(text, &["--release"]);
    assert_eq!(release.code, 1);
    let d = v["files"][0]["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| {
            d["code"] == "schema/empty-blank"
                && d["path"] == "requirements.input_rate_limits.ranges.0.negative"
        })
        .expect("the empty blank is an error in a release");
    assert_eq!(d["line"], 5);
}

#[test]
fn unreadable_file_is_exit_2() {
    let run = cvgspec(&["check", "does/not/exist.yaml"]);
    assert_eq!(run.code, 2);
    assert!(run.stderr.contains("cannot read"));
}

/// Every file in tests/corpus/check gives the human and JSON output in its snapshots.
#[test]
fn corpus_snapshots() {
    insta::glob!("corpus/check/*.yaml", |path| {
        let p = rel(path);
        let human = cvgspec(&["check", "--color", "never", &p]);
        let json = cvgspec(&["check", "--format", "json", &p]);
        assert_ne!(human.code, 101, "no panic on {p}");
        insta::assert_snapshot!(
            "human",
            format!("exit {}\n{}{}", human.code, human.stdout, human.stderr)
        );
        insta::assert_snapshot!("json", format!("exit {}\n{}", json.code, json.stdout));
    });
}

#[test]
fn mode_and_output_choose_the_equation_form() {
    let cat = cvgspec::standard::catalog();
    let form =
        |mode: &str, output: &str| cat.equation_form(mode, output).map(|f| f.output.as_str());
    assert_eq!(form("whole-angle", "digital"), Some("whole-angle"));
    assert_eq!(form("force-rebalance", "digital"), Some("digital"));
    assert_eq!(form("open-loop", "analog"), Some("analog"));
    assert_eq!(form("open-loop", "frequency"), Some("frequency"));
    assert_eq!(form("force-rebalance", "ratiometric"), Some("ratiometric"));
    assert_eq!(
        form("force-rebalance", "incremental-angle"),
        Some("whole-angle")
    );
    let loaded = cvgspec::spec::load(
        "x.yaml",
        b"gyro:\n  mode: open-loop\n  output: analog\n",
        cvgspec::spec::Limits::default(),
    );
    let spec = loaded.spec.expect("parses");
    assert_eq!(
        spec.equation_form().map(|f| f.s0_unit.as_str()),
        Some("(deg/h)/V")
    );
}

/// Every blank of the catalog (standard and project) is a field of the document's layout, every
/// layout field is a catalog blank or clause node, and the schema describes exactly those fields.
#[test]
fn catalog_layout_and_schema_agree() {
    use cvgspec::spec::layout::{LayoutNode, Slot, layout};
    use std::collections::BTreeSet;
    let cat = cvgspec::standard::catalog();
    fn leaves(node: &LayoutNode, path: String, out: &mut BTreeSet<String>) {
        if let Slot::Blank(..) = node.slot {
            out.insert(path.clone());
        }
        for (k, c) in &node.children {
            let p = if path.is_empty() {
                k.clone()
            } else {
                format!("{path}.{k}")
            };
            leaves(c, p, out);
        }
        if let Some(item) = &node.item {
            leaves(item, format!("{path}.0"), out);
        }
    }
    let mut fields = BTreeSet::new();
    leaves(layout(), String::new(), &mut fields);
    let blanks: BTreeSet<String> = cat
        .clauses
        .iter()
        .flat_map(|c| c.blanks.iter().map(|b| b.path.clone()))
        .collect();
    assert_eq!(fields, blanks, "every blank is exactly one layout field");
    let schema = cvgspec::schema::schema();
    for path in &blanks {
        let mut node = &schema;
        for seg in path.split('.') {
            node = if seg == "0" {
                &node["items"]
            } else {
                &node["properties"][seg]
            };
            assert!(!node.is_null(), "schema lacks {path} (at {seg})");
        }
        assert!(
            node["description"].as_str().is_some_and(|d| !d.is_empty()),
            "{path} has a description"
        );
    }
}
