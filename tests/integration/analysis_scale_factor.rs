//! 12.9.4.1 / 12.9.4.2 scale factor, linearity and asymmetry; 12.12.4.1 misalignment; 12.11.4.1.1 bias;
//! the sensitivities — against exact references.

use crate::analysis_support;

use analysis_support::Dd;
use cvgspec::analysis::bias::{EARTH_RATE, Orientation, drift_bias, earth_rate_along};
use cvgspec::analysis::misalignment::{PositionOutputs, input_axis_misalignment};
use cvgspec::analysis::scale_factor::{RateMeasurement, ScaleFactorError, scale_factor};
use cvgspec::analysis::sensitivity::{
    least_squares_sensitivity, max_change_sensitivity, ramp_drift_rate, spread,
};

const DEG: f64 = std::f64::consts::PI / 180.0;

/// ± 1e-3 … 1e3 °/s (seven decades), three measurements per rate, and two zero-rate runs.
fn rates() -> Vec<f64> {
    let mut r = vec![0.0, 0.0];
    for e in -3..=3 {
        for mant in [1.0, 2.0, 5.0] {
            let w = mant * 10f64.powi(e) * DEG;
            if w <= 1e3 * DEG {
                r.extend([w, w, w, -w, -w, -w]);
            }
        }
    }
    r
}

/// The exact least-squares line of (x, y − ȳ0), evaluated in double-double.
fn exact_fit(points: &[RateMeasurement]) -> (f64, f64) {
    let zero: Vec<_> = points.iter().filter(|p| p.input_rate == 0.0).collect();
    let mut o0 = Dd::ZERO;
    for p in &zero {
        o0 = o0.add(Dd::from(p.output));
    }
    let o0 = o0.div(Dd::from(zero.len() as f64));
    let fit: Vec<_> = points.iter().filter(|p| p.input_rate != 0.0).collect();
    let n = Dd::from(fit.len() as f64);
    let (mut sx, mut sy) = (Dd::ZERO, Dd::ZERO);
    for p in &fit {
        sx = sx.add(Dd::from(p.input_rate));
        sy = sy.add(Dd::from(p.output).sub(o0));
    }
    let (xm, ym) = (sx.div(n), sy.div(n));
    let (mut sxx, mut sxy) = (Dd::ZERO, Dd::ZERO);
    for p in &fit {
        let dx = Dd::from(p.input_rate).sub(xm);
        let dy = Dd::from(p.output).sub(o0).sub(ym);
        sxx = sxx.add(dx.mul(dx));
        sxy = sxy.add(dx.mul(dy));
    }
    let slope = sxy.div(sxx);
    (slope.f64(), ym.sub(slope.mul(xm)).f64())
}

/// ≤ 1e-12 relative to the exact least-squares slope on data with a 3-ppm quadratic nonlinearity and a
/// 5-ppm asymmetry: the centred compensated sums lose a few ulps, not the 1e-6 spread-squared of the
/// raw normal equations over six decades.
#[test]
fn fit_equals_exact_least_squares_over_six_decades() {
    let s = 0.01 / DEG; // 0.01 V/(deg/s) in V/(rad/s)
    let full = 1e3 * DEG;
    let points: Vec<RateMeasurement> = rates()
        .into_iter()
        .map(|w| {
            let asym = if w > 0.0 { 1.0 + 2.5e-6 } else { 1.0 - 2.5e-6 };
            RateMeasurement {
                input_rate: w,
                output: 0.0123 + s * w * asym * (1.0 + 3e-6 * (w / full).abs()),
            }
        })
        .collect();
    let r = scale_factor(&points).unwrap();
    let (slope, intercept) = exact_fit(&points);
    assert!(((r.scale_factor - slope) / slope).abs() <= 1e-12);
    // the intercept is a small difference of outputs of size s·full: a few ulps of that
    assert!((r.intercept - intercept).abs() <= 1e-12 * s * full);
    // asymmetry at every rate is (1+a − (1−a))/1 = 2a = 5 ppm, modified by the 3 ppm·|w|/full term that
    // is common to both signs (it cancels in the ratio); the ulps of the outputs bound the error at the
    // smallest rate: 1e-16·0.0123 V / (s·1e-3 °/s) ≈ 2e-10
    for a in &r.asymmetry {
        assert!((a.asymmetry - 5e-6).abs() < 1e-9, "{a:?}");
    }
    assert_eq!(r.asymmetry.len(), 19);
    // the largest linearity residual lies at the full-scale end, a fraction of 3 ppm of full scale
    assert!(r.max_linearity_error_of_full_scale.abs() < 3e-6);
    assert!(r.max_linearity_error_of_full_scale.abs() > 1e-7);
}

#[test]
fn recovers_the_true_scale_factor_on_noise_free_linear_data() {
    let s = 123.456 / DEG; // LSB per (deg/s)
    let points: Vec<RateMeasurement> = rates()
        .into_iter()
        .map(|w| RateMeasurement {
            input_rate: w,
            output: 7.5 + s * w,
        })
        .collect();
    let r = scale_factor(&points).unwrap();
    assert!(((r.scale_factor - s) / s).abs() <= 1e-12);
    assert!((r.bias - 7.5 / s).abs() <= 1e-12 * 7.5 / s);
    assert!(r.max_linearity_error.abs() <= 1e-12 * 1e3 * DEG);
}

#[test]
fn scale_factor_needs_zero_rate_and_two_rates() {
    let p = |w: f64| RateMeasurement {
        input_rate: w,
        output: w,
    };
    assert_eq!(
        scale_factor(&[p(1.0), p(2.0)]),
        Err(ScaleFactorError::NoZeroRate)
    );
    assert_eq!(
        scale_factor(&[p(0.0), p(2.0), p(2.0)]),
        Err(ScaleFactorError::TooFewRates { distinct: 1 })
    );
    assert_eq!(
        scale_factor(&[p(0.0), p(f64::NAN)]),
        Err(ScaleFactorError::NonFinite { index: 1 })
    );
}

/// Hand-computed with S = 2 and θ̇ = 0.1 rad/s: δ1 = (0.52 − 0.48)/(2·2·0.1) = 0.1, δ2 = −0.015/0.4.
#[test]
fn misalignment_by_hand() {
    let m = input_axis_misalignment(
        PositionOutputs {
            positive: 0.52,
            negative: 0.48,
        },
        PositionOutputs {
            positive: 0.5 - 0.0075,
            negative: 0.5 + 0.0075,
        },
        2.0,
        0.1,
    )
    .unwrap();
    assert!((m.delta1 - 0.1).abs() < 1e-15);
    assert!((m.delta2 + 0.0375).abs() < 1e-15);
    let want = (0.1f64.hypot(0.0375)).asin();
    assert!((m.alpha - want).abs() < 1e-15);
}

#[test]
fn bias_removes_earth_rate_component() {
    let lat = 45.0 * DEG;
    let true_bias = 1.0 / 3600.0 * DEG; // 1 deg/h
    for (_, o) in Orientation::ALL {
        let e = earth_rate_along(o, lat);
        let rate = vec![true_bias + e; 1000];
        let b = drift_bias(&rate, o, lat).unwrap();
        assert!((b.bias - true_bias).abs() < 1e-18, "{o:?}");
        assert_eq!(b.earth_rate_removed, e);
    }
    assert_eq!(earth_rate_along(Orientation::Polar, 0.3), EARTH_RATE);
    assert!(drift_bias::<f64>(&[], Orientation::Up, 0.0).is_err());
}

/// A bias 1e6 times the noise: the compensated mean is exact to ≤ 1e-9 relative of the bias-removed
/// mean computed in double-double.
#[test]
fn bias_is_exact_under_large_offset() {
    let rate: Vec<f64> = (0..100_000)
        .map(|i| 1e6 + ((i * 7919 % 1000) as f64 - 499.5) * 1e-3)
        .collect();
    let mut s = Dd::ZERO;
    for &v in &rate {
        s = s.add(Dd::from(v));
    }
    let exact = s.div(Dd::from(rate.len() as f64)).f64();
    let b = drift_bias(&rate, Orientation::East, 0.0).unwrap();
    assert!(((b.bias - exact) / exact).abs() <= 1e-15);
}

#[test]
fn sensitivities_by_hand() {
    let s = spread(&[1.0, 2.0, 4.0]).unwrap();
    assert!((s.mean - 7.0 / 3.0).abs() < 1e-15);
    assert!((s.std_dev - (7.0f64 / 3.0).sqrt()).abs() < 1e-15); // Σ(x−m)² = 14/3, /(n−1)
    assert_eq!(s.max_spread, 3.0);
    // SF 100, 100.2, 99.9 at −40, 25, 85 °C: (100.2 − 99.9)/(85 − (−40))
    let t = max_change_sensitivity(&[-40.0, 25.0, 85.0], &[100.0, 100.2, 99.9]).unwrap();
    assert!((t - 0.3 / 125.0).abs() < 1e-15);
    let slope = least_squares_sensitivity(&[0.0, 1.0, 2.0], &[1.0, 3.0, 5.0]).unwrap();
    assert!((slope - 2.0).abs() < 1e-15);
    assert!((ramp_drift_rate(&[1.0, 1.5, 0.5], 0.5).unwrap() - 2.0).abs() < 1e-15);
    assert!(max_change_sensitivity(&[1.0, 1.0], &[2.0, 3.0]).is_err());
}
