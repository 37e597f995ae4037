//! The JSON Schema (draft 2020-12) that editors use for completion and checking.
//!
//! The document's shape comes from the catalog's layout (so the schema names every clause and blank
//! and cannot drift from the loader); the mapping forms of values and the `additional` section come
//! from their Rust types through schemars.

use schemars::JsonSchema;
use serde_json::{Map, Value, json};

use crate::spec::layout::{ADDITIONAL_KEY, LayoutNode, Slot, layout};
use crate::standard::{Blank, BlankKind, Clause, catalog};

/// `{value, unit}`: the mapping form of a value blank.
#[derive(JsonSchema)]
#[schemars(deny_unknown_fields)]
#[allow(dead_code)]
struct QuantityMapping {
    /// The number, as written.
    value: f64,
    /// The unit, e.g. "deg/h".
    unit: String,
}

/// `{min, max, unit}`: the mapping form of a range blank.
#[derive(JsonSchema)]
#[schemars(deny_unknown_fields)]
#[allow(dead_code)]
struct RangeMapping {
    /// The low end.
    min: f64,
    /// The high end.
    max: f64,
    /// The unit of both ends.
    unit: String,
}

/// `{nominal, tolerance | plus + minus, unit, tolerance_unit}`: the mapping form of nominal ± tolerance.
#[derive(JsonSchema)]
#[schemars(deny_unknown_fields)]
#[allow(dead_code)]
struct ToleranceMapping {
    /// The nominal value.
    nominal: f64,
    /// A symmetric tolerance.
    tolerance: Option<f64>,
    /// The upper tolerance (with `minus`).
    plus: Option<f64>,
    /// The lower tolerance, as a magnitude (with `plus`).
    minus: Option<f64>,
    /// The nominal's unit.
    unit: String,
    /// The tolerance's unit (ppm, % or the nominal's), when it differs from `unit`.
    tolerance_unit: Option<String>,
}

/// The schema as pretty JSON text, ending in a newline.
pub fn schema_text() -> String {
    let mut s = serde_json::to_string_pretty(&schema()).expect("a JSON value always serializes");
    s.push('\n');
    s
}

/// The schema as a JSON value.
pub fn schema() -> Value {
    let mut generator = schemars::generate::SchemaSettings::draft2020_12().into_generator();
    let quantity = generator.subschema_for::<QuantityMapping>();
    let range = generator.subschema_for::<RangeMapping>();
    let tolerance = generator.subschema_for::<ToleranceMapping>();
    let additions = generator.subschema_for::<crate::spec::AdditionsSchema>();
    let forms = Forms {
        quantity: quantity.to_value(),
        range: range.to_value(),
        tolerance: tolerance.to_value(),
    };
    let mut root = node_schema(layout(), &forms, "");
    if let Some(props) = root.get_mut("properties").and_then(Value::as_object_mut) {
        let mut add = additions.to_value();
        if let Some(o) = add.as_object_mut() {
            o.insert(
                "description".into(),
                json!("Requirements and tests the writer adds beyond the standard's (5.2.3), linked with `verifies:`."),
            );
        }
        props.insert(ADDITIONAL_KEY.into(), add);
    }
    let root_obj = root.as_object_mut().expect("node_schema returns an object");
    root_obj.insert(
        "$schema".into(),
        json!("https://json-schema.org/draft/2020-12/schema"),
    );
    root_obj.insert(
        "$id".into(),
        json!("https://cvgspec.dev/cvgspec.schema.json"),
    );
    root_obj.insert(
        "title".into(),
        json!(format!("CVG specification ({})", catalog().standard)),
    );
    let mut defs: Map<String, Value> = generator.take_definitions(true).into_iter().collect();
    defs.insert("QualifiedValue".into(), qualified_value());
    defs.insert("DecisionRule".into(), decision_rule());
    root_obj.insert("$defs".into(), Value::Object(defs));
    root
}

/// The qualified form of a requirement's value (`spec::qualifiers`): the limit as `value`,
/// `maximum` and/or `minimum`, a `typical` value, and the qualifiers.
fn qualified_value() -> Value {
    use crate::spec::qualifiers::{CONDITIONS, OTHER_CONDITION};
    let figure = json!({"type": ["string", "number"]});
    let mut conditions = Map::new();
    for (name, dim, unit, _, _) in CONDITIONS {
        conditions.insert(
            name.into(),
            json!({"type": "string", "description": format!("a {} or a range (\"-20 .. 60 {unit}\")", dim.name())}),
        );
    }
    conditions.insert(
        OTHER_CONDITION.into(),
        json!({"type": "string", "description": "any other condition, in words"}),
    );
    json!({
        "description": "A requirement's value as a datasheet states it: the limit (`value` in the compact form, or one-sided `maximum`/`minimum`), a `typical` value, and its qualifiers (5.3).",
        "type": "object",
        "properties": {
            "value": {"description": "the limit in the blank's compact form", "type": ["string", "number"]},
            "unit": {"description": "the unit of bare numbers in value, maximum, minimum and typical", "type": "string"},
            "maximum": {"description": "a one-sided upper limit", "type": figure["type"]},
            "minimum": {"description": "a one-sided lower limit", "type": figure["type"]},
            "typical": {"description": "a typical value (not a limit)", "type": figure["type"]},
            "statistic": {"description": "the statistic of the limit (maximum, 1-sigma, 3-sigma, …); where the clause has a statistic blank, this is that blank", "type": "string"},
            "scope": {"description": "what the statistic is taken over", "enum": ["population", "in-run"]},
            "conditions": {
                "description": "the conditions the limit holds under, each a typed value or range",
                "type": "object",
                "properties": conditions,
                "additionalProperties": false,
            },
            "verification": {"description": "how the requirement is verified; analysis and inspection need no test", "enum": ["test", "analysis", "inspection", "demonstration"]},
            "basis": {"description": "what the figure rests on; characterization takes it out of the acceptance class", "enum": ["production-test", "characterization", "similarity", "assumed"]},
            "decision_rule": {"$ref": "#/$defs/DecisionRule"},
        },
        "additionalProperties": false,
        "anyOf": [
            {"required": ["value"]},
            {"required": ["maximum"]},
            {"required": ["minimum"]},
            {"required": ["typical"]},
        ],
    })
}

/// The decision rule (ISO/IEC 17025:2017 7.1.3): simple, or guarded with a guard band.
fn decision_rule() -> Value {
    json!({
        "description": "The decision rule agreed before testing (ISO/IEC 17025 7.1.3): simple acceptance, or guarded acceptance with a guard band (a fraction of the limit such as \"10 %\", or an amount in the limit's unit on a requirement).",
        "anyOf": [
            {"enum": ["simple"]},
            {
                "type": "object",
                "properties": {
                    "rule": {"enum": ["simple", "guarded"]},
                    "guard_band": {"type": "string"},
                },
                "additionalProperties": false,
            },
        ],
    })
}

struct Forms {
    quantity: Value,
    range: Value,
    tolerance: Value,
}

fn describe_clause(c: &Clause) -> String {
    if c.summary.is_empty() {
        format!("{} {}", c.id, c.title)
    } else {
        format!("{} {}: {}", c.id, c.title, c.summary)
    }
}

fn describe_blank(c: &Clause, b: &Blank) -> String {
    let mut s = format!("{} {}: {}", c.id, c.title, b.name);
    if !b.units.is_empty() {
        s.push_str(&format!(
            " [{}{}]",
            b.units.join(", "),
            if b.open_unit { ", …" } else { "" }
        ));
    }
    if !b.tolerance_units.is_empty() {
        s.push_str(&format!(" ± [{}]", b.tolerance_units.join(", ")));
    }
    s
}

fn nullable(mut alternatives: Vec<Value>, description: String) -> Value {
    alternatives.push(json!({"type": "null"}));
    json!({"description": description, "anyOf": alternatives})
}

fn blank_schema(c: &Clause, b: &Blank, forms: &Forms) -> Value {
    let d = describe_blank(c, b);
    let text = json!({"type": "string"});
    let choices = |open: bool| {
        let mut v =
            vec![json!({"enum": b.choices.iter().chain(b.units.iter()).collect::<Vec<_>>()})];
        if open {
            v.push(text.clone());
        }
        v
    };
    match b.kind {
        BlankKind::Value if b.units.is_empty() && !b.open_unit => {
            let mut alternatives = vec![json!({"type": "number"})];
            if crate::spec::qualifiers::takes_qualifiers(c, b) {
                alternatives.push(json!({"$ref": "#/$defs/QualifiedValue"}));
            }
            nullable(alternatives, d)
        }
        BlankKind::Value | BlankKind::Range | BlankKind::Tolerance => {
            let form = match b.kind {
                BlankKind::Range => forms.range.clone(),
                BlankKind::Tolerance => forms.tolerance.clone(),
                _ => forms.quantity.clone(),
            };
            let mut alternatives = vec![text, form];
            if crate::spec::qualifiers::takes_qualifiers(c, b) {
                alternatives.push(json!({"$ref": "#/$defs/QualifiedValue"}));
            }
            nullable(alternatives, d)
        }
        BlankKind::Statistic => nullable(choices(true), d),
        BlankKind::Choice | BlankKind::UnitChoice => nullable(choices(b.open_choice), d),
        BlankKind::ClauseReference if crate::spec::is_computed(c, b) => nullable(
            vec![text],
            format!("{d} (filled by cvgspec from the Annex C trace; leave empty)"),
        ),
        BlankKind::Text | BlankKind::DrawingReference | BlankKind::ClauseReference => {
            nullable(vec![text, json!({"type": "number"})], d)
        }
    }
}

fn reserved(props: &mut Map<String, Value>, clause: &Clause) {
    props.insert(
        "applicable".into(),
        json!({"type": "boolean", "description": format!("false when {} does not apply to this gyro (give `reason`)", clause.id)}),
    );
    props.insert(
        "reason".into(),
        json!({"type": "string", "description": "why the clause does not apply; printed in the specification"}),
    );
    props.insert(
        "remarks".into(),
        json!({"type": "string", "description": "the writer's remarks on this clause"}),
    );
    if crate::spec::is_test_clause(clause) {
        let ids: Vec<&str> = catalog()
            .test_classes
            .iter()
            .map(|c| c.id.as_str())
            .collect();
        props.insert(
            "classes".into(),
            json!({"type": "array", "items": {"enum": ids}, "description": "6.1 test classes this test runs in"}),
        );
        props.insert(
            "verifies".into(),
            json!({"type": "array", "items": {"type": "string"}, "description": "requirements verified beyond those Annex C maps to this test"}),
        );
        props.insert(
            "procedure".into(),
            json!({"type": "string", "description": "the writer's own procedure for this test, printed in the test procedure beside the standard one"}),
        );
        props.insert(
            "replaces_standard".into(),
            json!({"type": "boolean", "description": "true when `procedure` replaces the standard procedure instead of being printed beside it (needs `procedure`)"}),
        );
    }
}

fn node_schema(node: &LayoutNode, forms: &Forms, path: &str) -> Value {
    if let Slot::Blank(c, b) = node.slot {
        return blank_schema(c, b, forms);
    }
    let description = match node.slot {
        Slot::Clause(c) => describe_clause(c),
        _ => format!("`{}`", if path.is_empty() { "document" } else { path }),
    };
    if let Some(item) = &node.item {
        let items = node_schema(item, forms, &format!("{path}.0"));
        return json!({"description": description, "type": ["array", "null"], "items": items});
    }
    let mut props = Map::new();
    for (key, child) in &node.children {
        let p = if path.is_empty() {
            key.clone()
        } else {
            format!("{path}.{key}")
        };
        props.insert(key.clone(), node_schema(child, forms, &p));
    }
    if let Slot::Clause(c) = node.slot {
        reserved(&mut props, c);
        if c.id == "6" {
            props.insert(
                crate::spec::qualifiers::DECISION_RULE_KEY.into(),
                json!({"$ref": "#/$defs/DecisionRule"}),
            );
        }
    } else if node.is_optional_group() {
        props.insert(
            "applicable".into(),
            json!({"type": "boolean", "description": "false when the writer leaves this optional group out (it may also be absent)"}),
        );
        props.insert(
            "reason".into(),
            json!({"type": "string", "description": "why the group is left out"}),
        );
    }
    let types = if path.is_empty() {
        json!("object")
    } else {
        json!(["object", "null"])
    };
    json!({
        "description": description,
        "type": types,
        "properties": props,
        "additionalProperties": false,
    })
}
