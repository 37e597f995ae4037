//! Requirements and tests the writer adds beyond the standard's own (5.2.3 and 6.6 allow them), with
//! explicit `verifies:` links so they enter the compliance matrix.
//!
//! ```yaml
//! additional:
//!   requirements:
//!     - id: R-1
//!       title: Output latency
//!       statement: The delay from input to output shall not exceed 2 ms.
//!   tests:
//!     - id: T-1
//!       title: Latency test
//!       procedure: Step the rate table and time the output's response.
//!       verifies: [R-1]
//!       classes: [qualification]
//! ```

use schemars::JsonSchema;
use serde::Deserialize;

use super::node::{Node, Value};
use crate::diagnostic::{Diagnostic, Location};

/// A writer-added requirement (schema only: the loader reads it with locations).
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AddedRequirementSchema {
    /// The writer's identifier, unique in the document, e.g. "R-1". Not a clause number of the standard.
    pub id: String,
    /// A short title.
    pub title: String,
    /// The requirement as it will appear in the specification.
    pub statement: String,
}

/// A writer-added test (schema only).
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AddedTestSchema {
    /// The writer's identifier, unique in the document, e.g. "T-1".
    pub id: String,
    /// A short title.
    pub title: String,
    /// How the test is carried out.
    pub procedure: String,
    /// The requirements it verifies: clause numbers of the standard ("5.3.1") or writer-added ids.
    pub verifies: Vec<String>,
    /// The test classes of 6.1 it runs in.
    #[serde(default)]
    pub classes: Vec<String>,
}

/// The `additional` section (schema only).
#[derive(Debug, Clone, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AdditionsSchema {
    /// Writer-added requirements (5.2.3).
    #[serde(default)]
    pub requirements: Vec<AddedRequirementSchema>,
    /// Writer-added tests.
    #[serde(default)]
    pub tests: Vec<AddedTestSchema>,
}

/// A `verifies:` link as written.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// The target id.
    pub target: String,
    /// Its YAML path.
    pub path: String,
    /// Where it is written.
    pub location: Location,
}

/// A writer-added requirement.
#[derive(Clone, Debug, PartialEq)]
pub struct AddedRequirement {
    /// Its id.
    pub id: String,
    /// Its title.
    pub title: String,
    /// Its statement.
    pub statement: String,
    /// YAML path of the item.
    pub path: String,
    /// Where the item is.
    pub location: Location,
}

/// A writer-added test.
#[derive(Clone, Debug, PartialEq)]
pub struct AddedTest {
    /// Its id.
    pub id: String,
    /// Its title.
    pub title: String,
    /// Its procedure text.
    pub procedure: String,
    /// What it verifies.
    pub verifies: Vec<Link>,
    /// Its test classes.
    pub classes: Vec<(String, Location)>,
    /// YAML path of the item.
    pub path: String,
    /// Where the item is.
    pub location: Location,
}

/// The writer-added items.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Additions {
    /// Requirements.
    pub requirements: Vec<AddedRequirement>,
    /// Tests.
    pub tests: Vec<AddedTest>,
}

fn wrong(path: &str, loc: Location, expected: &str, found: &Value) -> Diagnostic {
    Diagnostic::error(
        "schema/wrong-type",
        format!("`{path}` must be {expected}, found {}", found.kind_name()),
    )
    .clauses(["5.2.3"])
    .at(path, loc)
}

fn text_field(
    entries: &[(super::node::Key, Node)],
    key: &str,
    path: &str,
    loc: Location,
    diags: &mut Vec<Diagnostic>,
) -> String {
    match entries.iter().find(|(k, _)| k.name == key) {
        Some((_, n)) => match &n.value {
            Value::String(s) | Value::Number(_, s) => s.clone(),
            other => {
                diags.push(wrong(&format!("{path}.{key}"), n.location, "text", other));
                String::new()
            }
        },
        None => {
            diags.push(
                Diagnostic::error("schema/missing-key", format!("`{path}` needs `{key}`"))
                    .clauses(["5.2.3"])
                    .at(path, loc),
            );
            String::new()
        }
    }
}

/// Whether `id` is a well-formed writer-added id: a letter, then letters, digits, `.`, `_` or `-`
/// (`[A-Za-z][A-Za-z0-9._-]*`). Such an id cannot be taken for a clause number of the standard and
/// is safe as it stands in a table cell, a CSV cell, a link anchor or a file name.
pub fn is_writer_id(id: &str) -> bool {
    let mut chars = id.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-'))
}

/// The `id` of a writer-added item, refused (located at the value) unless it is a well-formed id.
fn id_field(
    entries: &[(super::node::Key, Node)],
    path: &str,
    loc: Location,
    diags: &mut Vec<Diagnostic>,
) -> String {
    let id = text_field(entries, "id", path, loc, diags);
    if let Some((_, n)) = entries.iter().find(|(k, _)| k.name == "id")
        && matches!(n.value, Value::String(_) | Value::Number(..))
        && !is_writer_id(&id)
    {
        diags.push(
            Diagnostic::error(
                "trace/invalid-id",
                format!(
                    "`{path}.id` is {id:?}; a writer-added id starts with a letter and holds only letters, digits, `.`, `_` and `-` (e.g. \"R-1\", \"LAT.2\")"
                ),
            )
            .clauses(["5.2.3"])
            .at(format!("{path}.id"), n.location),
        );
    }
    id
}

fn check_keys(
    entries: &[(super::node::Key, Node)],
    allowed: &[&str],
    path: &str,
    diags: &mut Vec<Diagnostic>,
) {
    for (k, _) in entries {
        if !allowed.contains(&k.name.as_str()) {
            let hint = crate::suggest::closest(&k.name, allowed.iter().copied())
                .map(|s| format!("; did you mean `{s}`?"))
                .unwrap_or_default();
            diags.push(
                Diagnostic::error(
                    "schema/unknown-key",
                    format!(
                        "`{}` is not a key of `{path}` (keys: {}){hint}",
                        k.name,
                        allowed.join(", ")
                    ),
                )
                .clauses(["5.2.3"])
                .at(format!("{path}.{}", k.name), k.location),
            );
        }
    }
}

/// Reads a `verifies:` value: one id or a list of ids.
pub(super) fn links(node: &Node, path: &str, owner: &str) -> (Vec<Link>, Vec<Diagnostic>) {
    let mut diags = Vec::new();
    let mut out = Vec::new();
    let items: Vec<(String, &Node)> = match &node.value {
        Value::Seq(items) => items
            .iter()
            .enumerate()
            .map(|(i, n)| (format!("{path}.{i}"), n))
            .collect(),
        Value::String(_) | Value::Number(..) => vec![(path.to_owned(), node)],
        other => {
            diags.push(wrong(
                path,
                node.location,
                "a list of requirement ids",
                other,
            ));
            return (out, diags);
        }
    };
    for (p, n) in items {
        match n.value.scalar_text() {
            Some(t) => {
                if t == owner {
                    diags.push(
                        Diagnostic::error(
                            "trace/self-link",
                            format!("`{owner}` lists itself in `verifies`; a test verifies requirements, not itself"),
                        )
                        .at(p.clone(), n.location),
                    );
                } else {
                    out.push(Link {
                        target: t.to_owned(),
                        path: p,
                        location: n.location,
                    });
                }
            }
            None => diags.push(wrong(&p, n.location, "a requirement id", &n.value)),
        }
    }
    (out, diags)
}

/// Reads the `additional` section.
pub(super) fn read(node: &Node) -> (Additions, Vec<Diagnostic>) {
    let mut diags = Vec::new();
    let mut adds = Additions::default();
    let entries = match &node.value {
        Value::Map(e) => e,
        Value::Null => return (adds, diags),
        other => {
            diags.push(wrong("additional", node.location, "a mapping", other));
            return (adds, diags);
        }
    };
    check_keys(
        entries,
        &["requirements", "tests"],
        "additional",
        &mut diags,
    );
    for (key, list) in entries {
        let section = format!("additional.{}", key.name);
        let items = match &list.value {
            Value::Seq(items) => items,
            Value::Null => continue,
            other => {
                diags.push(wrong(&section, list.location, "a list", other));
                continue;
            }
        };
        for (i, item) in items.iter().enumerate() {
            let path = format!("{section}.{i}");
            let Value::Map(fields) = &item.value else {
                diags.push(wrong(&path, item.location, "a mapping", &item.value));
                continue;
            };
            let loc = item.location;
            match key.name.as_str() {
                "requirements" => {
                    check_keys(fields, &["id", "title", "statement"], &path, &mut diags);
                    adds.requirements.push(AddedRequirement {
                        id: id_field(fields, &path, loc, &mut diags),
                        title: text_field(fields, "title", &path, loc, &mut diags),
                        statement: text_field(fields, "statement", &path, loc, &mut diags),
                        path,
                        location: loc,
                    });
                }
                "tests" => {
                    check_keys(
                        fields,
                        &["id", "title", "procedure", "verifies", "classes"],
                        &path,
                        &mut diags,
                    );
                    let id = id_field(fields, &path, loc, &mut diags);
                    let verifies = match fields.iter().find(|(k, _)| k.name == "verifies") {
                        Some((_, v)) => {
                            let (l, d) = links(v, &format!("{path}.verifies"), &id);
                            diags.extend(d);
                            l
                        }
                        None => {
                            diags.push(
                                Diagnostic::error(
                                    "trace/unlinked-test",
                                    format!("writer-added test `{id}` needs `verifies:` naming the requirements it verifies (6.6: no test without a requirement)"),
                                )
                                .clauses(["6.6"])
                                .at(path.clone(), loc),
                            );
                            Vec::new()
                        }
                    };
                    let classes = match fields.iter().find(|(k, _)| k.name == "classes") {
                        Some((_, v)) => match &v.value {
                            Value::Seq(items) => items
                                .iter()
                                .filter_map(|n| {
                                    n.value.scalar_text().map(|t| (t.to_owned(), n.location))
                                })
                                .collect(),
                            other => {
                                diags.push(wrong(
                                    &format!("{path}.classes"),
                                    v.location,
                                    "a list of test classes",
                                    other,
                                ));
                                Vec::new()
                            }
                        },
                        None => Vec::new(),
                    };
                    adds.tests.push(AddedTest {
                        id,
                        title: text_field(fields, "title", &path, loc, &mut diags),
                        procedure: text_field(fields, "procedure", &path, loc, &mut diags),
                        verifies,
                        classes,
                        path,
                        location: loc,
                    });
                }
                _ => {}
            }
        }
    }
    (adds, diags)
}

#[cfg(test)]
mod tests {
    use super::is_writer_id;

    #[test]
    fn writer_ids_are_a_letter_then_letters_digits_dot_underscore_or_hyphen() {
        for ok in ["R", "R-1", "lat.2_b", "Z9-x.y_z"] {
            assert!(is_writer_id(ok), "{ok}");
        }
        for bad in [
            "", "1R", "-R", ".R", "_R", "R 1", "R|1", "=A1", "+1", "@x", "R\t1", "Ré", "R/1",
        ] {
            assert!(!is_writer_id(bad), "{bad:?}");
        }
    }
}
