//! The least-squares straight line y = a·x + b on centred data with compensated sums, so a fit over
//! six decades of x loses no more than a few ulps (never the raw normal equations, whose condition
//! number grows as the square of the spread of x).

use super::compensated::{CompensatedSum, sum};

/// Slope a and intercept b.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    pub slope: f64,
    pub intercept: f64,
}

/// Fits a line to the pairs (x_i, y_i); `None` when x has fewer than two distinct values.
pub fn fit_line(x: &[f64], y: &[f64]) -> Option<Line> {
    let n = x.len().min(y.len());
    if n < 2 {
        return None;
    }
    let (x, y) = (&x[..n], &y[..n]);
    let xm = sum(x.iter().copied()) / n as f64;
    let ym = sum(y.iter().copied()) / n as f64;
    let mut sxx = CompensatedSum::default();
    let mut sxy = CompensatedSum::default();
    for (&xi, &yi) in x.iter().zip(y) {
        let dx = xi - xm;
        sxx.add_product(dx, dx);
        sxy.add_product(dx, yi - ym);
    }
    let sxx = sxx.value();
    if sxx.is_nan() || sxx <= 0.0 {
        return None;
    }
    let slope = sxy.value() / sxx;
    Some(Line {
        slope,
        intercept: ym - slope * xm,
    })
}
