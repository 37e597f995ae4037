//! `cvgspec render`: every filled value appears, typeset, in its own clause's section; every
//! included procedure appears in the test procedure; the CSV rows are the trace; HTML is well
//! formed, escaped and deterministic; empty blanks are refused unless `--draft`. The findings of
//! the documents issue (writer text, references, the matrix, typesetting, document control) are
//! tested in `render_documents`.

use std::collections::BTreeMap;
use std::path::Path;

use super::common;

use cvgspec::check::{self, Options};
use cvgspec::standard::{Blank, BlankKind, Clause};
use cvgspec::template::{self, Choices};

/// A valid value of the blank's kind; numbers written with trailing zeros ("0.30") so a float
/// round trip would show.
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
        BlankKind::Value => with_unit("0.30"),
        BlankKind::Range => with_unit("0.10 .. 1.50"),
        BlankKind::Tolerance => {
            let tol = b.tolerance_units.first().map(String::as_str).or(unit);
            match (unit, tol) {
                (Some(u), Some(t)) => format!("1.20 {u} ± 0.50 {t}"),
                _ => "1.20 ± 0.50".to_owned(),
            }
        }
        BlankKind::Statistic | BlankKind::Choice => b.choices.first()?.clone(),
        BlankKind::UnitChoice => b.choices.first().or(b.units.first())?.clone(),
        BlankKind::Text => format!("text of {}", c.id),
        BlankKind::DrawingReference => "drawing D-100, figure 1".to_owned(),
        BlankKind::ClauseReference => "5.2.3".to_owned(),
    })
}

/// A filled specification written by `cvgspec new` and the filler, into `dir`.
pub(super) fn filled_spec(dir: &Path) -> String {
    let choices = Choices {
        mode: Some("force-rebalance".into()),
        output: Some("digital".into()),
        schema_path: "cvgspec.schema.json".into(),
    };
    let path = dir.join(FILLED);
    std::fs::write(&path, template::render(&choices, &valid)).unwrap();
    path.to_string_lossy().into_owned()
}

/// The file name of the filled template.
const FILLED: &str = "filled-template.yaml";

/// Renders `spec`. The filled template holds a value of its kind in every blank, not one coherent
/// gyro, so `check --release` finds consistency and testability errors in it that only a draft may
/// carry: it is rendered with `--draft`. The examples are releases and render as they are.
pub(super) fn render_into(spec: &str, out: &Path, extra: &[&str]) -> common::Run {
    let o = out.to_string_lossy().into_owned();
    let mut args = vec!["render", spec, "--out", &o];
    args.extend_from_slice(extra);
    if spec.ends_with(FILLED) && !extra.contains(&"--draft") {
        args.push("--draft");
    }
    common::cvgspec(&args)
}

const FILES: [&str; 7] = [
    "specification.md",
    "specification.html",
    "test-procedure.md",
    "test-procedure.html",
    "compliance-matrix.md",
    "compliance-matrix.html",
    "compliance-matrix.csv",
];

/// The Markdown split at its headings: the clause number of each heading → its text.
pub(super) fn clause_sections(md: &str) -> BTreeMap<String, String> {
    let mut out: BTreeMap<String, String> = BTreeMap::new();
    let mut current = String::new();
    for line in md.lines() {
        if let Some(h) = line.strip_prefix('#') {
            let h = h.trim_start_matches('#').trim();
            let mut words = h.split_whitespace();
            let mut number = words.next().unwrap_or("").to_owned();
            if let Some(letter) = words.next().and_then(|w| w.strip_suffix(')'))
                && letter.len() == 1
            {
                number = format!("{number}.{letter}");
            }
            current = number;
            continue;
        }
        out.entry(current.clone()).or_default().push_str(line);
        out.entry(current.clone()).or_default().push('\n');
    }
    out
}

/// Undoes the Markdown backslash escapes of a printed value.
pub(super) fn unescape(s: &str) -> String {
    let mut out = String::new();
    let mut chars = s.chars();
    while let Some(c) = chars.next() {
        if c == '\\' {
            if let Some(n) = chars.next() {
                out.push(n);
            }
        } else {
            out.push(c);
        }
    }
    out
}

/// The specifications every per-document test runs on: the filled template and every example.
fn specs(dir: &Path) -> Vec<String> {
    let mut v = vec![filled_spec(dir)];
    v.extend(
        common::examples()
            .iter()
            .map(|p| p.to_string_lossy().into_owned()),
    );
    v
}

#[test]
fn every_filled_value_appears_in_its_own_clause() {
    let dir = tempfile::tempdir().unwrap();
    for spec in specs(dir.path()) {
        values_in_sections(&spec, &dir.path().join("values"));
    }
}

#[test]
fn csv_rows_are_the_trace() {
    let dir = tempfile::tempdir().unwrap();
    for spec in specs(dir.path()) {
        csv_is_trace(&spec, &dir.path().join("csv"));
    }
}

/// Snapshots of every document of every example, so a wording change shows in review. The HTML
/// is the Markdown converted plus the page wrapper, so the Markdown and CSV carry the wording.
#[test]
fn example_documents_snapshots() {
    let dir = tempfile::tempdir().unwrap();
    for example in common::examples() {
        let out = dir.path().join("snap");
        let e = example.to_string_lossy().into_owned();
        assert_eq!(render_into(&e, &out, &[]).code, 0);
        let stem = example.file_stem().unwrap().to_string_lossy().into_owned();
        for f in [
            "specification.md",
            "test-procedure.md",
            "compliance-matrix.md",
            "compliance-matrix.csv",
        ] {
            let text = std::fs::read_to_string(out.join(f)).unwrap();
            insta::assert_snapshot!(format!("render__{stem}__{f}"), text);
        }
    }
}

fn values_in_sections(spec: &str, out: &Path) {
    let spec = spec.to_owned();
    let run = render_into(&spec, out, &[]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    for f in FILES {
        assert!(out.join(f).is_file(), "{f} written");
    }
    let bytes = std::fs::read(&spec).unwrap();
    let loaded = cvgspec::spec::load(&spec, &bytes, Default::default());
    let s = loaded.spec.unwrap();
    let spec_md = unescape(&std::fs::read_to_string(out.join("specification.md")).unwrap());
    let proc_md = unescape(&std::fs::read_to_string(out.join("test-procedure.md")).unwrap());
    let spec_sections = clause_sections(&spec_md);
    let proc_sections = clause_sections(&proc_md);
    let mut checked = 0;
    let output = s.text_at("gyro.output").unwrap_or_default().to_owned();
    for f in &s.values {
        // A project parameter ("X.<clause>.<name>") prints inside the clause it serves; the
        // document's own (title, revision, control) and the mode and output in the identification.
        let id = match f.clause.id.strip_prefix("X.") {
            Some(rest) => {
                let serves = rest.rsplit_once('.').map_or("", |(c, _)| c);
                if f.clause.id == "X.5.5.6.output_swing" && output == "digital"
                    || f.clause.id == "X.5.5.6.word_length" && output == "analog"
                {
                    continue;
                }
                serves.to_owned()
            }
            None => f.clause.id.clone(),
        };
        let part_two = id
            .split('.')
            .next()
            .and_then(|n| n.parse::<u32>().ok())
            .is_some_and(|n| n >= 9);
        let sections = if part_two {
            &proc_sections
        } else {
            &spec_sections
        };
        let whole = spec_md.clone();
        let text = if id == "document" || id == "5.1" && f.clause.id.starts_with("X.") {
            &whole
        } else {
            sections
                .get(&id)
                .unwrap_or_else(|| panic!("clause {id} has a section"))
        };
        // The number as written, its sign aside (the documents print a true minus sign), or the
        // writer's text; a choice prints as words, its words appear.
        let digits = |t: &str| t.trim_start_matches(['-', '+']).to_owned();
        let mantissa =
            |n: &cvgspec::quantity::Number| digits(n.text.split(['e', 'E']).next().unwrap_or(""));
        let expected: Vec<String> = match &f.value {
            cvgspec::spec::BlankValue::Quantity(q) => vec![mantissa(&q.number)],
            cvgspec::spec::BlankValue::Range(r) => {
                vec![mantissa(&r.low.number), mantissa(&r.high.number)]
            }
            cvgspec::spec::BlankValue::Tolerance(t) => {
                vec![mantissa(&t.nominal.number), mantissa(&t.plus.number)]
            }
            cvgspec::spec::BlankValue::Statistic(_) => Vec::new(),
            cvgspec::spec::BlankValue::Number(_, t) => vec![digits(t)],
            // Choices print as words; the three that typeset symbols, as written here by hand.
            cvgspec::spec::BlankValue::Text(t) if f.blank.kind == BlankKind::Choice => {
                match t.as_str() {
                    "plus-minus" => vec!["±".to_owned()],
                    "minus-3-db-gain" => vec!["−3 db gain".to_owned()],
                    "minus-90-deg-phase" => vec!["−90° phase".to_owned()],
                    _ => t
                        .split('-')
                        .filter(|w| w.len() > 3)
                        .map(str::to_owned)
                        .collect(),
                }
            }
            cvgspec::spec::BlankValue::Text(t) => {
                vec![t.split_whitespace().collect::<Vec<_>>().join(" ")]
            }
        };
        let flat = text.split_whitespace().collect::<Vec<_>>().join(" ");
        let flat = if f.blank.kind == BlankKind::Choice {
            flat.to_lowercase()
        } else {
            flat
        };
        for value in expected {
            assert!(
                flat.contains(&value),
                "{} {}: `{value}` not in its section:\n{text}",
                f.clause.id,
                f.blank.name
            );
        }
        checked += 1;
    }
    assert!(
        checked > 100,
        "the filled template has many values ({checked})"
    );
    assert!(!spec_md.contains("0.30000000000000004"));
}

fn csv_is_trace(spec: &str, out: &Path) {
    let spec = spec.to_owned();
    assert_eq!(render_into(&spec, out, &[]).code, 0);
    let bytes = std::fs::read(&spec).unwrap();
    let report = check::check(&spec, &bytes, Options::default());
    let trace = serde_json::to_value(&report.trace).unwrap();
    let csv = std::fs::read_to_string(out.join("compliance-matrix.csv")).unwrap();
    let lines: Vec<&str> = csv.split("\r\n").filter(|l| !l.is_empty()).collect();
    assert!(lines[0].starts_with("requirement,title,"));
    let rows = trace.as_array().unwrap();
    assert_eq!(lines.len() - 1, rows.len());
    for (line, row) in lines[1..].iter().zip(rows) {
        let fields = parse_csv_line(line);
        assert_eq!(fields.len(), 12, "{line}");
        assert_eq!(fields[0], row["requirement"].as_str().unwrap());
        let list = |k: &str| -> String {
            row[k]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_str().unwrap())
                .collect::<Vec<_>>()
                .join(" ")
        };
        assert_eq!(fields[4], list("tests"));
        assert_eq!(fields[5], list("procedures"));
        // A specification assigns tests; "verified" belongs to a test report.
        let allowed: &[&str] = match row["status"].as_str().unwrap() {
            "verified" => &["test-assigned", "not-stated"],
            "not-verified" => &["no-test-included", "not-stated"],
            "no-test-method" => &["no-test-method", "not-stated"],
            "not-applicable" => &["not-applicable"],
            other => &[if other == "writer-added" {
                "writer-added"
            } else {
                "?"
            }],
        };
        assert!(allowed.contains(&fields[7].as_str()), "{line}");
        assert!(
            fields[9..].iter().all(String::is_empty),
            "supplier columns empty: {line}"
        );
    }
}

/// RFC 4180 fields of one line (no line breaks inside fields in these rows).
fn parse_csv_line(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    out.push(cur);
    out
}

#[test]
fn html_is_well_formed_escaped_and_deterministic() {
    let dir = tempfile::tempdir().unwrap();
    let spec = filled_spec(dir.path());
    let text = std::fs::read_to_string(&spec).unwrap().replacen(
        "text of 5.1",
        "<script>alert(1)</script>",
        1,
    );
    std::fs::write(&spec, text).unwrap();
    let a = dir.path().join("a");
    let b = dir.path().join("b");
    assert_eq!(render_into(&spec, &a, &[]).code, 0);
    assert_eq!(render_into(&spec, &b, &[]).code, 0);
    for f in FILES {
        assert_eq!(
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
            "{f} is deterministic"
        );
    }
    for f in FILES.iter().filter(|f| f.ends_with(".html")) {
        let html = std::fs::read_to_string(a.join(f)).unwrap();
        assert!(!html.contains("<script"), "{f}: no script element");
        if *f == "specification.html" {
            assert!(
                html.contains("&lt;script&gt;alert(1)&lt;&#x2F;script&gt;")
                    || html.contains("&lt;script&gt;alert(1)&lt;/script&gt;"),
                "the title shows as text"
            );
        }
        assert_eq!(html.matches("<h1").count(), 1, "{f}: one h1");
        assert_balanced(&html, f);
        let mut ids: Vec<&str> = html
            .split(" id=\"")
            .skip(1)
            .map(|s| s.split('"').next().unwrap())
            .collect();
        let n = ids.len();
        ids.sort();
        ids.dedup();
        assert_eq!(ids.len(), n, "{f}: ids unique");
    }
}

/// Every element except the void ones is closed in the order it was opened.
fn assert_balanced(html: &str, name: &str) {
    const VOID: [&str; 5] = ["meta", "br", "hr", "img", "!DOCTYPE"];
    let mut stack: Vec<String> = Vec::new();
    let mut rest = html;
    while let Some(i) = rest.find('<') {
        rest = &rest[i + 1..];
        let end = rest.find('>').expect("tag closes");
        let tag = &rest[..end];
        rest = &rest[end + 1..];
        if let Some(closing) = tag.strip_prefix('/') {
            let open = stack.pop();
            assert_eq!(open.as_deref(), Some(closing), "{name}: </{closing}>");
        } else {
            let t = tag.split([' ', '/']).next().unwrap();
            if !VOID.contains(&t) && !tag.ends_with('/') {
                stack.push(t.to_owned());
            }
        }
    }
    assert!(stack.is_empty(), "{name}: unclosed {stack:?}");
}

#[test]
fn empty_blanks_are_refused_unless_draft() {
    let dir = tempfile::tempdir().unwrap();
    let choices = Choices {
        mode: Some("open-loop".into()),
        output: Some("analog".into()),
        schema_path: "cvgspec.schema.json".into(),
    };
    let spec = dir.path().join("empty.yaml");
    std::fs::write(&spec, template::render(&choices, &|_, _| None)).unwrap();
    let s = spec.to_string_lossy().into_owned();
    let out = dir.path().join("out");
    let run = render_into(&s, &out, &[]);
    assert_eq!(run.code, 1);
    assert!(run.stderr.contains("schema/empty-blank"), "{}", run.stderr);
    assert!(
        !out.exists() || std::fs::read_dir(&out).unwrap().next().is_none(),
        "nothing written"
    );
    let run = render_into(&s, &out, &["--draft"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let bytes = std::fs::read(&spec).unwrap();
    let release = check::check(
        &s,
        &bytes,
        Options {
            release: true,
            ..Options::default()
        },
    );
    let refused = release
        .diagnostics
        .iter()
        .filter(|d| d.code == "schema/empty-blank")
        .count();
    let md = std::fs::read_to_string(out.join("specification.md")).unwrap();
    let proc_md = std::fs::read_to_string(out.join("test-procedure.md")).unwrap();
    let shown = md.matches("to be filled:").count() + proc_md.matches("to be filled:").count();
    assert_eq!(
        shown, refused,
        "one placeholder per blank a release refuses"
    );
    assert!(
        run.stderr
            .contains(&format!("draft: {shown} empty blank(s)")),
        "{}",
        run.stderr
    );
    assert!(
        md.contains("\\[to be filled: positive limit, clause 5.3.1\\]"),
        "placeholder names the clause"
    );
}

#[test]
fn a_template_naming_a_missing_value_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let spec = filled_spec(dir.path());
    let templates = dir.path().join("t");
    std::fs::create_dir(&templates).unwrap();
    std::fs::write(templates.join("document.html.j2"), "{{ no_such_value }}\n").unwrap();
    let out = dir.path().join("out");
    let t = templates.to_string_lossy().into_owned();
    let run = render_into(&spec, &out, &["--templates", &t]);
    assert_eq!(run.code, 2);
    assert!(run.stderr.contains("document.html.j2"), "{}", run.stderr);
    assert!(!out.join("specification.md").exists(), "no partial set");
    std::fs::write(
        templates.join("document.html.j2"),
        "<title>{{ title }}</title>{{ body }}\n",
    )
    .unwrap();
    assert_eq!(
        render_into(&spec, &out, &["--templates", &t, "--format", "html"]).code,
        0
    );
    let html = std::fs::read_to_string(out.join("compliance-matrix.html")).unwrap();
    assert!(
        html.starts_with("<title>text of X.document.title: compliance matrix</title><section"),
        "{html}"
    );
}

/// 8.3: the specification prints the model equation form `Spec::equation_form` gives (the one check
/// and eval use): an incremental-angle output takes the whole-angle form even in force-rebalance
/// mode, a digital output the digital form.
#[test]
fn model_equation_form_is_the_one_check_and_eval_use() {
    let dir = tempfile::tempdir().unwrap();
    let example = common::root().join("examples/tactical-mems-digital.yaml");
    let digital = std::fs::read_to_string(&example).unwrap();
    assert!(
        digital.contains("\n  output: digital\n"),
        "the example is digital"
    );
    let incremental = digital.replacen(
        "\n  output: digital\n",
        "\n  output: incremental-angle\n",
        1,
    );
    for (name, text, form) in [
        ("digital", &digital, "digital"),
        ("incremental", &incremental, "whole-angle"),
    ] {
        let path = dir.path().join(format!("{name}.yaml"));
        std::fs::write(&path, text).unwrap();
        let loaded = cvgspec::spec::load(name, text.as_bytes(), Default::default());
        let spec = loaded.spec.unwrap();
        assert_eq!(spec.equation_form().map(|f| f.output.as_str()), Some(form));
        let out = dir.path().join(name);
        // A draft: an incremental-angle output needs the Figure 2 wave shape the digital example
        // leaves empty, which this test of 8.3 does not fill.
        let run = render_into(
            &path.to_string_lossy(),
            &out,
            &["--format", "md", "--draft"],
        );
        assert_eq!(run.code, 0, "{}", run.stderr);
        let md = unescape(&std::fs::read_to_string(out.join("specification.md")).unwrap());
        let section = &clause_sections(&md)["8.3"];
        let words = if form == "whole-angle" {
            "whole angle"
        } else {
            form
        };
        assert!(
            section.contains(&format!("follows the {words} form")),
            "{name}: {section}"
        );
    }
}

/// The HTML of one example, so a change to the page (its wrapper, contents, CSS or the Markdown
/// conversion) shows in review beside the structure tests above.
#[test]
fn example_html_snapshots() {
    let dir = tempfile::tempdir().unwrap();
    let example = common::root().join("examples/tactical-mems-digital.yaml");
    let out = dir.path().join("html");
    let run = render_into(&example.to_string_lossy(), &out, &["--format", "html"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    for f in [
        "specification.html",
        "test-procedure.html",
        "compliance-matrix.html",
    ] {
        let text = std::fs::read_to_string(out.join(f)).unwrap();
        insta::assert_snapshot!(format!("render__tactical-mems-digital__{f}"), text);
    }
}

/// Several specifications in one run: each one's documents go to DIR/<file stem>/, byte for byte
/// what a run of that specification alone writes; one specification with errors stops the whole set.
#[test]
fn several_specifications_render_into_one_folder_each() {
    let dir = tempfile::tempdir().unwrap();
    let all = dir.path().join("all");
    let examples = common::examples();
    let paths: Vec<String> = examples
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    let mut args = vec!["render".to_owned()];
    args.extend(paths.iter().cloned());
    args.extend(["--out".to_owned(), all.to_string_lossy().into_owned()]);
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let run = common::cvgspec(&refs);
    assert_eq!(run.code, 0, "{}", run.stderr);
    for p in &examples {
        let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
        let alone = dir.path().join(format!("alone-{stem}"));
        let one = common::cvgspec(&[
            "render",
            &p.to_string_lossy(),
            "--out",
            &alone.to_string_lossy(),
        ]);
        assert_eq!(one.code, 0, "{}", one.stderr);
        let mut names: Vec<String> = std::fs::read_dir(&alone)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(names.len(), 7);
        for name in names {
            assert_eq!(
                std::fs::read(all.join(&stem).join(&name)).unwrap(),
                std::fs::read(alone.join(&name)).unwrap(),
                "{stem}/{name}"
            );
        }
    }
    // A specification with errors among them: exit 1 and nothing written.
    let bad = dir.path().join("bad.yaml");
    std::fs::write(&bad, "document: [\n").unwrap();
    let none = dir.path().join("none");
    let run = common::cvgspec(&[
        "render",
        &paths[0],
        &bad.to_string_lossy(),
        "--out",
        &none.to_string_lossy(),
    ]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(
        run.stderr.contains("nothing was rendered"),
        "{}",
        run.stderr
    );
    assert!(!none.exists(), "no partial set");
    // Two specifications with the same file name would share a folder: refused.
    let run = common::cvgspec(&[
        "render",
        &paths[0],
        &paths[0],
        "--out",
        &none.to_string_lossy(),
    ]);
    assert_eq!(run.code, 2, "{}", run.stderr);
}
