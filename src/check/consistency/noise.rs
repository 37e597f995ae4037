//! The random drift coefficients of 5.3.3.2 against the output's own resolution and against noise
//! figures stated elsewhere in the specification.

use super::read::{cite, locate, quantity, rounding_si, scale_factor, show};
use crate::diagnostic::Diagnostic;
use crate::quantity::{Dimension, Quantity};
use crate::spec::{Filled, Spec};

/// 5.3.3.2.e against the 8.3 angle forms (whole angle, incremental angle: S0 in angle per LSB): an
/// output that carries its rounding residue has an angle error uniform over one LSB, whose Allan
/// variance is that of quantization noise with Q = LSB/√12 (IEEE Std 952-1997, C.1). A Q limit below
/// it cannot be met by any device with this output.
pub fn quantization(spec: &Spec) -> Vec<Diagnostic> {
    let (Some((qf, q)), Some((sf_f, sf))) = (
        quantity(spec, "5.3.3.2.e", "Q"),
        scale_factor(spec, Dimension::ANGLE.checked_div(Dimension::COUNT)),
    ) else {
        return Vec::new();
    };
    let lsb = sf.si_difference().abs();
    let floor = lsb / 12f64.sqrt();
    if q.si_difference() >= floor {
        return Vec::new();
    }
    let d = Diagnostic::error(
        "consistency/quantization-below-lsb",
        format!(
            "quantization coefficient limit Q = {q} {} is below what the output's own rounding gives: one LSB of the scale factor {sf} {} is {}, and LSB/√12 = {} > {q}",
            cite(qf),
            cite(sf_f),
            show(lsb, &q.unit),
            show(floor, &q.unit),
        ),
    )
    .clauses(["5.3.3.2.e", "5.3.2", "8.3"]);
    vec![locate(d, qf, &[(sf_f, "5.3.2 scale factor (LSB angle)")])]
}

/// The convention the coherence messages state.
const CONVENTION: &str = "two-sided PSD convention: √PSD in (°/h)/√Hz = 60·N for N in °/√h, and the rate σ in a noise-equivalent bandwidth B (Hz) = 60·N·√(2B) °/h";

/// One noise figure implied by N and the same figure stated elsewhere.
struct Implied<'a> {
    /// The stated figure.
    stated: (&'a Filled, &'a Quantity),
    /// What N implies for it, in SI, and the factor from N to it (SI).
    factor: f64,
    /// "60·N", "60·N·√(2 × 100 Hz)".
    formula: String,
    /// The project clause of the stated figure and the others involved.
    clauses: Vec<&'static str>,
    /// Other values the implication uses.
    from: Vec<(&'a Filled, &'static str)>,
    /// The assumption it rests on, if any.
    assumption: Option<String>,
}

/// 5.3.3.2.a against a rate noise density (X.5.3.3.2.noise_density) and a rate noise σ in the bandwidth
/// (X.5.3.3.2.rate_noise, in X.5.3.11.bandwidth): with white rate noise of two-sided density N² the
/// density is N and the variance in a band of width B is N²·2B (IEEE Std 952-1997, C.1; the factor 60
/// converts °/√h to (°/h)/√Hz). The figures agree when they differ by no more than their rounding
/// (half a unit in the last written digit of each).
pub fn random_drift(spec: &Spec) -> Vec<Diagnostic> {
    let Some((nf, n)) = quantity(spec, "5.3.3.2.a", "N") else {
        return Vec::new();
    };
    let mut implied = Vec::new();
    if let Some(stated) = quantity(spec, "X.5.3.3.2.noise_density", "rate noise density") {
        implied.push(Implied {
            stated,
            factor: 1.0,
            formula: "60·N".to_owned(),
            clauses: vec!["X.5.3.3.2.noise_density"],
            from: Vec::new(),
            assumption: None,
        });
    }
    if let (Some(stated), Some((bf, b))) = (
        quantity(spec, "X.5.3.3.2.rate_noise", "rate noise"),
        quantity(spec, "X.5.3.11.bandwidth", "bandwidth"),
    ) && b.si() > 0.0
    {
        implied.push(Implied {
            stated,
            factor: (2.0 * b.si()).sqrt(),
            formula: format!("60·N·√(2B) with B = {b} {}", cite(bf)),
            clauses: vec!["X.5.3.3.2.rate_noise", "X.5.3.11.bandwidth", "5.3.11"],
            from: vec![(bf, "bandwidth")],
            assumption: Some(format!(
                "the bandwidth {b} is the noise-equivalent bandwidth of the rate noise"
            )),
        });
    }
    let mut out = Vec::new();
    for i in implied {
        let (sf, stated) = i.stated;
        let expected = n.si_difference() * i.factor;
        let slack = rounding_si(n) * i.factor + rounding_si(stated);
        if (stated.si_difference() - expected).abs() <= slack {
            continue;
        }
        let unit = &stated.unit;
        let mut message = format!(
            "angle random walk N = {n} {} and {} {stated} {} disagree: {} gives {}, not {stated} ({}; the difference {} exceeds the rounding of the written figures, {})",
            cite(nf),
            sf.blank.name,
            cite(sf),
            i.formula,
            show(expected, unit),
            CONVENTION,
            show((stated.si_difference() - expected).abs(), unit),
            show(slack, unit),
        );
        let d = match i.assumption {
            Some(a) => {
                message.push_str(&format!("; this assumes {a}"));
                Diagnostic::warning("consistency/random-drift-coherence", message)
            }
            None => Diagnostic::error("consistency/random-drift-coherence", message),
        };
        let mut related = vec![(nf, "5.3.3.2.a N")];
        related.extend(i.from.iter().copied());
        let d = d.clauses(std::iter::once("5.3.3.2.a").chain(i.clauses.iter().copied()));
        out.push(locate(d, sf, &related));
    }
    out
}
