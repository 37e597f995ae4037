//! Helpers of the `--simulate` bench tests: fixtures read, edited and bound, benches run, results and
//! findings picked out.

use cvgspec::check::simulate::{self, BenchReport, Settings, SimulationResult};
use cvgspec::spec::{self, Limits, Spec};
use serde_json::Value;

use super::common::{cvgspec, root};

/// A file of the repository, relative to its root, as text.
pub fn text(path: &str) -> String {
    std::fs::read_to_string(root().join(path)).unwrap()
}

/// A document bound from `text`, named `name` in its locations.
pub fn parse(name: &str, text: &str) -> Spec {
    spec::load(name, text.as_bytes(), Limits::default())
        .spec
        .expect("the document binds")
}

/// A repository file bound as a document.
pub fn load(path: &str) -> Spec {
    parse(path, &text(path))
}

/// `text` with each `(from, to)` replaced, each `from` present exactly once.
pub fn edit(text: &str, edits: &[(&str, &str)]) -> String {
    let mut out = text.to_owned();
    for (from, to) in edits {
        assert_eq!(out.matches(from).count(), 1, "{from}");
        out = out.replace(from, to);
    }
    out
}

/// The bench of `spec` at `trials` trials per fraction, the other settings at their defaults.
pub fn bench(spec: &Spec, trials: u32) -> BenchReport {
    simulate::bench(
        spec,
        Settings {
            trials,
            ..Settings::default()
        },
    )
}

/// The bench result of one requirement.
pub fn result<'a>(results: &'a [SimulationResult], requirement: &str) -> &'a SimulationResult {
    results
        .iter()
        .find(|r| r.requirement == requirement)
        .unwrap_or_else(|| panic!("{requirement} in {results:?}"))
}

/// The `testability/simulated-resolution` findings of one file of a JSON report.
pub fn simulated_findings(file: &Value) -> Vec<&Value> {
    file["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|d| d["code"] == simulate::CODE)
        .collect()
}

/// `cvgspec check --simulate --trials N --format json PATH`: the exit code and the file's report.
pub fn simulate_json(path: &str, trials: &str) -> (i32, Value) {
    let run = cvgspec(&[
        "check",
        "--simulate",
        "--trials",
        trials,
        "--format",
        "json",
        path,
    ]);
    let out: Value =
        serde_json::from_str(&run.stdout).unwrap_or_else(|e| panic!("{e}: {}", run.stderr));
    (run.code, out["files"][0].clone())
}
