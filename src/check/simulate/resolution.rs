//! The resolution factor r of a simulated procedure (issue 5, virtual test bench): the smallest r such
//! that a device at limit/r passes and a device at limit·r fails, each with probability at least 95 %.
//!
//! The pass probability p(f) is known at the simulated fractions f of the limit only; between them it
//! is interpolated linearly in log f (the fractions are spaced geometrically, so log f is the natural
//! axis). Beyond the simulated fractions nothing is extrapolated: when the smallest fraction passes
//! with less than 95 % or the largest fails with less than 95 %, r is only known to exceed that
//! fraction's factor and [`resolution_factor`] returns `None`.

/// The probability with which the device at limit/r must pass and the one at limit·r must fail.
pub const CONFIDENCE: f64 = 0.95;

/// The fraction f ≤ 1 up to which the interpolated p stays at or above [`CONFIDENCE`], walking up
/// from the smallest fraction; `None` when the smallest fraction already falls short.
fn pass_edge(fractions: &[f64], p: &[f64]) -> Option<f64> {
    if *p.first()? < CONFIDENCE {
        return None;
    }
    let mut edge = fractions[0];
    for i in 1..fractions.len() {
        if fractions[i - 1] >= 1.0 {
            break;
        }
        if p[i] >= CONFIDENCE {
            edge = fractions[i];
            continue;
        }
        let t = (p[i - 1] - CONFIDENCE) / (p[i - 1] - p[i]);
        edge = (fractions[i - 1].ln() + t * (fractions[i].ln() - fractions[i - 1].ln())).exp();
        break;
    }
    Some(edge.min(1.0))
}

/// The fraction f ≥ 1 down to which the interpolated p stays at or below 1 − [`CONFIDENCE`], walking
/// down from the largest fraction; `None` when the largest fraction still passes too often.
fn fail_edge(fractions: &[f64], p: &[f64]) -> Option<f64> {
    let most = 1.0 - CONFIDENCE;
    if *p.last()? > most {
        return None;
    }
    let mut edge = *fractions.last()?;
    for i in (1..fractions.len()).rev() {
        if fractions[i] <= 1.0 {
            break;
        }
        if p[i - 1] <= most {
            edge = fractions[i - 1];
            continue;
        }
        let t = (most - p[i]) / (p[i - 1] - p[i]);
        edge = (fractions[i].ln() + t * (fractions[i - 1].ln() - fractions[i].ln())).exp();
        break;
    }
    Some(edge.max(1.0))
}

/// r = max(1/f_pass, f_fail) from the pass probabilities `p` at the increasing `fractions`; `None`
/// when r lies beyond the simulated fractions (r > 1/min f or r > max f).
pub fn resolution_factor(fractions: &[f64], p: &[f64]) -> Option<f64> {
    if fractions.len() != p.len() {
        return None;
    }
    let pass = pass_edge(fractions, p)?;
    let fail = fail_edge(fractions, p)?;
    Some((1.0 / pass).max(fail))
}

/// The standard error √(p(1 − p)/n) of a pass probability estimated from `n` trials.
pub fn standard_error(p: f64, n: u32) -> f64 {
    (p * (1.0 - p) / f64::from(n.max(1))).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    const F: [f64; 4] = [0.5, 0.8, 1.25, 2.0];

    #[test]
    fn a_clean_step_resolves_to_the_interpolation_floor() {
        // p falls from 1 at 0.8 to 0 at 1.25: 0.95 is crossed 5 % of the way up in log f and 0.05 5 %
        // of the way down, so r = 1.5625^0.95·0.8 on the fail side = 1/(0.8·1.5625^0.05) on the pass
        // side: the smallest r these four fractions can show (below the warning factor 1.25).
        let r = resolution_factor(&F, &[1.0, 1.0, 0.0, 0.0]).unwrap();
        assert!(
            (r - 1.0 / (0.8 * 1.5625f64.powf(0.05))).abs() < 1e-12,
            "{r}"
        );
        assert!((r - 1.25 * 0.64f64.powf(0.05)).abs() < 1e-12, "{r}");
        assert!(r < 1.25);
        // Fractions that reach 1 on both sides resolve a clean step to exactly 1.
        let g = [0.5, 1.0, 1.0, 2.0];
        assert_eq!(resolution_factor(&g, &[1.0, 1.0, 0.0, 0.0]), Some(1.0));
    }

    #[test]
    fn crossings_are_interpolated_in_log_f() {
        // Pass side: p falls from 1 to 0.5 between 0.5 and 0.8, crossing 0.95 a tenth of the way in
        // log f: f = 0.5·1.6^0.1. Fail side: from 0.5 at 0.8 to 0 at 1.25, crossing 0.05 a tenth of
        // the way down from 1.25: f = 1.25·0.64^0.1. r is the larger of 1/f_pass and f_fail.
        let r = resolution_factor(&F, &[1.0, 0.5, 0.0, 0.0]).unwrap();
        let pass = 0.5 * 1.6f64.powf(0.1);
        let fail = 1.25 * 0.64f64.powf(0.1);
        assert!((r - (1.0 / pass).max(fail)).abs() < 1e-12, "{r}");
        assert!((r - 1.0 / pass).abs() < 1e-12);
    }

    #[test]
    fn the_fail_side_can_bind() {
        // Passes surely up to 0.8, still passes half the time at 1.25, fails surely at 2: the fail
        // edge is 2·0.625^0.1 (p = 0.05 a tenth of the way from 2 down to 1.25 in log f), which
        // exceeds 1/f_pass = 1/(0.8·1.5625^0.1).
        let r = resolution_factor(&F, &[1.0, 1.0, 0.5, 0.0]).unwrap();
        assert!((r - 2.0 * 0.625f64.powf(0.1)).abs() < 1e-12, "{r}");
        assert!(r > 1.0 / (0.8 * 1.5625f64.powf(0.1)));
    }

    #[test]
    fn beyond_the_fractions_is_unbounded() {
        assert_eq!(resolution_factor(&F, &[0.9, 0.5, 0.1, 0.0]), None);
        assert_eq!(resolution_factor(&F, &[1.0, 0.9, 0.5, 0.2]), None);
    }

    #[test]
    fn standard_error_of_a_proportion() {
        assert_eq!(standard_error(0.5, 100), 0.05);
        assert_eq!(standard_error(1.0, 200), 0.0);
    }
}
