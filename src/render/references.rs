//! The "clause ___" blanks of Part II, filled with what each one asks for (`references.yaml`): the
//! requirement a results subclause judges, the clause that states a setup's conditions. Only leaf
//! clauses are named; a target the writer marked not applicable prints as such with the clause to
//! see, and a target the specification does not state says so, never an empty or a parent clause.

use super::model::{self, Inline, Ref};
use super::sections::capital;
use crate::spec::Spec;
use crate::standard::{Clause, Reference, ReferenceTarget, ReferenceTo, catalog, parent_id};

/// How the document stands on one clause a reference names.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Standing {
    /// The document states it and it applies.
    Stated,
    /// The writer (or an enclosing clause) marked it not applicable.
    NotApplicable,
    /// The document says nothing of it.
    NotStated,
}

/// One resolved target: the clause as printed with its link and how the document stands on it.
#[derive(Clone, Debug, PartialEq)]
pub struct Resolved {
    /// The link to the clause ("5.3.3.1.1 b)" links to 5.3.3.1.1).
    pub reference: Ref,
    /// How the document stands on it.
    pub standing: Standing,
}

/// The targets of one blank in this document. `serving` is the environmental test method a
/// 12.17 outline blank belongs to (its Annex C rows are the targets).
pub fn resolve(spec: &Spec, reference: &Reference, serving: Option<&Clause>) -> Vec<Resolved> {
    let targets: Vec<ReferenceTo> = match reference.target {
        ReferenceTarget::EnvironmentRequirement => serving
            .map(|t| annex_rows(&t.id))
            .unwrap_or_default()
            .into_iter()
            .map(|clause| ReferenceTo {
                clause,
                item: String::new(),
                keys: Vec::new(),
            })
            .collect(),
        _ => reference.refers_to.clone(),
    };
    targets
        .iter()
        .map(|t| Resolved {
            reference: Ref {
                text: t.number(),
                ..model::clause_ref(&t.clause)
            },
            standing: standing(spec, t),
        })
        .collect()
}

/// The leaf Annex C rows of a test method, with the trace's links for it: the requirements mapped
/// to it that no other row of it encloses (5.6.4.15 rather than 5.6.4).
fn annex_rows(test: &str) -> Vec<String> {
    let rows: Vec<&str> = catalog()
        .compliance
        .iter()
        .filter(|r| r.tests.iter().any(|t| t == test))
        .map(|r| r.requirement.as_str())
        .collect();
    let links = catalog()
        .trace_links
        .iter()
        .filter(|l| l.tests.iter().any(|t| t == test))
        .map(|l| l.requirement.as_str());
    let rows: Vec<&str> = rows.into_iter().chain(links).collect();
    rows.iter()
        .filter(|r| {
            !rows
                .iter()
                .any(|o| o != *r && o.starts_with(&format!("{r}.")))
        })
        .map(|r| (*r).to_owned())
        .collect()
}

/// Whether the document states the target, marks it not applicable, or says nothing of it.
pub fn standing(spec: &Spec, t: &ReferenceTo) -> Standing {
    let mut cur = Some(t.clause.as_str());
    while let Some(id) = cur {
        if spec.clauses.get(id).is_some_and(|n| !n.applicable) {
            return Standing::NotApplicable;
        }
        cur = parent_id(id);
    }
    let node = catalog()
        .clause(&t.clause)
        .and_then(|c| c.path.clone())
        .unwrap_or_default();
    let prefix = format!("{node}.");
    let within = format!("{}.", t.clause);
    let key_is = |rel: &str, k: &str| {
        rel.strip_prefix(k)
            .is_some_and(|rest| rest.is_empty() || rest.starts_with('.'))
    };
    let filled = spec.values.iter().any(|f| {
        (f.clause.id == t.clause || f.clause.id.starts_with(&within))
            && (t.keys.is_empty()
                || f.path
                    .strip_prefix(&prefix)
                    .is_some_and(|rel| t.keys.iter().any(|k| key_is(rel, k))))
    });
    let node_only = t.keys.is_empty()
        && spec
            .clauses
            .get(t.clause.as_str())
            .is_some_and(|n| n.applicable);
    if filled || node_only {
        Standing::Stated
    } else {
        Standing::NotStated
    }
}

/// The targets that decide the sentence: the stated ones, else the not-applicable ones, else all;
/// with how they stand.
fn decisive(resolved: &[Resolved]) -> (Standing, Vec<Inline>) {
    for standing in [Standing::Stated, Standing::NotApplicable] {
        let these: Vec<&Resolved> = resolved.iter().filter(|r| r.standing == standing).collect();
        if !these.is_empty() {
            return (
                standing,
                list(these.iter().map(|r| Inline::Ref(r.reference.clone()))),
            );
        }
    }
    (
        Standing::NotStated,
        list(resolved.iter().map(|r| Inline::Ref(r.reference.clone()))),
    )
}

/// The targets of a reference as they stand in a procedure step: the clauses that decide it, and
/// after them, where the document does not state them, that it does not.
pub fn targets(resolved: &[Resolved]) -> Vec<Inline> {
    if resolved.is_empty() {
        return vec![Inline::text("no clause of this specification")];
    }
    let (standing, mut refs) = decisive(resolved);
    match standing {
        Standing::Stated => {}
        Standing::NotApplicable => refs.push(Inline::text(" (not applicable)")),
        Standing::NotStated => {
            refs.push(Inline::text(" (which this specification does not state)"))
        }
    }
    refs
}

/// Items joined as "a", "a and b", "a, b and c".
pub fn list(items: impl Iterator<Item = Inline>) -> Vec<Inline> {
    let items: Vec<Inline> = items.collect();
    let mut out = Vec::new();
    let n = items.len();
    for (i, item) in items.into_iter().enumerate() {
        if i > 0 {
            out.push(Inline::text(if i + 1 == n { " and " } else { ", " }));
        }
        out.push(item);
    }
    out
}

/// The sentence a reference blank prints, in this project's words, with the targets in place:
/// what the blank asks for when the document states it, that it does not apply (with the clause
/// to see) when the writer marked it so, that the specification does not state it otherwise.
/// `name` leads the sentence where a clause has several judged blanks; `lower` starts it in
/// lower case (after "For 6.6.17.2 Mechanical shock: ").
pub fn sentence(
    target: ReferenceTarget,
    name: Option<&str>,
    lower: bool,
    resolved: &[Resolved],
) -> Vec<Inline> {
    if resolved.is_empty() {
        return vec![Inline::text(first(
            "No requirement of this specification is judged here.",
            lower,
        ))];
    }
    let (standing, refs) = decisive(resolved);
    let what = match target {
        ReferenceTarget::JudgedRequirement | ReferenceTarget::EnvironmentRequirement => {
            "the requirement these results are judged against"
        }
        ReferenceTarget::TestTemperature => "the test temperature",
        ReferenceTarget::Impedances => "the list of impedances to measure",
        ReferenceTarget::AppliedPower => "the power to apply",
        ReferenceTarget::IraDefinition => "the definition of the input reference axis",
        ReferenceTarget::InputRateLimits => "the input rate limits",
        ReferenceTarget::RepetitionConditions => "the conditions between the repetitions",
        ReferenceTarget::OperatingLimits => "the operating environmental limits",
        ReferenceTarget::InterruptTime => "the power interrupt time",
        ReferenceTarget::OnOffCycles => "the on-off cycles",
        ReferenceTarget::LifeCompletion => "the operating life that ends the test",
    };
    let (before, after) = match standing {
        Standing::NotApplicable => (
            format!("{}: not applicable (see ", capital(what)),
            ").".to_owned(),
        ),
        Standing::NotStated => (
            format!("{} would be stated in ", capital(what)),
            ", which this specification does not state.".to_owned(),
        ),
        Standing::Stated => {
            let (b, a) = match target {
                ReferenceTarget::JudgedRequirement | ReferenceTarget::EnvironmentRequirement => {
                    ("The results shall meet the requirements of ", ".")
                }
                ReferenceTarget::TestTemperature => {
                    ("The test temperature is the one stated in ", ".")
                }
                ReferenceTarget::Impedances => {
                    ("The impedances to measure are those listed in ", ".")
                }
                ReferenceTarget::AppliedPower => ("Power is applied as stated in ", "."),
                ReferenceTarget::IraDefinition => {
                    ("The input reference axis is the one defined in ", ".")
                }
                ReferenceTarget::InputRateLimits => ("The input rate limits are those of ", "."),
                ReferenceTarget::RepetitionConditions => (
                    "Between the repetitions, the conditions are those stated in ",
                    ".",
                ),
                ReferenceTarget::OperatingLimits => {
                    ("The operating environmental limits are those of ", ".")
                }
                ReferenceTarget::InterruptTime => {
                    ("The power is interrupted for the time stated in ", ".")
                }
                ReferenceTarget::OnOffCycles => ("The on-off cycles are those stated in ", "."),
                ReferenceTarget::LifeCompletion => (
                    "The test runs until the operating life stated in ",
                    " is reached.",
                ),
            };
            (b.to_owned(), a.to_owned())
        }
    };
    let before = match name {
        Some(n) => format!("{}: {}", capital(n), first(&before, true)),
        None => first(&before, lower),
    };
    [vec![Inline::text(before)], refs, vec![Inline::text(after)]].concat()
}

/// The text with its first letter lowered when `lower`.
fn first(s: &str, lower: bool) -> String {
    if !lower {
        return s.to_owned();
    }
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_lowercase().chain(c).collect(),
        None => String::new(),
    }
}
