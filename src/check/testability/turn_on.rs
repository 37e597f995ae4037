//! 12.5 turn-on time test against 5.3.6.1 and 5.3.1: the table rate is one the gyro measures to
//! specification, and the indicated rate tolerance of 12.5.4 is the output accuracy of 5.3.6.1.

use crate::check::consistency::read::{
    cite, input_rate_limits, locate, quantity, rounding_si, show,
};
use crate::diagnostic::Diagnostic;
use crate::quantity::Dimension;
use crate::spec::{Filled, Spec};

/// 12.5.3 table rate within the 5.3.1 input rate limits of its sign.
pub fn table_rate(spec: &Spec) -> Vec<Diagnostic> {
    let Some((tf, rate)) = quantity(spec, "12.5.3", "table rate") else {
        return Vec::new();
    };
    let negative = rate.si() < 0.0;
    let Some((lf, limit)) = input_rate_limits(spec)
        .into_iter()
        .filter(|(_, q)| (q.si() < 0.0) == negative)
        .max_by(|a, b| a.1.si().abs().total_cmp(&b.1.si().abs()))
    else {
        return Vec::new();
    };
    if rate.si().abs() <= limit.si().abs() + rounding_si(limit) + rounding_si(rate) {
        return Vec::new();
    }
    let d = Diagnostic::error(
        "testability/turn-on-table-rate",
        format!(
            "turn-on table rate {rate} {} = {} lies beyond the input rate limit {limit} {}: the output is not specified there",
            cite(tf),
            show(rate.si(), &limit.unit),
            cite(lf),
        ),
    )
    .clauses(["12.5.3", "5.3.1", "12.5"]);
    vec![locate(d, tf, &[(lf, "5.3.1 input rate limit")])]
}

/// 12.5.4 indicated rate tolerance against the 5.3.6.1 output accuracy: a rate, or a fraction of the
/// 5.3.6.1 input rate (or of the 12.5.3 table rate where 5.3.6.1 states none). They agree to the
/// rounding of the written figures.
pub fn tolerance(spec: &Spec) -> Vec<Diagnostic> {
    let (Some((tf, tol)), Some((af, accuracy))) = (
        quantity(spec, "12.5.4", "indicated rate tolerance"),
        quantity(spec, "5.3.6.1", "output accuracy"),
    ) else {
        return Vec::new();
    };
    let mut related: Vec<(&Filled, &str)> = vec![(af, "5.3.6.1 output accuracy")];
    let (expected, slack, arithmetic) = if accuracy.dimension() == Dimension::ANGULAR_RATE {
        (
            accuracy.si_difference(),
            rounding_si(accuracy),
            format!("{accuracy} {}", cite(af)),
        )
    } else if accuracy.dimension() == Dimension::DIMENSIONLESS {
        let Some((rf, rate)) = quantity(spec, "5.3.6.1", "input rate")
            .or_else(|| quantity(spec, "12.5.3", "table rate"))
            .filter(|(_, q)| q.si() != 0.0)
        else {
            return Vec::new();
        };
        related.push((rf, "input rate"));
        let a = accuracy.si_difference();
        (
            a * rate.si().abs(),
            rounding_si(accuracy) * rate.si().abs() + a * rounding_si(rate),
            format!(
                "{accuracy} {} of the input rate {rate} {}",
                cite(af),
                cite(rf)
            ),
        )
    } else {
        return Vec::new();
    };
    let slack = slack + rounding_si(tol);
    let difference = (tol.si_difference() - expected).abs();
    if difference <= slack {
        return Vec::new();
    }
    let unit = &tol.unit;
    let d = Diagnostic::error(
        "testability/turn-on-tolerance",
        format!(
            "turn-on indicated rate tolerance {tol} {} does not match the output accuracy of 5.3.6.1: {arithmetic} = {}, a difference of {} beyond the rounding of the written figures ({})",
            cite(tf),
            show(expected, unit),
            show(difference, unit),
            show(slack, unit),
        ),
    )
    .clauses(["12.5.4", "5.3.6.1"]);
    vec![locate(d, tf, &related)]
}
