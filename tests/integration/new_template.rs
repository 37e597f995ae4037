//! `cvgspec new`: the template loads as a draft, and filled in it passes a release check.

use super::common;

use cvgspec::check::{self, Options};
use cvgspec::diagnostic::Severity;
use cvgspec::standard::{Blank, BlankKind, Clause};
use cvgspec::template::{self, Choices};

/// A valid value of the blank's kind, in its first listed unit.
fn valid(c: &Clause, b: &Blank) -> Option<String> {
    if cvgspec::spec::is_computed(c, b) {
        return None;
    }
    let unit = b.units.first().map(String::as_str);
    let with_unit = |n: &str| match unit {
        Some(u) => format!("{n} {u}"),
        None => n.to_owned(),
    };
    Some(match b.kind {
        BlankKind::Value => with_unit("1"),
        BlankKind::Range => with_unit("0 .. 1"),
        BlankKind::Tolerance => {
            let tol = b.tolerance_units.first().map(String::as_str).or(unit);
            match (unit, tol) {
                (Some(u), Some(t)) => format!("1 {u} ± 0.5 {t}"),
                _ => "1 ± 0.5".to_owned(),
            }
        }
        BlankKind::Statistic | BlankKind::Choice => b.choices.first()?.clone(),
        BlankKind::UnitChoice => b.choices.first().or(b.units.first())?.clone(),
        BlankKind::Text => "as agreed".to_owned(),
        BlankKind::DrawingReference => "drawing D-100, figure 1".to_owned(),
        BlankKind::ClauseReference => "5.2.3".to_owned(),
    })
}

fn errors(text: &str, release: bool) -> Vec<String> {
    let report = check::check(
        "new.yaml",
        text.as_bytes(),
        Options {
            release,
            ..Options::default()
        },
    );
    report
        .diagnostics
        .iter()
        // The filler writes "1 <unit>" everywhere: structurally complete, numerically arbitrary, so
        // the rules about the numbers (consistency/…, testability/…) are not this test's subject.
        .filter(|d| d.severity == Severity::Error)
        .filter(|d| !d.code.starts_with("consistency/") && !d.code.starts_with("testability/"))
        .map(|d| format!("{}: {} ({:?})", d.code, d.message, d.path))
        .collect()
}

#[test]
fn empty_template_loads_as_a_draft() {
    for (mode, output) in [
        ("open-loop", "analog"),
        ("force-rebalance", "digital"),
        ("whole-angle", "incremental-angle"),
    ] {
        let choices = Choices {
            mode: Some(mode.into()),
            output: Some(output.into()),
            schema_path: "cvgspec.schema.json".into(),
        };
        let text = template::render(&choices, &|_, _| None);
        let e = errors(&text, false);
        assert!(e.is_empty(), "{mode}/{output}: {e:#?}");
        assert!(
            !errors(&text, true).is_empty(),
            "a release refuses the empty template"
        );
    }
}

#[test]
fn filled_template_passes_release() {
    let choices = Choices {
        mode: Some("force-rebalance".into()),
        output: Some("digital".into()),
        schema_path: "cvgspec.schema.json".into(),
    };
    let text = template::render(&choices, &valid);
    let e = errors(&text, true);
    assert!(e.is_empty(), "{e:#?}");
}

#[test]
fn new_command_prints_the_template_and_refuses_to_overwrite() {
    let run = common::cvgspec(&["new", "--mode", "whole-angle", "--output-type", "digital"]);
    assert_eq!(run.code, 0);
    assert!(run.stdout.contains("mode: whole-angle"));
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("spec.yaml");
    let o = out.to_string_lossy().into_owned();
    assert_eq!(common::cvgspec(&["new", "-o", &o]).code, 0);
    let first = std::fs::read(&out).unwrap();
    assert_eq!(
        common::cvgspec(&["new", "--mode", "open-loop", "-o", &o]).code,
        2
    );
    assert_eq!(
        std::fs::read(&out).unwrap(),
        first,
        "an existing file is never modified"
    );
}
