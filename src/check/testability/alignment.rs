//! 12.12 misalignment test against 5.3.4.1: the IRA to fixture alignment of 11.1.2.2, the fixture's
//! alignment to the table (project fixture accuracy) and the mounting perpendicularity of 12.12.3.1
//! enter the measured misalignment as systematic errors.

use super::{judge, systematic_resolution};
use crate::check::consistency::read::{cite, locate, quantity, show};
use crate::diagnostic::Diagnostic;
use crate::spec::{Filled, Spec};

/// The summed alignment errors against the misalignment limit.
pub fn fixture(spec: &Spec) -> Vec<Diagnostic> {
    let Some((lf, limit)) = quantity(spec, "5.3.4.1", "misalignment") else {
        return Vec::new();
    };
    let mut parts: Vec<(&Filled, f64, String)> = Vec::new();
    if let Some((f, q)) = quantity(spec, "12.12.3.1", "IRA perpendicularity to the table axis") {
        parts.push((
            f,
            q.si_difference(),
            format!("mounting alignment {q} {}", cite(f)),
        ));
    }
    // 11.1.2.2: the IRA's alignment to the fixture, kept under every test condition, is an error
    // of the mounting that the 12.12 reduction does not remove.
    if let Some((f, q)) = quantity(spec, "11.1.2.2", "IRA to fixture alignment") {
        parts.push((
            f,
            q.si_difference(),
            format!("IRA to fixture alignment {q} {}", cite(f)),
        ));
    }
    if let Some((f, q)) = quantity(spec, "X.11.fixture_alignment", "fixture alignment accuracy") {
        parts.push((
            f,
            q.si_difference(),
            format!("fixture alignment {q} {}", cite(f)),
        ));
    }
    if parts.is_empty() {
        return Vec::new();
    }
    let unit = &limit.unit;
    let error: f64 = parts.iter().map(|p| p.1).sum();
    let rss = parts.iter().map(|p| p.1 * p.1).sum::<f64>().sqrt();
    let l = limit.si_difference();
    let r = systematic_resolution(error, l);
    let texts: Vec<&str> = parts.iter().map(|p| p.2.as_str()).collect();
    let message = format!(
        "misalignment limit {limit} {} is not resolved by the 12.12 setup: {} = {} of systematic error (root-sum-square {}), {:.0} % of the limit; r = {} / ({} − {})",
        cite(lf),
        texts.join(" + "),
        show(error, unit),
        show(rss, unit),
        100.0 * error / l,
        limit,
        limit,
        show(error, unit),
    );
    let Some(d) = judge("testability/misalignment-fixture", r, message) else {
        return Vec::new();
    };
    let d = d.clauses(["12.12.3.1", "5.3.4.1", "11.1.2.2", "X.11.fixture_alignment"]);
    let related: Vec<(&Filled, &str)> = parts.iter().map(|p| (p.0, "alignment error")).collect();
    let main = parts[0].0;
    vec![locate(d, main, &related[1..]).related(
        lf.path.clone(),
        lf.location,
        "5.3.4.1 misalignment limit",
    )]
}
