//! The registry of diagnostic codes: each code's family, default severity and what it means. Codes
//! are stable: tools and CI configurations match on them.

use crate::diagnostic::{Diagnostic, Severity};
use crate::spec::Spec;
use crate::standard::Part;

/// One rule.
#[derive(Clone, Copy, Debug)]
pub struct Rule {
    /// The stable code.
    pub code: &'static str,
    /// Its default severity.
    pub severity: Severity,
    /// The clauses it enforces ("" where it is about the file format).
    pub clauses: &'static str,
    /// What it finds, in one line.
    pub summary: &'static str,
}

const fn rule(
    code: &'static str,
    severity: Severity,
    clauses: &'static str,
    summary: &'static str,
) -> Rule {
    Rule {
        code,
        severity,
        clauses,
        summary,
    }
}

use Severity::{Error, Warning};

/// Every code cvgspec emits.
pub const RULES: &[Rule] = &[
    rule("yaml/syntax", Error, "", "the file is not well-formed YAML"),
    rule("yaml/not-utf8", Error, "", "the file is not UTF-8 text"),
    rule(
        "yaml/empty-document",
        Error,
        "",
        "the file holds no YAML document",
    ),
    rule(
        "yaml/too-large",
        Error,
        "",
        "the file exceeds the loader's size limit",
    ),
    rule(
        "yaml/budget",
        Error,
        "",
        "nesting, node count or alias expansion exceeds the loader's budget",
    ),
    rule(
        "yaml/duplicate-key",
        Error,
        "",
        "a mapping has the same key twice",
    ),
    rule(
        "yaml/multiple-documents",
        Error,
        "",
        "the file holds more than one YAML document",
    ),
    rule(
        "schema/not-a-mapping",
        Error,
        "",
        "the document is not a mapping of sections",
    ),
    rule(
        "schema/unknown-key",
        Error,
        "",
        "a key that is no clause, blank or reserved key at its place",
    ),
    rule(
        "schema/missing-key",
        Error,
        "5.2.3",
        "a writer-added item lacks a required field",
    ),
    rule(
        "schema/wrong-type",
        Error,
        "",
        "a value of the wrong kind (a list where a mapping belongs, text where a value belongs)",
    ),
    rule(
        "schema/bad-choice",
        Error,
        "",
        "a value that is not one of the blank's alternatives",
    ),
    rule(
        "schema/not-in-standard-list",
        Warning,
        "",
        "a statistic or choice outside the standard's alternatives, accepted where the standard leaves the list open",
    ),
    rule(
        "schema/computed-blank",
        Warning,
        "",
        "a clause cross-reference written by hand; cvgspec fills these from the trace",
    ),
    rule(
        "schema/not-applicable-without-reason",
        Error,
        "",
        "a clause marked not applicable without a reason",
    ),
    rule(
        "schema/empty-blank",
        Error,
        "",
        "with --release: an empty blank of an included, applicable clause",
    ),
    rule(
        "unit/unknown",
        Error,
        "",
        "a unit cvgspec does not know (with a did-you-mean)",
    ),
    rule(
        "unit/missing",
        Error,
        "",
        "a number without the unit its blank needs",
    ),
    rule(
        "unit/wrong-dimension",
        Error,
        "",
        "a unit of the wrong kind for its blank",
    ),
    rule(
        "unit/not-in-standard-list",
        Warning,
        "",
        "a unit of the right kind that the standard does not list for this blank",
    ),
    rule("unit/not-finite", Error, "", "NaN or infinity"),
    rule(
        "unit/reversed-range",
        Error,
        "",
        "a range whose low end exceeds its high end",
    ),
    rule(
        "unit/negative-tolerance",
        Error,
        "",
        "a tolerance below zero",
    ),
    rule(
        "unit/syntax",
        Error,
        "",
        "a value that cannot be read as a quantity, range or tolerance",
    ),
    rule(
        "trace/test-without-requirement",
        Error,
        "6.6",
        "an included test that verifies no stated requirement",
    ),
    rule(
        "trace/unknown-link",
        Error,
        "",
        "a `verifies:` link to something that is not a requirement",
    ),
    rule(
        "trace/link-to-test",
        Error,
        "",
        "a `verifies:` link to a test",
    ),
    rule(
        "trace/self-link",
        Error,
        "",
        "an item that lists itself in `verifies:`",
    ),
    rule(
        "trace/duplicate-id",
        Error,
        "",
        "a writer-added id used twice or equal to a clause number",
    ),
    rule(
        "trace/unlinked-test",
        Error,
        "6.6",
        "a writer-added test without `verifies:`",
    ),
    rule(
        "trace/requirement-not-verified",
        Warning,
        "Annex C",
        "a stated requirement that no included test verifies",
    ),
    rule(
        "trace/not-in-acceptance-class",
        Warning,
        "6.2.1",
        "a usual acceptance test that is not in the acceptance class",
    ),
    rule(
        "consistency/resonator-run-down",
        Error,
        "5.3.8, 5.3.12.1, 12.14, B.7",
        "a run-down time longer than the stated Q and drive frequency allow (a warning when the 12.14 threshold is assumed)",
    ),
    rule(
        "consistency/resonator-bandwidth",
        Error,
        "5.3.11, 5.3.12, B.25",
        "an open-loop bandwidth beyond what the stated split and damping give",
    ),
];

/// The rule of a code.
pub fn rule_of(code: &str) -> Option<&'static Rule> {
    RULES.iter().find(|r| r.code == code)
}

/// `--release`: every empty blank of an included, applicable clause is an error. The project
/// parameters under `project` are the exception: the standard asks for none of them, and each only
/// serves the checks that need it (a word length means nothing to an analog gyro).
pub fn empty_blanks(spec: &Spec) -> Vec<Diagnostic> {
    spec.empty
        .iter()
        .filter(|e| !(e.clause.part == Part::Project && e.path.starts_with("project.")))
        .filter(|e| {
            crate::spec::layout::clause_at(&e.path)
                .and_then(|c| spec.clauses.get(&c.id))
                .is_none_or(|n| n.applicable)
        })
        .map(|e| {
            let units = if e.blank.units.is_empty() {
                String::new()
            } else {
                format!(" [{}]", e.blank.units.join(", "))
            };
            Diagnostic::error(
                "schema/empty-blank",
                format!(
                    "{} {}: {}{} is empty; a release fills every blank of an included clause (or marks the clause `applicable: false` with a reason)",
                    e.clause.id, e.clause.title, e.blank.name, units
                ),
            )
            .clauses([e.clause.id.clone()])
            .at(e.path.clone(), e.location)
        })
        .collect()
}
