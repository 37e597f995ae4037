//! 6.4.2 demonstration testing (12.19) against the MTBF of 5.8.2: a time-terminated test of total
//! time T with k failures shows MTBF ≥ 2T/χ²_C(2k + 2) at confidence C (the χ² bound for an
//! exponential life, e.g. MIL-HDBK-781A, 5.9).

use crate::analysis::confidence::chi_square_quantile;
use crate::check::consistency::read::{cite, count, locate, quantity, show};
use crate::diagnostic::Diagnostic;
use crate::quantity::format_sig;
use crate::spec::Spec;

/// The confidence assumed where the writer states none (a common demonstration level).
const ASSUMED_CONFIDENCE: f64 = 0.9;

/// Units × hours per unit reach the stated total; the total demonstrates the MTBF.
pub fn demonstration(spec: &Spec) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let total = quantity(spec, "6.4.2", "minimum combined hours");
    if let (Some((uf, units)), Some((hf, each)), Some((tf, t))) = (
        count(spec, "6.4.2", "number of units"),
        quantity(spec, "6.4.2", "minimum hours per unit"),
        total,
    ) {
        let product = units * each.si_difference();
        if product < t.si_difference() {
            let d = Diagnostic::error(
                "testability/reliability-hours",
                format!(
                    "{} units × {each} {} = {} fall short of the combined hours {t} {}",
                    crate::quantity::format_shortest(units),
                    cite(hf),
                    show(product, &t.unit),
                    cite(tf),
                ),
            )
            .clauses(["6.4.2"]);
            out.push(locate(
                d,
                tf,
                &[(uf, "number of units"), (hf, "hours per unit")],
            ));
        }
    }
    let (Some((tf, t)), Some((mf, mtbf))) = (total, quantity(spec, "5.8.2", "MTBF")) else {
        return out;
    };
    let stated = quantity(spec, "X.6.4.2.confidence", "confidence level");
    let c = stated.map_or(ASSUMED_CONFIDENCE, |(_, q)| q.si_difference());
    if !(c > 0.0 && c < 1.0) {
        return out;
    }
    let needed = mtbf.si_difference() * chi_square_quantile(c, 2.0) / 2.0;
    if t.si_difference() >= needed {
        return out;
    }
    let level = format!("{} %", format_sig(100.0 * c, 3));
    let mut message = format!(
        "combined test hours {t} {} cannot demonstrate the MTBF {mtbf} {} at {level} confidence even with no failure: that needs MTBF × χ²({level}; 2)/2 = {} (time-terminated test)",
        cite(tf),
        cite(mf),
        show(needed, &t.unit),
    );
    let d = match stated {
        Some(_) => Diagnostic::error("testability/reliability-demonstration", message),
        None => {
            message.push_str(&format!(
                "; this assumes {level} confidence, state project.reliability_confidence"
            ));
            Diagnostic::warning("testability/reliability-demonstration", message)
        }
    };
    let mut related = vec![(mf, "5.8.2 MTBF")];
    if let Some((cf, _)) = stated {
        related.push((cf, "confidence level"));
    }
    out.push(locate(
        d.clauses(["6.4.2", "5.8.2", "12.19", "X.6.4.2.confidence"]),
        tf,
        &related,
    ));
    out
}
