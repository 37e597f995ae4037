//! Limits as datasheets state them: the mapping form of a requirement's value with its qualifiers,
//! and the decision rule that turns a limit into acceptance.
//!
//! IEEE 1431-2004 5.3 asks each performance limit to say which statistic it is and under which
//! conditions it holds; datasheets add typical figures, one-sided limits and the basis of a figure
//! (production test or characterization). ISO/IEC 17025:2017 7.1.3 asks for the decision rule to be
//! agreed before testing: simple acceptance, or guarded acceptance with a guard band.
//!
//! ```yaml
//! limit:
//!   maximum: 9 deg/s
//!   typical: 3 deg/s
//!   statistic: 3-sigma
//!   scope: population
//!   conditions: {temperature: -20 .. 60 degC, supply: 3.3 V}
//!   verification: test
//!   basis: characterization
//!   decision_rule: {rule: guarded, guard_band: 10 %}
//! ```

use serde::Serialize;

use super::fill::{self, BlankValue, Problem};
use super::node::{Key, Node, Value};
use crate::diagnostic::{Location, Severity};
use crate::quantity::{Dimension, Quantity, Range, Statistic, Unit};
use crate::standard::{Blank, BlankKind, Clause, ClauseRole, Part, SentencePart};
use crate::suggest;

/// The qualifier keys; any of them makes a mapping the qualified form of a requirement's value.
pub const QUALIFIER_KEYS: [&str; 9] = [
    "typical",
    "maximum",
    "minimum",
    "statistic",
    "scope",
    "conditions",
    "verification",
    "basis",
    "decision_rule",
];

/// The key of the decision rule, in the qualified form and in the `quality` section.
pub const DECISION_RULE_KEY: &str = "decision_rule";

/// The conditions a limit may be stated under, each with the kind of quantity it takes, a unit for
/// messages, and the words that introduce it in a sentence (for one value, for a range).
pub const CONDITIONS: [(&str, Dimension, &str, &str, &str); 9] = [
    ("temperature", Dimension::TEMPERATURE, "degC", "at", "over"),
    (
        "supply",
        Dimension::VOLTAGE,
        "V",
        "at a supply of",
        "over a supply of",
    ),
    (
        "bandwidth",
        Dimension::FREQUENCY,
        "Hz",
        "in a bandwidth of",
        "in a bandwidth of",
    ),
    (
        "rate",
        Dimension::ANGULAR_RATE,
        "deg/s",
        "at an input rate of",
        "over input rates of",
    ),
    (
        "acceleration",
        Dimension::ACCELERATION,
        "g",
        "under an acceleration of",
        "over accelerations of",
    ),
    (
        "frequency",
        Dimension::FREQUENCY,
        "Hz",
        "at a frequency of",
        "over frequencies of",
    ),
    (
        "pressure",
        Dimension::PRESSURE,
        "Pa",
        "at a pressure of",
        "over pressures of",
    ),
    (
        "duration",
        Dimension::TIME,
        "s",
        "over",
        "over durations of",
    ),
    (
        "humidity",
        Dimension::DIMENSIONLESS,
        "%",
        "at a relative humidity of",
        "over a relative humidity of",
    ),
];

/// The key of a condition given in words.
pub const OTHER_CONDITION: &str = "other";

/// Whether a blank's value may take the qualified form: the values, tolerances and ranges of the
/// clause-5 requirements.
pub fn takes_qualifiers(clause: &Clause, blank: &Blank) -> bool {
    clause.part == Part::I
        && clause.role == ClauseRole::Requirement
        && clause.id.starts_with("5.")
        && matches!(
            blank.kind,
            BlankKind::Value | BlankKind::Tolerance | BlankKind::Range
        )
}

/// Whether a node is the qualified form (a mapping with at least one qualifier key).
pub fn is_qualified(node: &Node) -> bool {
    match &node.value {
        Value::Map(entries) => entries
            .iter()
            .any(|(k, _)| QUALIFIER_KEYS.contains(&k.name.as_str())),
        _ => false,
    }
}

/// Which way the clause's sentence bounds a blank: "shall not exceed {x}" from above, "at least
/// {x}" from below, "shall be {x}" neither.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Sense {
    /// The sentence states an upper bound.
    Upper,
    /// The sentence states a lower bound.
    Lower,
    /// The sentence states the value itself.
    Neutral,
}

/// The sense of a blank in its clause's sentence, from the words before it; a blank joined to the
/// previous one by "and", "or" or "nor" takes that one's sense ("not exceed {a} of full scale and
/// {b} of output").
pub fn sense(clause: &Clause, blank: &Blank) -> Sense {
    let Some(index) = clause.blanks.iter().position(|b| std::ptr::eq(b, blank)) else {
        return Sense::Neutral;
    };
    let Some(sentence) = &clause.sentence else {
        return Sense::Neutral;
    };
    let mut walk = Walk {
        since: String::new(),
        previous: Sense::Neutral,
    };
    walk.to(&sentence.parts, index).unwrap_or(Sense::Neutral)
}

struct Walk {
    since: String,
    previous: Sense,
}

impl Walk {
    fn to(&mut self, parts: &[SentencePart], index: usize) -> Option<Sense> {
        for p in parts {
            match p {
                SentencePart::Text(t) => self.since.push_str(t),
                SentencePart::Blank(i) => {
                    let s = self.classify();
                    if *i == index {
                        return Some(s);
                    }
                    self.previous = s;
                    self.since.clear();
                }
                SentencePart::Optional(group) | SentencePart::Alternative { parts: group, .. } => {
                    if let Some(s) = self.to(group, index) {
                        return Some(s);
                    }
                }
            }
        }
        None
    }

    fn classify(&self) -> Sense {
        let t = self.since.trim_end().to_lowercase();
        const UPPER: [&str; 6] = [
            "not exceed",
            "within",
            "no more than",
            "at most",
            "more than",
            "later than",
        ];
        if UPPER.iter().any(|w| t.ends_with(w)) {
            Sense::Upper
        } else if t.ends_with("at least") {
            Sense::Lower
        } else if t.is_empty()
            || [" and", " or", " nor", ", nor"]
                .iter()
                .any(|w| t.ends_with(w) || t == w.trim())
        {
            self.previous
        } else {
            Sense::Neutral
        }
    }
}

/// What a statistic is taken over.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Scope {
    /// The population of gyros, unit to unit.
    Population,
    /// One gyro within one run.
    InRun,
}

/// How a requirement is verified.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Verification {
    /// By a test of 6.6.
    Test,
    /// By analysis.
    Analysis,
    /// By inspection.
    Inspection,
    /// By demonstration.
    Demonstration,
}

/// What a stated figure rests on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Basis {
    /// Tested on every production gyro.
    ProductionTest,
    /// Established by characterization of samples, not production tested.
    Characterization,
    /// Taken from a similar gyro.
    Similarity,
    /// Assumed by the writer where the source is silent.
    Assumed,
}

const SCOPES: [(&str, Scope); 2] = [("population", Scope::Population), ("in-run", Scope::InRun)];
const VERIFICATIONS: [(&str, Verification); 4] = [
    ("test", Verification::Test),
    ("analysis", Verification::Analysis),
    ("inspection", Verification::Inspection),
    ("demonstration", Verification::Demonstration),
];
const BASES: [(&str, Basis); 4] = [
    ("production-test", Basis::ProductionTest),
    ("characterization", Basis::Characterization),
    ("similarity", Basis::Similarity),
    ("assumed", Basis::Assumed),
];

impl Verification {
    /// The word printed ("analysis").
    pub fn word(self) -> &'static str {
        VERIFICATIONS
            .iter()
            .find(|(_, v)| *v == self)
            .map_or("", |(w, _)| w)
    }
}

impl Basis {
    /// The word written ("characterization").
    pub fn word(self) -> &'static str {
        BASES
            .iter()
            .find(|(_, v)| *v == self)
            .map_or("", |(w, _)| w)
    }
}

/// A condition a limit holds under.
#[derive(Clone, Debug, PartialEq)]
pub struct LimitCondition {
    /// Its key ("temperature", "supply", …, or "other").
    pub name: String,
    /// Its value.
    pub value: ConditionValue,
    /// Where it is.
    pub location: Location,
}

/// The value of a condition.
#[derive(Clone, Debug, PartialEq)]
pub enum ConditionValue {
    /// One value ("at 25 °C").
    Quantity(Quantity),
    /// A range ("over −20 °C to +60 °C").
    Range(Range),
    /// Words (the `other` condition).
    Text(String),
}

/// The decision rule of ISO/IEC 17025:2017 7.1.3.
#[derive(Clone, Debug, PartialEq)]
pub enum DecisionRule {
    /// A measured value conforms where it lies within the limit.
    Simple,
    /// A measured value conforms only where it lies within the limit narrowed by the guard band.
    Guarded(GuardBand),
}

/// A guard band: a fraction of the limit (% or ppm), or an amount in the limit's unit.
#[derive(Clone, Debug, PartialEq)]
pub enum GuardBand {
    /// A fraction of the limit (of the tolerance, for nominal ± tolerance).
    Relative(Quantity),
    /// An amount in the limit's kind of unit.
    Absolute(Quantity),
}

impl GuardBand {
    /// The band as written.
    pub fn quantity(&self) -> &Quantity {
        match self {
            GuardBand::Relative(q) | GuardBand::Absolute(q) => q,
        }
    }
}

/// A decision rule with where the writer stated it.
#[derive(Clone, Debug, PartialEq)]
pub struct StatedRule {
    /// The rule.
    pub rule: DecisionRule,
    /// Its YAML path.
    pub path: String,
    /// Where it is.
    pub location: Location,
}

/// The qualifiers of a requirement's value written in the qualified form.
#[derive(Clone, Debug, PartialEq)]
pub struct Qualifiers {
    /// How the clause's sentence bounds the blank.
    pub sense: Sense,
    /// A one-sided upper limit (`maximum`).
    pub maximum: Option<BlankValue>,
    /// A one-sided lower limit (`minimum`).
    pub minimum: Option<BlankValue>,
    /// A typical value.
    pub typical: Option<BlankValue>,
    /// Where the typical value is.
    pub typical_location: Option<Location>,
    /// Whether a limit is stated (`value`, `maximum` or `minimum`); false for a typical value only.
    pub limited: bool,
    /// The statistic, and whether it filled the clause's own statistic blank.
    pub statistic: Option<(Statistic, Location)>,
    /// True where the statistic is the clause's statistic blank (printed there, not again here).
    pub statistic_is_blank: bool,
    /// What the statistic is taken over.
    pub scope: Option<Scope>,
    /// The conditions the limit holds under.
    pub conditions: Vec<LimitCondition>,
    /// How the requirement is verified.
    pub verification: Option<Verification>,
    /// What the figure rests on.
    pub basis: Option<Basis>,
    /// The requirement's own decision rule.
    pub decision: Option<StatedRule>,
}

impl Qualifiers {
    /// The range of the `temperature` condition, if one is stated as a range.
    pub fn temperature_range(&self) -> Option<&Range> {
        self.conditions.iter().find_map(|c| match &c.value {
            ConditionValue::Range(r) if c.name == "temperature" => Some(r),
            _ => None,
        })
    }
}

fn get<'a>(entries: &'a [(Key, Node)], key: &str) -> Option<&'a (Key, Node)> {
    entries.iter().find(|(k, _)| k.name == key)
}

/// Sets the location of the problems pushed since `from` that have none to `key` at `location`.
fn locate(problems: &mut [Problem], from: usize, key: &str, location: Location) {
    for p in &mut problems[from..] {
        if p.at.is_none() {
            p.at = Some((key.to_owned(), location));
        }
    }
}

/// A scalar of the mapping as the node a blank reader takes, with the form's `unit` appended to a
/// bare number.
fn with_unit(node: &Node, unit: Option<&str>) -> Node {
    match (&node.value, unit) {
        (Value::Number(_, t), Some(u)) => Node {
            value: Value::String(format!("{t} {u}")),
            location: node.location,
        },
        _ => node.clone(),
    }
}

/// A number standing for a quantity of unit one, so that plain-number blanks compare too.
fn as_quantity(v: &BlankValue) -> Option<Quantity> {
    match v {
        BlankValue::Quantity(q) => Some(q.clone()),
        BlankValue::Number(x, _) => Some(Quantity::new(*x, Unit::one())),
        _ => None,
    }
}

/// Reads the qualified form of a requirement's value: the value the blank holds (the compact
/// `value`, the one-sided limit, both ends as a range, or the typical value alone), and its
/// qualifiers. Problems carry the key they are about.
pub(super) fn read(
    clause: &Clause,
    blank: &Blank,
    node: &Node,
) -> (Option<BlankValue>, Option<Qualifiers>, Vec<Problem>) {
    let mut problems = Vec::new();
    let Value::Map(entries) = &node.value else {
        return (None, None, problems);
    };
    let allowed: Vec<&str> = ["value", "unit"]
        .into_iter()
        .chain(QUALIFIER_KEYS)
        .collect();
    for (k, _) in entries {
        if !allowed.contains(&k.name.as_str()) {
            let hint = suggest::closest(&k.name, allowed.iter().copied())
                .map(|s| format!("; did you mean `{s}`?"))
                .unwrap_or_default();
            problems.push(
                Problem::error(
                    "schema/unknown-key",
                    format!(
                        "`{}` is not a field of the qualified form of {} (fields: {}){hint}",
                        k.name,
                        blank.name,
                        allowed.join(", ")
                    ),
                )
                .at(&k.name, k.location),
            );
        }
    }
    let unit = get(entries, "unit").and_then(|(_, n)| n.value.scalar_text());
    let part = |key: &str, whole: bool, problems: &mut Vec<Problem>| {
        let (k, n) = get(entries, key)?;
        let start = problems.len();
        let n = with_unit(n, unit);
        let v = if whole {
            fill::read_kind(blank, &n, problems)
        } else {
            fill::read_value(blank, &n, problems)
        };
        locate(problems, start, &k.name, n.location);
        v.map(|v| (v, k.location))
    };
    let value = part("value", true, &mut problems);
    let maximum = part("maximum", false, &mut problems);
    let minimum = part("minimum", false, &mut problems);
    let typical = part("typical", false, &mut problems);
    let sense = sense(clause, blank);
    let words = |s: Sense| match s {
        Sense::Upper => "an upper bound",
        Sense::Lower => "a lower bound",
        Sense::Neutral => "the value itself",
    };
    if let (Some(_), Some((_, loc))) = (&value, maximum.as_ref().or(minimum.as_ref())) {
        problems.push(
            Problem::error(
                "limits/conflicting-limit",
                format!(
                    "{}: give the limit once, as `value` or as `maximum`/`minimum`",
                    blank.name
                ),
            )
            .at(
                if maximum.is_some() {
                    "maximum"
                } else {
                    "minimum"
                },
                *loc,
            ),
        );
    }
    for (key, given, wrong) in [
        ("maximum", &maximum, Sense::Lower),
        ("minimum", &minimum, Sense::Upper),
    ] {
        if let Some((_, loc)) = given
            && sense == wrong
        {
            let other = if key == "maximum" {
                "minimum"
            } else {
                "maximum"
            };
            problems.push(
                Problem::error(
                    "limits/bound-against-sentence",
                    format!(
                        "{}: the sentence of {} states {} here, so a `{key}` contradicts it; write `{other}` or `value`",
                        blank.name,
                        clause.id,
                        words(sense)
                    ),
                )
                .at(key, *loc),
            );
        }
    }
    let stated = match (&value, &maximum, &minimum) {
        (Some((v, _)), _, _) => Some(v.clone()),
        (None, Some((hi, loc)), Some((lo, _))) => match (as_quantity(lo), as_quantity(hi)) {
            (Some(lo), Some(hi)) => match Range::from_quantities(lo, hi) {
                Ok(r) => Some(BlankValue::Range(r)),
                Err(e) => {
                    problems.push(
                        Problem::error(
                            "unit/reversed-range",
                            format!("{}: minimum and maximum: {e}", blank.name),
                        )
                        .at("maximum", *loc),
                    );
                    None
                }
            },
            _ => None,
        },
        (None, Some((v, _)), None) | (None, None, Some((v, _))) => Some(v.clone()),
        (None, None, None) => typical.as_ref().map(|(v, _)| v.clone()),
    };
    let limited = value.is_some() || maximum.is_some() || minimum.is_some();
    if !limited && typical.is_none() && !problems.iter().any(|p| p.severity == Severity::Error) {
        problems.push(Problem::error(
            "schema/missing-key",
            format!(
                "{}: the qualified form states the figure as `value`, `maximum`, `minimum` or `typical`",
                blank.name
            ),
        ));
    }
    if let Some((t, loc)) = &typical {
        typical_beyond(
            blank,
            sense,
            t,
            *loc,
            &value,
            &maximum,
            &minimum,
            &mut problems,
        );
    }
    let statistic = get(entries, "statistic").and_then(|(k, n)| {
        let text = n.value.scalar_text()?;
        match Statistic::parse(text) {
            Ok(s) => Some((s, n.location)),
            Err(e) => {
                problems.push(
                    Problem::error("schema/bad-choice", format!("{}: {e}", blank.name))
                        .at(&k.name, n.location),
                );
                None
            }
        }
    });
    let scope = choice(entries, "scope", &SCOPES, blank, &mut problems);
    let verification = choice(
        entries,
        "verification",
        &VERIFICATIONS,
        blank,
        &mut problems,
    );
    let basis = choice(entries, "basis", &BASES, blank, &mut problems);
    let conditions = get(entries, "conditions")
        .map(|(k, n)| conditions(blank, k, n, &mut problems))
        .unwrap_or_default();
    let decision = get(entries, DECISION_RULE_KEY).and_then(|(k, n)| {
        let start = problems.len();
        let rule = decision_rule(n, stated.as_ref(), &mut problems);
        locate(&mut problems, start, &k.name, n.location);
        rule.map(|rule| StatedRule {
            rule,
            path: k.name.clone(),
            location: n.location,
        })
    });
    let qualifiers = Qualifiers {
        sense,
        maximum: maximum.map(|(v, _)| v),
        minimum: minimum.map(|(v, _)| v),
        typical_location: get(entries, "typical").map(|(_, n)| n.location),
        typical: typical.map(|(v, _)| v),
        limited,
        statistic,
        statistic_is_blank: false,
        scope,
        conditions,
        verification,
        basis,
        decision,
    };
    (stated, Some(qualifiers), problems)
}

/// A typical value beyond the limit stated beside it is a warning: the figure cannot be typical of
/// gyros that meet the limit.
#[allow(clippy::too_many_arguments)]
fn typical_beyond(
    blank: &Blank,
    sense: Sense,
    typical: &BlankValue,
    location: Location,
    value: &Option<(BlankValue, Location)>,
    maximum: &Option<(BlankValue, Location)>,
    minimum: &Option<(BlankValue, Location)>,
    problems: &mut Vec<Problem>,
) {
    let Some(t) = as_quantity(typical) else {
        return;
    };
    let upper = maximum.as_ref().or(match sense {
        Sense::Upper => value.as_ref(),
        _ => None,
    });
    let lower = minimum.as_ref().or(match sense {
        Sense::Lower => value.as_ref(),
        _ => None,
    });
    let beyond = |limit: &Option<&(BlankValue, Location)>, above: bool| {
        limit
            .and_then(|(v, _)| as_quantity(v))
            .filter(|l| l.dimension() == t.dimension())
            .filter(|l| {
                if above {
                    t.si().abs() > l.si().abs()
                } else {
                    t.si() < l.si()
                }
            })
    };
    for (limit, above) in [(upper, true), (lower, false)] {
        if let Some(l) = beyond(&limit, above) {
            problems.push(Problem {
                code: "limits/typical-beyond-limit",
                severity: Severity::Warning,
                message: format!(
                    "{}: the typical value {t} lies beyond the limit {l} it is stated beside",
                    blank.name
                ),
                at: Some(("typical".to_owned(), location)),
            });
        }
    }
}

fn choice<T: Copy>(
    entries: &[(Key, Node)],
    key: &str,
    options: &[(&str, T)],
    blank: &Blank,
    problems: &mut Vec<Problem>,
) -> Option<T> {
    let (k, n) = get(entries, key)?;
    let text = n.value.scalar_text().unwrap_or("").trim();
    if let Some((_, v)) = options.iter().find(|(w, _)| *w == text) {
        return Some(*v);
    }
    let words: Vec<&str> = options.iter().map(|(w, _)| *w).collect();
    let hint = suggest::closest(text, words.iter().copied())
        .map(|s| format!("; did you mean `{s}`?"))
        .unwrap_or_default();
    problems.push(
        Problem::error(
            "schema/bad-choice",
            format!(
                "{}: `{}` must be one of {}, found {}{hint}",
                blank.name,
                key,
                words.join(", "),
                if text.is_empty() {
                    n.value.kind_name().to_owned()
                } else {
                    format!("\"{text}\"")
                }
            ),
        )
        .at(&k.name, n.location),
    );
    None
}

/// Reads the `conditions` mapping: each known condition a value or a range of its kind of quantity,
/// `other` in words.
fn conditions(
    blank: &Blank,
    key: &Key,
    node: &Node,
    problems: &mut Vec<Problem>,
) -> Vec<LimitCondition> {
    let Value::Map(entries) = &node.value else {
        problems.push(
            Problem::error(
                "schema/wrong-type",
                format!(
                    "{}: `conditions` is a mapping of conditions (temperature, supply, bandwidth, …), found {}",
                    blank.name,
                    node.value.kind_name()
                ),
            )
            .at(&key.name, node.location),
        );
        return Vec::new();
    };
    let names: Vec<&str> = CONDITIONS
        .iter()
        .map(|c| c.0)
        .chain([OTHER_CONDITION])
        .collect();
    let mut out = Vec::new();
    for (k, n) in entries {
        let sub = format!("conditions.{}", k.name);
        let Some(text) = n.value.scalar_text() else {
            problems.push(
                Problem::error(
                    "schema/wrong-type",
                    format!(
                        "{}: condition `{}` takes a value or a range, found {}",
                        blank.name,
                        k.name,
                        n.value.kind_name()
                    ),
                )
                .at(&sub, n.location),
            );
            continue;
        };
        if k.name == OTHER_CONDITION {
            out.push(LimitCondition {
                name: k.name.clone(),
                value: ConditionValue::Text(text.to_owned()),
                location: n.location,
            });
            continue;
        }
        let Some((_, dim, example, _, _)) = CONDITIONS.iter().find(|c| c.0 == k.name) else {
            let hint = suggest::closest(&k.name, names.iter().copied())
                .map(|s| format!("; did you mean `{s}`?"))
                .unwrap_or_default();
            problems.push(
                Problem::error(
                    "schema/unknown-key",
                    format!(
                        "{}: `{}` is not a condition (conditions: {}){hint}",
                        blank.name,
                        k.name,
                        names.join(", ")
                    ),
                )
                .at(&sub, k.location),
            );
            continue;
        };
        match condition_value(text, *dim) {
            Ok(value) => out.push(LimitCondition {
                name: k.name.clone(),
                value,
                location: n.location,
            }),
            Err((code, why)) => problems.push(
                Problem::error(
                    code,
                    format!(
                        "{}: condition `{}` takes a {} such as \"{}\" or a range such as \"-20 .. 60 {example}\"; {why}",
                        blank.name,
                        k.name,
                        dim.name(),
                        if *dim == Dimension::TEMPERATURE {
                            "25 degC".to_owned()
                        } else {
                            format!("10 {example}")
                        }
                    ),
                )
                .at(&sub, n.location),
            ),
        }
    }
    out
}

/// A condition's text as a value or a range of dimension `dim`; the code and the reason otherwise.
fn condition_value(text: &str, dim: Dimension) -> Result<ConditionValue, (&'static str, String)> {
    let t = text.trim();
    if t.parse::<f64>().is_ok() && dim != Dimension::DIMENSIONLESS {
        return Err(("unit/missing", format!("\"{t}\" has no unit")));
    }
    let is_range =
        t.contains("..") || t.contains(" to ") || t.starts_with('±') || t.starts_with("+-");
    let parsed = if is_range {
        Range::parse_for(t, dim).map(ConditionValue::Range)
    } else {
        Quantity::parse_for(t, dim).map(ConditionValue::Quantity)
    };
    match parsed {
        Ok(ConditionValue::Range(r)) if r.dimension() != dim => Err((
            "unit/wrong-dimension",
            format!("\"{t}\" is a {}", r.dimension().name()),
        )),
        Ok(ConditionValue::Quantity(q)) if q.dimension() != dim => Err((
            "unit/wrong-dimension",
            format!("\"{t}\" is a {}", q.dimension().name()),
        )),
        Ok(v) => Ok(v),
        Err(e) => {
            let code = match e {
                crate::quantity::QuantityError::Unit(_) => "unit/unknown",
                crate::quantity::QuantityError::WrongDimension { .. } => "unit/wrong-dimension",
                crate::quantity::QuantityError::Reversed { .. } => "unit/reversed-range",
                _ => "unit/syntax",
            };
            Err((code, e.to_string()))
        }
    }
}

/// Reads a decision rule: `simple`, or `{rule: simple | guarded, guard_band: …}`. The guard band
/// is relative (% or ppm of the limit) or, where the limit is known (`limit`), absolute in the
/// limit's kind of unit, and smaller than the limit. Problems carry their sub-key where there is
/// one.
pub(super) fn decision_rule(
    node: &Node,
    limit: Option<&BlankValue>,
    problems: &mut Vec<Problem>,
) -> Option<DecisionRule> {
    let (rule_node, band) = match &node.value {
        Value::String(_) => (Some(node), None),
        Value::Map(entries) => {
            for (k, _) in entries {
                if k.name != "rule" && k.name != "guard_band" {
                    let hint = suggest::closest(&k.name, ["rule", "guard_band"])
                        .map(|s| format!("; did you mean `{s}`?"))
                        .unwrap_or_default();
                    problems.push(
                        Problem::error(
                            "schema/unknown-key",
                            format!(
                                "`{}` is not a field of a decision rule (fields: rule, guard_band){hint}",
                                k.name
                            ),
                        )
                        .at(&format!("{DECISION_RULE_KEY}.{}", k.name), k.location),
                    );
                }
            }
            (
                get(entries, "rule").map(|(_, n)| n),
                get(entries, "guard_band"),
            )
        }
        other => {
            problems.push(Problem::error(
                "schema/wrong-type",
                format!(
                    "a decision rule is `simple`, `guarded` with a `guard_band`, or a mapping {{rule, guard_band}}; found {}",
                    other.kind_name()
                ),
            ));
            return None;
        }
    };
    let rule_text = rule_node.and_then(|n| n.value.scalar_text()).map(str::trim);
    let guarded = match rule_text {
        Some("simple") => false,
        Some("guarded") => true,
        None if band.is_some() => true,
        found => {
            let found = found.unwrap_or("nothing");
            let hint = suggest::closest(found, ["simple", "guarded"])
                .map(|s| format!("; did you mean `{s}`?"))
                .unwrap_or_default();
            let mut p = Problem::error(
                "schema/bad-choice",
                format!(
                    "the decision rule must be simple or guarded (ISO/IEC 17025 7.1.3), found \"{found}\"{hint}"
                ),
            );
            if let Some(n) = rule_node
                && !std::ptr::eq(n, node)
            {
                p = p.at(&format!("{DECISION_RULE_KEY}.rule"), n.location);
            }
            problems.push(p);
            return None;
        }
    };
    let sub = format!("{DECISION_RULE_KEY}.guard_band");
    match (guarded, band) {
        (false, None) => Some(DecisionRule::Simple),
        (false, Some((k, _))) => {
            problems.push(
                Problem::error(
                    "decision/guard-band-without-guarded",
                    "simple acceptance has no guard band; write `rule: guarded` or remove `guard_band`",
                )
                .at(&sub, k.location),
            );
            None
        }
        (true, None) => {
            problems.push(Problem::error(
                "decision/missing-guard-band",
                "guarded acceptance needs its `guard_band` (a fraction of the limit such as \"10 %\", or an amount in the limit's unit)",
            ));
            None
        }
        (true, Some((_, n))) => guard_band(n, limit, problems, &sub).map(DecisionRule::Guarded),
    }
}

fn guard_band(
    node: &Node,
    limit: Option<&BlankValue>,
    problems: &mut Vec<Problem>,
    sub: &str,
) -> Option<GuardBand> {
    let fail = |problems: &mut Vec<Problem>, code: &'static str, message: String| {
        problems.push(Problem::error(code, message).at(sub, node.location));
        None
    };
    let Some(text) = node.value.scalar_text() else {
        return fail(
            problems,
            "schema/wrong-type",
            format!(
                "the guard band is a value such as \"10 %\", found {}",
                node.value.kind_name()
            ),
        );
    };
    let q = match Quantity::parse(text) {
        Ok(q) if q.unit.is_one() => {
            return fail(
                problems,
                "unit/missing",
                format!(
                    "the guard band \"{}\" needs a unit: % or ppm of the limit, or the limit's unit",
                    text.trim()
                ),
            );
        }
        Ok(q) => q,
        Err(e) => return fail(problems, "unit/unknown", format!("the guard band: {e}")),
    };
    if q.value() < 0.0 {
        return fail(
            problems,
            "decision/negative-guard-band",
            format!(
                "the guard band {q} is negative; a guard band narrows the limit by a positive amount"
            ),
        );
    }
    if q.dimension() == Dimension::DIMENSIONLESS {
        if q.si_difference() >= 1.0 {
            return fail(
                problems,
                "decision/guard-band-exceeds-limit",
                format!("the guard band {q} is not smaller than the limit it narrows (100 %)"),
            );
        }
        return Some(GuardBand::Relative(q));
    }
    let Some(limit) = limit else {
        return fail(
            problems,
            "decision/guard-band-unit",
            format!(
                "the guard band {q} is an amount, but here it applies to every requirement, whatever its unit; give it as a fraction (% or ppm), or give an absolute guard band on the requirement"
            ),
        );
    };
    let half_width = match limit {
        BlankValue::Quantity(l) if l.dimension() == q.dimension() => Some(l.si_difference().abs()),
        BlankValue::Tolerance(t) if t.nominal.dimension() == q.dimension() => {
            Some(t.plus_si().min(t.minus_si()))
        }
        BlankValue::Range(r) if r.dimension() == q.dimension() => {
            Some(0.5 * (r.high.si() - r.low.si()))
        }
        _ => None,
    };
    let Some(half_width) = half_width else {
        let unit = match limit {
            BlankValue::Quantity(l) => l.unit.to_string(),
            BlankValue::Tolerance(t) => t.nominal.unit.to_string(),
            BlankValue::Range(r) => r.low.unit.to_string(),
            _ => "no unit".to_owned(),
        };
        return fail(
            problems,
            "decision/guard-band-unit",
            format!(
                "the guard band {q} ({}) is not of the limit's kind ({unit}); give it in the limit's unit, or as % or ppm",
                q.dimension().name()
            ),
        );
    };
    if q.si_difference() >= half_width {
        return fail(
            problems,
            "decision/guard-band-exceeds-limit",
            format!("the guard band {q} is not smaller than the limit it narrows"),
        );
    }
    Some(GuardBand::Absolute(q))
}
