//! The documents a procurement engineer issues: every word the writer wrote appears in its own
//! clause; the "clause ___" references name what their blank asks for (expected values written by
//! hand from IEEE Std 1431-2004, not from the catalog); the matrix assigns tests and leaves the
//! supplier's columns to answer; values are typeset; document control and markings print.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::common;
use super::render::{render_into, unescape};

/// The Markdown split at its headings (a heading the writer's text escaped is not one), each
/// section's escapes undone.
fn clause_sections(md: &str) -> BTreeMap<String, String> {
    super::render::clause_sections(md)
        .into_iter()
        .map(|(k, v)| (k, unescape(&v)))
        .collect()
}

/// The example specifications and the writer-text fixture.
fn documents() -> Vec<PathBuf> {
    let mut v = common::examples();
    v.push(common::root().join("tests/fixtures/render/writer-text.yaml"));
    v
}

struct Rendered {
    spec_md: String,
    proc_md: String,
    matrix_md: String,
    csv: String,
    spec_html: String,
    proc_html: String,
    matrix_html: String,
}

fn render(path: &Path, out: &Path, extra: &[&str]) -> Rendered {
    let run = render_into(&path.to_string_lossy(), out, extra);
    assert_eq!(run.code, 0, "{}: {}", path.display(), run.stderr);
    let read = |f: &str| std::fs::read_to_string(out.join(f)).unwrap_or_default();
    Rendered {
        spec_md: read("specification.md"),
        proc_md: read("test-procedure.md"),
        matrix_md: read("compliance-matrix.md"),
        csv: read("compliance-matrix.csv"),
        spec_html: read("specification.html"),
        proc_html: read("test-procedure.html"),
        matrix_html: read("compliance-matrix.html"),
    }
}

fn flat(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Every remark, reason, writer-added statement and procedure appears, as the writer wrote its
/// words, in the section of its own clause.
#[test]
fn every_written_word_appears_in_its_own_clause() {
    let dir = tempfile::tempdir().unwrap();
    let mut checked = 0;
    for path in documents() {
        let out = dir.path().join(path.file_stem().unwrap());
        let r = render(&path, &out, &["--format", "md"]);
        let bytes = std::fs::read(&path).unwrap();
        let spec = cvgspec::spec::load("x", &bytes, Default::default())
            .spec
            .unwrap();
        let spec_sections = clause_sections(&r.spec_md);
        let proc_sections = clause_sections(&r.proc_md);
        let section = |id: &str| -> String {
            let part_two = id
                .split('.')
                .next()
                .and_then(|n| n.parse::<u32>().ok())
                .is_some_and(|n| n >= 9);
            let s = if part_two {
                &proc_sections
            } else {
                &spec_sections
            };
            flat(
                s.get(id)
                    .unwrap_or_else(|| panic!("{}: {id} has a section", path.display())),
            )
        };
        // The writer's words with the Markdown subset's markers (list numbers, dashes, emphasis)
        // kept as the Markdown printer writes them.
        let words = |t: &str| flat(t);
        let mut na_parents: Vec<String> = Vec::new();
        for node in spec.clauses.values() {
            let inside_na = na_parents
                .iter()
                .any(|p| node.clause.id.starts_with(&format!("{p}.")));
            if !node.applicable && !inside_na {
                na_parents.push(node.clause.id.clone());
            }
        }
        for node in spec.clauses.values() {
            // A clause inside one that does not apply is not printed at all.
            if na_parents
                .iter()
                .any(|p| node.clause.id.starts_with(&format!("{p}.")))
            {
                continue;
            }
            for text in [node.remarks.as_deref(), node.reason.as_deref()]
                .into_iter()
                .flatten()
            {
                let expected = words(text);
                let got = section(&node.clause.id);
                assert!(
                    got.contains(&expected),
                    "{}: {} text not in its section:\n{expected}\n---\n{got}",
                    path.display(),
                    node.clause.id
                );
                checked += 1;
            }
        }
        for req in &spec.additions.requirements {
            assert!(
                section(&req.id).contains(&words(&req.statement)),
                "{}",
                req.id
            );
            checked += 1;
        }
        for t in &spec.additions.tests {
            let got = flat(&proc_sections[&t.id]);
            for line in t.procedure.lines().filter(|l| !l.trim().is_empty()) {
                assert!(got.contains(&flat(line)), "{}: {line}\n{got}", t.id);
            }
            checked += 1;
        }
    }
    assert!(
        checked > 84,
        "the examples' remarks and reasons ({checked})"
    );
}

/// The writer's Markdown subset becomes structure, and markup outside it stays text.
#[test]
fn writer_text_keeps_its_structure_and_cannot_become_markup() {
    let dir = tempfile::tempdir().unwrap();
    let path = common::root().join("tests/fixtures/render/writer-text.yaml");
    let r = render(&path, dir.path(), &[]);
    let spec = clause_sections(&r.spec_md);
    let precedence = &spec["5.2.1"];
    assert!(precedence.contains("1. the purchase order;\n2. this specification, with *its* drawings;\n3. the documents of clause 4."), "{precedence}");
    assert!(
        precedence.contains("<script>alert(1)</script>"),
        "{precedence}"
    );
    assert!(precedence.contains("# not a heading"), "{precedence}");
    // In the Markdown itself both are escaped, so neither becomes markup.
    assert!(
        r.spec_md
            .contains("Raw \\<script\\>alert(1)\\</script\\> stays text")
    );
    assert!(r.spec_md.contains("\n\\# not a heading\n"));
    // HTML: an ordered list, emphasis, and the script as text.
    assert!(
        r.spec_html.contains("<ol>\n<li>the purchase order;</li>"),
        "ordered list"
    );
    assert!(r.spec_html.contains("<em>its</em>"));
    assert!(
        r.spec_html
            .contains("&lt;script&gt;alert(1)&lt;/script&gt;")
    );
    assert!(!r.spec_html.contains("<script"), "no script element");
    // The writer's line breaks are kept.
    assert!(
        r.spec_html
            .contains("The output latency shall not exceed 2 ms.<br>\n=HYPERLINK"),
        "line break kept"
    );
    // CSV: formula-looking cells are neutralised, as text.
    let row = r
        .csv
        .split("\r\n")
        .find(|l| l.starts_with("R-CMD.1,"))
        .expect("the writer's requirement has a row");
    assert!(row.starts_with("R-CMD.1,'-1+cmd|' /C calc'!A0,"), "{row}");
    assert!(
        r.csv.contains("\"'The output latency") || row.contains(",\"The output latency"),
        "{row}"
    );
}

/// What each "clause ___" blank refers to, written by hand from the procedure text of IEEE Std
/// 1431-2004 (12.1 to 12.19): the clause each results subclause judges, or where a setup's
/// conditions are stated. Leaf clauses, lettered items as the standard prints them.
const REFERENCES: [(&str, &str); 55] = [
    ("12.1", "5.4.1, 5.4.2, 5.4.3, 5.4.4 and 5.4.6"),
    ("12.2.1.4", "5.5.8"),
    ("12.2.2.3", "11.1.1.1.2"),
    ("12.2.2.3", "5.5.2"),
    ("12.2.2.4", "5.5.2"),
    ("12.2.3.4", "5.5.9"),
    ("12.2.4.4", "5.5.11"),
    ("12.3.4", "5.4.5"),
    ("12.4.3", "5.5.3"),
    ("12.4.4", "5.5.3"),
    ("12.5.4", "5.3.6.1"),
    ("12.6.4", "5.3.6.2"),
    ("12.7.1", "5.4.3"),
    ("12.7.4", "5.3.9.1 and 5.3.9.2"),
    ("12.8.1.4", "5.5.7 a)"),
    ("12.8.1.4", "5.5.7 b)"),
    ("12.8.2.4", "5.3.5"),
    ("12.9.4.1", "5.3.2"),
    ("12.9.4.2.1", "5.3.2.1.1"),
    ("12.9.4.2.2", "5.3.2.1.2"),
    ("12.9.4.2.3", "5.3.2.1.3"),
    ("12.9.4.2.4", "5.3.2.1.4"),
    ("12.9.4.2.5", "5.3.2.1.5"),
    ("12.9.4.3.1", "5.3.2.2.1"),
    ("12.9.4.3.2", "5.3.2.2.2"),
    ("12.10.3", "5.3.1"),
    ("12.10.4", "5.3.1"),
    ("12.10.4", "5.3.2.1.1"),
    ("12.11.3.2", "5.3.3.1.1 b)"),
    ("12.11.4.1.1", "5.3.3.1.1 a)"),
    ("12.11.4.1.2", "5.3.3.2 a), 5.3.3.2 b)"),
    ("12.11.4.2", "5.3.3.1.1 b)"),
    ("12.11.4.3.1", "5.3.3.1.2 b)"),
    ("12.11.4.3.2", "5.3.3.1.2 d)"),
    ("12.12.3.2", "5.3.4.2"),
    ("12.12.4.1", "5.3.4.1"),
    ("12.12.4.2", "5.3.4.2"),
    ("12.13.1.3", "5.6.3.1"),
    ("12.13.1.4", "5.3.7.1"),
    ("12.13.2.3", "5.6.3.1"),
    ("12.13.2.4", "5.3.7.2"),
    ("12.13.3.3", "5.6.3.1"),
    ("12.13.3.3", "5.3.7.3"),
    ("12.13.3.4", "5.3.7.3"),
    ("12.14.4", "5.3.8"),
    ("12.15.4", "5.3.11"),
    ("12.16.1.4", "5.5.10"),
    ("12.16.2.4", "5.4.7"),
    (
        "12.17.1.4",
        "For 6.6.17.2 Mechanical shock: the results shall meet the requirements of 5.6.4.2.",
    ),
    ("12.18.1.4", "5.3.2 and 5.3.3.1.1 a)"),
    ("12.18.2.3", "5.7.2"),
    ("12.18.2.4", "5.3.2 and 5.3.3.1.1 a)"),
    ("12.19.3", "5.7.2"),
    ("12.19.4", "5.8.2"),
    (
        "12.17.1.4",
        "For 6.6.17.1 Temperature: the results shall meet the requirements of 5.6.4.4.",
    ),
];

/// Clauses a reference must never name in these sections (the findings: parent clauses,
/// another test's rows, a whole verifies list).
const NEVER: [(&str, &str); 6] = [
    ("12.2.2.3", "5.5.4"),
    ("12.2.1.4", "5.5.5"),
    ("12.9.4.3.1", "5.6.4.4"),
    ("12.11.4.3.1", "5.3.3.1.2 f)"),
    ("12.13.1.3", "5.3.7"),
    ("12.7.1", "5.3.9.1"),
];

/// In the tactical example every reference is resolved as the table says; where the example marks
/// the target not applicable (5.3.5, 5.3.3.1.2 d)), the sentence says so and names the clause.
#[test]
fn clause_references_name_what_their_blank_asks_for() {
    let dir = tempfile::tempdir().unwrap();
    let path = common::root().join("examples/tactical-mems-digital.yaml");
    let r = render(&path, dir.path(), &["--format", "md"]);
    let sections = clause_sections(&r.proc_md);
    let not_applicable = ["5.3.5", "5.3.3.1.2 d)"];
    let mut checked = 0;
    for (clause, expected) in REFERENCES {
        // The example includes every procedure but 12.8.2 (not temperature controlled).
        let Some(text) = sections.get(clause).map(|t| flat(t)) else {
            assert_eq!(clause, "12.8.2.4", "{clause} is printed");
            continue;
        };
        let ok = if expected.starts_with("For ") {
            text.contains(expected)
        } else if not_applicable.contains(&expected) {
            text.contains(&format!("not applicable (see {expected})."))
        } else {
            text.contains(&format!(" {expected}."))
                || text.contains(&format!(" {expected} is reached."))
                || text.contains(&format!(" {expected} and "))
                // A setup reference stands inside its procedure step.
                || text.contains(&format!(" {expected},"))
                || text.contains(&format!(" {expected} between runs."))
        };
        assert!(ok, "{clause}: expected {expected:?} in:\n{text}");
        checked += 1;
    }
    for (clause, never) in NEVER {
        let text = flat(&sections[clause]);
        assert!(!text.contains(never), "{clause} names {never}:\n{text}");
    }
    assert_eq!(checked, REFERENCES.len() - 1);
    // The tactical gyro states N, B and K (5.3.3.2 d) to f) do not apply).
    assert!(flat(&sections["12.11.4.1.2"]).contains("of 5.3.3.2 a), 5.3.3.2 b) and 5.3.3.2 c)."));
    assert!(!r.proc_md.contains("requirements of not applicable"));
}

/// The other examples: every reference section states its target, says it does not apply, or says
/// the specification does not state it; never an empty reference.
#[test]
fn every_reference_of_every_example_is_resolved_or_says_why_not() {
    let dir = tempfile::tempdir().unwrap();
    for path in documents() {
        let out = dir.path().join(path.file_stem().unwrap());
        let r = render(&path, &out, &["--format", "md"]);
        let sections = clause_sections(&r.proc_md);
        for (clause, expected) in REFERENCES {
            let Some(text) = sections.get(clause) else {
                continue;
            };
            let text = flat(text);
            if expected.starts_with("For ") {
                continue;
            }
            assert!(
                text.contains(expected),
                "{}: {clause} names {expected}:\n{text}",
                path.display()
            );
        }
        assert!(!r.proc_md.contains("clause ___"));
        assert!(!r.proc_md.contains("of ."), "an empty reference");
    }
}

/// `catalog --format json` lists each reference blank with what it refers to.
#[test]
fn the_catalog_lists_each_reference_blank_with_its_target() {
    let run = common::cvgspec(&["catalog", "--format", "json"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let v: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    let clauses = v["clauses"].as_array().unwrap();
    let by_id: BTreeMap<&str, &serde_json::Value> = clauses
        .iter()
        .map(|c| (c["id"].as_str().unwrap(), c))
        .collect();
    let refers = |id: &str| by_id[id]["blanks"][0]["refers"].clone();
    assert_eq!(refers("12.2.1.4")["target"], "judged-requirement");
    assert_eq!(refers("12.2.1.4")["refers_to"][0]["clause"], "5.5.8");
    assert_eq!(refers("12.7.1")["target"], "ira-definition");
    assert_eq!(refers("12.7.1")["refers_to"][0]["clause"], "5.4.3");
    assert_eq!(refers("12.11.4.2")["refers_to"][0]["item"], "b");
    let reference_blanks = clauses
        .iter()
        .filter(|c| c["part"] == "II")
        .flat_map(|c| c["blanks"].as_array().unwrap())
        .filter(|b| b["kind"] == "clause-reference");
    for b in reference_blanks {
        assert!(b["refers"]["target"].is_string(), "{b}");
    }
}

/// The matrix: its columns, no "verified", the statuses a specification can give, the
/// verification method, and a row the writer left empty marked not stated.
#[test]
fn the_matrix_assigns_tests_and_leaves_the_supplier_columns() {
    let dir = tempfile::tempdir().unwrap();
    let path = common::root().join("tests/fixtures/render/writer-text.yaml");
    let r = render(&path, dir.path(), &[]);
    let header = r
        .matrix_md
        .lines()
        .find(|l| l.starts_with("| Requirement"))
        .unwrap();
    assert_eq!(
        header,
        "| Requirement | Title | Stated value | Verification | Tests | Procedures | Classes | Status | Compliance (comply / partial / non-comply) | Deviation reference | Supplier remarks |"
    );
    for doc in [&r.matrix_md, &r.matrix_html, &r.csv] {
        assert!(
            !doc.to_lowercase().contains("verified"),
            "no row claims verification"
        );
    }
    let row = |id: &str| -> Vec<String> {
        r.csv
            .split("\r\n")
            .find(|l| l.starts_with(&format!("{id},")))
            .unwrap_or_else(|| panic!("{id} row"))
            .split(',')
            .map(str::to_owned)
            .collect()
    };
    // 5.3.2.2.3 "other sensitivities" is present but empty in the fixture.
    assert_eq!(row("5.3.2.2.3")[7], "not-stated");
    assert_eq!(row("5.3.2.2.3")[3], "");
    // 12.1 examination is an inspection; the scale factor a test.
    assert_eq!(row("5.4.4")[3], "inspection");
    assert_eq!(row("5.3.2")[3], "test");
    assert_eq!(row("5.3.2")[7], "test-assigned");
    assert_eq!(row("5.3.5")[7], "not-applicable");
    // Links: a requirement to its clause in the specification, a procedure to the test procedure.
    assert!(
        r.matrix_html
            .contains("<a href=\"specification.html#clause-5-3-2\">5.3.2</a>")
    );
    assert!(
        r.matrix_html
            .contains("<a href=\"test-procedure.html#clause-12-9-4-1\">12.9.4.1</a>")
    );
    assert!(
        r.matrix_html.contains("size: A4 landscape"),
        "landscape pages"
    );
}

/// Values print typeset; no input syntax leaks into the documents outside the writer's own text.
#[test]
fn values_are_typeset_and_no_input_syntax_leaks() {
    let dir = tempfile::tempdir().unwrap();
    let path = common::root().join("examples/tactical-mems-digital.yaml");
    let r = render(&path, dir.path(), &[]);
    let spec = clause_sections(&r.spec_md);
    // The example writes "±" as `sign: plus-minus` and `limit: 25 deg/h`; -40 .. 85 degC; 1e-8 cm^3/s.
    assert!(
        spec["5.3.3.1.1"].contains("within ±25 °/h"),
        "{}",
        spec["5.3.3.1.1"]
    );
    assert!(
        spec["5.3.2.2.1"].contains("−40 °C to +85 °C"),
        "{}",
        spec["5.3.2.2.1"]
    );
    assert!(
        spec["5.4.5"].contains("1 × 10⁻⁸ cm³/s"),
        "{}",
        spec["5.4.5"]
    );
    assert!(
        spec["5.3.2.1.3"].contains("within 300 ppm (1σ)"),
        "{}",
        spec["5.3.2.1.3"]
    );
    assert!(spec["3"].contains("inertial measurement unit"));
    assert!(spec["5.3.4.2"].contains("100 µrad"));
    for doc in documents() {
        let out = dir.path().join(doc.file_stem().unwrap());
        let r = render(&doc, &out, &["--format", "html"]);
        for (name, html) in [
            ("spec", &r.spec_html),
            ("proc", &r.proc_html),
            ("matrix", &r.matrix_html),
        ] {
            let body = without_writer_text(html);
            for leak in [
                "plus-minus",
                " .. ",
                "urad",
                "deg/h",
                "deg/s",
                "degC",
                "1-sigma",
                "inertial-measurement-unit",
                "minus-3-db-gain",
                "human-body-model",
                "X.5.",
                "X.11",
                "5.3.3.2.a",
                "5.3.3.1.2.b",
                "Groups the subclauses",
                "Includes the test method",
                "How the results of",
            ] {
                assert!(
                    !exponent(&body),
                    "{} {name}: an e-notation number",
                    doc.display()
                );
                assert!(
                    !body.contains(leak),
                    "{} {name}: `{leak}` printed: …{}…",
                    doc.display(),
                    around(&body, leak)
                );
            }
        }
    }
}

/// The HTML without the writer's own text (remarks, reasons, statements): what cvgspec wrote.
fn without_writer_text(html: &str) -> String {
    let mut out = String::new();
    let mut rest = html;
    while let Some((i, close)) = [
        ("<div class=\"writer", "</div>"),
        ("<div class=\"not-applicable-note", "</div>"),
        ("<span class=\"value written\">", "</span>"),
    ]
    .iter()
    .filter_map(|(open, close)| rest.find(open).map(|i| (i, *close)))
    .min()
    {
        out.push_str(&rest[..i]);
        let end = rest[i..]
            .find(close)
            .map_or(rest.len(), |j| i + j + close.len());
        rest = &rest[end..];
    }
    out.push_str(rest);
    // Table cells of the matrix and identification show writer-chosen values too (titles of
    // applicable documents, statements): those are writer text as well.
    out.lines()
        .filter(|l| !l.starts_with("<tr"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Whether the text holds a number in e-notation ("1e-9", "2.5E6").
fn exponent(s: &str) -> bool {
    let b = s.as_bytes();
    (1..b.len().saturating_sub(1)).any(|i| {
        matches!(b[i], b'e' | b'E')
            && b[i - 1].is_ascii_digit()
            && (b[i + 1].is_ascii_digit()
                || (matches!(b[i + 1], b'-' | b'+')
                    && b.get(i + 2).is_some_and(u8::is_ascii_digit)))
    })
}

fn around<'a>(s: &'a str, what: &str) -> &'a str {
    let i = s.find(what).unwrap_or(0);
    let start = s[..i].char_indices().rev().nth(60).map_or(0, |(j, _)| j);
    let end = s[i..]
        .char_indices()
        .nth(80)
        .map_or(s.len(), |(j, _)| i + j);
    &s[start..end]
}

/// 8.3 prints the equation of the gyro's output form (the standard's symbols, written here by
/// hand) as MathML, with the coefficients the document states.
#[test]
fn the_model_equation_prints_as_an_equation() {
    let dir = tempfile::tempdir().unwrap();
    for (example, equation) in [
        ("tactical-mems-digital", "S0·Vd = [I + D]·[1 + 10⁻⁶·εK]⁻¹"),
        (
            "automotive-open-loop-analog",
            "S0·Vo = [I + D]·[1 + 10⁻⁶·εK]⁻¹",
        ),
        (
            "navigation-hrg-whole-angle",
            "S0·(Δθpickoff/Δt) = [I + D]·[1 + 10⁻⁶·εK]⁻¹",
        ),
    ] {
        let path = common::root().join(format!("examples/{example}.yaml"));
        let out = dir.path().join(example);
        let r = render(&path, &out, &[]);
        let section = &clause_sections(&r.spec_md)["8.3"];
        assert!(
            section.contains(&format!("    {equation}\n")),
            "{example}: {section}"
        );
        assert!(
            section.contains("    εK = εK0 + εT·ΔT + Sa·a\n"),
            "{example}"
        );
        assert!(
            section.contains("| Clause | Coefficient | Value |"),
            "{example}"
        );
        assert!(r.spec_html.contains(
            "<math display=\"block\" class=\"equation\"><mrow><msub><mi>S</mi><mn>0</mn></msub>"
        ));
    }
}

/// A project parameter prints inside the clause it serves, with its meaning, and only where it
/// means something for the output type.
#[test]
fn project_parameters_print_in_their_clause_where_they_apply() {
    let dir = tempfile::tempdir().unwrap();
    let digital = render(
        &common::root().join("examples/tactical-mems-digital.yaml"),
        &dir.path().join("d"),
        &["--format", "md"],
    );
    let s = clause_sections(&digital.spec_md);
    assert!(s["5.5.6"].contains("*Output word length* (a parameter of this specification beyond the standard's blanks): 24."), "{}", s["5.5.6"]);
    let analog = render(
        &common::root().join("examples/automotive-open-loop-analog.yaml"),
        &dir.path().join("a"),
        &["--format", "md"],
    );
    assert!(!analog.spec_md.contains("Output word length"));
    assert!(!analog.spec_md.contains("Parameters beyond the standard"));
}

/// Document control: the revision record, approvals with signature cells, and the markings in the
/// control block and in every page's margin.
#[test]
fn document_control_and_markings_print_on_every_document() {
    let dir = tempfile::tempdir().unwrap();
    let path = common::root().join("tests/fixtures/render/writer-text.yaml");
    let r = render(&path, dir.path(), &[]);
    for (html, md) in [
        (&r.spec_html, &r.spec_md),
        (&r.proc_html, &r.proc_md),
        (&r.matrix_html, &r.matrix_md),
    ] {
        assert!(html.contains("<td>B</td><td>2026-12-18</td><td>Bias repeatability conditions stated; &lt;b&gt;no markup&lt;/b&gt; &amp; a pipe | here.</td><td>M. Chen</td>"));
        assert!(html.contains("<tr><td>Approved, quality assurance</td><td>Q. Assurer</td><td class=\"signature\"></td><td class=\"signature\"></td></tr>"));
        assert!(html.contains("@top-right { content: \"Distribution statement C: U.S. Government agencies and their contractors only. · Export controlled: EAR, ECCN 7A994 · Proprietary to Example Inertial Sensors Ltd.; do not disclose without written consent.\";"));
        assert!(html.contains("@top-left { content: \"CVG-TAC-0490, revision B\";"));
        assert!(html.contains("counter(page) \" of \" counter(pages)"));
        assert!(md.starts_with("# "));
        assert_eq!(
            md.matches("**Export controlled: EAR, ECCN 7A994**").count(),
            2,
            "top and bottom"
        );
        assert!(md.contains("| B | 2026-12-18 | Bias repeatability conditions stated; \\<b\\>no markup\\</b\\> \\& a pipe \\| here. | M. Chen |"));
    }
    let draft = render(
        &path,
        &dir.path().join("draft"),
        &["--draft", "--format", "html"],
    );
    assert!(
        draft
            .spec_html
            .contains("@top-right { content: \"DRAFT · Distribution")
    );
    assert!(
        draft
            .spec_html
            .contains("<p class=\"draft\">DRAFT: not released</p>")
    );
}

/// Anchors come from clause ids and references link across the three documents.
#[test]
fn anchors_come_from_clause_ids_and_references_link_across_documents() {
    let dir = tempfile::tempdir().unwrap();
    let path = common::root().join("examples/tactical-mems-digital.yaml");
    let r = render(&path, dir.path(), &["--format", "html"]);
    assert!(
        r.spec_html
            .contains("<section class=\"clause\" id=\"clause-5-3-3-1-2-a\">")
    );
    assert!(
        r.spec_html
            .contains("<section class=\"clause not-applicable\" id=\"clause-5-3-3-1-2-d\">")
    );
    assert!(
        r.proc_html
            .contains("the requirements of <a href=\"specification.html#clause-5-5-8\">5.5.8</a>.")
    );
    assert!(
        r.proc_html
            .contains("<a href=\"specification.html#clause-5-3-3-1-1\">5.3.3.1.1 b)</a>")
    );
    assert!(
        r.spec_html
            .contains("<a href=\"test-procedure.html#clause-12-9-4-1\">12.9.4.1</a>")
    );
}

/// The `id` attributes of an HTML page.
fn ids(html: &str) -> std::collections::BTreeSet<String> {
    html.split("id=\"")
        .skip(1)
        .filter_map(|s| s.split('"').next())
        .map(str::to_owned)
        .collect()
}

/// `html` without the elements that open with `open` and close with `close` (not nested).
fn drop_elements(html: &str, open: &str, close: &str) -> String {
    let mut out = String::new();
    let mut rest = html;
    while let Some(i) = rest.find(open) {
        out.push_str(&rest[..i]);
        rest = rest[i..]
            .find(close)
            .map_or("", |j| &rest[i + j + close.len()..]);
    }
    out.push_str(rest);
    out
}

/// The clause-number-shaped tokens of a text with the anchor each would have: "11.2.2" →
/// "clause-11-2-2", "5.3.3.1.2 a)" → "clause-5-3-3-1-2-a".
fn clause_numbers(text: &str) -> Vec<(String, String)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let boundary =
            i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b".-+_/".contains(&b[i - 1]));
        if !(b[i].is_ascii_digit() && boundary) {
            i += 1;
            continue;
        }
        let mut end = i;
        let mut dots = 0;
        loop {
            while end < b.len() && b[end].is_ascii_digit() {
                end += 1;
            }
            if end + 1 < b.len() && b[end] == b'.' && b[end + 1].is_ascii_digit() {
                end += 1;
                dots += 1;
            } else {
                break;
            }
        }
        let mut anchor = format!("clause-{}", text[i..end].replace('.', "-"));
        let mut token_end = end;
        if text[end..].len() >= 3
            && b[end] == b' '
            && b[end + 1].is_ascii_lowercase()
            && b[end + 2] == b')'
        {
            anchor.push('-');
            anchor.push(b[end + 1] as char);
            token_end = end + 3;
        } else if end < b.len() && b[end].is_ascii_alphanumeric() {
            dots = 0;
        }
        if dots > 0 {
            out.push((text[i..token_end].to_owned(), anchor));
        }
        i = token_end.max(i + 1);
    }
    out
}

#[test]
fn clause_numbers_in_the_text_link_to_their_clause_and_no_link_dangles() {
    for path in documents() {
        let dir = tempfile::tempdir().unwrap();
        let r = render(&path, dir.path(), &["--format", "html"]);
        let pages = [
            ("specification.html", &r.spec_html),
            ("test-procedure.html", &r.proc_html),
            ("compliance-matrix.html", &r.matrix_html),
        ];
        let printed: BTreeMap<&str, _> = pages.iter().map(|(f, h)| (*f, ids(h))).collect();
        for (file, html) in pages {
            // Every link reaches an anchor its page has.
            for href in html
                .split("href=\"")
                .skip(1)
                .filter_map(|s| s.split('"').next())
            {
                let (target, anchor) = href.split_once('#').unwrap_or((href, ""));
                let target = if target.is_empty() { file } else { target };
                assert!(
                    printed.get(target).is_some_and(|ids| ids.contains(anchor)),
                    "{}: {file} links to {href}, which is not printed",
                    path.display()
                );
            }
            // The project's own sentences: no bare number of a clause the documents print.
            let body = &html[html.find("<main").unwrap_or(0)..];
            // Values are quantities ("4.5 %"); a value that is a clause number is a link.
            let text = drop_elements(&without_writer_text(body), "<span class=\"value", "</span>");
            let mut text = drop_elements(&text, "<a ", "</a>");
            for h in 1..=6 {
                text = drop_elements(&text, &format!("<h{h}"), &format!("</h{h}>"));
            }
            let text = drop_elements(&text, "<", ">");
            for (token, anchor) in clause_numbers(&text) {
                let head: u32 = token.split('.').next().unwrap().parse().unwrap();
                let owner = if (9..=12).contains(&head) {
                    "test-procedure.html"
                } else {
                    "specification.html"
                };
                assert!(
                    !printed[owner].contains(&anchor),
                    "{}: {file} prints the clause number {token} without a link to {owner}#{anchor}",
                    path.display()
                );
            }
        }
    }
    // One by hand: the equipment of the insulation test names 11.2.2 as a link.
    let dir = tempfile::tempdir().unwrap();
    let path = common::root().join("examples/tactical-mems-digital.yaml");
    let r = render(&path, dir.path(), &["--format", "html"]);
    assert!(
        r.proc_html
            .contains("standard operating equipment of <a href=\"#clause-11-2-2\">11.2.2</a>"),
        "{}",
        around(&r.proc_html, "standard operating equipment of")
    );
}

/// 5.3.3.1.1 a): with no trend stated, the bias limit holds between calibrations or over the life
/// (IEEE Std 1431-2004, the note under 5.3.3.1.1 a)); the sentence says so instead of dropping it.
#[test]
fn a_bias_without_a_trend_says_what_the_limit_then_covers() {
    let dir = tempfile::tempdir().unwrap();
    let example = common::root().join("examples/tactical-mems-digital.yaml");
    let text = std::fs::read_to_string(&example).unwrap();
    let trend = "      trend:\n        limit: 0.5 (deg/h)/h\n        period: 12 h\n";
    assert!(
        text.contains(trend),
        "the example states its trend as expected"
    );
    let without = dir.path().join("no-trend.yaml");
    std::fs::write(&without, text.replace(trend, "")).unwrap();
    let out = dir.path().join("out");
    let r = render(&without, &out, &["--draft", "--format", "md"]);
    let section = &clause_sections(&r.spec_md)["5.3.3.1.1"];
    assert!(
        section.contains(
            "with no trend stated, this limit holds between calibrations and over the gyro's life. b)"
        ),
        "{section}"
    );
    assert!(!section.contains("trend shall not exceed"), "{section}");
    let with = render(&example, &dir.path().join("with"), &["--format", "md"]);
    let section = &clause_sections(&with.spec_md)["5.3.3.1.1"];
    assert!(
        section.contains("its trend shall not exceed 0.5 (°/h)/h over 12 h."),
        "{section}"
    );
    assert!(!section.contains("no trend stated"), "{section}");
}
