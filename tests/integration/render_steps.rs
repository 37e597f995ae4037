//! Part II as procedures a technician can run (issue #14): every included procedure of every
//! example has numbered steps and an acceptance sentence; the steps show the example's own values
//! typeset (expected strings written by hand from the example YAML); the 12.9.3.1 rates print as a
//! table with a row per rate; a writer's own procedure prints beside the standard one or replaces
//! it (`replaces_standard: true`), and the check refuses a replacement without a procedure.

use std::path::Path;

use super::common;
use super::render::{clause_sections, render_into, unescape};

/// Each clause-12 procedure and the clause that holds its numbered steps, by hand from the
/// standard's outline (12.1 has no subclauses).
const SETUPS: [(&str, &str, &str); 27] = [
    ("12.1", "12.1", "12.1"),
    ("12.2.1", "12.2.1.3", "12.2.1.4"),
    ("12.2.2", "12.2.2.3", "12.2.2.4"),
    ("12.2.3", "12.2.3.3", "12.2.3.4"),
    ("12.2.4", "12.2.4.3", "12.2.4.4"),
    ("12.3", "12.3.3", "12.3.4"),
    ("12.4", "12.4.3", "12.4.4"),
    ("12.5", "12.5.3", "12.5.4"),
    ("12.6", "12.6.3", "12.6.4"),
    ("12.7", "12.7.3", "12.7.4"),
    ("12.8.1", "12.8.1.3", "12.8.1.4"),
    ("12.8.2", "12.8.2.3", "12.8.2.4"),
    ("12.9", "12.9.3.1", "12.9.4.1"),
    ("12.10", "12.10.3", "12.10.4"),
    ("12.11", "12.11.3.1", "12.11.4.1.1"),
    ("12.12", "12.12.3.1", "12.12.4.1"),
    ("12.13.1", "12.13.1.3", "12.13.1.4"),
    ("12.13.2", "12.13.2.3", "12.13.2.4"),
    ("12.13.3", "12.13.3.3", "12.13.3.4"),
    ("12.14", "12.14.3", "12.14.4"),
    ("12.15", "12.15.3", "12.15.4"),
    ("12.16.1", "12.16.1.3", "12.16.1.4"),
    ("12.16.2", "12.16.2.3", "12.16.2.4"),
    ("12.17.1", "12.17.1.3", "12.17.1.4"),
    ("12.18.1", "12.18.1.3", "12.18.1.4"),
    ("12.18.2", "12.18.2.3", "12.18.2.4"),
    ("12.19", "12.19.3", "12.19.4"),
];

fn procedure_md(spec: &Path, out: &Path) -> String {
    let run = render_into(&spec.to_string_lossy(), out, &[]);
    assert_eq!(run.code, 0, "{}: {}", spec.display(), run.stderr);
    std::fs::read_to_string(out.join("test-procedure.md")).unwrap()
}

fn flat(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Whether a section holds a numbered list that starts at 1.
fn numbered(section: &str) -> bool {
    section.lines().any(|l| l.starts_with("1. "))
}

#[test]
fn every_included_procedure_has_numbered_steps_and_an_acceptance_sentence() {
    let dir = tempfile::tempdir().unwrap();
    for spec in common::examples() {
        let md = procedure_md(&spec, &dir.path().join(spec.file_stem().unwrap()));
        let sections = clause_sections(&md);
        let mut checked = 0;
        for (procedure, setup, results) in SETUPS {
            let Some(text) = sections.get(setup) else {
                continue;
            };
            if text.contains("**Not applicable.**")
                || sections
                    .get(procedure)
                    .is_some_and(|t| t.contains("**Not applicable.**"))
            {
                continue;
            }
            assert!(
                numbered(text),
                "{}: {setup} ({procedure}) has no numbered steps:\n{text}",
                spec.display()
            );
            let judged = flat(&unescape(&sections[results]));
            assert!(
                [
                    "shall meet the requirements of",
                    "which this specification does not state",
                    "not applicable (see",
                ]
                .iter()
                .any(|s| judged.contains(s)),
                "{}: {results} has no acceptance sentence:\n{judged}",
                spec.display()
            );
            checked += 1;
        }
        assert!(
            checked >= 20,
            "{}: only {checked} procedures checked",
            spec.display()
        );
    }
}

/// Step text of one clause, flattened, escapes undone.
fn step(sections: &std::collections::BTreeMap<String, String>, id: &str) -> String {
    flat(&unescape(
        sections
            .get(id)
            .unwrap_or_else(|| panic!("clause {id} is printed")),
    ))
}

#[test]
fn named_steps_show_the_examples_values_typeset() {
    // (example, clause, text the step shows), written by hand from each example's YAML.
    let cases: [(&str, &str, &str); 13] = [
        (
            "tactical-mems-digital",
            "12.2.1.3",
            "1. Apply 50 ± 5 V dc between one pair of isolated circuits, and hold it for 60 ± 5 s.",
        ),
        (
            "tactical-mems-digital",
            "12.2.3.3",
            "at about 50 V/s until it reaches 100 ± 5 V rms at 60 Hz.",
        ),
        (
            "tactical-mems-digital",
            "12.5.4",
            "stays within 0.01745 rad/s of the table rate",
        ),
        (
            "tactical-mems-digital",
            "12.9.3.1",
            "Level the rate table axis to within 0.1 mrad of the vertical.",
        ),
        (
            "tactical-mems-digital",
            "12.11.3.1",
            "2. Record the output for 12 h, accumulating the data over sample intervals of 0.01 s.",
        ),
        (
            "tactical-mems-digital",
            "12.11.3.2",
            "1. Run 12.11.3.1 again 10 times, with the conditions of 5.3.3.1.1 b) between runs.",
        ),
        (
            "tactical-mems-digital",
            "12.12.3.1",
            "1. Turn the table at 1.745 ± 0.0017 rad/s positive and record the output over 20 revolutions.",
        ),
        (
            "tactical-mems-digital",
            "12.11.3.3.2",
            "1. Hold the gyro at −40 ± 1 °C for 60 min.",
        ),
        (
            "tactical-mems-digital",
            "12.9.3.1",
            "ambient temperature 23 ± 2 °C",
        ),
        (
            "automotive-open-loop-analog",
            "12.2.1.3",
            "1. Apply 50 ± 5 V dc between one pair of isolated circuits, and hold it for 60 ± 5 s.",
        ),
        (
            "automotive-open-loop-analog",
            "12.11.3.1",
            "2. Record the output for 8 h,",
        ),
        (
            "navigation-hrg-whole-angle",
            "12.2.1.3",
            "1. Apply 500 ± 25 V dc between one pair of isolated circuits, and hold it for 60 ± 5 s.",
        ),
        (
            "navigation-hrg-whole-angle",
            "12.11.3.1",
            "2. Record the output for 100 h,",
        ),
    ];
    let dir = tempfile::tempdir().unwrap();
    let mut rendered = std::collections::BTreeMap::new();
    for (example, clause, text) in cases {
        let sections = rendered.entry(example).or_insert_with(|| {
            let spec = common::root().join(format!("examples/{example}.yaml"));
            clause_sections(&procedure_md(&spec, &dir.path().join(example)))
        });
        let got = step(sections, clause);
        assert!(
            got.contains(text),
            "{example} {clause}: {text:?} not in\n{got}"
        );
    }
}

#[test]
fn the_rate_table_has_a_row_per_rate() {
    // Rows counted by hand from `tests.scale_factor_series.setup.rates` of each example.
    let dir = tempfile::tempdir().unwrap();
    for (example, rows) in [
        ("tactical-mems-digital", 10),
        ("automotive-open-loop-analog", 8),
        ("navigation-hrg-whole-angle", 10),
    ] {
        let spec = common::root().join(format!("examples/{example}.yaml"));
        let out = dir.path().join(example);
        let md = procedure_md(&spec, &out);
        let section = &clause_sections(&md)["12.9.3.1"];
        let table: Vec<&str> = section
            .lines()
            .map(str::trim_start)
            .filter(|l| l.starts_with('|'))
            .collect();
        assert!(
            table[0].contains("Nominal input rate") && table[0].contains("Direction"),
            "{example}: {}",
            table[0]
        );
        assert_eq!(table.len() - 2, rows, "{example}: {section}");
        assert!(table[2].starts_with("| 1 |"), "{example}: {}", table[2]);
        let html = std::fs::read_to_string(out.join("test-procedure.html")).unwrap();
        let start = html
            .find("id=\"clause-12-9-3-1\"")
            .expect("12.9.3.1 anchor");
        let end = start + html[start..].find("id=\"clause-12-9-3-2\"").unwrap_or(0);
        let body = &html[start..end];
        let table = &body[body.find("<table>").expect("a table")..body.find("</table>").unwrap()];
        assert_eq!(table.matches("<tr").count() - 1, rows, "{example}");
        assert!(body.contains("<ol>"), "{example}: numbered steps in HTML");
    }
}

#[test]
fn the_transfer_function_test_points_are_a_table_over_the_stated_span() {
    // The tactical example states `project.transfer_function_frequencies: 1 .. 500 Hz`; the 1-2-5
    // series with both ends is, by hand: 1, 2, 5, 10, 20, 50, 100, 200 and 500 Hz.
    let dir = tempfile::tempdir().unwrap();
    let spec = common::root().join("examples/tactical-mems-digital.yaml");
    let md = procedure_md(&spec, dir.path());
    let section = &clause_sections(&md)["12.15.3"];
    let rows: Vec<&str> = section
        .lines()
        .map(str::trim_start)
        .filter(|l| l.starts_with('|'))
        .skip(2)
        .collect();
    let points: Vec<&str> = rows
        .iter()
        .map(|r| r.split('|').nth(2).unwrap_or("").trim())
        .collect();
    assert_eq!(
        points,
        [
            "1 Hz", "2 Hz", "5 Hz", "10 Hz", "20 Hz", "50 Hz", "100 Hz", "200 Hz", "500 Hz"
        ],
        "{section}"
    );
    assert!(flat(section).contains("over 1 Hz to 500 Hz"), "{section}");
}

const NODE: &str = "    insulation_resistance:\n      classes: [acceptance]\n";

fn with_writer_procedure(dir: &Path, extra: &str) -> std::path::PathBuf {
    let src = common::root().join("examples/tactical-mems-digital.yaml");
    let text = std::fs::read_to_string(&src).unwrap();
    assert!(
        text.contains(NODE),
        "the example has the insulation test node"
    );
    let text = text.replacen(NODE, &format!("{NODE}{extra}"), 1);
    let path = dir.join("own.yaml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_writers_procedure_prints_beside_the_standard_one_or_replaces_it() {
    let dir = tempfile::tempdir().unwrap();
    let own = "      procedure: Clamp the gyro in fixture EIS-FX-12 and run the megohmmeter script IR-3.\n";

    let beside = with_writer_procedure(dir.path(), own);
    let sections = clause_sections(&procedure_md(&beside, &dir.path().join("beside")));
    let root = step(&sections, "12.2.1");
    assert!(root.contains("megohmmeter script IR-3"), "{root}");
    assert!(root.contains("beside the standard procedure"), "{root}");
    assert!(step(&sections, "12.2.1.3").contains("1. Apply 50 ± 5 V dc"));

    let replacing =
        with_writer_procedure(dir.path(), &format!("{own}      replaces_standard: true\n"));
    let sections = clause_sections(&procedure_md(&replacing, &dir.path().join("instead")));
    let root = step(&sections, "12.2.1");
    assert!(root.contains("megohmmeter script IR-3"), "{root}");
    assert!(root.contains("replaces the standard procedure"), "{root}");
    let setup = step(&sections, "12.2.1.3");
    assert!(!setup.contains("Apply 50"), "{setup}");
    assert!(
        setup.contains("replaces the standard steps here"),
        "{setup}"
    );
    // The acceptance sentence still judges the results.
    assert!(step(&sections, "12.2.1.4").contains("shall meet the requirements of 5.5.8"));
    // Other procedures keep their steps.
    assert!(numbered(&sections["12.2.2.3"]));
}

#[test]
fn replacing_the_standard_procedure_needs_a_procedure() {
    let dir = tempfile::tempdir().unwrap();
    let path = with_writer_procedure(dir.path(), "      replaces_standard: true\n");
    let run = common::cvgspec(&["check", &path.to_string_lossy()]);
    assert_ne!(run.code, 0);
    let all = format!("{}{}", run.stdout, run.stderr);
    assert!(all.contains("schema/replaces-without-procedure"), "{all}");

    let path = with_writer_procedure(dir.path(), "      replaces_standard: yes please\n");
    let run = common::cvgspec(&["check", &path.to_string_lossy()]);
    assert_ne!(run.code, 0);
    let all = format!("{}{}", run.stdout, run.stderr);
    assert!(all.contains("replaces_standard"), "{all}");
}
