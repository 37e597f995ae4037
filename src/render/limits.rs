//! The words a qualified requirement's value carries in a sentence and in the matrix — its bound
//! ("at most"), its conditions ("over −20 °C to +60 °C"), its typical value, statistic, basis and
//! decision rule — and the decision rule's own sentences (ISO/IEC 17025:2017 7.1.3).

use super::typeset;
use crate::quantity::{Quantity, format_sig};
use crate::spec::{
    Basis, BlankValue, ConditionValue, DecisionRule, Filled, GuardBand, Qualifiers, Scope, Sense,
    Spec, StatedRule, Verification,
};

/// The words before and after a value.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Words {
    /// Before the value ("at most ").
    pub before: String,
    /// After the value (" over −20 °C to +60 °C (typical 3 °/s)").
    pub after: String,
}

/// The words around a filled value: empty for a value written without qualifiers.
pub fn words(f: &Filled) -> Words {
    let Some(q) = &f.qualifiers else {
        return Words::default();
    };
    let before = match (&q.maximum, &q.minimum, q.sense) {
        (Some(_), None, Sense::Neutral) if q.limited => "at most ",
        (None, Some(_), Sense::Neutral) if q.limited => "at least ",
        _ => "",
    };
    let mut after = String::new();
    let conditions: Vec<String> = q.conditions.iter().map(condition).collect();
    if !conditions.is_empty() {
        after.push(' ');
        after.push_str(&conditions.join(", "));
    }
    let notes = notes(f, q);
    if !notes.is_empty() {
        after.push_str(&format!(" ({})", notes.join("; ")));
    }
    Words {
        before: before.to_owned(),
        after,
    }
}

/// A condition in words: "over −20 °C to +60 °C", "at a supply of 3.3 V", "in a 262 Hz bandwidth".
fn condition(c: &crate::spec::LimitCondition) -> String {
    let entry = crate::spec::qualifiers::CONDITIONS
        .iter()
        .find(|e| e.0 == c.name);
    match (&c.value, entry) {
        (ConditionValue::Quantity(q), Some(_)) if c.name == "bandwidth" => {
            format!("in a {} bandwidth", typeset::quantity(q))
        }
        (ConditionValue::Quantity(q), Some((_, _, _, one, _))) => {
            format!("{one} {}", typeset::quantity(q))
        }
        (ConditionValue::Range(r), Some((_, _, _, _, range))) => {
            format!("{range} {}", typeset::range(r))
        }
        (ConditionValue::Text(t), _) => t.clone(),
        (ConditionValue::Quantity(q), None) => typeset::quantity(q),
        (ConditionValue::Range(r), None) => typeset::range(r),
    }
}

/// The parenthetical notes of a qualified value, in a fixed order.
fn notes(f: &Filled, q: &Qualifiers) -> Vec<String> {
    let mut out = Vec::new();
    match &q.typical {
        Some(_) if !q.limited => out.push("typical; no limit stated".to_owned()),
        Some(t) => out.push(format!("typical {}", typeset::value(f.blank, t))),
        None => {}
    }
    let scope = q.scope.map(|s| match s {
        Scope::Population => "of the population",
        Scope::InRun => "within a run",
    });
    match (q.statistic.filter(|_| !q.statistic_is_blank), scope) {
        (Some((s, _)), Some(over)) => out.push(format!("{} {over}", typeset::statistic(s))),
        (Some((s, _)), None) => out.push(typeset::statistic(s).to_owned()),
        (None, Some(over)) => out.push(format!("taken {over}")),
        (None, None) => {}
    }
    match q.verification {
        Some(v @ (Verification::Analysis | Verification::Inspection)) => {
            out.push(format!("verified by {}", v.word()));
        }
        Some(Verification::Demonstration) => out.push("verified by demonstration".to_owned()),
        Some(Verification::Test) | None => {}
    }
    match q.basis {
        Some(Basis::Characterization) => {
            out.push("established by characterization, not production tested".to_owned());
        }
        Some(Basis::Similarity) => out.push("established by similarity".to_owned()),
        Some(Basis::Assumed) => out.push("assumed".to_owned()),
        Some(Basis::ProductionTest) => out.push("production tested".to_owned()),
        None => {}
    }
    if let Some(rule) = &q.decision {
        out.push(rule_phrase(rule, Some((&f.value, q))));
    }
    out
}

/// "simple acceptance", "guarded acceptance with a guard band of 10 % (acceptance limit 8.1 °/s)".
fn rule_phrase(rule: &StatedRule, limit: Option<(&BlankValue, &Qualifiers)>) -> String {
    match &rule.rule {
        DecisionRule::Simple => "simple acceptance".to_owned(),
        DecisionRule::Guarded(g) => {
            let band = guard_band_words(g);
            match limit.and_then(|(v, q)| acceptance_limit(v, q, g)) {
                Some(a) => {
                    format!("guarded acceptance with a guard band of {band}; acceptance limit {a}")
                }
                None => format!("guarded acceptance with a guard band of {band}"),
            }
        }
    }
}

fn guard_band_words(g: &GuardBand) -> String {
    match g {
        GuardBand::Relative(q) => format!("{} of the limit", typeset::quantity(q)),
        GuardBand::Absolute(q) => typeset::quantity(q),
    }
}

/// The acceptance limit of a one-sided limit L under a guard band w (ISO/IEC 17025:2017 7.1.3
/// guarded acceptance, as ILAC-G8:09/2019 4.2.2 describes it): the limit moved inside the
/// conformance zone by the band, L − w for an upper limit and L + w for a lower one; a relative
/// band g is w = g·|L|. In the limit's unit; `None` where the limit is not one quantity.
fn acceptance_limit(v: &BlankValue, q: &Qualifiers, g: &GuardBand) -> Option<String> {
    let BlankValue::Quantity(l) = v else {
        return None;
    };
    let upper = match (&q.maximum, &q.minimum, q.sense) {
        (Some(_), None, _) | (None, None, Sense::Upper) => true,
        (None, Some(_), _) | (None, None, Sense::Lower) => false,
        _ => return None,
    };
    let w = match g {
        GuardBand::Relative(f) => f.si_difference() * l.value().abs(),
        GuardBand::Absolute(a) => a.si_difference() / l.unit.si_factor(),
    };
    let a = if upper { l.value() - w } else { l.value() + w };
    let text = format_sig(a, 6);
    let text = if text.contains('.') && !text.contains('e') {
        text.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        text
    };
    let number = crate::quantity::Number::parse(&text).ok()?;
    Some(typeset::quantity(&Quantity {
        number,
        unit: l.unit.clone(),
    }))
}

/// The decision rule of the specification, in the words clause 6 prints: the document's rule (or
/// simple acceptance, the default) and how a requirement's own rule overrides it.
pub fn decision_rule_sentence(spec: &Spec) -> String {
    let own = spec
        .values
        .iter()
        .filter(|f| f.qualifiers.as_ref().is_some_and(|q| q.decision.is_some()))
        .count();
    let rule = match spec.decision_rule.as_ref().map(|r| &r.rule) {
        None | Some(DecisionRule::Simple) => {
            "simple acceptance: a gyro conforms to a requirement where the measured value lies within its limit".to_owned()
        }
        Some(DecisionRule::Guarded(g)) => format!(
            "guarded acceptance: a gyro conforms to a requirement only where the measured value lies within its limit narrowed by a guard band of {}",
            guard_band_words(g)
        ),
    };
    let mut s = format!("Decision rule, agreed before testing (ISO/IEC 17025 7.1.3): {rule}.");
    if own > 0 {
        s.push_str(" A requirement that states its own decision rule follows that rule instead.");
    }
    s
}

/// The decision rule's name for the matrix ("simple acceptance", "guarded acceptance, guard band
/// 10 %").
pub fn rule_name(rule: Option<&StatedRule>) -> String {
    match rule.map(|r| &r.rule) {
        None | Some(DecisionRule::Simple) => "simple acceptance".to_owned(),
        Some(DecisionRule::Guarded(g)) => {
            format!("guarded acceptance, guard band {}", guard_band_words(g))
        }
    }
}
