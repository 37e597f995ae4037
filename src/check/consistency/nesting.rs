//! Values that must nest or order: ranges within ranges, a reference inside its range, a shorter
//! time before a longer one, a part of a budget not larger than the whole.

use super::budget::{environment_ranges, operating_temperature};
use super::read::{cite, locate, quantity, range, show, values};
use crate::diagnostic::Diagnostic;
use crate::quantity::{Quantity, Range};
use crate::spec::{BlankValue, Filled, Spec};

/// 5.3.2.2.1: the reference temperature lies within the temperature range it is referred over.
pub fn reference_temperature(spec: &Spec) -> Vec<Diagnostic> {
    let (Some((rf, reference)), Some((gf, r))) = (
        quantity(spec, "5.3.2.2.1", "reference temperature"),
        range(spec, "5.3.2.2.1", "temperature range"),
    ) else {
        return Vec::new();
    };
    if r.contains(reference) {
        return Vec::new();
    }
    let d = Diagnostic::error(
        "consistency/reference-outside-range",
        format!(
            "reference temperature {reference} {} lies outside the temperature range {r} {} it is referred over",
            cite(rf),
            cite(gf)
        ),
    )
    .clauses(["5.3.2.2.1"]);
    vec![locate(d, rf, &[(gf, "5.3.2.2.1 temperature range")])]
}

/// 5.3.2.1.1 against 5.3.2: a linearity error of output larger than the scale factor tolerance leaves
/// nothing of the tolerance for the other contributors of 5.3.
pub fn linearity(spec: &Spec) -> Vec<Diagnostic> {
    let Some((lf, lin)) = quantity(spec, "5.3.2.1.1", "linearity error of output") else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for f in values(spec, "5.3.2", "scale factor") {
        let BlankValue::Tolerance(t) = &f.value else {
            continue;
        };
        let nominal = t.nominal.si_difference().abs();
        if nominal == 0.0 {
            continue;
        }
        let tolerance = t.plus_si().min(t.minus_si()) / nominal;
        if lin.si_difference() > tolerance {
            let d = Diagnostic::error(
                "consistency/linearity-exceeds-tolerance",
                format!(
                    "linearity error {lin} {} exceeds the scale factor tolerance {t} {} ({} > {})",
                    cite(lf),
                    cite(f),
                    show(lin.si_difference(), &lin.unit),
                    show(tolerance, &lin.unit),
                ),
            )
            .clauses(["5.3.2.1.1", "5.3.2"]);
            out.push(locate(d, lf, &[(f, "5.3.2 scale factor tolerance")]));
        }
    }
    out
}

/// 5.3.7.1 against 5.3.7.2: the angle stored in normal operation is below the angle storage an
/// over-range pulse must have.
pub fn angle_storage(spec: &Spec) -> Vec<Diagnostic> {
    let (Some((nf, normal)), Some((of, over))) = (
        quantity(spec, "5.3.7.1", "maximum stored angle"),
        quantity(spec, "5.3.7.2", "minimum angle storage"),
    ) else {
        return Vec::new();
    };
    if normal.si() < over.si() {
        return Vec::new();
    }
    let d = Diagnostic::error(
        "consistency/angle-storage-order",
        format!(
            "normal-operation stored angle {normal} {} is not below the over-range angle storage {over} {}",
            cite(nf),
            cite(of)
        ),
    )
    .clauses(["5.3.7.1", "5.3.7.2"]);
    vec![locate(d, nf, &[(of, "5.3.7.2 minimum angle storage")])]
}

/// 5.3.6.1 against 5.3.6.2: the output is usable (turn-on) no later than it meets the full
/// performance (warm-up).
pub fn activation_time(spec: &Spec) -> Vec<Diagnostic> {
    let (Some((tf, turn_on)), Some((wf, warm_up))) = (
        quantity(spec, "5.3.6.1", "turn-on time"),
        quantity(spec, "5.3.6.2", "warm-up time"),
    ) else {
        return Vec::new();
    };
    if turn_on.si() <= warm_up.si() {
        return Vec::new();
    }
    let d = Diagnostic::error(
        "consistency/turn-on-after-warm-up",
        format!(
            "turn-on time {turn_on} {} is longer than the warm-up time {warm_up} {} ({} > {})",
            cite(tf),
            cite(wf),
            show(turn_on.si(), &warm_up.unit),
            warm_up
        ),
    )
    .clauses(["5.3.6.1", "5.3.6.2"]);
    vec![locate(d, tf, &[(wf, "5.3.6.2 warm-up time")])]
}

fn within(inner: &Range, outer: &Range) -> bool {
    outer.low.si() <= inner.low.si() && inner.high.si() <= outer.high.si()
}

/// 5.6.4.4: the operating temperature range lies within every storage and survival temperature
/// range; 5.6.4.5: the thermal shock limits lie within every survival temperature range.
pub fn environments(spec: &Spec) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let survival = |s: &str| s == "storage" || s.starts_with("survival");
    let outer = environment_ranges(spec, "5.6.4.4", "temperature range", survival);
    for (of, op) in operating_temperature(spec) {
        for (sf, r) in &outer {
            if !within(op, r) {
                let set = spec
                    .text_at(&super::read::sibling(&sf.path, "applies_to"))
                    .unwrap_or("survival");
                let d = Diagnostic::error(
                    "consistency/operating-outside-survival",
                    format!(
                        "operating temperature range {op} {} is not within the {set} temperature range {r} {}",
                        cite(of),
                        cite(sf)
                    ),
                )
                .clauses(["5.6.4.4", "5.6.3.1"]);
                out.push(locate(d, of, &[(sf, "5.6.4.4 temperature range")]));
            }
        }
    }
    let survival_only = |s: &str| s.starts_with("survival");
    let survival_ranges = environment_ranges(spec, "5.6.4.4", "temperature range", survival_only);
    for f in values(spec, "5.6.4.5", "temperature limits") {
        let BlankValue::Range(shock) = &f.value else {
            continue;
        };
        for (sf, r) in &survival_ranges {
            if !within(shock, r) {
                let d = Diagnostic::error(
                    "consistency/thermal-shock-outside-survival",
                    format!(
                        "thermal shock limits {shock} {} reach beyond the survival temperature range {r} {}",
                        cite(f),
                        cite(sf)
                    ),
                )
                .clauses(["5.6.4.5", "5.6.4.4"]);
                out.push(locate(d, f, &[(sf, "5.6.4.4 survival temperature range")]));
            }
        }
    }
    out
}

/// A test temperature outside the range it verifies.
fn test_temperature(
    test_clause: &'static str,
    requirement_clause: &'static str,
    temperature: &Filled,
    nominal: &Quantity,
    range_f: &Filled,
    r: &Range,
) -> Option<Diagnostic> {
    if r.contains(nominal) {
        return None;
    }
    let d = Diagnostic::error(
        "consistency/test-temperature-outside-range",
        format!(
            "test temperature {nominal} {} lies outside the range {r} {} the test verifies",
            cite(temperature),
            cite(range_f)
        ),
    )
    .clauses([test_clause, requirement_clause]);
    Some(locate(d, temperature, &[(range_f, "range verified")]))
}

/// 12.9.3.2.1 test temperatures within the 5.3.2.2.1 range; 12.11.3.3.1 temperatures within the
/// operating range of 5.6.4.4 (the range over which 5.3.3.1.2.b holds).
pub fn test_temperatures(spec: &Spec) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let nominal = |f: &Filled| match &f.value {
        BlankValue::Tolerance(t) => Some(t.nominal.clone()),
        BlankValue::Quantity(q) => Some(q.clone()),
        _ => None,
    };
    if let Some((rf, r)) = range(spec, "5.3.2.2.1", "temperature range") {
        for f in values(spec, "12.9.3.2.1", "test temperature") {
            if let Some(q) = nominal(f) {
                out.extend(test_temperature("12.9.3.2.1", "5.3.2.2.1", f, &q, rf, r));
            }
        }
    }
    if let Some((of, op)) = operating_temperature(spec).first().copied() {
        for blank in ["first stabilization temperature", "additional temperature"] {
            for f in values(spec, "12.11.3.3.1", blank) {
                if let Some(q) = nominal(f) {
                    out.extend(test_temperature(
                        "12.11.3.3.1",
                        "5.3.3.1.2.b",
                        f,
                        &q,
                        of,
                        op,
                    ));
                }
            }
        }
    }
    out
}
