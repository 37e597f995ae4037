//! Binding the YAML tree to the layout: every key is a clause, a blank, a reserved key or a mistake.

use std::collections::BTreeMap;

use super::additions;
use super::fill;
use super::layout::{
    ADDITIONAL_KEY, GROUP_KEYS, LayoutNode, RESERVED_KEYS, Slot, TEST_KEYS, layout,
};
use super::node::{Key, Node, Value};
use super::qualifiers::{self, DECISION_RULE_KEY, StatedRule};
use super::{ClauseNode, EmptyBlank, Filled, Spec};
use crate::diagnostic::{Diagnostic, Location};
use crate::spec::additions::Link;
use crate::standard::{Clause, catalog};
use crate::suggest;

struct Binder {
    spec: Spec,
    diagnostics: Vec<Diagnostic>,
}

/// Binds a parsed document. Always returns a `Spec` (possibly partial) and the findings.
pub(super) fn bind(root: &Node) -> (Spec, Vec<Diagnostic>) {
    let mut b = Binder {
        spec: Spec {
            clauses: BTreeMap::new(),
            values: Vec::new(),
            empty: Vec::new(),
            additions: Default::default(),
            decision_rule: None,
        },
        diagnostics: Vec::new(),
    };
    match &root.value {
        Value::Map(entries) => {
            let mut rest = Vec::new();
            for (key, node) in entries {
                if key.name == ADDITIONAL_KEY {
                    let (adds, diags) = additions::read(node);
                    b.spec.additions = adds;
                    b.diagnostics.extend(diags);
                } else {
                    rest.push((key.clone(), node.clone()));
                }
            }
            b.mapping(layout(), &rest, "", root.location, true, Scope::default(), true);
            b.statistics_to_blanks();
        }
        other => b.diagnostics.push(
            Diagnostic::error(
                "schema/not-a-mapping",
                format!(
                    "a specification is a mapping of sections (document, gyro, requirements, tests, …), found {}",
                    other.kind_name()
                ),
            )
            .at_location(root.location),
        ),
    }
    (b.spec, b.diagnostics)
}

/// What a node inherits from the clause nodes above it.
#[derive(Clone, Default)]
struct Scope {
    not_applicable: bool,
    classes: Vec<(String, Location)>,
}

fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_owned()
    } else {
        format!("{prefix}.{key}")
    }
}

impl Binder {
    /// Walks a mapping at a layout node. `present` says whether the mapping exists in the document
    /// (false when recording the empty blanks below a missing structural node).
    #[allow(clippy::too_many_arguments)]
    fn mapping(
        &mut self,
        layout: &LayoutNode,
        entries: &[(Key, Node)],
        path: &str,
        location: Location,
        present: bool,
        scope: Scope,
        top: bool,
    ) {
        let clause = layout.clause();
        let group = layout.is_optional_group();
        let mut seen: Vec<&str> = Vec::new();
        for (key, node) in entries {
            let name = key.name.as_str();
            if seen.contains(&name) {
                continue;
            }
            seen.push(name);
            if (clause.is_some() && RESERVED_KEYS.contains(&name))
                || (clause.is_some_and(is_test) && TEST_KEYS.contains(&name))
                || (group && GROUP_KEYS.contains(&name))
            {
                continue;
            }
            if let Some(c) = clause
                && c.id == "6"
                && name == DECISION_RULE_KEY
            {
                self.global_decision_rule(c, key, node, path);
                continue;
            }
            match layout.child(name) {
                Some(child) => {
                    self.node(child, key, node, &join(path, name), scope.clone());
                }
                None => self.unknown_key(layout, key, path, clause, top),
            }
        }
        if !present || scope.not_applicable {
            return;
        }
        for (name, child) in &layout.children {
            if seen.contains(&name.as_str()) {
                continue;
            }
            self.record_missing(child, &join(path, name), location);
        }
    }

    /// `quality.decision_rule`: the decision rule every requirement follows unless it states its own
    /// (ISO/IEC 17025:2017 7.1.3); its guard band is relative, since it serves limits of every unit.
    fn global_decision_rule(
        &mut self,
        clause: &'static Clause,
        key: &Key,
        node: &Node,
        path: &str,
    ) {
        let mut problems = Vec::new();
        let rule = qualifiers::decision_rule(node, None, &mut problems);
        for p in problems {
            let (sub, location) =
                p.at.clone()
                    .unwrap_or_else(|| (DECISION_RULE_KEY.to_owned(), node.location));
            self.diagnostics.push(
                Diagnostic::new(
                    p.code,
                    p.severity,
                    format!("{} {}: {}", clause.id, clause.title, p.message),
                )
                .clauses([clause.id.clone()])
                .at(join(path, &sub), location),
            );
        }
        self.spec.decision_rule = rule.map(|rule| StatedRule {
            rule,
            path: join(path, &key.name),
            location: node.location,
        });
    }

    /// A statistic written in the qualified form of a value is the clause's statistic blank where
    /// the clause has one beside the value: it fills that blank when empty, and must agree with it
    /// when the writer filled both.
    fn statistics_to_blanks(&mut self) {
        let mut fills = Vec::new();
        for (i, f) in self.spec.values.iter().enumerate() {
            let Some((stat, location)) = f.qualifiers.as_ref().and_then(|q| q.statistic) else {
                continue;
            };
            let parent = f.path.rsplit_once('.').map_or("", |(p, _)| p);
            let pattern_parent = f.blank.path.rsplit_once('.').map_or("", |(p, _)| p);
            let Some(blank) = f.clause.blanks.iter().find(|b| {
                b.kind == crate::standard::BlankKind::Statistic
                    && b.path.rsplit_once('.').map_or("", |(p, _)| p) == pattern_parent
            }) else {
                continue;
            };
            let name = blank
                .path
                .rsplit_once('.')
                .map_or(blank.path.as_str(), |(_, n)| n);
            let target = join(parent, name);
            fills.push((i, f.clause, blank, target, stat, location));
        }
        for (i, clause, blank, target, stat, location) in fills {
            if let Some(q) = self.spec.values[i].qualifiers.as_mut() {
                q.statistic_is_blank = true;
            }
            match self.spec.values.iter().find(|v| v.path == target) {
                Some(v) => {
                    if v.value != fill::BlankValue::Statistic(stat) {
                        self.diagnostics.push(
                            Diagnostic::error(
                                "limits/conflicting-statistic",
                                format!(
                                    "{} {}: the statistic {} written with the value is the clause's {} blank, which says {}; write it once",
                                    clause.id,
                                    clause.title,
                                    stat.canonical(),
                                    blank.name,
                                    v.value_text()
                                ),
                            )
                            .clauses([clause.id.clone()])
                            .at(format!("{}.statistic", self.spec.values[i].path), location)
                            .related(target.clone(), v.location, "the statistic blank"),
                        );
                    }
                }
                None => {
                    if !blank.open_choice
                        && !blank.choices.is_empty()
                        && !blank.choices.iter().any(|c| c == stat.canonical())
                    {
                        self.diagnostics.push(
                            Diagnostic::warning(
                                "schema/not-in-standard-list",
                                format!(
                                    "{} {}: {} is {}, which the standard does not list here ({})",
                                    clause.id,
                                    clause.title,
                                    blank.name,
                                    stat.canonical(),
                                    blank.choices.join(", ")
                                ),
                            )
                            .clauses([clause.id.clone()])
                            .at(format!("{}.statistic", self.spec.values[i].path), location),
                        );
                    }
                    self.spec.empty.retain(|e| e.path != target);
                    self.spec.values.push(Filled {
                        clause,
                        blank,
                        path: target,
                        location,
                        value: fill::BlankValue::Statistic(stat),
                        qualifiers: None,
                    });
                }
            }
        }
    }

    fn unknown_key(
        &mut self,
        layout: &LayoutNode,
        key: &Key,
        path: &str,
        clause: Option<&'static Clause>,
        top: bool,
    ) {
        let mut names: Vec<&str> = layout.children.iter().map(|(k, _)| k.as_str()).collect();
        if clause.is_some() {
            names.extend(RESERVED_KEYS);
            if clause.is_some_and(is_test) {
                names.extend(TEST_KEYS);
            }
        } else if layout.is_optional_group() {
            names.extend(GROUP_KEYS);
        }
        if top {
            names.push(ADDITIONAL_KEY);
        }
        let hint = suggest::closest(&key.name, names.iter().copied())
            .map(|s| format!("; did you mean `{s}`?"))
            .unwrap_or_default();
        let place = match clause {
            Some(c) => format!("clause {} {}", c.id, c.title),
            None if path.is_empty() => "the top level of a specification".to_owned(),
            None => format!("`{path}`"),
        };
        let mut d = Diagnostic::error(
            "schema/unknown-key",
            format!("`{}` is not a key of {place}{hint}", key.name),
        )
        .at(join(path, &key.name), key.location);
        if let Some(c) = clause {
            d = d.clauses([c.id.clone()]);
        }
        self.diagnostics.push(d);
    }

    /// A missing child: its blanks are empty, unless it is (or holds only) clauses, which are simply
    /// not included.
    fn record_missing(&mut self, layout: &LayoutNode, path: &str, location: Location) {
        match layout.slot {
            Slot::Clause(_) => {}
            Slot::Blank(clause, blank) => {
                if !fill::is_computed(clause, blank) {
                    self.spec.empty.push(EmptyBlank {
                        clause,
                        blank,
                        path: path.to_owned(),
                        location,
                        needed: false,
                    });
                }
            }
            Slot::Structural => {
                for (name, child) in &layout.children {
                    self.record_missing(child, &join(path, name), location);
                }
                if let Some(item) = &layout.item {
                    self.record_missing(item, &join(path, "0"), location);
                }
            }
        }
    }

    fn node(&mut self, layout: &LayoutNode, key: &Key, node: &Node, path: &str, scope: Scope) {
        match layout.slot {
            Slot::Blank(clause, blank) => {
                if matches!(node.value, Value::Null) {
                    if !scope.not_applicable && !fill::is_computed(clause, blank) {
                        self.spec.empty.push(EmptyBlank {
                            clause,
                            blank,
                            path: path.to_owned(),
                            location: key.location,
                            needed: false,
                        });
                    }
                    return;
                }
                let (value, qualifiers, problems) = fill::read(clause, blank, node);
                for p in problems {
                    self.diagnostics
                        .push(fill::diagnostic(p, clause, path, node));
                }
                if let Some(value) = value {
                    self.spec.values.push(Filled {
                        clause,
                        blank,
                        path: path.to_owned(),
                        location: node.location,
                        value,
                        qualifiers,
                    });
                }
            }
            Slot::Clause(clause) => {
                let scope = self.clause_node(clause, key, node, path, scope);
                self.container(layout, node, path, scope);
            }
            Slot::Structural => {
                let scope = self.optional_group(layout, node, path, scope);
                self.container(layout, node, path, scope)
            }
        }
    }

    /// Reads `applicable` and `reason` on a node of optional blanks (the trend of 5.3.3.1.1 a)):
    /// `applicable: false` says the writer leaves the whole group out, which needs no reason since
    /// the standard makes the group optional.
    fn optional_group(
        &mut self,
        layout: &LayoutNode,
        node: &Node,
        path: &str,
        mut scope: Scope,
    ) -> Scope {
        if !layout.is_optional_group() {
            return scope;
        }
        for (k, v) in map_entries(node) {
            let ok = match (k.name.as_str(), &v.value) {
                ("applicable", Value::Bool(b)) => {
                    scope.not_applicable |= !b;
                    true
                }
                ("reason", Value::String(_)) => true,
                ("applicable" | "reason", _) => false,
                _ => true,
            };
            if !ok {
                let expected = if k.name == "applicable" {
                    "true or false"
                } else {
                    "text"
                };
                let mut d = Diagnostic::error(
                    "schema/wrong-type",
                    format!(
                        "`{}` of `{path}` must be {expected}, found {}",
                        k.name,
                        v.value.kind_name()
                    ),
                )
                .at(join(path, &k.name), v.location);
                if let Some(c) = super::layout::clause_at(path) {
                    d = d.clauses([c.id.clone()]);
                }
                self.diagnostics.push(d);
            }
        }
        scope
    }

    /// A mapping or list below a clause or structural node.
    fn container(&mut self, layout: &LayoutNode, node: &Node, path: &str, scope: Scope) {
        match (&node.value, &layout.item) {
            (Value::Map(entries), None) => {
                self.mapping(layout, entries, path, node.location, true, scope, false);
            }
            (Value::Null, None) => {
                self.mapping(layout, &[], path, node.location, true, scope, false);
            }
            (Value::Seq(items), Some(item)) => {
                for (i, it) in items.iter().enumerate() {
                    let key = Key {
                        name: i.to_string(),
                        location: it.location,
                    };
                    self.node(item, &key, it, &join(path, &i.to_string()), scope.clone());
                }
                if items.is_empty() && !scope.not_applicable {
                    self.record_missing(item, &join(path, "0"), node.location);
                }
            }
            (Value::Null, Some(item)) => {
                if !scope.not_applicable {
                    self.record_missing(item, &join(path, "0"), node.location);
                }
            }
            (other, _) => {
                let expected = if layout.item.is_some() {
                    "a list"
                } else {
                    "a mapping"
                };
                let mut d = Diagnostic::error(
                    "schema/wrong-type",
                    format!("`{path}` must be {expected}, found {}", other.kind_name()),
                )
                .at(path, node.location);
                if let Some(c) = super::layout::clause_at(path) {
                    d = d.clauses([c.id.clone()]);
                }
                self.diagnostics.push(d);
            }
        }
    }

    /// Records a present clause node and reads its reserved keys.
    fn clause_node(
        &mut self,
        clause: &'static Clause,
        key: &Key,
        node: &Node,
        path: &str,
        mut scope: Scope,
    ) -> Scope {
        let mut applicable = !scope.not_applicable;
        let mut reason = None;
        let mut remarks = None;
        let mut verifies = Vec::new();
        let mut classes_here = None;
        let mut procedure = None;
        let mut replaces_standard = None;
        if let Value::Map(entries) = &node.value {
            for (k, v) in entries {
                let kpath = join(path, &k.name);
                match k.name.as_str() {
                    "applicable" => match v.value {
                        Value::Bool(b) => applicable &= b,
                        _ => self.diagnostics.push(
                            Diagnostic::error(
                                "schema/wrong-type",
                                format!(
                                    "`applicable` of {} must be true or false, found {}",
                                    clause.id,
                                    v.value.kind_name()
                                ),
                            )
                            .clauses([clause.id.clone()])
                            .at(kpath, v.location),
                        ),
                    },
                    "reason" | "remarks" => match &v.value {
                        Value::String(s) if k.name == "reason" => reason = Some(s.clone()),
                        Value::String(s) => remarks = Some(s.clone()),
                        other => self.diagnostics.push(
                            Diagnostic::error(
                                "schema/wrong-type",
                                format!(
                                    "`{}` of {} must be text, found {}",
                                    k.name,
                                    clause.id,
                                    other.kind_name()
                                ),
                            )
                            .clauses([clause.id.clone()])
                            .at(kpath, v.location),
                        ),
                    },
                    "classes" => classes_here = Some(self.classes(clause, v, &kpath)),
                    "verifies" => verifies = self.links(clause, v, &kpath),
                    "procedure" | "replaces_standard" if is_test(clause) => {
                        match (k.name.as_str(), &v.value) {
                            ("procedure", Value::String(s)) => procedure = Some(s.clone()),
                            ("replaces_standard", Value::Bool(b)) => {
                                replaces_standard = Some((*b, kpath.clone(), v.location));
                            }
                            (name, other) => self.diagnostics.push(
                                Diagnostic::error(
                                    "schema/wrong-type",
                                    format!(
                                        "`{name}` of {} must be {}, found {}",
                                        clause.id,
                                        if name == "procedure" {
                                            "text"
                                        } else {
                                            "true or false"
                                        },
                                        other.kind_name()
                                    ),
                                )
                                .clauses([clause.id.clone()])
                                .at(kpath, v.location),
                            ),
                        }
                    }
                    _ => {}
                }
            }
        }
        if let Some((true, kpath, location)) = &replaces_standard
            && procedure.as_deref().is_none_or(|p| p.trim().is_empty())
        {
            self.diagnostics.push(
                Diagnostic::error(
                    "schema/replaces-without-procedure",
                    format!(
                        "{} {} sets `replaces_standard: true` but gives no `procedure` to run instead of the standard one",
                        clause.id, clause.title
                    ),
                )
                .clauses([clause.id.clone()])
                .at(kpath.clone(), *location),
            );
        }
        let is_test = is_test(clause);
        if !is_test {
            for (k, v) in map_entries(node) {
                if k.name == "classes" || k.name == "verifies" {
                    self.diagnostics.push(
                        Diagnostic::error(
                            "schema/unknown-key",
                            format!(
                                "`{}` belongs on test nodes (under `tests`); {} {} is not a test",
                                k.name, clause.id, clause.title
                            ),
                        )
                        .clauses([clause.id.clone()])
                        .at(join(path, &k.name), v.location),
                    );
                }
            }
        }
        if !applicable && !scope.not_applicable && reason.is_none() {
            self.diagnostics.push(
                Diagnostic::error(
                    "schema/not-applicable-without-reason",
                    format!(
                        "{} {} is marked not applicable; give the `reason` that the rendered specification will state",
                        clause.id, clause.title
                    ),
                )
                .clauses([clause.id.clone()])
                .at(path, key.location),
            );
        }
        if let Some(classes) = classes_here {
            scope.classes = classes;
        }
        scope.not_applicable = !applicable;
        self.spec
            .clauses
            .entry(clause.id.clone())
            .or_insert_with(|| ClauseNode {
                clause,
                path: path.to_owned(),
                location: key.location,
                applicable,
                reason,
                remarks,
                classes: if is_test {
                    scope.classes.clone()
                } else {
                    Vec::new()
                },
                verifies,
                procedure,
                replaces_standard: replaces_standard.is_some_and(|(b, _, _)| b),
            });
        scope
    }

    fn classes(&mut self, clause: &Clause, v: &Node, path: &str) -> Vec<(String, Location)> {
        let ids: Vec<&str> = catalog()
            .test_classes
            .iter()
            .map(|c| c.id.as_str())
            .collect();
        let mut out = Vec::new();
        let items: Vec<&Node> = match &v.value {
            Value::Seq(items) => items.iter().collect(),
            Value::String(_) => vec![v],
            other => {
                self.diagnostics.push(
                    Diagnostic::error(
                        "schema/wrong-type",
                        format!(
                            "`classes` of {} is a list of test classes ({}), found {}",
                            clause.id,
                            ids.join(", "),
                            other.kind_name()
                        ),
                    )
                    .clauses([clause.id.clone(), "6.1".to_owned()])
                    .at(path, v.location),
                );
                return out;
            }
        };
        for it in items {
            match it.value.scalar_text() {
                Some(t) if ids.contains(&t) => out.push((t.to_owned(), it.location)),
                found => {
                    let found = found.unwrap_or("a non-text value");
                    let hint = suggest::closest(found, ids.iter().copied())
                        .map(|s| format!("; did you mean `{s}`?"))
                        .unwrap_or_default();
                    self.diagnostics.push(
                        Diagnostic::error(
                            "schema/bad-choice",
                            format!(
                                "test class \"{found}\" of {} is not one of 6.1's classes ({}){hint}",
                                clause.id,
                                ids.join(", ")
                            ),
                        )
                        .clauses([clause.id.clone(), "6.1".to_owned()])
                        .at(path, it.location),
                    );
                }
            }
        }
        out
    }

    fn links(&mut self, clause: &Clause, v: &Node, path: &str) -> Vec<Link> {
        let (links, diags) = additions::links(v, path, &clause.id);
        self.diagnostics.extend(diags);
        links
    }
}

/// Whether a clause is a test (a 6.6 test method, whose node lives under `tests`).
pub fn is_test(clause: &Clause) -> bool {
    clause.procedure.is_some()
        || clause
            .path
            .as_deref()
            .is_some_and(|p| p.starts_with("tests."))
}

fn map_entries(node: &Node) -> &[(Key, Node)] {
    match &node.value {
        Value::Map(e) => e,
        _ => &[],
    }
}
