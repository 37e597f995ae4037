//! Annex C traceability: the compliance matrix of a specification and the rules that keep it whole.
//!
//! Each stated requirement is traced to the included tests that verify it (the test methods Annex C
//! maps it to, plus explicit `verifies:` links); each included test must verify a stated requirement
//! (6.6 lists no test method without a clause 5 requirement).

use std::collections::{HashMap, HashSet};
use std::sync::OnceLock;

use serde::Serialize;

use crate::diagnostic::{Diagnostic, Location};
use crate::spec::{Spec, Verification};
use crate::standard::{Clause, catalog};
use crate::suggest;

/// How a requirement stands in the matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// At least one included test verifies it.
    Verified,
    /// Annex C names test methods for it, but none is included.
    NotVerified,
    /// Annex C has no test method for it (an N/A row).
    NoTestMethod,
    /// The writer marked it not applicable.
    NotApplicable,
    /// The writer added it beyond the standard.
    WriterAdded,
    /// The writer states it is verified by analysis or inspection, so it needs no test.
    NoTestNeeded,
}

impl Status {
    /// The words shown in documents.
    pub fn words(self) -> &'static str {
        match self {
            Status::Verified => "verified",
            Status::NotVerified => "not verified",
            Status::NoTestMethod => "no test method",
            Status::NotApplicable => "not applicable",
            Status::WriterAdded => "writer-added",
            Status::NoTestNeeded => "no test needed",
        }
    }
}

/// One row of the compliance matrix.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TraceEntry {
    /// The requirement's clause (or the writer's id).
    pub requirement: String,
    /// Its title.
    #[serde(skip)]
    pub title: String,
    /// How it stands.
    pub status: Status,
    /// The included tests that verify it (6.6 ids or writer ids).
    pub tests: Vec<String>,
    /// The clause 12 procedures of those tests.
    pub procedures: Vec<String>,
    /// The test classes those tests run in.
    #[serde(skip)]
    pub classes: Vec<String>,
    /// The writer's reason, for a requirement not applicable.
    #[serde(skip)]
    pub reason: Option<String>,
}

/// A test included in the document.
struct IncludedTest<'a> {
    id: String,
    procedure: Option<String>,
    verifies: Vec<String>,
    classes: Vec<String>,
    path: &'a str,
    location: Location,
}

/// Derives the compliance matrix of a document and the traceability findings.
pub fn trace(spec: &Spec) -> (Vec<TraceEntry>, Vec<Diagnostic>) {
    let mut diags = Vec::new();
    let ids = WriterIds::of(spec);
    let tests = included_tests(spec, &ids, &mut diags);
    let verifiers = verifiers(&tests);
    let verifying_tests = |requirement: &str| -> Vec<&IncludedTest> {
        verifiers
            .get(requirement)
            .map_or_else(Vec::new, |v| v.iter().map(|&i| &tests[i]).collect())
    };
    let mut entries = Vec::new();
    for (requirement, methods) in requirement_methods() {
        let requirement = *requirement;
        let Some(node) = spec.clauses.get(requirement) else {
            continue;
        };
        let title = node.clause.title.clone();
        if !node.applicable {
            entries.push(TraceEntry {
                requirement: requirement.to_owned(),
                title,
                status: Status::NotApplicable,
                tests: Vec::new(),
                procedures: Vec::new(),
                classes: Vec::new(),
                reason: node.reason.clone(),
            });
            continue;
        }
        let verifying = verifying_tests(requirement);
        let status = if !verifying.is_empty() {
            Status::Verified
        } else if methods.is_empty() {
            Status::NoTestMethod
        } else if verified_otherwise(spec, requirement).is_some() {
            Status::NoTestNeeded
        } else {
            diags.push(
                Diagnostic::warning(
                    "trace/requirement-not-verified",
                    format!(
                        "{requirement} {title} is stated but no included test verifies it; Annex C names {}",
                        methods.join(", ")
                    ),
                )
                .clauses(std::iter::once(requirement).chain(methods.iter().copied()))
                .at(node.path.clone(), node.location),
            );
            Status::NotVerified
        };
        entries.push(entry(requirement.to_owned(), title, status, &verifying));
    }
    for req in &spec.additions.requirements {
        let verifying = verifying_tests(&req.id);
        if verifying.is_empty() {
            diags.push(
                Diagnostic::warning(
                    "trace/requirement-not-verified",
                    format!(
                        "writer-added requirement `{}` ({}) is verified by no test; add a test with `verifies: [{}]`",
                        req.id, req.title, req.id
                    ),
                )
                .at(req.path.clone(), req.location),
            );
        }
        entries.push(entry(
            req.id.clone(),
            req.title.clone(),
            Status::WriterAdded,
            &verifying,
        ));
    }
    test_rules(spec, &ids, &tests, &mut diags);
    (entries, diags)
}

fn entry(
    requirement: String,
    title: String,
    status: Status,
    verifying: &[&IncludedTest],
) -> TraceEntry {
    let mut tests: Vec<String> = verifying.iter().map(|t| t.id.clone()).collect();
    tests.dedup();
    let mut procedures: Vec<String> = Vec::new();
    let mut classes: Vec<String> = Vec::new();
    for t in verifying {
        if let Some(p) = &t.procedure
            && !procedures.contains(p)
        {
            procedures.push(p.clone());
        }
        for c in &t.classes {
            if !classes.contains(c) {
                classes.push(c.clone());
            }
        }
    }
    TraceEntry {
        requirement,
        title,
        status,
        tests,
        procedures,
        classes,
        reason: None,
    }
}

/// How the writer says a requirement is verified where it is not by test: the `verification` of
/// its qualified values, where at least one says analysis or inspection and none says test or
/// demonstration. Such a requirement needs no test.
pub fn verified_otherwise(spec: &Spec, requirement: &str) -> Option<Verification> {
    let mut found = None;
    for f in spec
        .values
        .iter()
        .filter(|f| row_owner(&f.clause.id) == Some(requirement))
    {
        match f.verification() {
            Some(v @ (Verification::Analysis | Verification::Inspection)) => {
                found.get_or_insert(v);
            }
            Some(Verification::Test | Verification::Demonstration) => return None,
            None => {}
        }
    }
    found
}

/// The matrix row a clause's values belong to: its own, or that of the nearest enclosing clause
/// that has one (an Annex C row or a trace link).
pub fn row_owner(id: &str) -> Option<&'static str> {
    static ROWS: OnceLock<HashSet<&'static str>> = OnceLock::new();
    let rows = ROWS.get_or_init(|| requirement_methods().iter().map(|(r, _)| *r).collect());
    let mut cur = Some(id);
    while let Some(c) = cur {
        if let Some(r) = rows.get(c) {
            return Some(r);
        }
        cur = crate::standard::parent_id(c);
    }
    None
}

/// The writer's ids, by id: what check_link and the 6.6 rule ask of every link, answered by a
/// lookup rather than a scan of the additions (a scan per link made the check quadratic).
struct WriterIds<'s> {
    requirements: HashSet<&'s str>,
    tests: HashSet<&'s str>,
}

impl<'s> WriterIds<'s> {
    fn of(spec: &'s Spec) -> WriterIds<'s> {
        let adds = &spec.additions;
        WriterIds {
            requirements: adds.requirements.iter().map(|r| r.id.as_str()).collect(),
            tests: adds.tests.iter().map(|t| t.id.as_str()).collect(),
        }
    }
}

/// For each requirement id, the positions of the included tests that verify it, ascending and each
/// test once.
fn verifiers<'t>(tests: &'t [IncludedTest]) -> HashMap<&'t str, Vec<usize>> {
    let mut map: HashMap<&str, Vec<usize>> = HashMap::new();
    for (i, t) in tests.iter().enumerate() {
        for r in &t.verifies {
            let v = map.entry(r.as_str()).or_default();
            if v.last() != Some(&i) {
                v.push(i);
            }
        }
    }
    map
}

/// The tests of a document with the requirements each verifies (Annex C plus `verifies:`).
fn included_tests<'a>(
    spec: &'a Spec,
    ids: &WriterIds,
    diags: &mut Vec<Diagnostic>,
) -> Vec<IncludedTest<'a>> {
    let cat = catalog();
    let mut out = Vec::new();
    for node in spec.clauses.values() {
        if !node.applicable || node.clause.procedure.is_none() {
            continue;
        }
        // A test carries out its own Annex C rows and, as a part of its series, those of the test
        // methods it lies under (6.6.11.3.1 angle random walk is part of 6.6.11.3 random drift, which
        // Annex C maps 5.3.3.2 to).
        let mut verifies: Vec<String> = requirement_methods()
            .iter()
            .filter(|(_, methods)| methods.iter().any(|t| is_same_or_below(&node.clause.id, t)))
            .map(|(r, _)| (*r).to_owned())
            .collect();
        for l in &node.verifies {
            check_link(spec, ids, &node.clause.id, l, diags);
            verifies.push(l.target.clone());
        }
        out.push(IncludedTest {
            id: node.clause.id.clone(),
            procedure: node.clause.procedure.clone(),
            verifies,
            classes: node.classes.iter().map(|(c, _)| c.clone()).collect(),
            path: &node.path,
            location: node.location,
        });
    }
    let mut seen: HashSet<&str> = HashSet::new();
    let added_reqs = &spec.additions.requirements;
    for r in added_reqs {
        if !seen.insert(&r.id) || cat.clause(&r.id).is_some() {
            diags.push(duplicate(&r.id, &r.path, r.location));
        }
    }
    for t in &spec.additions.tests {
        if !seen.insert(&t.id) || cat.clause(&t.id).is_some() {
            diags.push(duplicate(&t.id, &t.path, t.location));
        }
        for l in &t.verifies {
            check_link(spec, ids, &t.id, l, diags);
        }
        for (c, loc) in &t.classes {
            if !cat.test_classes.iter().any(|k| &k.id == c) {
                diags.push(
                    Diagnostic::error(
                        "schema/bad-choice",
                        format!(
                            "test class \"{c}\" of `{}` is not one of 6.1's classes ({})",
                            t.id,
                            class_ids().join(", ")
                        ),
                    )
                    .clauses(["6.1"])
                    .at(format!("{}.classes", t.path), *loc),
                );
            }
        }
        out.push(IncludedTest {
            id: t.id.clone(),
            procedure: None,
            verifies: t.verifies.iter().map(|l| l.target.clone()).collect(),
            classes: t.classes.iter().map(|(c, _)| c.clone()).collect(),
            path: &t.path,
            location: t.location,
        });
    }
    out
}

/// Every requirement the matrix can hold, in catalog order: the Annex C rows and the requirements
/// the catalog's trace links add (lettered items and the documented resolutions), each with the
/// test methods that verify it. Built once: a scan of the catalog per included test was most of the
/// time of a trace.
fn requirement_methods() -> &'static [(&'static str, Vec<&'static str>)] {
    static METHODS: OnceLock<Vec<(&'static str, Vec<&'static str>)>> = OnceLock::new();
    METHODS.get_or_init(|| {
        let cat = catalog();
        cat.clauses
            .iter()
            .filter(|c| {
                cat.compliance_for(&c.id).is_some()
                    || cat.trace_links.iter().any(|l| l.requirement == c.id)
            })
            .map(|c| (c.id.as_str(), cat.tests_for(&c.id).collect()))
            .collect()
    })
}

/// Whether clause `id` is `ancestor` or numbered below it ("6.6.11.3.1" is below "6.6.11.3").
fn is_same_or_below(id: &str, ancestor: &str) -> bool {
    id == ancestor
        || id
            .strip_prefix(ancestor)
            .is_some_and(|rest| rest.starts_with('.'))
}

fn class_ids() -> Vec<&'static str> {
    catalog()
        .test_classes
        .iter()
        .map(|c| c.id.as_str())
        .collect()
}

fn duplicate(id: &str, path: &str, location: Location) -> Diagnostic {
    Diagnostic::error(
        "trace/duplicate-id",
        format!("the id `{id}` is already used (by a clause of the standard or another writer-added item); ids must be unique"),
    )
    .at(path, location)
}

/// A `verifies:` target must be a requirement: a clause 5 clause of the standard or a writer-added
/// requirement, not a test and not something unknown.
fn check_link(
    spec: &Spec,
    ids: &WriterIds,
    owner: &str,
    link: &crate::spec::Link,
    diags: &mut Vec<Diagnostic>,
) {
    let cat = catalog();
    let t = link.target.as_str();
    let is_added_req = ids.requirements.contains(t);
    let is_added_test = ids.tests.contains(t);
    let std_clause = cat.clause(t);
    let ok = is_added_req || std_clause.is_some_and(is_requirement);
    if ok {
        return;
    }
    let d = if is_added_test || std_clause.is_some_and(|c| c.procedure.is_some()) {
        Diagnostic::error(
            "trace/link-to-test",
            format!("`{owner}` verifies `{t}`, which is a test; `verifies:` names requirements"),
        )
    } else if let Some(c) = std_clause {
        Diagnostic::error(
            "trace/unknown-link",
            format!(
                "`{owner}` verifies {t} {}, which is not a clause 5 requirement",
                c.title
            ),
        )
    } else {
        let mut candidates: Vec<&str> = spec
            .additions
            .requirements
            .iter()
            .map(|r| r.id.as_str())
            .collect();
        candidates.extend(cat.compliance.iter().map(|r| r.requirement.as_str()));
        let hint = suggest::closest(t, candidates)
            .map(|s| format!("; did you mean `{s}`?"))
            .unwrap_or_default();
        Diagnostic::error(
            "trace/unknown-link",
            format!(
                "`{owner}` verifies `{t}`, which is neither a clause of the standard nor a writer-added requirement{hint}"
            ),
        )
    };
    diags.push(d.at(link.path.clone(), link.location));
}

/// A clause 5 requirement (a Part I clause numbered 5.x or one of its lettered items).
fn is_requirement(c: &Clause) -> bool {
    c.id.starts_with("5.") && c.procedure.is_none()
}

/// 6.6: each included test must verify an included requirement; 6.2.1: the usual acceptance tests
/// should run in the acceptance class.
fn test_rules(spec: &Spec, ids: &WriterIds, tests: &[IncludedTest], diags: &mut Vec<Diagnostic>) {
    let cat = catalog();
    let stated = |id: &str| spec.includes(id) || ids.requirements.contains(id);
    for t in tests {
        let is_standard = cat.clause(&t.id).is_some();
        if is_standard && has_included_child(spec, &t.id) {
            // A test series whose tests below it are included: those tests answer for their own
            // requirements, and the series node is their container (6.6.16 holds 6.6.16.1 and
            // 6.6.16.2 whether or not 5.3.10 is stated).
            continue;
        }
        if !t.verifies.iter().any(|r| stated(r)) {
            let mut d = Diagnostic::error(
                "trace/test-without-requirement",
                if t.verifies.is_empty() {
                    format!(
                        "test {} is included but Annex C maps no requirement to it and it has no `verifies:`; 6.6 allows no test without a clause 5 requirement",
                        t.id
                    )
                } else {
                    format!(
                        "test {} is included but none of the requirements it verifies ({}) is stated and applicable; 6.6 allows no test without a clause 5 requirement",
                        t.id,
                        t.verifies.join(", ")
                    )
                },
            )
            .clauses(["6.6".to_owned(), t.id.clone()])
            .at(t.path, t.location);
            if let Some(p) = &t.procedure {
                d = d.clauses([p.clone()]);
            }
            diags.push(d);
        }
        if is_standard
            && cat.acceptance_tests.contains(&t.id)
            && !t.classes.iter().any(|c| c == "acceptance")
        {
            diags.push(
                Diagnostic::warning(
                    "trace/not-in-acceptance-class",
                    format!(
                        "test {} is one of the usual acceptance tests of 6.2.1 but is not in the acceptance class",
                        t.id
                    ),
                )
                .clauses(["6.2.1".to_owned(), t.id.clone()])
                .at(t.path, t.location),
            );
        }
    }
}

/// Whether an applicable clause numbered below `id` is present: the clause map is ordered by id, so
/// those clauses ("6.6.16.1", "6.6.16.2" below "6.6.16") are the keys that follow "6.6.16.".
fn has_included_child(spec: &Spec, id: &str) -> bool {
    let prefix = format!("{id}.");
    spec.clauses
        .range::<str, _>((
            std::ops::Bound::Included(prefix.as_str()),
            std::ops::Bound::Unbounded,
        ))
        .take_while(|(k, _)| k.starts_with(&prefix))
        .any(|(_, n)| n.applicable)
}
