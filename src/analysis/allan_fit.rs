//! 12.11.4.1.2 b) The random drift coefficients N, B, K, R, Q fitted to the Allan variance
//!
//! σ²(τ) = N²/τ + (2 ln 2/π)·B² + K²·τ/3 + R²·τ²/2 + 3·Q²/τ²
//!
//! (the standard form of IEEE Std 952 Annex C; in SI: τ in s, N in rad/√s, B in rad/s, K in rad/s^(3/2),
//! R in rad/s², Q in rad).
//!
//! The model is linear in the squares c = (N², B², K², R², Q²) ≥ 0. Each row is weighted by
//! √(ν/2)/σ̂², the inverse relative standard error of the estimate, so the fit minimizes relative misfit
//! in units of each point's own uncertainty. Columns are scaled to unit norm before the solve (their
//! raw norms span τ⁻² to τ², 20 orders of magnitude over a typical curve), and each least-squares
//! subproblem is solved by Householder QR. Non-negativity: with five unknowns the exact NNLS optimum is
//! found by trying every support set — the optimum is the unconstrained solution on its own support, so
//! the best feasible support solution is the NNLS solution.
//!
//! The weights are those of the *model* variance, not of the measured one: weighting a point by its
//! own estimate σ̂² favours the points that came out low, which biases every coefficient low — most
//! the ones seen only at long τ, where ν is a few and σ̂² spreads over a decade (rate random walk was
//! fitted 20–70 % low that way). So the fit is iteratively reweighted: a first fit weighted by the
//! measured σ̂² with angle-random-walk EDFs, then [`REWEIGHTINGS`] refits, each weighted by the
//! previous fit's σ²(τ) and by the Welch–Satterthwaite EDF of its terms' mix at each point
//! ([`DriftCoefficients::edf`]): the EDF of the dominant term alone overstates the precision of points
//! where a term of few degrees of freedom still carries a good part of the variance. With weights fixed
//! from the model, E[σ̂²] = σ² makes each weighted equation unbiased.
//!
//! The read-off values are the classic graphical estimates: the line of each term's slope that touches
//! the curve from below, e.g. N = min_τ σ(τ)·√τ (its value at τ = 1 in the time unit), B = min σ/0.664.
//! Each is an upper bound of the fitted value and equals it where that term dominates.

use std::f64::consts::{LN_2, PI};
use std::fmt;

use nalgebra::{DMatrix, DVector};

use super::allan::AllanVariance;
use super::confidence::{NoiseType, edf};

/// The five random drift coefficients, in SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriftCoefficients {
    /// N, angle random walk, rad/√s.
    pub n: f64,
    /// B, bias instability, rad/s.
    pub b: f64,
    /// K, rate random walk, rad/s^(3/2).
    pub k: f64,
    /// R, rate ramp, rad/s².
    pub r: f64,
    /// Q, quantization, rad.
    pub q: f64,
}

/// The noise types in the order of the coefficient vector.
pub(crate) const TERMS: [NoiseType; 5] = [
    NoiseType::AngleRandomWalk,
    NoiseType::BiasInstability,
    NoiseType::RateRandomWalk,
    NoiseType::RateRamp,
    NoiseType::Quantization,
];

/// Refits weighted by the previous fit's model variance.
pub const REWEIGHTINGS: usize = 4;

/// The flicker plateau factor 2 ln 2 / π (σ = 0.664·B).
pub const FLICKER_FACTOR: f64 = 2.0 * LN_2 / PI;

/// The basis function of each term at τ: σ²(τ) = Σ c_j f_j(τ).
pub(crate) fn basis(tau: f64) -> [f64; 5] {
    [
        1.0 / tau,
        FLICKER_FACTOR,
        tau / 3.0,
        tau * tau / 2.0,
        3.0 / (tau * tau),
    ]
}

impl DriftCoefficients {
    /// The squares (N², B², K², R², Q²), the fit's unknowns.
    pub(crate) fn squares(&self) -> [f64; 5] {
        [self.n, self.b, self.k, self.r, self.q].map(|v| v * v)
    }

    pub(crate) fn from_squares(c: [f64; 5]) -> Self {
        let [n, b, k, r, q] = c.map(f64::sqrt);
        DriftCoefficients { n, b, k, r, q }
    }

    /// Every coefficient times `factor` (the curve's scale taken back out).
    pub(crate) fn scaled(&self, factor: f64) -> Self {
        let [n, b, k, r, q] = [self.n, self.b, self.k, self.r, self.q].map(|v| v * factor);
        DriftCoefficients { n, b, k, r, q }
    }

    /// The model Allan variance σ²(τ).
    pub fn avar(&self, tau: f64) -> f64 {
        basis(tau)
            .iter()
            .zip(self.squares())
            .map(|(f, c)| f * c)
            .sum()
    }

    /// The EDF of the Allan variance at cluster size `n` (τ) of a record of `samples` with these
    /// coefficients: each term's χ² share combined by Welch–Satterthwaite,
    /// ν = (Σ s_j)² / Σ (s_j²/ν_j), with s_j the term's variance at τ and ν_j its EDF
    /// ([`super::confidence::edf`]). A point where a term of few degrees of freedom (rate random walk
    /// at long τ) carries a third of the variance has close to that term's EDF, not the EDF of the
    /// dominant one.
    pub fn edf(&self, samples: usize, n: usize, tau: f64) -> f64 {
        let f = basis(tau);
        let c = self.squares();
        let (mut total, mut spread) = (0.0, 0.0);
        for j in 0..5 {
            let s = f[j] * c[j];
            if s > 0.0 {
                total += s;
                spread += s * s / edf(TERMS[j], samples, n);
            }
        }
        if spread > 0.0 {
            total * total / spread
        } else {
            edf(NoiseType::AngleRandomWalk, samples, n)
        }
    }

    /// The term that contributes most at τ (it sets the EDF of that point).
    pub fn dominant(&self, tau: f64) -> NoiseType {
        let f = basis(tau);
        let c = self.squares();
        let mut best = 0;
        for j in 1..5 {
            if f[j] * c[j] > f[best] * c[best] {
                best = j;
            }
        }
        TERMS[best]
    }
}

/// The fit result.
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseFit {
    /// Weighted non-negative least-squares coefficients.
    pub fit: DriftCoefficients,
    /// Graphical read-off values (upper bounds), for the cross-check.
    pub read_off: DriftCoefficients,
    /// The dominant term at each point of the curve.
    pub dominant: Vec<NoiseType>,
    /// The EDF used for each point.
    pub edf: Vec<f64>,
}

/// Why the coefficients could not be fitted.
#[derive(Clone, Debug, PartialEq)]
pub enum FitError {
    /// The curve has no point with a positive variance (a constant record).
    NoVariance,
    /// No term was selected for the fit.
    NoTerms,
    /// A confidence level outside (0, 1).
    Confidence(f64),
    /// A significance level outside (0, 0.5).
    Significance(f64),
    /// A τ range (s) that is empty or not positive.
    TauRange(f64, f64),
}

impl fmt::Display for FitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FitError::NoVariance => write!(
                f,
                "the Allan variance is zero at every tau: there is no random drift to fit"
            ),
            FitError::NoTerms => write!(f, "no random drift term was selected for the fit"),
            FitError::Confidence(c) => write!(f, "confidence level {c} is not between 0 and 1"),
            FitError::Significance(a) => {
                write!(f, "significance level {a} is not between 0 and 0.5")
            }
            FitError::TauRange(lo, hi) => {
                write!(f, "the tau range {lo} s .. {hi} s is empty or not positive")
            }
        }
    }
}

impl std::error::Error for FitError {}

/// Fits N, B, K, R, Q to an Allan variance curve; points with zero variance carry no information and
/// are left out of the fit.
pub fn fit_drift_coefficients(avar: &AllanVariance) -> Result<NoiseFit, FitError> {
    fit_selected_coefficients(avar, &TERMS)
}

/// Fits only the `terms` listed (the others are held at zero): for a record known to have no rate
/// ramp (a stationary drift run), fitting N, B, K, Q without R keeps the last octaves' rise for K,
/// which R would otherwise share (over two or three octaves the +½ and +1 slopes are barely
/// distinguishable, and the non-negative split lowers K; see BENCHMARKS.md).
pub fn fit_selected_coefficients(
    avar: &AllanVariance,
    terms: &[NoiseType],
) -> Result<NoiseFit, FitError> {
    let allowed: u32 = TERMS
        .iter()
        .enumerate()
        .filter(|(_, t)| terms.contains(t))
        .map(|(j, _)| 1u32 << j)
        .sum();
    if allowed == 0 {
        return Err(FitError::NoTerms);
    }
    let pts: Vec<_> = avar.points.iter().filter(|p| p.avar > 0.0).collect();
    if pts.is_empty() {
        return Err(FitError::NoVariance);
    }
    let first_edf: Vec<f64> = pts
        .iter()
        .map(|p| edf(NoiseType::AngleRandomWalk, avar.samples, p.n))
        .collect();
    let measured: Vec<f64> = pts.iter().map(|p| p.avar).collect();
    let mut fit = weighted_nnls(&pts, &first_edf, &measured, allowed);
    for _ in 0..REWEIGHTINGS {
        let edfs: Vec<f64> = pts
            .iter()
            .map(|p| fit.edf(avar.samples, p.n, p.tau))
            .collect();
        let model: Vec<f64> = pts.iter().map(|p| fit.avar(p.tau)).collect();
        if model.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
            break;
        }
        fit = weighted_nnls(&pts, &edfs, &model, allowed);
    }
    let dominant: Vec<NoiseType> = avar.points.iter().map(|p| fit.dominant(p.tau)).collect();
    let edfs = avar
        .points
        .iter()
        .map(|p| fit.edf(avar.samples, p.n, p.tau))
        .collect();
    Ok(NoiseFit {
        fit,
        read_off: read_off(avar),
        dominant,
        edf: edfs,
    })
}

/// Weighted NNLS with row weights √(ν/2)/`reference` (the inverse standard error of each point when
/// `reference` is its true variance), over the columns in the bit mask `allowed`.
fn weighted_nnls(
    pts: &[&super::allan::AllanPoint],
    edfs: &[f64],
    reference: &[f64],
    allowed: u32,
) -> DriftCoefficients {
    let rows = pts.len();
    let mut a = DMatrix::<f64>::zeros(rows, 5);
    let mut y = DVector::<f64>::zeros(rows);
    for (i, ((p, &nu), &r)) in pts.iter().zip(edfs).zip(reference).enumerate() {
        let w = (nu / 2.0).sqrt() / r;
        for (j, f) in basis(p.tau).iter().enumerate() {
            a[(i, j)] = w * f;
        }
        y[i] = w * p.avar;
    }
    let scale: Vec<f64> = (0..5).map(|j| a.column(j).norm()).collect();
    for (j, s) in scale.iter().enumerate() {
        a.column_mut(j).unscale_mut(*s);
    }
    let mut best: Option<(f64, [f64; 5])> = None;
    for support in (1u32..32).filter(|s| s & !allowed == 0) {
        let cols: Vec<usize> = (0..5).filter(|j| support & (1 << j) != 0).collect();
        if cols.len() > rows {
            continue;
        }
        let sub = a.select_columns(&cols);
        let qr = sub.clone().qr();
        let qty = qr.q().transpose() * &y;
        let Some(x) = qr.r().solve_upper_triangular(&qty) else {
            continue;
        };
        if x.iter().any(|v| !(v.is_finite() && *v >= 0.0)) {
            continue;
        }
        let resid = (&sub * &x - &y).norm_squared();
        if best.is_none_or(|(r, _)| resid < r) {
            let mut c = [0.0; 5];
            for (xi, &j) in x.iter().zip(&cols) {
                c[j] = xi / scale[j];
            }
            best = Some((resid, c));
        }
    }
    // the one-column supports of positive data always give a feasible solution
    let (_, c) = best.unwrap_or((0.0, [0.0; 5]));
    DriftCoefficients::from_squares(c)
}

/// The graphical read-off: for each term alone, the largest coefficient whose curve stays below the
/// measured one.
pub(crate) fn read_off(avar: &AllanVariance) -> DriftCoefficients {
    let mut c = [f64::INFINITY; 5];
    for p in &avar.points {
        for (cj, f) in c.iter_mut().zip(basis(p.tau)) {
            *cj = cj.min(p.avar / f);
        }
    }
    DriftCoefficients::from_squares(c.map(|v| if v.is_finite() { v } else { 0.0 }))
}
