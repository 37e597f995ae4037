//! The IEEE 1431-2004 catalog: counts from the standard, agreement with the clause-id fixtures read
//! from the seed text, internal consistency, and the JSON contract of `cvgspec catalog`.

use std::collections::BTreeSet;
use std::process::Command;

use cvgspec::quantity::{Dimension, Unit};
use cvgspec::standard::{BlankKind, ClauseRole, Part, catalog, parent_id};

fn fixture(name: &str) -> Vec<String> {
    let path = format!(
        "{}/tests/fixtures/standard_ids/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{path}: {e}"))
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(str::to_string)
        .collect()
}

/// Sort key of a clause id: numeric segments numerically, lettered items after them.
fn id_key(id: &str) -> Vec<(u8, u32, String)> {
    id.split('.')
        .map(|s| match s.parse::<u32>() {
            Ok(n) => (0, n, String::new()),
            Err(_) => (1, 0, s.to_string()),
        })
        .collect()
}

fn is_numbered(id: &str) -> bool {
    id.split('.').all(|s| s.parse::<u32>().is_ok())
}

fn ids_of(part: Part) -> Vec<String> {
    catalog()
        .clauses
        .iter()
        .filter(|c| c.part == part)
        .map(|c| c.id.clone())
        .collect()
}

fn run(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_cvgspec"))
        .args(args)
        .output()
        .expect("run cvgspec");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).expect("utf-8 output"),
    )
}

// ---- counts given by the standard itself (issue 2 §1) ----

#[test]
fn clause_5_has_104_numbered_entries_and_19_lettered_items() {
    let in_5: Vec<_> = catalog()
        .clauses
        .iter()
        .filter(|c| c.id == "5" || c.id.starts_with("5."))
        .collect();
    assert_eq!(in_5.iter().filter(|c| is_numbered(&c.id)).count(), 104);
    let lettered: Vec<_> = in_5.iter().filter(|c| !is_numbered(&c.id)).collect();
    assert_eq!(lettered.len(), 19);
    assert_eq!(lettered.first().map(|c| c.id.as_str()), Some("5.3.3.1.2.a"));
    assert_eq!(lettered.last().map(|c| c.id.as_str()), Some("5.3.3.2.f"));
}

#[test]
fn clause_6_6_has_77_test_methods() {
    let methods: Vec<_> = catalog()
        .clauses
        .iter()
        .filter(|c| c.role == ClauseRole::TestMethod)
        .collect();
    assert_eq!(methods.len(), 77);
    assert!(methods.iter().all(|c| c.id.starts_with("6.6.")));
}

#[test]
fn clause_12_has_19_procedures() {
    let procs: Vec<_> = catalog()
        .clauses
        .iter()
        .filter(|c| c.id.starts_with("12.") && c.id.matches('.').count() == 1)
        .map(|c| c.id.as_str())
        .collect();
    assert_eq!(procs.len(), 19);
    assert_eq!(procs.last(), Some(&"12.19"));
}

#[test]
fn annex_c_has_102_rows_16_not_applicable() {
    let rows = &catalog().compliance;
    assert_eq!(rows.len(), 102);
    assert_eq!(rows.iter().filter(|r| r.tests.is_empty()).count(), 16);
}

#[test]
fn acceptance_list_model_forms_and_test_classes() {
    let cat = catalog();
    assert_eq!(cat.acceptance_tests.len(), 13);
    assert_eq!(cat.model_forms.len(), 5);
    let outputs: Vec<_> = cat.model_forms.iter().map(|m| m.output.as_str()).collect();
    assert_eq!(
        outputs,
        [
            "analog",
            "digital",
            "frequency",
            "ratiometric",
            "whole-angle"
        ]
    );
    let classes: Vec<_> = cat.test_classes.iter().map(|t| t.id.as_str()).collect();
    assert_eq!(
        classes,
        ["acceptance", "sample", "qualification", "reliability"]
    );
    for t in &cat.test_classes {
        assert!(cat.clause(&t.clause).is_some(), "{}", t.clause);
    }
}

// ---- the fixtures read from the seed text ----

#[test]
fn part_i_matches_fixture() {
    let mut ids = ids_of(Part::I);
    ids.sort_by_key(|i| id_key(i));
    assert_eq!(ids, fixture("part1.txt"));
}

#[test]
fn test_methods_match_fixture() {
    let methods: Vec<String> = catalog()
        .clauses
        .iter()
        .filter(|c| c.role == ClauseRole::TestMethod)
        .map(|c| c.id.clone())
        .collect();
    assert_eq!(methods, fixture("test_methods.txt"));
}

#[test]
fn part_ii_matches_fixture() {
    assert_eq!(ids_of(Part::II), fixture("part2.txt"));
}

#[test]
fn annex_c_matches_fixture() {
    let printed: Vec<String> = catalog()
        .compliance
        .iter()
        .map(|r| format!("{}\t{}", r.requirement, r.tests.join(",")))
        .collect();
    assert_eq!(printed, fixture("annex_c.txt"));
}

// ---- internal consistency ----

#[test]
fn clauses_are_in_document_order_with_unique_ids_and_existing_parents() {
    let cat = catalog();
    let mut seen = BTreeSet::new();
    for c in &cat.clauses {
        assert!(seen.insert(c.id.as_str()), "duplicate id {}", c.id);
        if let Some(p) = parent_id(&c.id) {
            assert!(seen.contains(p), "parent of {} missing or later", c.id);
        }
        assert!(!c.title.is_empty() && !c.summary.is_empty(), "{}", c.id);
    }
    let order = |part: Part| {
        let ids = ids_of(part);
        let mut sorted = ids.clone();
        sorted.sort_by_key(|i| id_key(i));
        assert_eq!(ids, sorted, "{part:?} out of order");
    };
    order(Part::I);
    order(Part::II);
    let parts: Vec<Part> = cat.clauses.iter().map(|c| c.part).collect();
    let mut sorted = parts.clone();
    sorted.sort_by_key(|p| match p {
        Part::I => 0,
        Part::II => 1,
        Part::Project => 2,
    });
    assert_eq!(parts, sorted, "parts out of order");
}

#[test]
fn paths_are_unique_well_formed_and_below_their_clause() {
    let cat = catalog();
    let well_formed = |p: &str| {
        p.split('.').all(|s| {
            !s.is_empty()
                && (s.chars().all(|c| c.is_ascii_digit())
                    || (s.starts_with(|c: char| c.is_ascii_lowercase())
                        && s.chars()
                            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')))
        })
    };
    let sections = [
        "document",
        "gyro",
        "documents",
        "requirements",
        "quality",
        "tests",
        "delivery",
        "notes",
        "conditions",
        "project",
    ];
    let reserved = ["applicable", "reason", "classes", "verifies", "remarks"];
    let mut paths = BTreeSet::new();
    for c in &cat.clauses {
        if let Some(p) = &c.path {
            assert!(well_formed(p), "{p}");
            assert!(paths.insert(p.clone()), "duplicate path {p}");
        }
        for b in &c.blanks {
            assert!(well_formed(&b.path), "{}", b.path);
            assert!(paths.insert(b.path.clone()), "duplicate path {}", b.path);
            let top = b.path.split('.').next().unwrap_or_default();
            assert!(sections.contains(&top), "{} outside the sections", b.path);
            assert!(
                !b.path.split('.').any(|s| reserved.contains(&s)),
                "{} uses a reserved key",
                b.path
            );
            match &c.path {
                Some(node) => assert!(b.path.starts_with(&format!("{node}.")), "{}", b.path),
                // A Part II procedure clause's blanks sit under the node of a test it carries out.
                None if c.part == Part::II && c.id.starts_with("12") => {
                    let under_a_test = cat.clauses.iter().any(|t| {
                        t.role == ClauseRole::TestMethod
                            && t.path
                                .as_ref()
                                .is_some_and(|n| b.path.starts_with(&format!("{n}.")))
                    });
                    assert!(under_a_test, "{} is under no test node", b.path);
                }
                None => {}
            }
        }
    }
    // A subclause's node lies below the node of an enclosing clause: nested as the standard nests,
    // or one level flatter where that reads better (5.3.1 is requirements.input_rate_limits, not
    // requirements.performance.input_rate_limits). A subclause may open a section of its own
    // (5.1 is `gyro`, 6.6 is `tests`).
    for c in &cat.clauses {
        let (Some(p), Some(parent)) = (&c.path, parent_id(&c.id)) else {
            continue;
        };
        if !p.contains('.') {
            assert!(sections.contains(&p.as_str()), "{p}");
            continue;
        }
        let mut anc = Some(parent);
        let mut below = false;
        while let Some(a) = anc {
            if let Some(ap) = cat.clause(a).and_then(|x| x.path.as_ref()) {
                below |= p.starts_with(&format!("{ap}."));
            }
            anc = parent_id(a);
        }
        assert!(below, "{} at {p} is below no enclosing clause's node", c.id);
    }
}

#[test]
fn blanks_are_well_described() {
    for c in &catalog().clauses {
        for b in &c.blanks {
            let quantity = matches!(
                b.kind,
                BlankKind::Value | BlankKind::Range | BlankKind::Tolerance
            );
            if !quantity {
                assert!(b.units.is_empty() && !b.open_unit, "{}", b.path);
            }
            if b.kind == BlankKind::Tolerance {
                assert!(
                    !b.units.is_empty() && !b.tolerance_units.is_empty(),
                    "{}",
                    b.path
                );
            } else {
                assert!(
                    b.tolerance_units.is_empty() && !b.open_tolerance_unit,
                    "{}",
                    b.path
                );
            }
            if matches!(
                b.kind,
                BlankKind::Statistic | BlankKind::Choice | BlankKind::UnitChoice
            ) {
                assert!(!b.choices.is_empty(), "{}", b.path);
                for ch in &b.choices {
                    assert!(
                        ch.chars()
                            .all(|x| x.is_ascii_lowercase() || x.is_ascii_digit() || x == '-'),
                        "choice {ch} of {} is not kebab-case",
                        b.path
                    );
                }
            } else {
                assert!(b.choices.is_empty() && !b.open_choice, "{}", b.path);
            }
            for u in b.units.iter().chain(&b.tolerance_units) {
                assert!(u.is_ascii() && !u.contains(' '), "unit {u} of {}", b.path);
            }
        }
    }
}

#[test]
fn every_test_method_has_a_clause_12_procedure_and_annex_c_is_derived() {
    let cat = catalog();
    for c in cat
        .clauses
        .iter()
        .filter(|c| c.role == ClauseRole::TestMethod)
    {
        let p = cat
            .procedure_of(&c.id)
            .unwrap_or_else(|| panic!("{} has no procedure", c.id));
        assert!(p.id.starts_with("12.") && p.part == Part::II, "{}", c.id);
        assert!(c.path.as_deref().is_some_and(|n| n.starts_with("tests.")));
    }
    for c in &cat.clauses {
        assert_eq!(
            c.procedure.is_some(),
            c.role == ClauseRole::TestMethod,
            "{}",
            c.id
        );
    }
    for r in &cat.compliance {
        let req = cat.clause(&r.requirement).expect("requirement exists");
        assert!(r.requirement == "5" || r.requirement.starts_with("5."));
        assert_eq!(req.part, Part::I);
        assert_eq!(r.tests.len(), r.procedures.len());
        for (t, p) in r.tests.iter().zip(&r.procedures) {
            let test = cat.clause(t).expect("Annex C test exists");
            assert_eq!(test.role, ClauseRole::TestMethod, "{t}");
            assert_eq!(test.procedure.as_ref(), Some(p));
        }
    }
    for t in &cat.acceptance_tests {
        assert_eq!(cat.clause(t).map(|c| c.role), Some(ClauseRole::TestMethod));
    }
    // The trace needs a node to find each requirement in a specification.
    for r in &cat.compliance {
        let c = cat.clause(&r.requirement).expect("requirement");
        assert!(c.path.is_some(), "{} has no node", c.id);
    }
}

#[test]
fn procedure_mapping_follows_the_standard() {
    let cat = catalog();
    let proc = |t: &str| cat.procedure_of(t).map(|c| c.id.as_str());
    // 6.6.N <-> 12.N at the top level.
    for n in 1..=19 {
        assert_eq!(proc(&format!("6.6.{n}")), Some(format!("12.{n}").as_str()));
    }
    // Below it, linearity and asymmetry cross over (see notes).
    assert_eq!(proc("6.6.9.2.1"), Some("12.9.4.2.2"));
    assert_eq!(proc("6.6.9.2.2"), Some("12.9.4.2.1"));
    // Every environmental test uses the 12.17 outline.
    for c in cat.clauses.iter().filter(|c| c.id.starts_with("6.6.17.")) {
        assert_eq!(c.procedure.as_deref(), Some("12.17"), "{}", c.id);
    }
    // 12.2.4 ESD has no 6.6 entry.
    assert_eq!(cat.tests_of("12.2.4").count(), 0);
    let row = cat.compliance_for("5.5.10").expect("row");
    assert_eq!(row.tests, ["6.6.16.1", "6.6.17.15"]);
    assert_eq!(row.procedures, ["12.16.1", "12.17"]);
    assert_eq!(
        cat.compliance_for("5.8.2").map(|r| r.tests.clone()),
        Some(vec!["6.6.19".to_string()])
    );
}

#[test]
fn every_test_method_verifies_a_requirement_through_annex_c_or_the_trace_links() {
    // 6.6: no test method without a clause-5 requirement. A series counts through its subtests;
    // only 6.6.17.19 ("Other") is left to a writer-added requirement (see notes).
    let cat = catalog();
    let verified: BTreeSet<&str> = cat
        .clauses
        .iter()
        .filter(|c| c.part == Part::I)
        .flat_map(|c| cat.tests_for(&c.id))
        .collect();
    let unverified: Vec<&str> = cat
        .clauses
        .iter()
        .filter(|c| c.role == ClauseRole::TestMethod)
        .filter(|c| {
            let below = format!("{}.", c.id);
            !verified.iter().any(|v| *v == c.id || v.starts_with(&below))
        })
        .map(|c| c.id.as_str())
        .collect();
    assert_eq!(unverified, ["6.6.17.19"]);
    for l in &cat.trace_links {
        assert!(cat.notes.iter().any(|n| n.clauses.first() == Some(&l.note)));
        let tests: Vec<&str> = cat.tests_for(&l.requirement).collect();
        assert!(l.tests.iter().all(|t| tests.contains(&t.as_str())));
    }
    assert_eq!(
        cat.tests_for("5.6.4.4").collect::<Vec<_>>(),
        ["6.6.9.3.1", "6.6.17.1"]
    );
}

#[test]
fn shared_procedure_blanks_are_expanded_under_each_test() {
    let cat = catalog();
    let outline = cat.clause("12.17.1.4").expect("12.17.1.4");
    let envs: Vec<_> = cat
        .clauses
        .iter()
        .filter(|c| c.id.starts_with("6.6.17."))
        .collect();
    assert_eq!(outline.blanks.len(), envs.len());
    for e in envs {
        let path = format!(
            "{}.results.requirement",
            e.path.as_deref().unwrap_or_default()
        );
        let (c, b) = cat.blank_by_path(&path).expect("expanded blank");
        assert_eq!(c.id, "12.17.1.4");
        assert_eq!(b.kind, BlankKind::ClauseReference);
    }
    // A procedure-specific results blank sits under the test it serves.
    let (c, _) = cat
        .blank_by_path("tests.scale_factor_series.errors.asymmetry.results.requirement")
        .expect("asymmetry results");
    assert_eq!(c.id, "12.9.4.2.2");
    let (c, _) = cat
        .blank_by_path("tests.input_rate_limits.setup.rate_limits_clause")
        .expect("12.10.3 blank");
    assert_eq!(c.id, "12.10.3");
}

#[test]
fn queries_find_clauses_blanks_and_children() {
    let cat = catalog();
    let c = cat
        .by_path("requirements.input_rate_limits")
        .expect("5.3.1");
    assert_eq!(
        (c.id.as_str(), c.title.as_str()),
        ("5.3.1", "Input rate limits")
    );
    let (c, b) = cat
        .blank_by_path("requirements.input_rate_limits.ranges.0.positive")
        .expect("blank");
    assert_eq!(c.id, "5.3.1");
    assert_eq!(b.units, ["deg/s", "rad/s"]);
    let (_, sf) = cat
        .blank_by_path("requirements.scale_factor.ranges.0.nominal")
        .expect("5.3.2 blank");
    assert_eq!(sf.kind, BlankKind::Tolerance);
    assert_eq!(sf.tolerance_units, ["ppm", "%"]);
    assert!(sf.open_unit && sf.open_tolerance_unit);
    let children: Vec<_> = cat.children("5.3.3.2").map(|c| c.id.as_str()).collect();
    assert_eq!(
        children,
        [
            "5.3.3.2.a",
            "5.3.3.2.b",
            "5.3.3.2.c",
            "5.3.3.2.d",
            "5.3.3.2.e",
            "5.3.3.2.f"
        ]
    );
    assert!(cat.clause("5.3.13").is_none());
    assert!(cat.compliance_for("6.6.1").is_none());
}

#[test]
fn project_part_is_marked_and_separate() {
    let cat = catalog();
    let project: Vec<_> = cat
        .clauses
        .iter()
        .filter(|c| c.part == Part::Project)
        .collect();
    assert!(!project.is_empty());
    for c in &project {
        assert!(c.id.starts_with("X."), "{}", c.id);
        assert_eq!(c.role, ClauseRole::Project);
        // One blank each, but the document control: the revision record, approvals, markings.
        let control = [
            "X.document.revisions",
            "X.document.approvals",
            "X.document.export_control",
        ];
        if !control.contains(&c.id.as_str()) {
            assert_eq!(c.blanks.len(), 1, "{}", c.id);
        }
    }
    for c in cat.clauses.iter().filter(|c| c.part != Part::Project) {
        assert!(!c.id.starts_with("X."), "{}", c.id);
    }
    for id in [
        "X.5.3.11.bandwidth",
        "X.5.5.6.word_length",
        "X.5.5.6.output_swing",
        "X.5.5.6.data_rate",
        "X.11.latitude",
        "X.11.table_rate_accuracy",
        "X.5.1.quality_factor",
    ] {
        assert!(cat.clause(id).is_some(), "{id}");
    }
    let (c, mode) = cat.blank_by_path("gyro.mode").expect("gyro.mode");
    assert_eq!(c.part, Part::Project);
    assert_eq!(
        mode.choices,
        ["open-loop", "force-rebalance", "whole-angle"]
    );
    let (_, output) = cat.blank_by_path("gyro.output").expect("gyro.output");
    assert_eq!(
        output.choices,
        [
            "analog",
            "digital",
            "frequency",
            "ratiometric",
            "incremental-angle"
        ]
    );
}

#[test]
fn notes_name_existing_clauses_and_cover_the_known_contradictions() {
    let cat = catalog();
    for n in &cat.notes {
        assert!(!n.clauses.is_empty() && !n.issue.is_empty() && !n.resolution.is_empty());
        for c in &n.clauses {
            assert!(cat.clause(c).is_some(), "note names unknown clause {c}");
        }
    }
    let has = |c: &[&str]| {
        cat.notes
            .iter()
            .any(|n| c.iter().all(|x| n.clauses.iter().any(|y| y == x)))
    };
    assert!(has(&["5.8.2", "6.6.19"]));
    assert!(has(&["6.2.1", "6.6.10"]));
    assert!(has(&["12.2.4", "5.5.11", "6.6.17.15"]));
    assert!(has(&["5.3.2.1.1", "6.6.9.2.1"]));
    assert!(has(&["5.3.2.2.1", "12.9.4.3.1"]));
    assert!(has(&["12.12.4.1", "8.3"]));
}

#[test]
fn every_unit_parses_to_a_dimension_of_its_blank() {
    for c in &catalog().clauses {
        for b in &c.blanks {
            assert_eq!(b.units.is_empty(), b.dimensions.is_empty(), "{}", b.path);
            for u in &b.units {
                assert!(
                    b.dimensions.iter().any(|&d| Unit::parse_for(u, d).is_ok()),
                    "unit {u} of {} has none of the blank's dimensions",
                    b.path
                );
            }
            for u in &b.tolerance_units {
                // A tolerance is in the nominal's dimension or relative to it (ppm, %).
                let ok = b
                    .dimensions
                    .iter()
                    .chain([&Dimension::DIMENSIONLESS])
                    .any(|&d| Unit::parse_for(u, d).is_ok());
                assert!(ok, "tolerance unit {u} of {}", b.path);
            }
        }
    }
}

#[test]
fn blank_dimensions_are_the_quantities_of_the_standard() {
    let cat = catalog();
    let dims = |path: &str| cat.blank_by_path(path).expect(path).1.dimensions.clone();
    assert_eq!(
        dims("requirements.input_rate_limits.ranges.0.positive"),
        [Dimension::ANGULAR_RATE]
    );
    // "[g, ____]" of 5.4.4 is the gram, not gravity.
    assert_eq!(
        dims("requirements.mechanical.weight.value"),
        [Dimension::MASS]
    );
    assert_eq!(
        dims("requirements.environmental.environments.mechanical_shock.levels.0.peak"),
        [Dimension::ACCELERATION]
    );
    assert_eq!(
        dims("requirements.drift_rate.random.angle_random_walk.limit"),
        [Dimension::ANGLE_RANDOM_WALK]
    );
    assert_eq!(
        dims("requirements.drift_rate.random.rate_random_walk.limit"),
        [Dimension::RATE_RANDOM_WALK]
    );
    assert_eq!(
        dims("requirements.operating_temperature.value"),
        [Dimension::TEMPERATURE]
    );
    // The scale factor's dimension depends on the output type: one per 8.3 form.
    assert_eq!(dims("requirements.scale_factor.ranges.0.nominal").len(), 4);
}

#[test]
fn model_forms_turn_the_output_into_an_angular_rate() {
    for m in &catalog().model_forms {
        let s0 = Unit::parse(&m.s0_unit).expect("S0 unit");
        let out = Unit::parse(&m.output_unit).expect("output unit");
        assert_eq!(
            s0.dimension().checked_mul(out.dimension()),
            Some(Dimension::ANGULAR_RATE),
            "{}",
            m.output
        );
    }
}

// ---- the command line ----

#[test]
fn json_output_is_the_catalog_contract() {
    let (code, out) = run(&["catalog", "--format", "json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).expect("valid JSON");
    assert_eq!(v["standard"], "IEEE 1431-2004");
    // Exactly the library's catalog, nothing lost or invented on the way out.
    assert_eq!(v, serde_json::to_value(catalog()).expect("serialize"));
    let clauses = v["clauses"].as_array().expect("clauses");
    let c531 = clauses.iter().find(|c| c["id"] == "5.3.1").expect("5.3.1");
    assert_eq!(c531["title"], "Input rate limits");
    assert_eq!(c531["part"], "I");
    assert_eq!(c531["path"], "requirements.input_rate_limits");
    let b = &c531["blanks"][0];
    assert_eq!(b["name"], "positive limit");
    assert_eq!(b["kind"], "value");
    assert_eq!(b["units"], serde_json::json!(["deg/s", "rad/s"]));
    assert_eq!(b["open_unit"], false);
    assert_eq!(
        b["path"],
        "requirements.input_rate_limits.ranges.0.positive"
    );
    for c in clauses {
        assert!(matches!(c["part"].as_str(), Some("I" | "II" | "project")));
        assert!(c["path"].is_string() || c["path"].is_null());
    }
    let row = v["compliance"]
        .as_array()
        .expect("compliance")
        .iter()
        .find(|r| r["requirement"] == "5.5.10")
        .expect("5.5.10");
    assert_eq!(row["tests"], serde_json::json!(["6.6.16.1", "6.6.17.15"]));
    assert_eq!(row["procedures"], serde_json::json!(["12.16.1", "12.17"]));
    let na = v["compliance"]
        .as_array()
        .expect("compliance")
        .iter()
        .find(|r| r["requirement"] == "5.8.1")
        .expect("5.8.1");
    assert_eq!(na["tests"], serde_json::json!([]));
    assert_eq!(na["procedures"], serde_json::json!([]));
}

#[test]
fn notes_json_output() {
    let (code, out) = run(&["catalog", "--notes", "--format", "json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).expect("valid JSON");
    let notes = v["notes"].as_array().expect("notes");
    assert_eq!(notes.len(), catalog().notes.len());
    for n in notes {
        assert!(n["clauses"].is_array() && n["issue"].is_string() && n["resolution"].is_string());
    }
    assert_eq!(v.as_object().map(|o| o.len()), Some(1));
}

#[test]
fn human_notes_snapshot() {
    let (code, out) = run(&["catalog", "--notes"]);
    assert_eq!(code, 0);
    insta::assert_snapshot!("catalog_notes", out);
}

#[test]
fn human_outline_snapshot() {
    // The whole catalog as a reviewer reads it: any change to the data shows in review.
    let (code, out) = run(&["catalog"]);
    assert_eq!(code, 0);
    insta::assert_snapshot!("catalog_outline", out);
}

#[test]
fn human_outline_lists_clauses_blanks_and_annex_c() {
    let (code, out) = run(&["catalog"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("IEEE 1431-2004\n"));
    assert!(out.contains("5.3.1 Input rate limits  [requirements.input_rate_limits]"));
    assert!(out.contains(
        "positive limit (value; [deg/s, rad/s]) requirements.input_rate_limits.ranges.0.positive"
    ));
    assert!(out.contains(
        "6.6.9.2.1 Asymmetry  [tests.scale_factor_series.errors.asymmetry]  -> 12.9.4.2.2"
    ));
    assert!(out.contains("  5.5.10  6.6.16.1, 6.6.17.15  (12.16.1, 12.17)"));
    assert!(out.contains("  5.8.1  N/A"));
    assert!(out.contains("Project parameters (not part of the standard)"));
}

#[test]
fn bad_arguments_exit_2() {
    let (code, _) = run(&["catalog", "--format", "xml"]);
    assert_eq!(code, 2);
}

/// Every clause of Part I with blanks has a sentence, and only Part I clauses have one; it names
/// each blank of its clause exactly once, so a rendered requirement shows every value the writer
/// filled and none twice.
#[test]
fn every_sentence_names_each_blank_of_its_clause_once() {
    use cvgspec::standard::SentencePart;
    fn count(parts: &[SentencePart], counts: &mut Vec<usize>) {
        for p in parts {
            match p {
                SentencePart::Blank(i) => counts[*i] += 1,
                SentencePart::Optional(g) | SentencePart::Alternative { parts: g, .. } => {
                    count(g, counts)
                }
                SentencePart::Text(_) => {}
            }
        }
    }
    let cat = catalog();
    for c in &cat.clauses {
        // Part I clauses with blanks have a sentence; so do the four without blanks whose
        // requirement carries a "shall" of its own (5.2.1, 6.2.1, 6.2.2.3, 6.2.2.4).
        let shall_without_blanks = ["5.2.1", "6.2.1", "6.2.2.3", "6.2.2.4"];
        assert_eq!(
            c.sentence.is_some(),
            c.part == Part::I
                && (!c.blanks.is_empty() || shall_without_blanks.contains(&c.id.as_str())),
            "{}: a sentence exactly for the Part I clauses with blanks or a shall",
            c.id
        );
        let Some(s) = &c.sentence else { continue };
        assert_eq!(c.part, Part::I, "{}", c.id);
        let mut counts = vec![0; c.blanks.len()];
        count(&s.parts, &mut counts);
        for (b, n) in c.blanks.iter().zip(&counts) {
            assert_eq!(*n, 1, "{}: blank \"{}\" named {n} times", c.id, b.name);
        }
    }
}
