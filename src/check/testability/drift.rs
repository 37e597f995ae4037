//! 12.11 drift rate test series against 5.3.3: the earth-rate error left by the orientation
//! tolerance, the record length and sample interval against the random drift coefficients, the
//! sample rate against the bandwidth.

use super::{judge, systematic_resolution};
use crate::analysis::bias::EARTH_RATE;
use crate::analysis::confidence::{NoiseType, chi_square_quantile, edf};
use crate::check::consistency::read::{cite, locate, quantity, show};
use crate::diagnostic::Diagnostic;
use crate::quantity::{Quantity, format_sig};
use crate::spec::{Filled, Spec};

/// 12.11.3.1: the earth-rate component the orientation tolerance δ leaves unremoved, against the
/// 5.3.3.1.1 bias limit. IRA vertical: Ω_E·cos φ·δ; horizontal north: Ω_E·sin φ·δ; polar: second
/// order, Ω_E·δ²/2. Without a stated latitude the worst latitude (factor 1) is assumed.
pub fn earth_rate(spec: &Spec) -> Vec<Diagnostic> {
    let (Some((lf, limit)), Some((af, delta)), Some(orientation)) = (
        quantity(spec, "5.3.3.1.1", "bias"),
        quantity(spec, "12.11.3.1", "orientation tolerance"),
        spec.values_of("12.11.3.1", "orientation")
            .find_map(|f| f.value.as_text().map(|t| (f, t))),
    ) else {
        return Vec::new();
    };
    let d = delta.si_difference();
    let latitude = quantity(spec, "X.11.latitude", "latitude");
    let (factor, formula) = match (orientation.1, latitude) {
        ("vertical", Some((_, phi))) => (
            phi.si().cos().abs() * d,
            format!("Ω_E·cos φ·δ with φ = {phi}"),
        ),
        ("horizontal", Some((_, phi))) => (
            phi.si().sin().abs() * d,
            format!("Ω_E·sin φ·δ with φ = {phi}"),
        ),
        ("vertical" | "horizontal", None) => {
            (d, "Ω_E·δ at the worst latitude (none is stated)".to_owned())
        }
        ("polar", _) => (0.5 * d * d, "Ω_E·δ²/2 (polar: second order)".to_owned()),
        _ => return Vec::new(),
    };
    let error = EARTH_RATE * factor;
    let unit = &limit.unit;
    let r = systematic_resolution(error, limit.si_difference());
    let message = format!(
        "bias limit {limit} {} is not resolved by the {} drift run: orientation tolerance δ = {delta} {} leaves {formula} = {} of earth rate, {:.0} % of the limit",
        cite(lf),
        orientation.1,
        cite(af),
        show(error, unit),
        100.0 * error / limit.si_difference(),
    );
    let Some(mut d) = judge("testability/drift-earth-rate", r, message) else {
        return Vec::new();
    };
    if latitude.is_none() && d.severity == crate::diagnostic::Severity::Error {
        d.severity = crate::diagnostic::Severity::Warning;
        d.message
            .push_str("; this assumes the worst latitude, state project.latitude");
    }
    let mut related = vec![(lf, "5.3.3.1.1 bias limit"), (orientation.0, "orientation")];
    if let Some((pf, _)) = latitude {
        related.push((pf, "test latitude"));
    }
    let d = d.clauses(["12.11.3.1", "5.3.3.1.1", "X.11.latitude"]);
    vec![locate(d, af, &related)]
}

/// 12.11.4.1.1 against 5.3.3.1.1: the bias is the mean of the 12.11.3.1 run, and a gyro at the K
/// limit of 5.3.3.2.c (and the R limit of 5.3.3.2.d) moves that mean away from the bias it turned on
/// with. A rate random walk started at zero has a run mean of variance K²T/3 over a record of T; a
/// ramp R moves it by R·T/2. As a 95 % error beside the limit (linear sum): 1.645·K·√(T/3) + R·T/2,
/// whose resolution factor is that of a systematic error of that size.
pub fn bias_wander(spec: &Spec) -> Vec<Diagnostic> {
    let (Some((lf, limit)), Some((tf, duration))) = (
        quantity(spec, "5.3.3.1.1", "bias"),
        quantity(spec, "12.11.3.1", "record length"),
    ) else {
        return Vec::new();
    };
    let k = quantity(spec, "5.3.3.2.c", "K").filter(|(_, q)| q.si_difference() > 0.0);
    let r = quantity(spec, "5.3.3.2.d", "R").filter(|(_, q)| q.si_difference() > 0.0);
    if k.is_none() && r.is_none() {
        return Vec::new();
    }
    let t = duration.si_difference();
    let wander = k.map_or(0.0, |(_, k)| k.si_difference() * (t / 3.0).sqrt());
    let ramp = r.map_or(0.0, |(_, r)| r.si_difference() * t / 2.0);
    let error = 1.645 * wander + ramp;
    let unit = &limit.unit;
    let mut terms = Vec::new();
    if let Some((kf, kq)) = k {
        terms.push(format!(
            "1.645 × K·√(T/3) = 1.645 × {} with K = {kq} {}",
            show(wander, unit),
            cite(kf)
        ));
    }
    if let Some((rf, rq)) = r {
        terms.push(format!(
            "R·T/2 = {} with R = {rq} {}",
            show(ramp, unit),
            cite(rf)
        ));
    }
    let message = format!(
        "bias limit {limit} {} is not resolved by the mean of the {duration} drift run {}: a gyro at the stated random drift limits moves the run mean from its turn-on bias by {} = {} (95 %), {:.0} % of the limit; this takes the 12.11.4.1.1 bias as the run mean",
        cite(lf),
        cite(tf),
        terms.join(" + "),
        show(error, unit),
        100.0 * error / limit.si_difference(),
    );
    let Some(d) = judge(
        "testability/drift-bias-wander",
        super::systematic_resolution(error, limit.si_difference()),
        message,
    ) else {
        return Vec::new();
    };
    let mut related = vec![(tf, "record length")];
    if let Some((kf, _)) = k {
        related.push((kf, "K limit"));
    }
    if let Some((rf, _)) = r {
        related.push((rf, "R limit"));
    }
    let d = d.clauses([
        "5.3.3.1.1",
        "12.11.3.1",
        "12.11.4.1.1",
        "5.3.3.2.c",
        "5.3.3.2.d",
    ]);
    vec![locate(d, lf, &related)]
}

/// One random drift coefficient: its Allan deviation term (12.11.4.1.2; the forms of IEEE Std
/// 952-1997 Annex C): σ²(τ) = N²/τ, (2 ln 2/π)·B², K²·τ/3.
#[derive(Clone, Copy)]
struct Coefficient<'a> {
    filled: &'a Filled,
    quantity: &'a Quantity,
    noise: NoiseType,
    symbol: &'static str,
    clause: &'static str,
}

impl Coefficient<'_> {
    fn avar(&self, tau: f64) -> f64 {
        let c = self.quantity.si_difference();
        match self.noise {
            NoiseType::AngleRandomWalk => c * c / tau,
            NoiseType::BiasInstability => {
                2.0 * std::f64::consts::LN_2 / std::f64::consts::PI * c * c
            }
            _ => c * c * tau / 3.0,
        }
    }
}

/// The resolution factor of one coefficient read at cluster size n from M samples: with ν the EDF
/// of the overlapping Allan variance (analysis::confidence), a device at limit/r passes with 95 %
/// when b·√(χ²₀.₉₅(ν)/ν) ≤ r, b = √(1 + other/own) the bias the other coefficients (at their limits)
/// add to the reading; a device at limit·r fails with 95 % when √(ν/χ²₀.₀₅(ν)) ≤ r.
fn resolution(
    own: &Coefficient,
    others: &[Coefficient],
    samples: usize,
    n: usize,
    tau: f64,
) -> f64 {
    let nu = edf(own.noise, samples, n);
    let b = (1.0 + others.iter().map(|o| o.avar(tau)).sum::<f64>() / own.avar(tau)).sqrt();
    let pass = b * (chi_square(0.95, Z_95, nu) / nu).sqrt();
    let fail = (nu / chi_square(0.05, -Z_95, nu)).sqrt();
    pass.max(fail)
}

/// The standard normal quantile at 0.95.
const Z_95: f64 = 1.644_853_626_951_472_2;

/// Above this many degrees of freedom the χ² quantile comes from the Wilson–Hilferty cube-root
/// approximation (Wilson and Hilferty, Proc. Natl. Acad. Sci. 17, 1931): the exact bisection of
/// `chi_square_quantile` sums an incomplete-gamma series of O(√ν) terms per step, which for the
/// millions of degrees of freedom of a long record at short τ costs milliseconds per call. The unit
/// test below bounds the approximation's relative error there.
const WILSON_HILFERTY_NU: f64 = 1000.0;

/// χ²_p(ν), with z the standard normal quantile at p.
fn chi_square(p: f64, z: f64, nu: f64) -> f64 {
    if nu > WILSON_HILFERTY_NU {
        let h = 2.0 / (9.0 * nu);
        nu * (1.0 - h + z * h.sqrt()).powi(3)
    } else {
        chi_square_quantile(p, nu)
    }
}

/// 12.11.3.1 record length and sample interval against 5.3.3.2.a–c: for each stated coefficient, the
/// best cluster time τ (octaves from the sample interval to half the record) and its resolution factor.
/// It judges one cluster time, which is why it can call a coefficient unresolved that the drift bench
/// of `check --simulate`, fitting every cluster time, resolves; the message says so.
pub fn record_length(spec: &Spec) -> Vec<Diagnostic> {
    let (Some((df, duration)), Some((sf, interval))) = (
        quantity(spec, "12.11.3.1", "record length"),
        quantity(spec, "12.11.3.1", "sample interval"),
    ) else {
        return Vec::new();
    };
    let (t, tau0) = (duration.si_difference(), interval.si_difference());
    if !(t > 0.0 && tau0 > 0.0) {
        return Vec::new();
    }
    let samples = (t / tau0).floor().min(1e15) as usize;
    let coefficients: Vec<Coefficient> = [
        ("5.3.3.2.a", "N", NoiseType::AngleRandomWalk),
        ("5.3.3.2.b", "B", NoiseType::BiasInstability),
        ("5.3.3.2.c", "K", NoiseType::RateRandomWalk),
    ]
    .into_iter()
    .filter_map(|(clause, symbol, noise)| {
        quantity(spec, clause, symbol).map(|(filled, quantity)| Coefficient {
            filled,
            quantity,
            noise,
            symbol,
            clause,
        })
    })
    .filter(|c| c.quantity.si_difference() > 0.0)
    .collect();
    let mut out = Vec::new();
    for (i, own) in coefficients.iter().enumerate() {
        let others: Vec<Coefficient> = coefficients
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != i)
            .map(|(_, c)| *c)
            .collect();
        // octave cluster sizes 1, 2, 4, … up to half the record (at least two clusters)
        let best = std::iter::successors(Some(1usize), |n| n.checked_mul(2))
            .take_while(|n| 2 * n <= samples)
            .map(|n| (resolution(own, &others, samples, n, n as f64 * tau0), n))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        let (r, at) = match best {
            Some((r, n)) => (
                r,
                format!("best at τ = {} s", format_sig(n as f64 * tau0, 3)),
            ),
            None => (f64::INFINITY, "no cluster time fits".to_owned()),
        };
        let message = format!(
            "{} limit {} {} is not resolved by a {duration} record {} sampled every {interval} {} ({samples} samples; Allan deviation {at}; the other stated coefficients taken at their limits); this reads the coefficient from the Allan deviation at that one cluster time, as a plain reading of 12.11.4.1.2 would, while the `check --simulate` drift bench fits the coefficients over every cluster time (12.11.4.1.2 b)) and can resolve it where this does not: a longer record or a shorter sample interval satisfies both",
            own.symbol,
            own.quantity,
            cite(own.filled),
            cite(df),
            cite(sf),
        );
        if let Some(d) = judge("testability/drift-record-length", r, message) {
            let d = d.clauses(["12.11.3.1", "12.11.4.1.2", own.clause]);
            out.push(locate(
                d,
                df,
                &[(own.filled, "coefficient limit"), (sf, "sample interval")],
            ));
        }
    }
    out
}

/// 12.11.3.1 sample interval against the bandwidth (X.5.3.11.bandwidth), taken as the highest
/// frequency of interest: the sample rate at least twice it.
pub fn sample_rate(spec: &Spec) -> Vec<Diagnostic> {
    let (Some((sf, interval)), Some((bf, bandwidth))) = (
        quantity(spec, "12.11.3.1", "sample interval"),
        quantity(spec, "X.5.3.11.bandwidth", "bandwidth"),
    ) else {
        return Vec::new();
    };
    let tau0 = interval.si_difference();
    if tau0.is_nan() || tau0 <= 0.0 || 1.0 / tau0 >= 2.0 * bandwidth.si() {
        return Vec::new();
    }
    let d = Diagnostic::warning(
        "testability/drift-sample-rate",
        format!(
            "drift sample interval {interval} {} gives {} Hz, below twice the bandwidth {bandwidth} {} (2 × {bandwidth} = {} Hz); this assumes the bandwidth is the highest frequency of interest",
            cite(sf),
            format_sig(1.0 / tau0, 3),
            cite(bf),
            format_sig(2.0 * bandwidth.si(), 3),
        ),
    )
    .clauses(["12.11.3.1", "5.3.11", "X.5.3.11.bandwidth"]);
    vec![locate(d, sf, &[(bf, "bandwidth")])]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the exact bisection from the switch-over up. The bound is what the verdicts can
    /// tolerate: r goes as the square root of the quantile and is printed to three significant
    /// digits, so a relative error of 1e-5 in χ² moves r by 5e-6, far inside its last printed digit
    /// (the error measured here is about 5e-7 at ν = 1000 and falls as ν^(-3/2)).
    #[test]
    fn wilson_hilferty_matches_the_exact_quantile_above_the_switch() {
        for nu in [1000.5, 3000.0, 1e4, 1e5] {
            for (p, z) in [(0.95, Z_95), (0.05, -Z_95)] {
                let exact = chi_square_quantile(p, nu);
                let approx = chi_square(p, z, nu);
                let rel = (approx / exact - 1.0).abs();
                assert!(rel < 1e-5, "ν = {nu}, p = {p}: {rel:e}");
            }
        }
    }
}
