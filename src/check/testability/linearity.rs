//! 12.9.4.1 and 12.9.4.2.1 against 5.3.2.1.1 and 5.3.2.1.2: the linearity error is the residual of
//! a straight line (slope and intercept) fitted by least squares to the 12.9.3.1 measurements. An
//! asymmetric gyro, S+ = S(1 + A/2) and S− = S(1 − A/2), outputs S·Ω + (A/2)·S·|Ω|: the even term
//! is no straight line, so the fit moves its mean into the intercept and leaves residuals
//! (A/2)·S·(|Ω| − m) about it, largest relative to the output at the slowest rate. A gyro at the
//! asymmetry limit then shows that linearity error of output with no nonlinearity and no noise.
//! A warning: 12.9.4.2.1 also allows the error over a limited range or after compensation.

use super::scale_factor::negative;
use super::{judge, systematic_resolution};
use crate::check::consistency::read::{cite, locate, number, ppm, quantity, sibling, values};
use crate::diagnostic::{Diagnostic, Severity};
use crate::quantity::Quantity;
use crate::spec::{Filled, Spec};

/// One measured rate of the table: its filled blank, its signed rate (rad/s) and its weight in the
/// fit (the number of measurements taken at it).
struct Point<'a> {
    filled: &'a Filled,
    quantity: &'a Quantity,
    rate: f64,
    weight: f64,
}

/// The 12.9.3.1 rates other than zero (the zero-rate runs are the correction, not points of the
/// line), each signed by its direction and weighted by its measurement count (one where none is
/// stated).
fn points(spec: &Spec) -> Vec<Point<'_>> {
    values(spec, "12.9.3.1", "nominal input rate")
        .filter_map(|f| {
            let q = f.value.as_quantity()?;
            let magnitude = q.si().abs();
            if magnitude == 0.0 {
                return None;
            }
            let weight = spec
                .value_at(&sibling(&f.path, "measurements"))
                .and_then(|v| number(&v.value))
                .filter(|&m| m > 0.0)
                .unwrap_or(1.0);
            Some(Point {
                filled: f,
                quantity: q,
                rate: if negative(spec, f, q) {
                    -magnitude
                } else {
                    magnitude
                },
                weight,
            })
        })
        .collect()
}

/// The residual of |Ω| about its weighted least-squares line a + b·Ω, divided by |Ω|, at each of the
/// (signed rate, weight) points: the linearity error of output of a gyro with A/2 = 1.
fn relative_residuals(points: &[(f64, f64)]) -> Vec<f64> {
    let w: f64 = points.iter().map(|p| p.1).sum();
    let mean = |f: &dyn Fn(f64) -> f64| points.iter().map(|&(r, wt)| wt * f(r)).sum::<f64>() / w;
    let (x, y) = (mean(&|r| r), mean(&|r| r.abs()));
    let sxx = mean(&|r| (r - x) * (r - x));
    let sxy = mean(&|r| (r - x) * (r.abs() - y));
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    points
        .iter()
        .map(|&(r, _)| (r.abs() - y - slope * (r - x)).abs() / r.abs())
        .collect()
}

/// A stated linearity error of output that a gyro at the stated asymmetry limit already exceeds
/// through the 12.9.4.1 fit over the stated rates.
pub fn asymmetry_residual(spec: &Spec) -> Vec<Diagnostic> {
    let (Some((lf, limit)), Some((af, asymmetry))) = (
        quantity(spec, "5.3.2.1.1", "linearity error of output"),
        quantity(spec, "5.3.2.1.2", "asymmetry limit"),
    ) else {
        return Vec::new();
    };
    let points = points(spec);
    // a line through fewer than three rates fits any two of them exactly
    if points.len() < 3 || limit.si_difference() <= 0.0 {
        return Vec::new();
    }
    let half = asymmetry.si_difference() / 2.0;
    let residuals = relative_residuals(
        &points
            .iter()
            .map(|p| (p.rate, p.weight))
            .collect::<Vec<_>>(),
    );
    let Some((worst, relative)) = points
        .iter()
        .zip(&residuals)
        .max_by(|a, b| a.1.total_cmp(b.1))
    else {
        return Vec::new();
    };
    let error = half * relative;
    let message = format!(
        "linearity error of output {limit} {} cannot be met by a gyro at the asymmetry limit {asymmetry} {}: the 12.9.4.1 straight line through the {} tabulated rates takes the mean of (A/2)·S·|Ω| into its intercept, which leaves A/2 × {} = {} of output at {} {} with no nonlinearity and no noise, {:.0} % of the limit; this assumes one line of 12.9.4.1, with its intercept, fitted to every measurement of both directions (12.9.4.2.1 also allows a limited range or compensation)",
        cite(lf),
        cite(af),
        points.len(),
        crate::quantity::format_sig(*relative, 3),
        ppm(error),
        worst.quantity,
        cite(worst.filled),
        100.0 * error / limit.si_difference(),
    );
    let Some(mut d) = judge(
        "testability/linearity-asymmetry",
        systematic_resolution(error, limit.si_difference()),
        message,
    ) else {
        return Vec::new();
    };
    // 12.9.4.2.1 also allows the error over a limited range or after compensation, where the
    // asymmetry need not enter: the verdict rests on the one line over both directions
    d.severity = Severity::Warning;
    let d = d.clauses([
        "5.3.2.1.1",
        "5.3.2.1.2",
        "12.9.3.1",
        "12.9.4.1",
        "12.9.4.2.1",
    ]);
    vec![locate(
        d,
        lf,
        &[
            (af, "5.3.2.1.2 asymmetry limit"),
            (worst.filled, "slowest-fitting rate"),
        ],
    )]
}

#[cfg(test)]
mod tests {
    use super::relative_residuals;

    /// Points +1 (one measurement), +3 (one), −2 (two): the weighted means of Ω and |Ω| are 0 and 2
    /// and the slope of |Ω| on Ω is 1/9, so the residuals about 2 + Ω/9 are −10/9, 2/3 and 2/9, and
    /// relative to |Ω| 10/9, 2/9 and 1/9 (worked by hand and in rational arithmetic).
    #[test]
    fn residuals_about_the_weighted_line() {
        let r = relative_residuals(&[(1.0, 1.0), (3.0, 1.0), (-2.0, 2.0)]);
        let exact = [10.0 / 9.0, 2.0 / 9.0, 1.0 / 9.0];
        for (a, b) in r.iter().zip(exact) {
            assert!((a - b).abs() <= 4.0 * f64::EPSILON, "{r:?}");
        }
    }

    /// A table symmetric in direction leaves the slope at zero and the mean |Ω| as the intercept.
    #[test]
    fn symmetric_table() {
        let r = relative_residuals(&[(1.0, 1.0), (-1.0, 1.0), (100.0, 1.0), (-100.0, 1.0)]);
        // mean |Ω| = 50.5: at 1, 49.5 / 1; at 100, 49.5 / 100
        assert_eq!(r, vec![49.5, 49.5, 0.495, 0.495]);
    }
}
