//! `cvgspec render` refuses what `cvgspec check --release` rejects: a fixture that is a release in
//! every respect but one consistency error (the 5.3.3.2 a) angle random walk against the stated rate
//! noise density) renders nothing and exits 1; `--draft` renders it and lists the error; with the
//! density corrected it renders without `--draft`.

use std::path::Path;

use super::common::{self, cvgspec, root};

const FIXTURE: &str = "tests/integration/fixtures/render/noise-coherence-release.yaml";

fn render(spec: &str, out: &Path, extra: &[&str]) -> common::Run {
    let o = out.to_string_lossy().into_owned();
    let mut args = vec!["render", spec, "--out", &o];
    args.extend_from_slice(extra);
    cvgspec(&args)
}

#[test]
fn check_rejects_the_fixture_for_one_consistency_error() {
    let run = cvgspec(&["check", "--release", "-q", FIXTURE]);
    assert_eq!(run.code, 1);
    assert_eq!(run.stdout.matches("error[").count(), 1, "{}", run.stdout);
    assert!(
        run.stdout
            .contains("error[consistency/random-drift-coherence]")
    );
}

#[test]
fn render_refuses_it_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let run = render(FIXTURE, &out, &[]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(
        run.stderr
            .contains("error[consistency/random-drift-coherence]"),
        "{}",
        run.stderr
    );
    // Located where check locates it: the stated density, line 17, column 23.
    assert!(
        run.stderr.contains("noise-coherence-release.yaml:17:23"),
        "{}",
        run.stderr
    );
    assert!(
        run.stderr.contains("nothing was rendered"),
        "{}",
        run.stderr
    );
    assert!(!out.exists(), "nothing written");
}

#[test]
fn draft_renders_it_and_lists_the_error() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let run = render(FIXTURE, &out, &["--draft"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(out.join("specification.md").is_file());
    assert!(
        run.stderr
            .contains("error[consistency/random-drift-coherence]")
            && run
                .stderr
                .contains("rendered with 1 consistency or testability error(s)"),
        "{}",
        run.stderr
    );
}

#[test]
fn corrected_it_renders_without_draft() {
    // 60 · 0.10 = 6.0 (deg/h)/sqrt(Hz): the density the angle random walk gives.
    let text = std::fs::read_to_string(root().join(FIXTURE)).unwrap();
    let fixed = text.replace(
        "rate_noise_density: 10 (deg/h)/sqrt(Hz)",
        "rate_noise_density: 6.0 (deg/h)/sqrt(Hz)",
    );
    assert_ne!(fixed, text);
    let dir = tempfile::tempdir().unwrap();
    let spec = dir.path().join("fixed.yaml");
    std::fs::write(&spec, fixed).unwrap();
    let out = dir.path().join("out");
    let run = render(&spec.to_string_lossy(), &out, &[]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(out.join("compliance-matrix.csv").is_file());
}

#[test]
fn a_load_error_stops_even_a_draft() {
    let dir = tempfile::tempdir().unwrap();
    let spec = dir.path().join("bad.yaml");
    std::fs::write(
        &spec,
        "additional:\n  requirements:\n    - id: 7-R\n      title: T\n      statement: S.\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let run = render(&spec.to_string_lossy(), &out, &["--draft"]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(run.stderr.contains("trace/invalid-id"), "{}", run.stderr);
    assert!(!out.exists());
}
