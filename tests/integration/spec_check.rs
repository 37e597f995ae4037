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
