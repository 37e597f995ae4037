//! One quantity stated twice: a Part I requirement's condition restated by the Part II procedure that
//! verifies it. The procedure's value (or tolerance band) must lie within the requirement's, widened
//! by the rounding of both written nominals (half a unit in the last written digit of each).

use super::read::{cite, locate, rounding_si, show_absolute, values};
use crate::diagnostic::Diagnostic;
use crate::quantity::{Unit, format_sig};
use crate::spec::{BlankValue, Filled, Spec};

/// The pairs the catalog has: (requirement clause, blank; procedure clause, blank).
const PAIRS: &[(&str, &str, &str, &str)] = &[
    ("5.3.6.1", "input rate", "12.5.3", "table rate"),
    ("5.4.5", "pressure", "12.3.3", "vacuum enclosure pressure"),
    ("5.4.5", "gyro temperature", "12.3.3", "gyro temperature"),
    ("5.5.8", "dc test voltage", "12.2.1.3", "dc test voltage"),
    ("5.5.8", "application time", "12.2.1.3", "application time"),
    ("5.5.9", "rms test voltage", "12.2.3.3", "rms test voltage"),
    ("5.5.9", "test frequency", "12.2.3.3", "test frequency"),
    ("5.5.9", "application time", "12.2.3.3", "hold time"),
];

/// A stated value as a band in SI: its lowest and highest allowed value, the rounding of its written
/// nominal, and the unit it was written in.
fn band(f: &Filled) -> Option<(f64, f64, f64, &Unit)> {
    match &f.value {
        BlankValue::Quantity(q) => Some((q.si(), q.si(), rounding_si(q), &q.unit)),
        BlankValue::Tolerance(t) => {
            let (lo, hi) = t.bounds_si();
            Some((lo, hi, rounding_si(&t.nominal), &t.nominal.unit))
        }
        _ => None,
    }
}

/// A band (SI) in `unit`: "28.6 deg/s", "450 .. 550 V".
fn interval(lo: f64, hi: f64, unit: &Unit) -> String {
    if lo == hi {
        show_absolute(lo, unit)
    } else {
        format!(
            "{} .. {}",
            format_sig(unit.from_si(lo), 3),
            show_absolute(hi, unit)
        )
    }
}

/// Each procedure value that does not lie within the requirement's value or band.
pub fn check(spec: &Spec) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for (req_clause, req_blank, test_clause, test_blank) in PAIRS {
        let Some(req) = values(spec, req_clause, req_blank).find(|f| band(f).is_some()) else {
            continue;
        };
        let Some((r_lo, r_hi, r_round, unit)) = band(req) else {
            continue;
        };
        for test in values(spec, test_clause, test_blank) {
            let Some((t_lo, t_hi, t_round, _)) = band(test) else {
                continue;
            };
            let slack = r_round + t_round;
            if t_lo >= r_lo - slack && t_hi <= r_hi + slack {
                continue;
            }
            let d = Diagnostic::error(
                "consistency/restated-value",
                format!(
                    "{test_clause} {test_blank} {} {} restates the {req_clause} {req_blank} {} {} but does not agree with it: {} is not within {} (the requirement's value widened by the rounding of both figures)",
                    test.value_text(),
                    cite(test),
                    req.value_text(),
                    cite(req),
                    interval(t_lo, t_hi, unit),
                    interval(r_lo - slack, r_hi + slack, unit),
                ),
            )
            .clauses([*req_clause, *test_clause]);
            out.push(locate(d, test, &[(req, "the requirement's value")]));
        }
    }
    out
}
