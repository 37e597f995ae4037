//! `check --format sarif` and `--format junit` against their published structure: SARIF 2.1.0's
//! required properties (OASIS SARIF 2.1.0, §3.13 sarifLog, §3.14 run, §3.18 tool, §3.19 driver,
//! §3.27 result, §3.49 reportingDescriptor) and the JUnit XML layout CI servers read (testsuites >
//! testsuite > testcase > failure/skipped/system-out), parsed by a small well-formedness checker.

use std::collections::BTreeMap;

use serde_json::Value;

use super::common::cvgspec;

/// A specification with a file-level finding (unknown key), a requirement finding (reversed range,
/// tied to 5.3.3.1.2.e), a verified requirement (5.3.1 by 6.6.10) and a markup character in a value.
const SPEC: &str = "requirements:
  input_rate_limits:
    ranges:
      - positive: 490 deg/s
        negative: 490 deg/s
  drift_rate:
    environmental:
      temperature_hysteresis:
        range: 85 degC .. -40 degC
tests:
  input_rate_limits:
    classes: [acceptance]
widgets: \"<&>\"
";

fn run(format: &str, extra: &[&str]) -> (i32, String) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("spec.yaml");
    std::fs::write(&path, SPEC).unwrap();
    let p = path.to_string_lossy().into_owned();
    let mut args = vec!["check", "--format", format];
    args.extend_from_slice(extra);
    args.push(&p);
    let r = cvgspec(&args);
    (r.code, r.stdout)
}

fn json_codes() -> Vec<(String, usize, usize)> {
    let (_, out) = run("json", &[]);
    let v: Value = serde_json::from_str(&out).unwrap();
    v["files"][0]["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| {
            (
                d["code"].as_str().unwrap().to_owned(),
                d["line"].as_u64().unwrap_or(1) as usize,
                d["column"].as_u64().unwrap_or(1) as usize,
            )
        })
        .collect()
}

#[test]
fn sarif_has_the_required_structure_and_one_result_per_diagnostic() {
    let (code, out) = run("sarif", &[]);
    assert_eq!(code, 1, "the findings still fail the run");
    let log: Value = serde_json::from_str(&out).expect("SARIF is JSON");
    assert_eq!(log["version"], "2.1.0");
    assert!(log["$schema"].as_str().unwrap().contains("sarif-2.1.0"));
    let runs = log["runs"].as_array().expect("runs is an array");
    assert_eq!(runs.len(), 1);
    let driver = &runs[0]["tool"]["driver"];
    assert_eq!(driver["name"], "cvgspec");
    let rules = driver["rules"].as_array().unwrap();
    assert_eq!(rules.len(), cvgspec::check::rules::RULES.len());
    for (r, reg) in rules.iter().zip(cvgspec::check::rules::RULES) {
        assert_eq!(r["id"], reg.code);
        assert!(!r["shortDescription"]["text"].as_str().unwrap().is_empty());
        assert!(r["properties"]["clauses"].is_array());
        let level = r["defaultConfiguration"]["level"].as_str().unwrap();
        assert!(["error", "warning", "note"].contains(&level));
    }
    let unverified = rules
        .iter()
        .find(|r| r["id"] == "trace/test-without-requirement")
        .unwrap();
    assert_eq!(unverified["properties"]["clauses"][0], "6.6");

    let results = runs[0]["results"].as_array().unwrap();
    let expected = json_codes();
    assert_eq!(results.len(), expected.len(), "one result per diagnostic");
    for (res, (code, line, column)) in results.iter().zip(&expected) {
        // 3.27.9 message: text is required.
        assert!(!res["message"]["text"].as_str().unwrap().is_empty());
        assert_eq!(res["ruleId"], code.as_str());
        let i = res["ruleIndex"].as_u64().unwrap() as usize;
        assert_eq!(rules[i]["id"], code.as_str());
        assert!(["error", "warning", "note"].contains(&res["level"].as_str().unwrap()));
        let loc = &res["locations"][0]["physicalLocation"];
        let uri = loc["artifactLocation"]["uri"].as_str().unwrap();
        assert!(
            uri.starts_with("file:///") && uri.ends_with("spec.yaml"),
            "{uri}"
        );
        // 3.30.5: startLine and startColumn are 1-based.
        assert_eq!(loc["region"]["startLine"].as_u64().unwrap() as usize, *line);
        assert_eq!(
            loc["region"]["startColumn"].as_u64().unwrap() as usize,
            *column
        );
    }
    let reversed = results
        .iter()
        .find(|r| r["ruleId"] == "unit/reversed-range")
        .expect("the reversed range is a result");
    assert_eq!(reversed["level"], "error");
    assert_eq!(
        reversed["locations"][0]["physicalLocation"]["region"]["startLine"],
        9
    );
}

/// One parsed XML element.
#[derive(Debug)]
struct Element {
    name: String,
    attrs: BTreeMap<String, String>,
    children: Vec<Element>,
    text: String,
}

/// A strict parser for the subset of XML 1.0 a JUnit report uses: the declaration, elements,
/// attributes in double quotes, text, the five predefined entities. It fails on unbalanced or
/// mismatched tags, a raw `<` or `&` in text, and an unknown entity.
fn parse_xml(s: &str) -> Element {
    let s = s
        .strip_prefix("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n")
        .expect("XML declaration");
    let mut pos = 0;
    let root = element(s, &mut pos);
    assert!(s[pos..].trim().is_empty(), "content after the root element");
    root
}

fn unescape(t: &str) -> String {
    let mut out = String::new();
    let mut rest = t;
    while let Some(i) = rest.find(['&', '<', '>']) {
        out.push_str(&rest[..i]);
        assert_ne!(&rest[i..i + 1], "<", "raw < in text: {t}");
        if &rest[i..i + 1] == ">" {
            out.push('>');
            rest = &rest[i + 1..];
            continue;
        }
        let end = rest[i..].find(';').expect("entity ends with ;") + i;
        out.push(match &rest[i..=end] {
            "&amp;" => '&',
            "&lt;" => '<',
            "&gt;" => '>',
            "&quot;" => '"',
            "&apos;" => '\'',
            e => panic!("unknown entity {e}"),
        });
        rest = &rest[end + 1..];
    }
    out.push_str(rest);
    out
}

fn element(s: &str, pos: &mut usize) -> Element {
    while s[*pos..].starts_with(char::is_whitespace) {
        *pos += 1;
    }
    assert!(s[*pos..].starts_with('<'), "element expected at {pos}");
    let end = s[*pos..].find('>').expect("tag ends") + *pos;
    let tag = &s[*pos + 1..end];
    let self_closing = tag.ends_with('/');
    let tag = tag.trim_end_matches('/');
    let (name, mut attrs_text) = tag.split_once(' ').unwrap_or((tag, ""));
    let mut attrs = BTreeMap::new();
    while !attrs_text.trim().is_empty() {
        let t = attrs_text.trim_start();
        let (key, rest) = t.split_once("=\"").expect("attribute key=\"value\"");
        let close = rest.find('"').expect("attribute value ends");
        let old = attrs.insert(key.to_owned(), unescape(&rest[..close]));
        assert!(old.is_none(), "duplicate attribute {key}");
        attrs_text = &rest[close + 1..];
    }
    *pos = end + 1;
    let mut e = Element {
        name: name.to_owned(),
        attrs,
        children: Vec::new(),
        text: String::new(),
    };
    if self_closing {
        return e;
    }
    loop {
        let next = s[*pos..].find('<').expect("closing tag") + *pos;
        e.text.push_str(&unescape(&s[*pos..next]));
        *pos = next;
        if s[*pos..].starts_with("</") {
            let close = s[*pos..].find('>').unwrap() + *pos;
            assert_eq!(&s[*pos + 2..close], e.name, "mismatched closing tag");
            *pos = close + 1;
            return e;
        }
        e.children.push(element(s, pos));
    }
}

fn count(e: &Element, attr: &str) -> usize {
    e.attrs[attr].parse().unwrap()
}

#[test]
fn junit_has_suites_cases_and_failures_where_the_findings_are() {
    let (code, out) = run("junit", &[]);
    assert_eq!(code, 1);
    let root = parse_xml(&out);
    assert_eq!(root.name, "testsuites");
    assert_eq!(root.children.len(), 1, "one testsuite per file");
    let suite = &root.children[0];
    assert_eq!(suite.name, "testsuite");
    assert!(suite.attrs["name"].ends_with("spec.yaml"));
    let cases = &suite.children;
    assert!(cases.iter().all(|c| c.name == "testcase"));
    assert_eq!(count(suite, "tests"), cases.len());
    assert_eq!(count(&root, "tests"), cases.len());
    let failed: Vec<&Element> = cases
        .iter()
        .filter(|c| c.children.iter().any(|x| x.name == "failure"))
        .collect();
    assert_eq!(count(suite, "failures"), failed.len());
    assert_eq!(count(&root, "failures"), failed.len());

    // The unknown key is tied to no requirement: it fails "load and schema", with the text intact.
    let load = &cases[0];
    assert_eq!(load.attrs["name"], "load and schema");
    let f = load.children.iter().find(|x| x.name == "failure").unwrap();
    assert_eq!(f.attrs["type"], "schema/unknown-key");
    assert!(f.text.contains("widgets"), "{}", f.text);

    // One case per row of the JSON trace, in order.
    let (_, json) = run("json", &[]);
    let v: Value = serde_json::from_str(&json).unwrap();
    let trace = v["files"][0]["trace"].as_array().unwrap();
    assert_eq!(cases.len(), trace.len() + 1);
    for (c, t) in cases[1..].iter().zip(trace) {
        assert!(
            c.attrs["name"].starts_with(t["requirement"].as_str().unwrap()),
            "{} vs {}",
            c.attrs["name"],
            t["requirement"]
        );
    }
    // The reversed range fails its requirement's case; the verified 5.3.1 passes with no children.
    let hysteresis = cases
        .iter()
        .find(|c| c.attrs["name"].starts_with("5.3.3.1.2.e "))
        .unwrap();
    let f = hysteresis
        .children
        .iter()
        .find(|x| x.name == "failure")
        .unwrap();
    assert!(f.text.contains("unit/reversed-range"), "{}", f.text);
    let rate = cases
        .iter()
        .find(|c| c.attrs["name"].starts_with("5.3.1 "))
        .unwrap();
    assert!(rate.children.is_empty(), "{rate:?}");
    // Warnings are listed but do not fail a case without --deny warnings.
    let drift = cases
        .iter()
        .find(|c| c.attrs["name"].starts_with("5.3.3 "))
        .unwrap();
    assert!(drift.children.iter().all(|x| x.name == "system-out"));
    assert!(
        drift.children[0]
            .text
            .contains("trace/requirement-not-verified")
    );

    // --deny warnings fails the same case, as it fails the run.
    let (_, denied) = run("junit", &["--deny", "warnings"]);
    let root = parse_xml(&denied);
    let drift = root.children[0]
        .children
        .iter()
        .find(|c| c.attrs["name"].starts_with("5.3.3 "))
        .unwrap();
    assert!(drift.children.iter().any(|x| x.name == "failure"));
}

#[test]
fn xml_checker_refuses_malformed_text() {
    for bad in [
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a><b></a>",
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a>x < y</a>",
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a>&nbsp;</a>",
    ] {
        assert!(
            std::panic::catch_unwind(|| parse_xml(bad)).is_err(),
            "{bad}"
        );
    }
}
