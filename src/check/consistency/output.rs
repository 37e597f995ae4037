//! Output capacity: the input rate limits fit the output, and the output data rate carries the
//! bandwidth.

use super::read::{cite, locate, quantity, range, show, values};
use crate::diagnostic::Diagnostic;
use crate::quantity::Unit;
use crate::spec::{BlankValue, Spec};

/// 5.3.11 with the project bandwidth and data rate: sampling theorem, the data rate at least twice
/// the bandwidth.
pub fn data_rate(spec: &Spec) -> Vec<Diagnostic> {
    let (Some((bf, bandwidth)), Some((rf, rate))) = (
        quantity(spec, "X.5.3.11.bandwidth", "bandwidth"),
        quantity(spec, "X.5.5.6.data_rate", "data rate"),
    ) else {
        return Vec::new();
    };
    if rate.si() >= 2.0 * bandwidth.si() {
        return Vec::new();
    }
    let d = Diagnostic::error(
        "consistency/data-rate-below-nyquist",
        format!(
            "output data rate {rate} {} is below twice the bandwidth {bandwidth} {}: 2 × {bandwidth} = {}",
            cite(rf),
            cite(bf),
            show(2.0 * bandwidth.si(), &rate.unit)
        ),
    )
    .clauses(["5.3.11", "X.5.3.11.bandwidth", "X.5.5.6.data_rate"]);
    vec![locate(d, rf, &[(bf, "bandwidth")])]
}

/// 5.3.1 against an analog output (8.3 analog form): the largest rate the output swing can express,
/// the larger swing end times the scale factor, covers every input rate limit.
pub fn analog_swing(spec: &Spec) -> Vec<Diagnostic> {
    if spec.text_at("gyro.output") != Some("analog") {
        return Vec::new();
    }
    let Some((sw_f, swing)) = range(spec, "X.5.5.6.output_swing", "output swing") else {
        return Vec::new();
    };
    let Ok(per_volt) = Unit::parse("(deg/s)/V") else {
        return Vec::new();
    };
    let Some((sf_f, sf)) = values(spec, "5.3.2", "scale factor").find_map(|f| match &f.value {
        BlankValue::Tolerance(t) if t.nominal.dimension() == per_volt.dimension() => {
            Some((f, &t.nominal))
        }
        _ => None,
    }) else {
        return Vec::new();
    };
    let volts = swing.low.si().abs().max(swing.high.si().abs());
    let capacity = volts * sf.si_difference().abs();
    let mut out = Vec::new();
    for blank in ["positive limit", "negative limit"] {
        for f in values(spec, "5.3.1", blank) {
            let Some(q) = f.value.as_quantity() else {
                continue;
            };
            if q.si().abs() <= capacity {
                continue;
            }
            let d = Diagnostic::error(
                "consistency/output-capacity",
                format!(
                    "input rate limit {q} {} exceeds what the analog output can express: swing {swing} {} × scale factor {sf} {} = {}",
                    cite(f),
                    cite(sw_f),
                    cite(sf_f),
                    show(capacity, &q.unit)
                ),
            )
            .clauses(["5.3.1", "5.3.2", "X.5.5.6.output_swing"]);
            out.push(locate(
                d,
                f,
                &[(sw_f, "output swing"), (sf_f, "5.3.2 scale factor")],
            ));
        }
    }
    out
}
