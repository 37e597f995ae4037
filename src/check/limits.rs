//! Limits as datasheets state them (the qualified form of a requirement's value) and the decision
//! rule: the release rule on typical values, and what `check --format json` reports of both.

use serde::Serialize;

use crate::diagnostic::Diagnostic;
use crate::spec::{
    BlankValue, ConditionValue, DecisionRule, Filled, GuardBand, Qualifiers, Spec, StatedRule,
};

/// The decision rule and the qualified values of a document, as the JSON report gives them.
#[derive(Debug, Default, Serialize)]
pub struct StatedLimits {
    /// The document's decision rule (`quality.decision_rule`; simple acceptance when not stated).
    pub decision_rule: Option<RuleReport>,
    /// Every value written in the qualified form, in document order.
    pub values: Vec<LimitReport>,
}

/// A decision rule.
#[derive(Debug, Serialize)]
pub struct RuleReport {
    /// `simple` or `guarded`.
    pub rule: &'static str,
    /// The guard band as written, for guarded acceptance.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub guard_band: Option<String>,
    /// `relative` (a fraction of the limit) or `absolute` (in the limit's unit).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub guard_band_kind: Option<&'static str>,
}

/// A condition a limit holds under.
#[derive(Debug, Serialize)]
pub struct ConditionReport {
    /// Its name ("temperature", "supply", …, "other").
    pub name: String,
    /// Its value or range as written.
    pub value: String,
}

/// One qualified value.
#[derive(Debug, Serialize)]
pub struct LimitReport {
    /// Its YAML path.
    pub path: String,
    /// Its clause.
    pub clause: String,
    /// Its blank.
    pub blank: String,
    /// The value the blank holds, as written.
    pub value: String,
    /// How the clause's sentence bounds it: upper, lower, neutral.
    pub sense: crate::spec::Sense,
    /// The one-sided upper limit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub maximum: Option<String>,
    /// The one-sided lower limit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub minimum: Option<String>,
    /// The typical value.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub typical: Option<String>,
    /// Whether a limit is stated (false: a typical value only).
    pub limited: bool,
    /// The statistic.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub statistic: Option<&'static str>,
    /// What the statistic is taken over.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scope: Option<crate::spec::Scope>,
    /// The conditions, as written.
    pub conditions: Vec<ConditionReport>,
    /// How it is verified.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub verification: Option<crate::spec::Verification>,
    /// What it rests on.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub basis: Option<crate::spec::Basis>,
    /// Its own decision rule.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub decision_rule: Option<RuleReport>,
    /// Where it is.
    pub line: usize,
    /// Where it is.
    pub column: usize,
}

fn text(v: &BlankValue) -> String {
    match v {
        BlankValue::Quantity(q) => q.to_string(),
        BlankValue::Number(_, t) | BlankValue::Text(t) => t.clone(),
        BlankValue::Range(r) => r.to_string(),
        BlankValue::Tolerance(t) => t.to_string(),
        BlankValue::Statistic(s) => s.canonical().to_owned(),
    }
}

/// A decision rule as the report gives it.
fn rule(r: &StatedRule) -> RuleReport {
    match &r.rule {
        DecisionRule::Simple => RuleReport {
            rule: "simple",
            guard_band: None,
            guard_band_kind: None,
        },
        DecisionRule::Guarded(g) => RuleReport {
            rule: "guarded",
            guard_band: Some(g.quantity().to_string()),
            guard_band_kind: Some(match g {
                GuardBand::Relative(_) => "relative",
                GuardBand::Absolute(_) => "absolute",
            }),
        },
    }
}

fn one(f: &Filled, q: &Qualifiers) -> LimitReport {
    LimitReport {
        path: f.path.clone(),
        clause: f.clause.id.clone(),
        blank: f.blank.name.clone(),
        value: text(&f.value),
        sense: q.sense,
        maximum: q.maximum.as_ref().map(text),
        minimum: q.minimum.as_ref().map(text),
        typical: q.typical.as_ref().map(text),
        limited: q.limited,
        statistic: q.statistic.map(|(s, _)| s.canonical()),
        scope: q.scope,
        conditions: q
            .conditions
            .iter()
            .map(|c| {
                let v = match &c.value {
                    ConditionValue::Quantity(q) => q.to_string(),
                    ConditionValue::Range(r) => r.to_string(),
                    ConditionValue::Text(t) => t.clone(),
                };
                ConditionReport {
                    name: c.name.clone(),
                    value: v,
                }
            })
            .collect(),
        verification: q.verification,
        basis: q.basis,
        decision_rule: q.decision.as_ref().map(rule),
        line: f.location.line,
        column: f.location.column,
    }
}

/// The decision rule and the qualified values of a document.
pub fn report(spec: &Spec) -> StatedLimits {
    StatedLimits {
        decision_rule: spec.decision_rule.as_ref().map(rule),
        values: spec
            .values
            .iter()
            .filter_map(|f| f.qualifiers.as_ref().map(|q| one(f, q)))
            .collect(),
    }
}

/// `--release`: a requirement stated by a typical value alone is a warning (5.3: a performance
/// limit is what the gyro shall meet; a typical figure binds no gyro).
pub fn typical_only(spec: &Spec) -> Vec<Diagnostic> {
    spec.values
        .iter()
        .filter_map(|f| {
            let q = f.qualifiers.as_ref().filter(|q| !q.limited)?;
            Some((f, q.typical_location.unwrap_or(f.location)))
        })
        .filter(|(f, _)| spec.clauses.get(&f.clause.id).is_none_or(|n| n.applicable))
        .map(|(f, location)| {
            Diagnostic::warning(
                "limits/typical-only",
                format!(
                    "{} {}: {} states only a typical value, {}; a typical figure binds no gyro, so a release states the limit it shall meet (`maximum`, `minimum` or `value`) beside it",
                    f.clause.id,
                    f.clause.title,
                    f.blank.name,
                    text(&f.value)
                ),
            )
            .clauses([f.clause.id.clone(), "5.3".to_owned()])
            .at(format!("{}.typical", f.path), location)
        })
        .collect()
}
