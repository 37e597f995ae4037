//! Reading one blank's value: the kinds of blank of IEEE 1431-2004 Part I and Part II, each checked
//! against the units or choices the catalog allows.

use super::node::{Node, Value};
use super::qualifiers::{self, Qualifiers};
use crate::diagnostic::{Diagnostic, Location, Severity};
use crate::quantity::{Dimension, Quantity, QuantityError, Range, Statistic, Tolerance, Unit};
use crate::standard::{Blank, BlankKind, Clause, Part};
use crate::suggest;

/// The value of a filled blank.
#[derive(Clone, Debug, PartialEq)]
pub enum BlankValue {
    /// A single value with its unit (or a bare number where the blank has no unit).
    Quantity(Quantity),
    /// A bare count or ratio where the blank has no unit.
    Number(f64, String),
    /// A range low .. high.
    Range(Range),
    /// Nominal ± tolerance.
    Tolerance(Tolerance),
    /// A statistic qualifier.
    Statistic(Statistic),
    /// One of the blank's choices, a unit choice, free text or a drawing reference.
    Text(String),
}

impl BlankValue {
    /// The quantity, for value blanks.
    pub fn as_quantity(&self) -> Option<&Quantity> {
        match self {
            BlankValue::Quantity(q) => Some(q),
            _ => None,
        }
    }

    /// The text, for choice, text and reference blanks.
    pub fn as_text(&self) -> Option<&str> {
        match self {
            BlankValue::Text(t) => Some(t),
            _ => None,
        }
    }
}

/// Whether cvgspec fills the blank itself: the "shall conform to the requirements of clause ___"
/// references of the Part II results subclauses, which the Annex C trace determines.
pub fn is_computed(clause: &Clause, blank: &Blank) -> bool {
    blank.kind == BlankKind::ClauseReference && clause.part == Part::II
}

/// What went wrong with a value, before the location and clause are attached.
pub(super) struct Problem {
    pub code: &'static str,
    pub severity: Severity,
    pub message: String,
    /// The key below the value's node the problem is about (a field of a mapping form), with its
    /// location; `None` for the node itself.
    pub at: Option<(String, Location)>,
}

impl Problem {
    pub(super) fn error(code: &'static str, message: impl Into<String>) -> Problem {
        Problem {
            code,
            severity: Severity::Error,
            message: message.into(),
            at: None,
        }
    }

    /// Points the problem at a key below the value's node.
    pub(super) fn at(mut self, key: &str, location: Location) -> Problem {
        self.at = Some((key.to_owned(), location));
        self
    }
}

/// Reads a blank's node. Returns the value (if usable), its qualifiers where the writer used the
/// qualified form of a requirement's value, and the problems found; a warning keeps the value, an
/// error drops it.
pub(super) fn read(
    clause: &Clause,
    blank: &Blank,
    node: &Node,
) -> (Option<BlankValue>, Option<Qualifiers>, Vec<Problem>) {
    if qualifiers::takes_qualifiers(clause, blank) && qualifiers::is_qualified(node) {
        let (value, q, problems) = qualifiers::read(clause, blank, node);
        if problems.iter().any(|p| p.severity == Severity::Error) {
            return (None, None, problems);
        }
        return (value, q, problems);
    }
    let (value, problems) = read_plain(clause, blank, node);
    (value, None, problems)
}

/// A value, range or tolerance blank's node in its compact or plain mapping form.
pub(super) fn read_kind(
    blank: &Blank,
    node: &Node,
    problems: &mut Vec<Problem>,
) -> Option<BlankValue> {
    match blank.kind {
        BlankKind::Range => read_range(blank, node, problems),
        BlankKind::Tolerance => read_tolerance(blank, node, problems),
        _ => read_value(blank, node, problems),
    }
}

fn read_plain(clause: &Clause, blank: &Blank, node: &Node) -> (Option<BlankValue>, Vec<Problem>) {
    let mut problems = Vec::new();
    let value = match blank.kind {
        BlankKind::Value => read_value(blank, node, &mut problems),
        BlankKind::Range => read_range(blank, node, &mut problems),
        BlankKind::Tolerance => read_tolerance(blank, node, &mut problems),
        BlankKind::Statistic => read_statistic(blank, node, &mut problems),
        BlankKind::Choice | BlankKind::UnitChoice => read_choice(blank, node, &mut problems),
        BlankKind::Text | BlankKind::DrawingReference => read_text(node, &mut problems),
        BlankKind::ClauseReference if !is_computed(clause, blank) => read_text(node, &mut problems),
        BlankKind::ClauseReference => {
            problems.push(Problem {
                code: "schema/computed-blank",
                severity: Severity::Warning,
                message: format!(
                    "{} of {} is a clause cross-reference that cvgspec fills from the Annex C trace; the value written here is ignored",
                    blank.name, clause.id
                ),
                at: None,
            });
            None
        }
    };
    if problems.iter().any(|p| p.severity == Severity::Error) {
        (None, problems)
    } else {
        (value, problems)
    }
}

/// The units a blank accepts, in words: its alternatives, the other kinds it admits, and the
/// inverses where the writer may state one (5.3.2 lists "(deg/s)/V, (deg/s)/Hz", admits the digital
/// and whole-angle forms of 8.3, and each of their inverses).
fn accepted(blank: &Blank) -> String {
    let mut units: Vec<&str> = blank.units.iter().map(String::as_str).collect();
    for k in &blank.kinds {
        if !units.contains(&k.as_str()) {
            units.push(k);
        }
    }
    let mut list = units.join(", ");
    if blank.open_unit {
        list.push_str(if list.is_empty() {
            "any unit"
        } else {
            ", or another unit of the same kind"
        });
    }
    if blank.inverse {
        let inverses: Vec<String> = units
            .iter()
            .filter_map(|u| Unit::parse(u).ok()?.inverse())
            .map(|u| u.canonical().to_owned())
            .collect();
        list.push_str(&format!(
            "; or the inverse of any of them ({}), inverted on load",
            inverses.join(", ")
        ));
    }
    list
}

/// Checks a parsed unit against a list of allowed units: exact member, same dimension (open list, or
/// a warning), or wrong dimension (an error).
/// `dims` are the dimensions the catalog admits for the value (an open list may admit more kinds than
/// its listed units show, e.g. one scale factor kind per 8.3 output form); empty means those of `units`.
fn check_unit(
    unit: &Unit,
    units: &[String],
    dims: &[Dimension],
    open: bool,
    what: &str,
    takes: Option<String>,
    problems: &mut Vec<Problem>,
) -> bool {
    if units.is_empty() {
        return true;
    }
    let listed = |u: &String| Unit::parse_for(u, unit.dimension()).ok();
    if units.iter().filter_map(listed).any(|l| l.same_as(unit)) {
        return true;
    }
    let same_dimension = dims.contains(&unit.dimension())
        || units.iter().any(|u| {
            Unit::parse_for(u, unit.dimension()).is_ok_and(|l| l.dimension() == unit.dimension())
        });
    // An SI prefix of a listed unit is that unit at another scale ("mrad" where the standard lists
    // "urad"): no reason to warn.
    let prefix_of_listed = || {
        units
            .iter()
            .filter_map(listed)
            .any(|l| l.shares_si_base(unit))
    };
    if same_dimension {
        if !open && !prefix_of_listed() {
            problems.push(Problem {
                code: "unit/not-in-standard-list",
                severity: Severity::Warning,
                message: format!(
                    "{what} is in {}, which is of the right kind but not one of the units the standard lists here ({})",
                    unit.canonical(),
                    units.join(", ")
                ),
                at: None,
            });
        }
        true
    } else {
        problems.push(Problem::error(
            "unit/wrong-dimension",
            format!(
                "{what} is in {} ({}), but this blank takes {}",
                unit.canonical(),
                unit.dimension().name(),
                takes.unwrap_or_else(|| units.join(", "))
            ),
        ));
        false
    }
}

fn quantity_problem(e: &QuantityError, blank: &Blank) -> Problem {
    let code = match e {
        QuantityError::Unit(_) => "unit/unknown",
        QuantityError::NotFinite { .. } => "unit/not-finite",
        QuantityError::WrongDimension { .. } => "unit/wrong-dimension",
        QuantityError::Reversed { .. } => "unit/reversed-range",
        QuantityError::NegativeTolerance { .. } => "unit/negative-tolerance",
        _ => "unit/syntax",
    };
    let expected = accepted(blank);
    let tail = if expected.is_empty() {
        String::new()
    } else {
        format!(" (accepted: {expected})")
    };
    Problem::error(code, format!("{}: {e}{tail}", blank.name))
}

/// Text of a scalar for quantity parsing; a mapping is handled by the caller.
fn scalar<'a>(node: &'a Node, blank: &Blank, problems: &mut Vec<Problem>) -> Option<&'a str> {
    match &node.value {
        Value::String(s) | Value::Number(_, s) => Some(s),
        other => {
            problems.push(Problem::error(
                "schema/wrong-type",
                format!(
                    "{} expects {}, found {}",
                    blank.name,
                    kind_phrase(blank),
                    other.kind_name()
                ),
            ));
            None
        }
    }
}

fn kind_phrase(blank: &Blank) -> String {
    let units = accepted(blank);
    let of = if units.is_empty() {
        String::new()
    } else {
        format!(" in {units}")
    };
    match blank.kind {
        BlankKind::Value => format!("a value{of} such as \"{}\"", example(blank)),
        BlankKind::Range => format!("a range{of} such as \"low .. high unit\""),
        BlankKind::Tolerance => format!("a nominal ± tolerance{of}"),
        BlankKind::Statistic => "a statistic such as maximum or 1-sigma".to_owned(),
        BlankKind::Choice | BlankKind::UnitChoice => {
            format!("one of {}", blank.choices.join(", "))
        }
        _ => "text".to_owned(),
    }
}

fn example(blank: &Blank) -> String {
    match blank.units.first() {
        Some(u) => format!("10 {u}"),
        None => "10".to_owned(),
    }
}

/// A value whose text names its unit: a quantity, a range or a tolerance.
trait Parsed: Sized {
    fn parse(text: &str) -> Result<Self, QuantityError>;
    fn parse_for(text: &str, d: Dimension) -> Result<Self, QuantityError>;
    /// The dimension the blank's units constrain (the nominal's, for a tolerance).
    fn dimension(&self) -> Dimension;
}

impl Parsed for Quantity {
    fn parse(text: &str) -> Result<Self, QuantityError> {
        Quantity::parse(text)
    }
    fn parse_for(text: &str, d: Dimension) -> Result<Self, QuantityError> {
        Quantity::parse_for(text, d)
    }
    fn dimension(&self) -> Dimension {
        self.unit.dimension()
    }
}

impl Parsed for Range {
    fn parse(text: &str) -> Result<Self, QuantityError> {
        Range::parse(text)
    }
    fn parse_for(text: &str, d: Dimension) -> Result<Self, QuantityError> {
        Range::parse_for(text, d)
    }
    fn dimension(&self) -> Dimension {
        self.low.unit.dimension()
    }
}

impl Parsed for Tolerance {
    fn parse(text: &str) -> Result<Self, QuantityError> {
        Tolerance::parse(text)
    }
    fn parse_for(text: &str, d: Dimension) -> Result<Self, QuantityError> {
        Tolerance::parse_for(text, d)
    }
    fn dimension(&self) -> Dimension {
        self.nominal.unit.dimension()
    }
}

/// Parses a value for a blank, resolving spellings whose meaning depends on the dimension ("g" is
/// gravity for an acceleration, gram for a mass) by the dimensions the blank admits.
fn parse_for_blank<T: Parsed>(text: &str, dims: &[Dimension]) -> Result<T, QuantityError> {
    let first = T::parse(text);
    if let Ok(v) = &first
        && (dims.is_empty() || dims.contains(&v.dimension()))
    {
        return first;
    }
    for d in dims {
        if let Ok(v) = T::parse_for(text, *d)
            && v.dimension() == *d
        {
            return Ok(v);
        }
    }
    first
}

fn map_get<'a>(node: &'a Node, key: &str) -> Option<&'a Node> {
    match &node.value {
        Value::Map(entries) => entries.iter().find(|(k, _)| k.name == key).map(|(_, n)| n),
        _ => None,
    }
}

/// Keys of a mapping form that are not among `allowed`.
fn unknown_keys(node: &Node, allowed: &[&str], blank: &Blank, problems: &mut Vec<Problem>) {
    if let Value::Map(entries) = &node.value {
        for (k, _) in entries {
            if !allowed.contains(&k.name.as_str()) {
                let hint = suggest::closest(&k.name, allowed.iter().copied())
                    .map(|s| format!("; did you mean `{s}`?"))
                    .unwrap_or_default();
                problems.push(Problem::error(
                    "schema/unknown-key",
                    format!(
                        "`{}` is not a field of the mapping form of {} (fields: {}){hint}",
                        k.name,
                        blank.name,
                        allowed.join(", ")
                    ),
                ));
            }
        }
    }
}

/// Joins a mapping form's number and unit into the compact text the quantity parser reads.
fn part_text(node: &Node, key: &str, unit: Option<&str>) -> Option<String> {
    let n = map_get(node, key)?;
    let t = n.value.scalar_text()?;
    Some(match unit {
        Some(u) => format!("{t} {u}"),
        None => t.to_owned(),
    })
}

fn unit_field(node: &Node, key: &str) -> Option<String> {
    map_get(node, key)
        .and_then(|n| n.value.scalar_text())
        .map(str::to_owned)
}

pub(super) fn read_value(
    blank: &Blank,
    node: &Node,
    problems: &mut Vec<Problem>,
) -> Option<BlankValue> {
    let dims = &blank.dimensions;
    let text = if matches!(node.value, Value::Map(_)) {
        unknown_keys(node, &["value", "unit"], blank, problems);
        let unit = unit_field(node, "unit");
        match part_text(node, "value", unit.as_deref()) {
            Some(t) => t,
            None => {
                problems.push(Problem::error(
                    "schema/wrong-type",
                    format!("{}: the mapping form needs `value` and `unit`", blank.name),
                ));
                return None;
            }
        }
    } else {
        scalar(node, blank, problems)?.to_owned()
    };
    if blank.units.is_empty() && !blank.open_unit {
        return match text.trim().parse::<f64>() {
            Ok(v) if v.is_finite() => Some(BlankValue::Number(v, text.trim().to_owned())),
            _ => {
                problems.push(Problem::error(
                    "schema/wrong-type",
                    format!("{} expects a plain number, found \"{text}\"", blank.name),
                ));
                None
            }
        };
    }
    if text.trim().parse::<f64>().is_ok() {
        problems.push(Problem::error(
            "unit/missing",
            format!(
                "{} needs a unit: write it as \"{} {}\" (accepted: {})",
                blank.name,
                text.trim(),
                blank.units.first().map_or("unit", String::as_str),
                accepted(blank)
            ),
        ));
        return None;
    }
    match parse_for_blank::<Quantity>(&text, dims) {
        Ok(q) => {
            check_unit(
                &q.unit,
                &blank.units,
                &blank.dimensions,
                blank.open_unit,
                &blank.name,
                listed(blank),
                problems,
            );
            Some(BlankValue::Quantity(q))
        }
        Err(e) => {
            problems.push(quantity_problem(&e, blank));
            None
        }
    }
}

fn read_range(blank: &Blank, node: &Node, problems: &mut Vec<Problem>) -> Option<BlankValue> {
    let dims = &blank.dimensions;
    let parsed = if matches!(node.value, Value::Map(_)) {
        unknown_keys(node, &["min", "max", "unit"], blank, problems);
        let unit = unit_field(node, "unit");
        match (
            part_text(node, "min", unit.as_deref()),
            part_text(node, "max", unit.as_deref()),
        ) {
            (Some(lo), Some(hi)) => parse_for_blank::<Range>(&format!("{lo} .. {hi}"), dims),
            _ => {
                problems.push(Problem::error(
                    "schema/wrong-type",
                    format!(
                        "{}: the mapping form needs `min`, `max` and `unit`",
                        blank.name
                    ),
                ));
                return None;
            }
        }
    } else {
        parse_for_blank::<Range>(scalar(node, blank, problems)?, dims)
    };
    match parsed {
        Ok(r) => {
            check_unit(
                &r.low.unit,
                &blank.units,
                &blank.dimensions,
                blank.open_unit,
                &blank.name,
                listed(blank),
                problems,
            );
            Some(BlankValue::Range(r))
        }
        Err(e) => {
            problems.push(quantity_problem(&e, blank));
            None
        }
    }
}

fn read_tolerance(blank: &Blank, node: &Node, problems: &mut Vec<Problem>) -> Option<BlankValue> {
    let dims = &blank.dimensions;
    let parsed = if matches!(node.value, Value::Map(_)) {
        unknown_keys(
            node,
            &[
                "nominal",
                "plus",
                "minus",
                "tolerance",
                "unit",
                "tolerance_unit",
            ],
            blank,
            problems,
        );
        let unit = unit_field(node, "unit");
        let tol_unit = unit_field(node, "tolerance_unit").or_else(|| unit.clone());
        let nominal = part_text(node, "nominal", unit.as_deref());
        let sym = part_text(node, "tolerance", tol_unit.as_deref());
        let plus = part_text(node, "plus", tol_unit.as_deref());
        let minus = part_text(node, "minus", tol_unit.as_deref());
        let text = match (nominal, sym, plus, minus) {
            (Some(n), Some(t), None, None) => format!("{n} ± {t}"),
            (Some(n), None, Some(p), Some(m)) => {
                let m = m.trim_start_matches('-');
                format!("{n} +{p}/-{m}")
            }
            _ => {
                problems.push(Problem::error(
                    "schema/wrong-type",
                    format!(
                        "{}: the mapping form needs `nominal` and either `tolerance` or both `plus` and `minus`",
                        blank.name
                    ),
                ));
                return None;
            }
        };
        parse_for_blank::<Tolerance>(&text, dims)
    } else {
        parse_for_blank::<Tolerance>(scalar(node, blank, problems)?, dims)
    };
    let parsed = parsed.map(|t| inverted(blank, t, problems));
    match parsed {
        Ok(None) => None,
        Ok(Some(t)) => {
            let what = format!("the nominal of {}", blank.name);
            check_unit(
                &t.nominal.unit,
                &blank.units,
                &blank.dimensions,
                blank.open_unit,
                &what,
                listed(blank),
                problems,
            );
            if !blank.tolerance_units.is_empty() {
                let same_as_nominal = t.plus.unit.dimension() == t.nominal.unit.dimension();
                if !same_as_nominal {
                    let what = format!("the tolerance of {}", blank.name);
                    check_unit(
                        &t.plus.unit,
                        &blank.tolerance_units,
                        &[],
                        blank.open_tolerance_unit,
                        &what,
                        None,
                        problems,
                    );
                }
            }
            Some(BlankValue::Tolerance(t))
        }
        Err(e) => {
            problems.push(quantity_problem(&e, blank));
            None
        }
    }
}

/// The accepted units to name in a wrong-dimension error where the alternatives do not show them
/// all (other kinds, inverses); `None` to name the alternatives.
fn listed(blank: &Blank) -> Option<String> {
    (blank.inverse || !blank.kinds.is_empty()).then(|| accepted(blank))
}

/// A tolerance written as the inverse of the blank's kinds (5.3.2: "16384 LSB/(deg/s) ± 2 %") is
/// inverted (see [`Tolerance::inverse`]) and keeps its written form; any other stays as it is. `None`
/// (with an error) where the inverse has no finite bound.
fn inverted(blank: &Blank, t: Tolerance, problems: &mut Vec<Problem>) -> Option<Tolerance> {
    let d = t.nominal.unit.dimension();
    let inverse_kind = Dimension::DIMENSIONLESS
        .checked_div(d)
        .is_some_and(|inv| blank.dimensions.contains(&inv));
    if !blank.inverse || blank.dimensions.contains(&d) || !inverse_kind {
        return Some(t);
    }
    let inverse = t.inverse();
    if inverse.is_none() {
        problems.push(Problem::error(
            "unit/wrong-dimension",
            format!(
                "{} is written as an inverse, {t}, whose range reaches zero, so the scale factor has no finite bound",
                blank.name
            ),
        ));
    }
    inverse
}

fn read_statistic(blank: &Blank, node: &Node, problems: &mut Vec<Problem>) -> Option<BlankValue> {
    let text = scalar(node, blank, problems)?;
    match Statistic::parse(text) {
        Ok(s) => {
            if !blank.open_choice
                && !blank.choices.is_empty()
                && !blank.choices.iter().any(|c| c == s.canonical())
            {
                problems.push(Problem {
                    code: "schema/not-in-standard-list",
                    severity: Severity::Warning,
                    message: format!(
                        "{} is {}, which the standard does not list here ({})",
                        blank.name,
                        s.canonical(),
                        blank.choices.join(", ")
                    ),
                    at: None,
                });
            }
            Some(BlankValue::Statistic(s))
        }
        Err(e) => {
            problems.push(Problem::error(
                "schema/bad-choice",
                format!(
                    "{}: {e} (the standard lists {})",
                    blank.name,
                    blank.choices.join(", ")
                ),
            ));
            None
        }
    }
}

fn read_choice(blank: &Blank, node: &Node, problems: &mut Vec<Problem>) -> Option<BlankValue> {
    let text = scalar(node, blank, problems)?.trim();
    let options: Vec<&str> = blank
        .choices
        .iter()
        .map(String::as_str)
        .chain(blank.units.iter().map(String::as_str))
        .collect();
    if options.is_empty() || options.contains(&text) {
        return Some(BlankValue::Text(text.to_owned()));
    }
    if blank.kind == BlankKind::UnitChoice
        && let Ok(u) = Unit::parse(text)
        && options.contains(&u.canonical())
    {
        return Some(BlankValue::Text(u.canonical().to_owned()));
    }
    if blank.open_choice {
        problems.push(Problem {
            code: "schema/not-in-standard-list",
            severity: Severity::Warning,
            message: format!(
                "{} is \"{text}\", which is not among the standard's alternatives ({})",
                blank.name,
                options.join(", ")
            ),
            at: None,
        });
        return Some(BlankValue::Text(text.to_owned()));
    }
    let hint = suggest::closest(text, options.iter().copied())
        .map(|s| format!("; did you mean `{s}`?"))
        .unwrap_or_default();
    problems.push(Problem::error(
        "schema/bad-choice",
        format!(
            "{} must be one of {}, found \"{text}\"{hint}",
            blank.name,
            options.join(", ")
        ),
    ));
    None
}

fn read_text(node: &Node, problems: &mut Vec<Problem>) -> Option<BlankValue> {
    match &node.value {
        Value::String(s) | Value::Number(_, s) => Some(BlankValue::Text(s.clone())),
        other => {
            problems.push(Problem::error(
                "schema/wrong-type",
                format!("expected text, found {}", other.kind_name()),
            ));
            None
        }
    }
}

/// Turns a problem into a located diagnostic naming the blank's clause.
pub(super) fn diagnostic(p: Problem, clause: &Clause, path: &str, node: &Node) -> Diagnostic {
    let (path, location) = match &p.at {
        Some((key, location)) => (format!("{path}.{key}"), *location),
        None => (path.to_owned(), node.location),
    };
    Diagnostic::new(
        p.code,
        p.severity,
        format!("{} {}: {}", clause.id, clause.title, p.message),
    )
    .clauses([clause.id.clone()])
    .at(path, location)
}
