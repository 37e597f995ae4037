//! Reading the values the consistency and testability rules compare: applicable filled blanks by
//! clause and blank name, and the writer's-unit texts the messages quote.

use crate::diagnostic::Diagnostic;
use crate::quantity::{Quantity, Range, Unit, format_sig};
use crate::spec::{BlankValue, Filled, Spec};

/// Every filled value of a clause's blank whose clause is applicable, in document order.
pub(in crate::check) fn values<'a>(
    spec: &'a Spec,
    clause: &'a str,
    blank: &'a str,
) -> impl Iterator<Item = &'a Filled> + 'a {
    spec.values_of(clause, blank).filter(move |f| {
        spec.clauses
            .get(f.clause.id.as_str())
            .is_none_or(|n| n.applicable)
    })
}

/// The first applicable quantity of a clause's blank, with its filled blank.
pub(in crate::check) fn quantity<'a>(
    spec: &'a Spec,
    clause: &'a str,
    blank: &'a str,
) -> Option<(&'a Filled, &'a Quantity)> {
    values(spec, clause, blank).find_map(|f| f.value.as_quantity().map(|q| (f, q)))
}

/// The first applicable range of a clause's blank, with its filled blank.
pub(in crate::check) fn range<'a>(
    spec: &'a Spec,
    clause: &'a str,
    blank: &'a str,
) -> Option<(&'a Filled, &'a Range)> {
    values(spec, clause, blank).find_map(|f| match &f.value {
        BlankValue::Range(r) => Some((f, r)),
        _ => None,
    })
}

/// A bare count (a blank without unit): a number, or a quantity of unit one.
pub(in crate::check) fn count<'a>(
    spec: &'a Spec,
    clause: &'a str,
    blank: &'a str,
) -> Option<(&'a Filled, f64)> {
    values(spec, clause, blank).find_map(|f| number(&f.value).map(|v| (f, v)))
}

/// A bare count's value: a number, or a quantity of unit one.
pub(in crate::check) fn number(value: &BlankValue) -> Option<f64> {
    match value {
        BlankValue::Number(v, _) => Some(*v),
        BlankValue::Quantity(q) if q.unit.is_one() => Some(q.value()),
        _ => None,
    }
}

/// "(5.3.2, line 31)": where a value was stated.
pub(in crate::check) fn cite(f: &Filled) -> String {
    format!("({}, line {})", f.clause.id, f.location.line)
}

/// A difference or coefficient given in SI, written in `unit` to three significant digits.
pub(in crate::check) fn show(v_si: f64, unit: &Unit) -> String {
    let v = v_si / unit.si_factor();
    if unit.is_one() {
        format_sig(v, 3)
    } else {
        format!("{} {}", format_sig(v, 3), unit)
    }
}

/// A relative value (SI fraction) in ppm.
pub(in crate::check) fn ppm(v: f64) -> String {
    format!("{} ppm", format_sig(v * 1e6, 3))
}

/// Points a finding at its main value and lists the others as related.
pub(in crate::check) fn locate(
    d: Diagnostic,
    main: &Filled,
    others: &[(&Filled, &str)],
) -> Diagnostic {
    let mut d = d.at(main.path.clone(), main.location);
    for (f, label) in others {
        d = d.related(f.path.clone(), f.location, *label);
    }
    d
}

/// The sibling path of a list item's blank: "a.levels.0.range" with "applies_to" is
/// "a.levels.0.applies_to".
pub(in crate::check) fn sibling(path: &str, key: &str) -> String {
    match path.rsplit_once('.') {
        Some((parent, _)) => format!("{parent}.{key}"),
        None => key.to_owned(),
    }
}

/// An absolute value given in SI (a temperature in kelvin), written in `unit` to three significant
/// digits.
pub(in crate::check) fn show_absolute(v_si: f64, unit: &Unit) -> String {
    format!("{} {}", format_sig(unit.from_si(v_si), 3), unit)
}

/// The first 5.3.2 nominal scale factor whose unit has `dimension` (the unit says which 8.3 form the
/// writer uses: (deg/s)/V analog, (deg/h)/LSB a digital rate word, deg/LSB an angle count), with its
/// filled blank.
pub(in crate::check) fn scale_factor(
    spec: &Spec,
    dimension: Option<crate::quantity::Dimension>,
) -> Option<(&Filled, &Quantity)> {
    let dimension = dimension?;
    values(spec, "5.3.2", "scale factor").find_map(|f| match &f.value {
        BlankValue::Tolerance(t) if t.nominal.dimension() == dimension => Some((f, &t.nominal)),
        _ => None,
    })
}

/// Every applicable 5.3.1 input rate limit, positive and negative, in document order.
pub(in crate::check) fn input_rate_limits(spec: &Spec) -> Vec<(&Filled, &Quantity)> {
    let mut limits: Vec<(&Filled, &Quantity)> = ["positive limit", "negative limit"]
        .into_iter()
        .flat_map(|blank| values(spec, "5.3.1", blank))
        .filter_map(|f| f.value.as_quantity().map(|q| (f, q)))
        .collect();
    limits.sort_by_key(|(f, _)| (f.location.line, f.location.column));
    limits
}

/// Half a unit in the last digit the writer wrote ("0.05236" → 0.000005, "1.5e3" → 50), in the
/// writer's unit: the rounding a figure carries, so two statements of one quantity that differ by
/// less than their summed rounding are the same figure.
pub(in crate::check) fn half_unit(n: &crate::quantity::Number) -> f64 {
    let t = n.text.trim_start_matches(['+', '-']);
    let (mantissa, exponent) = match t.find(['e', 'E']) {
        Some(i) => (&t[..i], t[i + 1..].parse::<i32>().unwrap_or(0)),
        None => (t, 0),
    };
    let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len());
    let decimals = i32::try_from(decimals).unwrap_or(i32::MAX / 2);
    0.5 * 10f64.powi(exponent.saturating_sub(decimals))
}

/// The rounding of a written quantity in SI (see [`half_unit`]).
pub(in crate::check) fn rounding_si(q: &Quantity) -> f64 {
    half_unit(&q.number) * q.unit.si_factor()
}
