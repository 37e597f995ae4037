//! Input safety: writer-added ids must be `[A-Za-z][A-Za-z0-9._-]*` (a located `trace/invalid-id`
//! otherwise), and `--max-bytes` raises the loader's 4 MiB size budget for `check` and `render`.

use super::common::{self, cvgspec};
use serde_json::Value;

/// Writes `text` into a temporary folder and runs `cvgspec ARGS… FILE`.
fn run_on(text: &str, args: &[&str]) -> (common::Run, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("spec.yaml");
    std::fs::write(&path, text).unwrap();
    let p = path.to_string_lossy().into_owned();
    let mut all = args.to_vec();
    all.push(&p);
    (cvgspec(&all), dir)
}

/// The (line, column) of every diagnostic with `code` in a `check --format json` output.
fn located(stdout: &str, code: &str) -> Vec<(u64, u64)> {
    let v: Value = serde_json::from_str(stdout).expect("JSON");
    v["files"][0]["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|d| d["code"] == code)
        .map(|d| (d["line"].as_u64().unwrap(), d["column"].as_u64().unwrap()))
        .collect()
}

#[test]
fn writer_ids_outside_the_pattern_are_errors_at_the_id() {
    // Each id value starts at column 11 (after "    - id: "); the bad ones are on lines 3, 6 and 13.
    let text = r#"additional:
  requirements:
    - id: "=HYPERLINK(1)"
      title: Latency
      statement: The output delay shall not exceed 2 ms.
    - id: 7-R
      title: Warm-up
      statement: The gyro shall meet its limits 1 s after power is applied.
    - id: lat.2_b-X
      title: Mass
      statement: The gyro shall weigh at most 50 g.
  tests:
    - id: T 1
      title: Latency test
      procedure: Step the table and time the response.
      verifies: ["=HYPERLINK(1)", 7-R, lat.2_b-X]
"#;
    let (run, _dir) = run_on(text, &["check", "--format", "json"]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert_eq!(
        located(&run.stdout, "trace/invalid-id"),
        [(3, 11), (6, 11), (13, 11)],
        "{}",
        run.stdout
    );
    let v: Value = serde_json::from_str(&run.stdout).unwrap();
    let errors: Vec<&str> = v["files"][0]["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|d| d["severity"] == "error")
        .map(|d| d["code"].as_str().unwrap())
        .collect();
    assert_eq!(errors, ["trace/invalid-id"; 3], "only the ids are wrong");
    let (human, _dir) = run_on(text, &["check"]);
    assert!(
        human.stdout.contains("spec.yaml:6:11") && human.stdout.contains("\"7-R\""),
        "{}",
        human.stdout
    );
}

#[test]
fn well_formed_writer_ids_pass() {
    let text = "additional:
  requirements:
    - id: R
      title: Latency
      statement: The output delay shall not exceed 2 ms.
    - id: Lat.2_b-X9
      title: Mass
      statement: The gyro shall weigh at most 50 g.
  tests:
    - id: t-1
      title: Latency test
      procedure: Step the table and time the response.
      verifies: [R, Lat.2_b-X9]
";
    let (run, _dir) = run_on(text, &["check", "--format", "json"]);
    assert_eq!(run.code, 0, "{}", run.stdout);
    assert!(located(&run.stdout, "trace/invalid-id").is_empty());
}

/// A clean specification of `n` writer-added requirements, each with a statement of 560
/// characters and verified by its own test: about 750 bytes a pair.
fn large(n: usize) -> String {
    let statement = "The gyro shall hold its output within the stated band. ".repeat(10);
    let mut s = String::from("additional:\n  requirements:\n");
    for i in 0..n {
        s.push_str(&format!(
            "    - id: R-{i}\n      title: Item {i}\n      statement: {statement}\n"
        ));
    }
    s.push_str("  tests:\n");
    for i in 0..n {
        s.push_str(&format!(
            "    - id: T-{i}\n      title: Test {i}\n      procedure: Measure item {i}.\n      verifies: [R-{i}]\n"
        ));
    }
    s
}

#[test]
fn max_bytes_admits_a_file_over_the_default_budget() {
    let text = large(6000);
    let size = text.len();
    assert!(
        size > 4 * 1024 * 1024,
        "{size} bytes: over the 4 MiB default"
    );
    let (run, _dir) = run_on(&text, &["check", "--format", "json"]);
    assert_eq!(run.code, 1);
    assert_eq!(located(&run.stdout, "yaml/too-large"), [(1, 1)]);
    let max = (size + 1).to_string();
    let (run, _dir) = run_on(&text, &["check", "--format", "json", "--max-bytes", &max]);
    assert_eq!(run.code, 0, "{}", &run.stdout[..run.stdout.len().min(2000)]);
    // The budget is the option's value exactly: one byte less than the file is refused.
    let max = (size - 1).to_string();
    let (run, _dir) = run_on(&text, &["check", "--max-bytes", &max]);
    assert_eq!(run.code, 1);
    assert!(
        run.stdout
            .contains(&format!("the loader accepts at most {max} bytes")),
        "{}",
        run.stdout
    );
}

#[test]
fn render_takes_max_bytes_too() {
    let text = large(1);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = out.to_string_lossy().into_owned();
    let (run, _d) = run_on(&text, &["render", "--out", &o, "--max-bytes", "100"]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(
        run.stderr.contains("yaml/too-large") && run.stderr.contains("at most 100 bytes"),
        "{}",
        run.stderr
    );
    assert!(!out.exists(), "nothing written");
}
