//! 12.9 scale factor test series and 12.10 input rate limits test against the 5.3.2 limits they
//! verify: which rates, temperatures and tilts the procedure visits, and what the rate table's own
//! errors leave of the limits.

use super::{judge, systematic_resolution};
use crate::check::consistency::read::{
    cite, input_rate_limits, locate, number, ppm, quantity, range, rounding_si, scale_factor, show,
    sibling, values,
};
use crate::diagnostic::{Diagnostic, Severity};
use crate::quantity::{Dimension, Quantity, STANDARD_GRAVITY, Unit, format_sig};
use crate::spec::{BlankValue, Filled, Spec};

/// Whether a tabulated 12.9.3.1 rate is in the negative direction: its `direction` choice, or else
/// its sign.
pub(super) fn negative(spec: &Spec, rate: &Filled, q: &Quantity) -> bool {
    match spec.text_at(&sibling(&rate.path, "direction")) {
        Some(direction) => direction == "negative",
        None => q.value() < 0.0,
    }
}

/// 12.10.3: the data points of the input rate limits test (the 12.9.3.1 rates, 12.10.3 runs the
/// 12.9.3 procedure) include each input rate limit of 5.3.1, within the rounding of both figures.
pub fn rate_limits(spec: &Spec) -> Vec<Diagnostic> {
    if !spec.includes("6.6.10") {
        return Vec::new();
    }
    let rates: Vec<(&Filled, &Quantity, bool)> = values(spec, "12.9.3.1", "nominal input rate")
        .filter_map(|f| f.value.as_quantity().map(|q| (f, q, negative(spec, f, q))))
        .collect();
    if rates.is_empty() {
        return Vec::new();
    }
    let mut out = Vec::new();
    for (lf, limit) in input_rate_limits(spec) {
        let limit_negative = limit.value() < 0.0;
        let direction = if limit_negative {
            "negative"
        } else {
            "positive"
        };
        let largest = rates
            .iter()
            .filter(|(_, _, n)| *n == limit_negative)
            .max_by(|a, b| a.1.si().abs().total_cmp(&b.1.si().abs()));
        let reached = largest.is_some_and(|(_, q, _)| {
            q.si().abs() >= limit.si().abs() - rounding_si(q) - rounding_si(limit)
        });
        if reached {
            continue;
        }
        let (tested, related): (String, Vec<(&Filled, &str)>) = match largest {
            Some((f, q, _)) => (
                format!(
                    "the largest {direction} rate tabulated in 12.9.3.1 is {q} {}",
                    cite(f)
                ),
                vec![(*f, "largest tabulated rate")],
            ),
            None => (
                format!("12.9.3.1 tabulates no {direction} rate"),
                Vec::new(),
            ),
        };
        let d = Diagnostic::error(
            "testability/input-rate-limits-not-tested",
            format!(
                "the 12.10.3 data points do not include the {direction} input rate limit {limit} {}: {tested}, so 12.10.4 computes no linearity error at the limit",
                cite(lf),
            ),
        )
        .clauses(["12.10.3", "5.3.1", "12.9.3.1"]);
        out.push(locate(d, lf, &related));
    }
    out
}

/// The nominal of a test temperature and its band (SI, K).
fn temperature_band(f: &Filled) -> Option<(&Quantity, f64, f64)> {
    match &f.value {
        BlankValue::Tolerance(t) => {
            let (lo, hi) = t.bounds_si();
            Some((&t.nominal, lo, hi))
        }
        BlankValue::Quantity(q) => Some((q, q.si(), q.si())),
        _ => None,
    }
}

/// 12.9.3.2.1 against 5.3.2.2.1: 12.9.4.3.1 takes the largest scale factor change over the specified
/// range, so the test temperatures (with their tolerances) reach both ends of it.
pub fn temperature_span(spec: &Spec) -> Vec<Diagnostic> {
    let Some((rf, r)) = range(spec, "5.3.2.2.1", "temperature range") else {
        return Vec::new();
    };
    let points: Vec<(&Filled, &Quantity, f64, f64)> =
        values(spec, "12.9.3.2.1", "test temperature")
            .filter_map(|f| temperature_band(f).map(|(q, lo, hi)| (f, q, lo, hi)))
            .collect();
    let (Some(lowest), Some(highest)) = (
        points.iter().min_by(|a, b| a.2.total_cmp(&b.2)),
        points.iter().max_by(|a, b| a.3.total_cmp(&b.3)),
    ) else {
        return Vec::new();
    };
    let unit = &r.low.unit;
    let low_gap = lowest.2 - r.low.si() - rounding_si(lowest.1) - rounding_si(&r.low);
    let high_gap = r.high.si() - highest.3 - rounding_si(highest.1) - rounding_si(&r.high);
    if low_gap <= 0.0 && high_gap <= 0.0 {
        return Vec::new();
    }
    let mut gaps = Vec::new();
    if low_gap > 0.0 {
        gaps.push(format!(
            "the lowest, {} {}, stops {} above {}",
            lowest.0.value_text(),
            cite(lowest.0),
            show(lowest.2 - r.low.si(), unit),
            r.low
        ));
    }
    if high_gap > 0.0 {
        gaps.push(format!(
            "the highest, {} {}, stops {} below {}",
            highest.0.value_text(),
            cite(highest.0),
            show(r.high.si() - highest.3, unit),
            r.high
        ));
    }
    let d = Diagnostic::error(
        "testability/scale-factor-temperature-span",
        format!(
            "the 12.9.3.2.1 test temperatures do not span the 5.3.2.2.1 range {r} {}: {}; 12.9.4.3.1 takes the largest change over the specified range",
            cite(rf),
            gaps.join(" and "),
        ),
    )
    .clauses(["12.9.3.2.1", "5.3.2.2.1", "12.9.4.3.1"]);
    let main = if low_gap > 0.0 { lowest.0 } else { highest.0 };
    vec![locate(d, main, &[(rf, "5.3.2.2.1 temperature range")])]
}

/// 12.9.3.2.2 against 5.3.2.2.2: tilting the table axis by θ from vertical puts g·cos θ along the
/// input axis and g·sin θ across it, never more than 1 g in all. The tilts must reach the stated
/// acceleration along and across the input axis; beyond 1 g only a centrifuge does, which the tilt
/// procedure does not use (a warning: a writer-added test may verify 5.3.2.2.2 that way).
pub fn tilt_acceleration(spec: &Spec) -> Vec<Diagnostic> {
    let Some((af, a)) = quantity(spec, "5.3.2.2.2", "acceleration") else {
        return Vec::new();
    };
    let tilts: Vec<(&Filled, f64)> = values(spec, "12.9.3.2.2", "table axis angle to vertical")
        .filter_map(|f| f.value.as_quantity().map(|q| (f, q.si())))
        .collect();
    if tilts.is_empty() {
        return Vec::new();
    }
    let by_writer_test = spec
        .additions
        .tests
        .iter()
        .any(|t| t.verifies.iter().any(|l| l.target == "5.3.2.2.2"));
    let needed = a.si_difference() - rounding_si(a);
    let g = STANDARD_GRAVITY;
    let related = |d: Diagnostic| {
        let others: Vec<(&Filled, &str)> = tilts.iter().map(|t| (t.0, "tilt")).collect();
        locate(d, af, &others)
    };
    let clauses = ["12.9.3.2.2", "5.3.2.2.2", "12.9.4.3.2"];
    let ms2 = Unit::parse("m/s^2").ok();
    let in_ms2 = |v: f64| ms2.as_ref().map_or(format_sig(v, 3), |u| show(v, u));
    if needed > g {
        if by_writer_test {
            return Vec::new();
        }
        let d = Diagnostic::warning(
            "testability/scale-factor-tilt-acceleration",
            format!(
                "the 12.9.3.2.2 tilts cannot reach the acceleration {a} {} of 5.3.2.2.2: a tilt of the table axis gives at most 1 g = {}, so {a} needs a centrifuge; this assumes 5.3.2.2.2 is verified by the tilt procedure alone (add a writer-added centrifuge test that verifies 5.3.2.2.2, or state the sensitivity at 1 g)",
                cite(af),
                in_ms2(g),
            ),
        )
        .clauses(clauses);
        return vec![related(d)];
    }
    let along = tilts.iter().map(|t| t.1.cos().abs()).fold(0.0, f64::max) * g;
    let across = tilts.iter().map(|t| t.1.sin().abs()).fold(0.0, f64::max) * g;
    let mut short = Vec::new();
    if along < needed {
        short.push(format!(
            "{} along the input axis (g·|cos θ|)",
            in_ms2(along)
        ));
    }
    if across < needed {
        short.push(format!(
            "{} across the input axis (g·|sin θ|)",
            in_ms2(across)
        ));
    }
    if short.is_empty() {
        return Vec::new();
    }
    let angles: Vec<String> = tilts.iter().map(|t| t.0.value_text()).collect();
    let d = Diagnostic::error(
        "testability/scale-factor-tilt-acceleration",
        format!(
            "the 12.9.3.2.2 tilts {} reach at most {}, short of the acceleration {a} {} at which 5.3.2.2.2 applies along any axis",
            angles.join(", "),
            short.join(" and "),
            cite(af),
        ),
    )
    .clauses(clauses);
    vec![related(d)]
}

/// One limit of the series against the table's systematic error on it.
struct Resolved<'a> {
    filled: &'a Filled,
    /// The limit, relative.
    limit: f64,
    limit_text: String,
    /// The systematic error on it, relative.
    error: f64,
    error_text: String,
    clause: &'static str,
    /// Whether the verdict rests on [`INDEPENDENT_SETTINGS`].
    assumed: bool,
}

/// The assumption the linearity and asymmetry verdicts rest on.
const INDEPENDENT_SETTINGS: &str = "this assumes the table's rate errors differ from one rate setting to the next (a scale error common to all settings cancels in linearity and asymmetry)";

/// 12.9.3.1 rate table against the limits the series verifies: the rate accuracy ε of each setting
/// (X.11.table_rate_accuracy) is an apparent nonlinearity of up to ε of output (5.3.2.1.1) and an
/// apparent asymmetry of up to 2ε (5.3.2.1.2, the positive and negative settings erring oppositely);
/// the scale factor itself (5.3.2) is off by up to ε plus δ²/2 from the IRA to table axis alignment δ
/// (the input axis sees the table rate times cos δ).
pub fn table(spec: &Spec) -> Vec<Diagnostic> {
    let Some((ef, eps)) = quantity(spec, "X.11.table_rate_accuracy", "rate accuracy") else {
        return Vec::new();
    };
    let e = eps.si_difference();
    let mut out = Vec::new();
    let mut limits: Vec<Resolved> = Vec::new();
    if let Some((f, q)) = quantity(spec, "5.3.2.1.1", "linearity error of output") {
        limits.push(Resolved {
            filled: f,
            limit: q.si_difference(),
            limit_text: format!("linearity limit {q}"),
            error: e,
            error_text: format!("rate accuracy {eps} {} at each setting", cite(ef)),
            clause: "5.3.2.1.1",
            assumed: true,
        });
    }
    if let Some((f, q)) = quantity(spec, "5.3.2.1.2", "asymmetry limit") {
        limits.push(Resolved {
            filled: f,
            limit: q.si_difference(),
            limit_text: format!("asymmetry limit {q}"),
            error: 2.0 * e,
            error_text: format!(
                "rate accuracy {eps} {} on the positive and the negative settings, 2 × {eps}",
                cite(ef)
            ),
            clause: "5.3.2.1.2",
            assumed: true,
        });
    }
    let alignment = quantity(spec, "12.9.3.1", "IRA to table axis alignment");
    if let Some(f) = values(spec, "5.3.2", "scale factor")
        .find(|f| matches!(&f.value, BlankValue::Tolerance(t) if t.nominal.si_difference() != 0.0))
        && let BlankValue::Tolerance(t) = &f.value
    {
        let tolerance = t.plus_si().min(t.minus_si()) / t.nominal.si_difference().abs();
        let (cosine, text) = match alignment {
            Some((af, d)) => {
                let c = 0.5 * d.si_difference().powi(2);
                (
                    c,
                    format!(
                        "rate accuracy {eps} {} + δ²/2 = {} for the alignment δ = {d} {}",
                        cite(ef),
                        ppm(c),
                        cite(af)
                    ),
                )
            }
            None => (0.0, format!("rate accuracy {eps} {}", cite(ef))),
        };
        limits.push(Resolved {
            filled: f,
            limit: tolerance,
            limit_text: format!("scale factor tolerance {t} ({})", ppm(tolerance)),
            error: e + cosine,
            error_text: text,
            clause: "5.3.2",
            assumed: false,
        });
    }
    for Resolved {
        filled: f,
        limit,
        limit_text,
        error,
        error_text,
        clause,
        assumed,
    } in limits
    {
        if limit <= 0.0 {
            continue;
        }
        let r = systematic_resolution(error, limit);
        let message = format!(
            "{limit_text} {} is not resolved by the 12.9.3.1 rate table: {error_text} = {} of systematic error, {:.0} % of the limit; r = {} / ({} − {})",
            cite(f),
            ppm(error),
            100.0 * error / limit,
            ppm(limit),
            ppm(limit),
            ppm(error),
        );
        let Some(mut d) = judge("testability/scale-factor-table", r, message) else {
            continue;
        };
        if assumed {
            d.severity = Severity::Warning;
            d.message.push_str("; ");
            d.message.push_str(INDEPENDENT_SETTINGS);
        }
        let mut related = vec![(ef, "table rate accuracy")];
        if let (false, Some((af, _))) = (assumed, alignment) {
            related.push((af, "IRA to table axis alignment"));
        }
        let d = d.clauses(["12.9.3.1", clause, "X.11.table_rate_accuracy"]);
        out.push(locate(d, f, &related));
    }
    out
}

/// One-sided 95 % point of the standard normal: a device's reading exceeds its true value by more
/// than 1.645σ with 5 % probability.
const Z_95: f64 = 1.644_853_626_951_472_2;

/// 12.9.3.1 measurement time against the linearity (5.3.2.1.1) and asymmetry (5.3.2.1.2) limits: a
/// rate Ω measured over n revolutions lasts T = n·2π/|Ω|, over which a gyro at its angle random walk
/// limit N (5.3.3.2.a) reads the rate with σ = N/√T (IEEE Std 952-1997, C.1), and an angle output
/// (S0 in angle per LSB) loses up to one LSB at the ends, LSB/T. Relative to Ω, 1.645σ + LSB/T is the
/// error a device at limit/r must stay clear of with 95 %: r = limit/(limit − error). Linearity is
/// taken at the worst tabulated rate (12.9.4.2.1 computes it at each input). An asymmetry compares a
/// positive and a negative reading of one magnitude (√2 of the noise, twice the quantization) at
/// rates the writer picks (12.9.4.2.2), so it is taken at the best rate tabulated in both directions.
pub fn measurement_noise(spec: &Spec) -> Vec<Diagnostic> {
    let Some((nf, n)) = quantity(spec, "5.3.3.2.a", "N") else {
        return Vec::new();
    };
    let lsb = scale_factor(spec, Dimension::ANGLE.checked_div(Dimension::COUNT));
    let points: Vec<(&Filled, &Quantity, f64)> = values(spec, "12.9.3.1", "nominal input rate")
        .filter_map(|f| {
            let q = f.value.as_quantity()?;
            let omega = q.si().abs();
            let revolutions = number(&spec.value_at(&sibling(&f.path, "revolutions"))?.value)?;
            (omega > 0.0 && revolutions > 0.0)
                .then(|| (f, q, revolutions * std::f64::consts::TAU / omega))
        })
        .collect();
    // (relative noise σ/Ω, relative quantization LSB/(T·Ω)) of the worst point
    let error = |(_, q, t): &(&Filled, &Quantity, f64)| {
        let omega = q.si().abs();
        let noise = n.si_difference() / t.sqrt() / omega;
        let quantization = lsb.map_or(0.0, |(_, s)| s.si_difference().abs() / t / omega);
        (noise, quantization)
    };
    let total = |p: &&(&Filled, &Quantity, f64)| {
        let e = error(p);
        e.0 + e.1
    };
    let worst = points.iter().max_by(|a, b| total(a).total_cmp(&total(b)));
    // a magnitude tabulated in both directions (to the rounding of the written rates)
    let paired = |a: &(&Filled, &Quantity, f64)| {
        points.iter().any(|b| {
            negative(spec, a.0, a.1) != negative(spec, b.0, b.1)
                && (a.1.si().abs() - b.1.si().abs()).abs() <= rounding_si(a.1) + rounding_si(b.1)
        })
    };
    let best_pair = points
        .iter()
        .filter(|p| paired(p))
        .min_by(|a, b| total(a).total_cmp(&total(b)));
    let mut out = Vec::new();
    let limits = [
        (
            "5.3.2.1.1",
            "linearity error of output",
            "linearity limit",
            1.0,
            1.0,
            worst,
        ),
        (
            "5.3.2.1.2",
            "asymmetry limit",
            "asymmetry limit",
            std::f64::consts::SQRT_2,
            2.0,
            best_pair,
        ),
    ];
    for (clause, blank, name, noise_factor, quantization_factor, at) in limits {
        let (Some((lf, limit)), Some(point)) = (quantity(spec, clause, blank), at) else {
            continue;
        };
        let (noise, quantization) = error(point);
        let l = limit.si_difference();
        if l <= 0.0 {
            continue;
        }
        let e = Z_95 * noise_factor * noise + quantization_factor * quantization;
        let r = systematic_resolution(e, l);
        let (wf, rate, t) = point;
        let q_text = match lsb {
            Some((sf, s)) => format!(
                " + {} × LSB/T (LSB {s} {})",
                format_sig(quantization_factor, 3),
                cite(sf)
            ),
            None => String::new(),
        };
        let message = format!(
            "{name} {limit} {} is not resolved by the 12.9.3.1 measurement at {rate} {} ({} s over its revolutions): 1.645 × {}σ with σ = N/√T for N = {n} {}{q_text} = {} of the rate, {:.0} % of the limit",
            cite(lf),
            cite(wf),
            format_sig(*t, 3),
            format_sig(noise_factor, 3),
            cite(nf),
            ppm(e),
            100.0 * e / l,
        );
        let Some(d) = judge("testability/scale-factor-noise", r, message) else {
            continue;
        };
        let d = d.clauses(["12.9.3.1", clause, "5.3.3.2.a"]);
        out.push(locate(
            d,
            lf,
            &[(wf, "tabulated rate"), (nf, "5.3.3.2.a N")],
        ));
    }
    out
}
