//! Error budgets (5.3): a performance limit includes the manufacturing, test and environmental
//! effects, so each tolerance must hold the worst-case (linear) sum of the limits stated for its
//! contributors over the stated environment. The root-sum-square is shown beside it as information.

use super::read::{cite, locate, ppm, quantity, range, show, show_absolute, values};
use crate::diagnostic::Diagnostic;
use crate::quantity::{Quantity, Range};
use crate::spec::{BlankValue, Filled, Spec};

/// One contributor to a budget.
struct Term<'a> {
    /// What it is, with its numbers and where they were stated.
    text: String,
    /// Its size in SI (relative for scale factor, rad/s for drift).
    value: f64,
    /// The values it comes from.
    from: Vec<(&'a Filled, &'static str)>,
    /// The clause it comes from.
    clause: &'static str,
    /// The assumption it rests on, if any.
    assumption: Option<String>,
}

/// Whether the writer listed a clause as an environmental exception (5.3: the clause named in the
/// 5.3 blank lists them).
fn excepted(spec: &Spec, clause: &str) -> bool {
    values(spec, "5.3", "clause listing environmental exceptions")
        .filter_map(|f| f.value.as_text())
        .any(|t| {
            t.split(|c: char| c == ',' || c.is_whitespace())
                .any(|w| w == clause)
        })
}

/// The operating temperature ranges of 5.6.4.4 (levels that apply to the operating set, 5.6.3.1).
pub(in crate::check) fn operating_temperature(spec: &Spec) -> Vec<(&Filled, &Range)> {
    environment_ranges(spec, "5.6.4.4", "temperature range", |set| {
        set == "operating"
    })
}

/// The ranges of an environment blank of 5.6.4 whose level applies to a set accepted by `sets`.
pub(in crate::check) fn environment_ranges<'a>(
    spec: &'a Spec,
    clause: &'a str,
    blank: &'a str,
    sets: impl Fn(&str) -> bool,
) -> Vec<(&'a Filled, &'a Range)> {
    values(spec, clause, blank)
        .filter_map(|f| match &f.value {
            BlankValue::Range(r) => Some((f, r)),
            _ => None,
        })
        .filter(|(f, _)| {
            spec.text_at(&super::read::sibling(&f.path, "applies_to"))
                .is_some_and(&sets)
        })
        .collect()
}

/// Checks the sum of terms against a limit and words the finding.
fn judge(
    code: &'static str,
    limit_clause: &'static str,
    limit: &Filled,
    limit_text: &str,
    limit_si: f64,
    terms: &[Term],
    fmt: &dyn Fn(f64) -> String,
) -> Option<Diagnostic> {
    let sum: f64 = terms.iter().map(|t| t.value).sum();
    if terms.is_empty() || sum <= limit_si {
        return None;
    }
    let rss = terms.iter().map(|t| t.value * t.value).sum::<f64>().sqrt();
    let parts: Vec<&str> = terms.iter().map(|t| t.text.as_str()).collect();
    let assumptions: Vec<&str> = terms
        .iter()
        .filter_map(|t| t.assumption.as_deref())
        .collect();
    let mut message = format!(
        "{limit_text} {} cannot hold: {} = {} > {} (worst case, linear sum per 5.3; root-sum-square {})",
        cite(limit),
        parts.join(" + "),
        fmt(sum),
        fmt(limit_si),
        fmt(rss),
    );
    // the verdict rests on an assumption only when the terms free of assumptions fit the limit
    let firm: f64 = terms
        .iter()
        .filter(|t| t.assumption.is_none())
        .map(|t| t.value)
        .sum();
    let d = if firm > limit_si || assumptions.is_empty() {
        Diagnostic::error(code, message)
    } else {
        message.push_str(&format!("; this assumes {}", assumptions.join(" and ")));
        Diagnostic::warning(code, message)
    };
    let mut clauses = vec![limit_clause, "5.3"];
    clauses.extend(terms.iter().map(|t| t.clause));
    let others: Vec<(&Filled, &str)> = terms.iter().flat_map(|t| t.from.iter().copied()).collect();
    Some(locate(d.clauses(clauses), limit, &others))
}

/// The largest distance of a range's ends from a reference temperature, with the end that gives it.
fn farthest(reference: f64, r: &Range) -> (f64, f64) {
    let (lo, hi) = (r.low.si(), r.high.si());
    if (reference - lo) >= (hi - reference) {
        (reference - lo, lo)
    } else {
        (hi - reference, hi)
    }
}

/// 5.3.2 scale factor tolerance against 5.3.2.2.1 (temperature change over the range about the
/// reference temperature, extrapolated linearly to a wider operating range of 5.6.4.4), 5.3.2.2.2
/// (Sa at its acceleration) and 5.3.2.1.1 (linearity error of output).
pub fn scale_factor(spec: &Spec) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let mut terms = Vec::new();
    if !excepted(spec, "5.3.2.2.1")
        && let Some((lim_f, lim)) = quantity(spec, "5.3.2.2.1", "scale factor change")
    {
        let mut value = lim.si_difference();
        let mut text = format!("temperature change {lim} {}", cite(lim_f));
        let mut from = vec![(lim_f, "5.3.2.2.1 scale factor change")];
        let mut assumption = None;
        let stated = range(spec, "5.3.2.2.1", "temperature range");
        let reference = quantity(spec, "5.3.2.2.1", "reference temperature");
        // A tolerance stated over a temperature condition (the qualified form) is budgeted over
        // that range instead of the operating range of 5.6.4.4.
        let condition = values(spec, "5.3.2", "scale factor").find_map(|f| {
            f.qualifiers
                .as_ref()
                .and_then(|q| q.temperature_range())
                .map(|r| (f, r))
        });
        let target = condition
            .map(|(f, r)| {
                (
                    f,
                    r,
                    "the temperature condition of the tolerance",
                    "5.3.2 temperature condition",
                )
            })
            .or_else(|| {
                operating_temperature(spec).first().map(|(f, r)| {
                    (
                        *f,
                        *r,
                        "the operating range",
                        "5.6.4.4 operating temperature range",
                    )
                })
            });
        if let (Some((r_f, r)), Some(op)) = (stated, target) {
            let ref_si = reference.map_or(0.5 * (r.low.si() + r.high.si()), |(_, q)| q.si());
            let (dt_stated, _) = farthest(ref_si, r);
            let (dt_op, corner) = farthest(ref_si, op.1);
            if dt_stated > 0.0 && dt_op > dt_stated {
                value *= dt_op / dt_stated;
                let unit = &r.low.unit;
                text = format!(
                    "temperature change {lim} over {r} {} scaled to {} {} {} at its corner {}: {lim} × {}/{} = {}",
                    cite(r_f),
                    op.2,
                    op.1,
                    cite(op.0),
                    show_absolute(corner, unit),
                    show(dt_op, unit),
                    show(dt_stated, unit),
                    ppm(value),
                );
                from.push((r_f, "5.3.2.2.1 temperature range"));
                from.push((op.0, op.3));
                assumption = Some(format!(
                    "the scale factor changes linearly with temperature beyond {r}"
                ));
            }
        }
        terms.push(Term {
            text,
            value,
            from,
            clause: "5.3.2.2.1",
            assumption,
        });
    }
    if !excepted(spec, "5.3.2.2.2")
        && let Some((f, q)) = quantity(spec, "5.3.2.2.2", "scale factor change")
    {
        let at = quantity(spec, "5.3.2.2.2", "acceleration")
            .map(|(_, a)| format!(" at {a}"))
            .unwrap_or_default();
        terms.push(Term {
            text: format!("acceleration sensitivity Sa·a {q}{at} {}", cite(f)),
            value: q.si_difference(),
            from: vec![(f, "5.3.2.2.2 scale factor change")],
            clause: "5.3.2.2.2",
            assumption: None,
        });
    }
    if let Some((f, q)) = quantity(spec, "5.3.2.1.1", "linearity error of output") {
        terms.push(Term {
            text: format!("linearity error {q} {}", cite(f)),
            value: q.si_difference(),
            from: vec![(f, "5.3.2.1.1 linearity error of output")],
            clause: "5.3.2.1.1",
            assumption: None,
        });
    }
    for f in values(spec, "5.3.2", "scale factor") {
        let BlankValue::Tolerance(t) = &f.value else {
            continue;
        };
        let nominal = t.nominal.si_difference().abs();
        if nominal == 0.0 {
            continue;
        }
        let tolerance = t.plus_si().min(t.minus_si()) / nominal;
        let text = format!("scale factor tolerance {} ({})", t, ppm(tolerance));
        out.extend(judge(
            "consistency/scale-factor-budget",
            "5.3.2",
            f,
            &text,
            tolerance,
            &terms,
            &ppm,
        ));
    }
    out
}

/// The steepest temperature ramp of the operating environment: a 5.6.4.5 thermal shock level that
/// applies to the operating set (5.6.3.1), its limits crossed in its transition time. With the range,
/// the transition and the rate in K/s.
fn operating_ramp(spec: &Spec) -> Option<(&Filled, &Range, &Filled, &Quantity, f64)> {
    environment_ranges(spec, "5.6.4.5", "temperature limits", |set| {
        set == "operating"
    })
    .into_iter()
    .filter_map(|(f, r)| {
        let tf = spec.value_at(&super::read::sibling(&f.path, "transition"))?;
        let t = tf.value.as_quantity()?;
        let seconds = t.si_difference();
        (seconds > 0.0).then(|| (f, r, tf, t, (r.high.si() - r.low.si()) / seconds))
    })
    .max_by(|a, b| a.4.total_cmp(&b.4))
}

/// 5.3.3.1.1 bias limit against DT·ΔT (5.3.3.1.2.b over the operating range of 5.6.4.4, or over the
/// limit's own temperature condition where the qualified form states one, about the
/// 5.3.2.2.1 reference temperature where one is stated, else about the range's middle, the reference
/// that gives the smallest ΔT), Da·a (5.3.3.1.2.a) and the temperature ramp term DṪ·Ṫ (5.3.3.1.2.d
/// at the steepest operating ramp, a 5.6.4.5 thermal shock level of the operating set). The gradient
/// term of 5.3.3.1.2.c has no counterpart: no clause states a temperature gradient of the
/// environment, so it enters no budget.
pub fn bias(spec: &Spec) -> Vec<Diagnostic> {
    let Some((lim_f, lim)) = quantity(spec, "5.3.3.1.1", "bias") else {
        return Vec::new();
    };
    let unit = &lim.unit;
    let mut terms = Vec::new();
    // A bias limit stated over a temperature condition (the qualified form) is budgeted over that
    // range, not over the whole operating range of 5.6.4.4.
    let over = lim_f
        .qualifiers
        .as_ref()
        .and_then(|q| q.temperature_range())
        .map(|r| {
            (
                lim_f,
                r,
                "5.3.3.1.1 temperature condition of the bias limit",
            )
        });
    let range_of = over.or_else(|| {
        operating_temperature(spec)
            .first()
            .map(|(f, r)| (*f, *r, "5.6.4.4 operating temperature range"))
    });
    if !excepted(spec, "5.3.3.1.2.b")
        && let Some((dt_f, dt)) = quantity(spec, "5.3.3.1.2.b", "temperature sensitivity")
        && let Some((op_f, op, op_label)) = range_of
    {
        let reference = quantity(spec, "5.3.2.2.1", "reference temperature");
        let (ref_si, ref_text, assumption) = match reference {
            Some((rf, q)) if op.contains(q) => (
                q.si(),
                format!("the reference temperature {q} {}", cite(rf)),
                Some(format!(
                    "the bias is referred to the 5.3.2.2.1 reference temperature {q}"
                )),
            ),
            _ => (
                0.5 * (op.low.si() + op.high.si()),
                "the middle of the range".to_owned(),
                None,
            ),
        };
        let (delta, corner) = farthest(ref_si, op);
        let value = dt.si_difference() * delta;
        let t_unit = &op.low.unit;
        let corner_text = show_absolute(corner, t_unit);
        let mut from = vec![(dt_f, "5.3.3.1.2.b DT")];
        if !std::ptr::eq(op_f, lim_f) {
            from.push((op_f, op_label));
        }
        if let (Some((rf, _)), Some(_)) = (reference, assumption.as_ref()) {
            from.push((rf, "5.3.2.2.1 reference temperature"));
        }
        terms.push(Term {
            text: format!(
                "DT·ΔT = {dt} {} × {} (from {ref_text} to the corner {corner_text} of {op} {}) = {}",
                cite(dt_f),
                show(delta, t_unit),
                cite(op_f),
                show(value, unit),
            ),
            value,
            from,
            clause: "5.3.3.1.2.b",
            assumption,
        });
    }
    if !excepted(spec, "5.3.3.1.2.a")
        && let Some((f, q)) = quantity(spec, "5.3.3.1.2.a", "drift rate change")
    {
        let at = quantity(spec, "5.3.3.1.2.a", "acceleration")
            .map(|(_, a)| format!(" at {a}"))
            .unwrap_or_default();
        terms.push(Term {
            text: format!("Da·a {q}{at} {}", cite(f)),
            value: q.si_difference(),
            from: vec![(f, "5.3.3.1.2.a drift rate change")],
            clause: "5.3.3.1.2.a",
            assumption: None,
        });
    }
    if !excepted(spec, "5.3.3.1.2.d")
        && let Some((rf, ramp)) = quantity(spec, "5.3.3.1.2.d", "temperature ramp sensitivity")
        && let Some((sf, shock, tf, transition, rate)) = operating_ramp(spec)
    {
        let value = ramp.si_difference() * rate;
        let t_unit = &shock.low.unit;
        terms.push(Term {
            text: format!(
                "DṪ·Ṫ = {ramp} {} × ({shock} {} in {transition} {}: {}/s) = {}",
                cite(rf),
                cite(sf),
                cite(tf),
                show(rate, t_unit),
                show(value, unit),
            ),
            value,
            from: vec![
                (rf, "5.3.3.1.2.d temperature ramp sensitivity"),
                (sf, "5.6.4.5 operating thermal shock"),
            ],
            clause: "5.3.3.1.2.d",
            assumption: None,
        });
    }
    let text = format!("bias limit {lim}");
    let fmt = |v: f64| show(v, unit);
    judge(
        "consistency/bias-budget",
        "5.3.3.1.1",
        lim_f,
        &text,
        lim.si_difference(),
        &terms,
        &fmt,
    )
    .into_iter()
    .collect()
}
