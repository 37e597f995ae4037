//! Whether a release needs an empty blank: the catalog's `required` conditions (see
//! [`crate::standard::Required`]) evaluated on one document.

use super::{EmptyBlank, Filled, Spec};
use crate::standard::{Condition, Required, catalog};

/// Why a release needs an empty blank filled.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Need {
    /// The blank is always needed.
    Always,
    /// None of the blanks of its "and/or" group is filled: the names of the group, in catalog order.
    OneOf(Vec<String>),
    /// The writer states the feature the blank belongs to: the names of the blanks filled there.
    Stated(Vec<String>),
    /// The blank's condition holds, or cannot be decided because what it reads is not stated.
    When {
        /// Whether what the condition reads is stated (false: needed because it cannot be decided).
        decided: bool,
    },
}

/// The parent node of a concrete path.
fn parent(path: &str) -> &str {
    path.rfind('.').map_or("", |i| &path[..i])
}

/// The filled blanks of the same clause below the same node as `e` whose requirement is `required`.
fn siblings<'a>(
    spec: &'a Spec,
    e: &'a EmptyBlank,
    required: &'a Required,
) -> impl Iterator<Item = &'a Filled> + 'a {
    spec.values.iter().filter(move |f| {
        f.clause.id == e.clause.id
            && &f.blank.required == required
            && parent(&f.path) == parent(&e.path)
    })
}

/// Whether a condition holds for the document: `None` where what it reads is not stated.
pub fn holds(spec: &Spec, condition: &Condition) -> Option<bool> {
    match condition {
        Condition::Is { path, choices } => {
            spec.text_at(path).map(|v| choices.iter().any(|c| c == v))
        }
        Condition::IsNot { path, choices } => {
            spec.text_at(path).map(|v| !choices.iter().any(|c| c == v))
        }
        Condition::Stated(ids) => Some(ids.iter().any(|id| spec.includes(id))),
    }
}

impl Spec {
    /// Why a release needs this empty blank filled, or `None` where the standard lets it stay empty:
    /// another blank of its one-of group is filled, the feature it belongs to is not stated, or its
    /// condition does not hold.
    pub fn release_needs(&self, e: &EmptyBlank) -> Option<Need> {
        match &e.blank.required {
            Required::Always => Some(Need::Always),
            Required::OneOf(_) => {
                if siblings(self, e, &e.blank.required).next().is_some() {
                    return None;
                }
                let group = catalog()
                    .clause(&e.clause.id)
                    .into_iter()
                    .flat_map(|c| c.blanks.iter())
                    .filter(|b| b.required == e.blank.required)
                    .map(|b| b.name.clone())
                    .collect();
                Some(Need::OneOf(group))
            }
            Required::IfStated => {
                let stated: Vec<String> = siblings(self, e, &e.blank.required)
                    .map(|f| f.blank.name.clone())
                    .collect();
                (!stated.is_empty()).then_some(Need::Stated(stated))
            }
            Required::When(condition) => match holds(self, condition) {
                Some(false) => None,
                decided => Some(Need::When {
                    decided: decided.is_some(),
                }),
            },
        }
    }
}
