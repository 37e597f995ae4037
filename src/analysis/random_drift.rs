//! 12.11.4.1.2 b) Noise identification: from an overlapping Allan variance curve to the random drift
//! coefficients the record supports (5.3.3.2 a)–e)), each with its confidence interval. This is the one
//! path `analyze allan` and the drift bench take; [`NoiseOptions`] holds every setting.
//!
//! The steps:
//! 1. **τ range.** The textbook slopes of IEEE Std 952 Annex C hold only well above the sample
//!    interval: a band-limited sensor, aliasing and any anti-alias filter bend the first octaves, and
//!    those carry the largest EDF, so they would set every coefficient. The fit reads τ ≥ 16·T0
//!    unless Q is a candidate (white angle noise shows only at the shortest τ; then τ ≥ T0) and, when
//!    the 5.3.11 bandwidth f is stated, τ ≥ 10/f: white rate noise through a first-order low pass of
//!    corner f has σ²(τ) = N²/τ·[1 − (3 − 4e^(−τ/T) + e^(−2τ/T))·T/(2τ)], T = 1/(2πf) (the Gauss–Markov
//!    Allan variance), so its relative departure 3/(4πfτ) is below 2.4 % there. A stated range wins;
//!    a default that leaves fewer points than candidate terms is widened octave by octave.
//! 2. **Scale.** The curve is divided by its largest point before the fit and the coefficients are
//!    multiplied back by its square root: the fit sees numbers near one whatever the record's
//!    magnitude.
//! 3. **Estimator.** The weighted non-negative least squares of [`super::allan_fit`] on the candidate
//!    terms (N, B, K; R and Q only when asked).
//! 4. **Covariance.** The fit is linear in the measured points for fixed weights, ĉ = P·σ̂², so
//!    Cov(ĉ) = P·Σ·Pᵀ with Σ the joint covariance of the points across τ at the fitted coefficients
//!    ([`super::allan_covariance`]).
//! 5. **Term selection.** Backward elimination by a one-sided significance test on that covariance:
//!    the term with the smallest z = ĉ_j/sd(ĉ_j) is dropped while z is below the normal quantile of
//!    1 − `significance`, and the rest refitted; a term the non-negative fit sets to zero is dropped.
//!    With `--terms` (a fixed set) nothing is dropped but a zero.
//! 6. **Intervals.** ĉ_j (a coefficient's square) is treated as a scaled χ² variable with the
//!    Satterthwaite EDF ν = 2ĉ_j²/Var(ĉ_j); its two-sided interval [νĉ/χ²_(1−a/2)(ν), νĉ/χ²_(a/2)(ν)]
//!    is taken to the square root.

use std::fmt;
use std::sync::OnceLock;

use nalgebra::{DMatrix, DVector};

use super::allan::{AllanPoint, AllanVariance};
use super::allan_covariance::CovarianceBasis;
use super::allan_fit::{
    DriftCoefficients, FitError, TERMS, basis as term_basis, fit_selected_coefficients, read_off,
};
use super::confidence::{NoiseType, normal_quantile, variance_interval};

/// Cluster sizes below which the textbook slopes are not read by default.
pub const FIRST_CLUSTER: usize = 16;

/// τ·f above which a stated bandwidth f no longer bends the white-noise slope by more than 2.4 %.
pub const BANDWIDTH_CYCLES: f64 = 10.0;

/// Which terms the fit may use.
#[derive(Clone, Debug, PartialEq)]
pub enum TermChoice {
    /// The candidates, of which the significance test keeps those the data support.
    Select(Vec<NoiseType>),
    /// Exactly these terms (`--terms`).
    Fixed(Vec<NoiseType>),
}

impl TermChoice {
    /// N, B, K, with R (5.3.3.2 d), a scene that can ramp) and Q (5.3.3.2 e), not for analog
    /// outputs) when allowed.
    pub fn candidates(ramp: bool, quantization: bool) -> TermChoice {
        let mut t = vec![
            NoiseType::AngleRandomWalk,
            NoiseType::BiasInstability,
            NoiseType::RateRandomWalk,
        ];
        if ramp {
            t.push(NoiseType::RateRamp);
        }
        if quantization {
            t.push(NoiseType::Quantization);
        }
        TermChoice::Select(t)
    }

    /// The terms listed.
    pub fn terms(&self) -> &[NoiseType] {
        match self {
            TermChoice::Select(t) | TermChoice::Fixed(t) => t,
        }
    }
}

/// The estimator of the coefficient squares from the Allan variance points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// IEEE 952 Annex C fit: weighted non-negative least squares, weights from the model variance
    /// and EDF of each point ([`super::allan_fit`]); covariance P·Σ·Pᵀ.
    Wls,
    /// Generalized least squares with the joint covariance Σ of the points across τ at the current
    /// fit (the best linear unbiased estimator of Vaccaro & Zaki, IEEE Trans. Instrum. Meas. 61(5),
    /// 2012), started from the weighted fit and iterated; a term that comes out negative is set to
    /// zero (and dropped); covariance (AᵀΣ⁻¹A)⁻¹.
    Gls,
}

impl Method {
    /// The method's name as the command line spells it.
    pub fn name(self) -> &'static str {
        match self {
            Method::Wls => "wls",
            Method::Gls => "gls",
        }
    }

    /// What the method is, for the output.
    pub fn description(self) -> &'static str {
        match self {
            Method::Wls => {
                "IEEE 952 Allan variance fit (weighted non-negative least squares, intervals from the joint covariance across tau)"
            }
            Method::Gls => {
                "generalized least squares on the Allan variance with its joint covariance across tau"
            }
        }
    }
}

/// The settings of a noise identification (what the supplier and user agree, 12.11.4).
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseOptions {
    /// The estimator.
    pub method: Method,
    /// The terms.
    pub terms: TermChoice,
    /// Confidence level of the intervals.
    pub confidence: f64,
    /// The one-sided level at which a term is dropped as not significant.
    pub significance: f64,
    /// The shortest τ read (s), if stated.
    pub tau_min: Option<f64>,
    /// The longest τ read (s), if stated.
    pub tau_max: Option<f64>,
    /// The 5.3.11 bandwidth (Hz), if stated.
    pub bandwidth: Option<f64>,
    /// The stated sample interval T0 (s) the default τ range counts from, when the curve comes from
    /// a record thinned to a longer interval (the drift bench); otherwise the curve's own.
    pub sample_interval: Option<f64>,
}

impl NoiseOptions {
    /// Selection among N, B, K (R, Q when allowed) at 95 % confidence and a 1 % significance test,
    /// the τ range from the sample interval.
    pub fn new(ramp: bool, quantization: bool) -> NoiseOptions {
        NoiseOptions {
            method: Method::Wls,
            terms: TermChoice::candidates(ramp, quantization),
            confidence: 0.95,
            significance: 0.01,
            tau_min: None,
            tau_max: None,
            bandwidth: None,
            sample_interval: None,
        }
    }
}

/// Why the fit starts at its shortest τ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TauRule {
    /// The range was stated.
    Stated,
    /// 16 sample intervals: the first octaves are left out.
    FirstOctaves,
    /// Q is a candidate: from the sample interval.
    Quantization,
    /// 10/f of the stated bandwidth f (Hz).
    Bandwidth(f64),
    /// The default left too few points: widened to this many sample intervals.
    Widened(usize),
}

impl fmt::Display for TauRule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TauRule::Stated => write!(f, "as stated"),
            TauRule::FirstOctaves => write!(
                f,
                "from {FIRST_CLUSTER} sample intervals: the first octaves depart from the textbook slopes in any band-limited record"
            ),
            TauRule::Quantization => {
                write!(
                    f,
                    "from the sample interval: Q shows only at the shortest tau"
                )
            }
            TauRule::Bandwidth(hz) => write!(
                f,
                "from {BANDWIDTH_CYCLES}/f of the stated bandwidth f = {hz} Hz: the low pass bends the white-noise slope by under 2.4 % there"
            ),
            TauRule::Widened(n) => write!(
                f,
                "from {n} sample intervals: the default range left fewer points than terms"
            ),
        }
    }
}

/// A coefficient the significance test dropped, with its z = ĉ/sd(ĉ) when it was dropped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dropped {
    /// The term.
    pub term: NoiseType,
    /// Its test statistic (0 when the non-negative fit set it to zero).
    pub z: f64,
}

/// The result of a noise identification (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseIdentification {
    /// The fitted coefficients (zero for the terms not fitted).
    pub fit: DriftCoefficients,
    /// The graphical read-off over the fitted τ range (upper bounds, for the cross-check).
    pub read_off: DriftCoefficients,
    /// The terms fitted, in the order N, B, K, R, Q.
    pub terms: Vec<NoiseType>,
    /// The candidate terms dropped, in the order dropped.
    pub dropped: Vec<Dropped>,
    /// The confidence interval of each coefficient (N, B, K, R, Q order), where fitted; the upper
    /// bound is infinite where the data bound the coefficient only from below.
    pub intervals: [Option<(f64, f64)>; 5],
    /// The τ range read (s).
    pub tau_range: (f64, f64),
    /// Why the range starts where it does.
    pub tau_rule: TauRule,
    /// The fit's EDF at each point of the whole curve (Welch–Satterthwaite over its terms).
    pub edf: Vec<f64>,
    /// The settings.
    pub options: NoiseOptions,
}

/// Noise identification with a given set of options: [`NoiseIdentifier::identify`] on any number of
/// curves, the joint covariance of the points kept for the next curve of the same record layout.
#[derive(Debug)]
pub struct NoiseIdentifier {
    options: NoiseOptions,
    basis: OnceLock<CovarianceBasis>,
}

impl NoiseIdentifier {
    /// The identifier with `options`.
    pub fn new(options: NoiseOptions) -> NoiseIdentifier {
        NoiseIdentifier {
            options,
            basis: OnceLock::new(),
        }
    }

    /// The settings.
    pub fn options(&self) -> &NoiseOptions {
        &self.options
    }

    /// Identifies the random drift coefficients of `avar` (see the module documentation).
    pub fn identify(&self, avar: &AllanVariance) -> Result<NoiseIdentification, FitError> {
        let o = &self.options;
        if !(o.confidence > 0.0 && o.confidence < 1.0) {
            return Err(FitError::Confidence(o.confidence));
        }
        if !(o.significance > 0.0 && o.significance < 0.5) {
            return Err(FitError::Significance(o.significance));
        }
        let candidates: Vec<NoiseType> = TERMS
            .iter()
            .copied()
            .filter(|t| o.terms.terms().contains(t))
            .collect();
        if candidates.is_empty() {
            return Err(FitError::NoTerms);
        }
        if !avar.points.iter().any(|p| p.avar > 0.0) {
            return Err(FitError::NoVariance);
        }
        let (tau_min, tau_max, tau_rule) = self.tau_range(avar, candidates.len())?;
        let used: Vec<AllanPoint> = avar
            .points
            .iter()
            .filter(|p| in_range(p.tau, tau_min, tau_max) && p.avar > 0.0)
            .copied()
            .collect();
        if used.is_empty() {
            return Err(FitError::NoVariance);
        }
        let scale = used.iter().map(|p| p.avar).fold(0.0, f64::max);
        let curve = AllanVariance {
            samples: avar.samples,
            tau0: avar.tau0,
            points: used
                .iter()
                .map(|p| AllanPoint {
                    avar: p.avar / scale,
                    ..*p
                })
                .collect(),
        };
        let clusters: Vec<usize> = curve.points.iter().map(|p| p.n).collect();
        let local;
        let basis = match self.basis.get() {
            Some(b) if b.matches(avar.samples, avar.tau0, &clusters) => b,
            Some(_) => {
                local = CovarianceBasis::new(avar.samples, avar.tau0, &clusters);
                &local
            }
            None => self
                .basis
                .get_or_init(|| CovarianceBasis::new(avar.samples, avar.tau0, &clusters)),
        };
        let critical = normal_quantile(1.0 - o.significance);
        let mut active = candidates;
        let mut dropped = Vec::new();
        let (fit, cov) = loop {
            let wls = fit_selected_coefficients(&curve, &active)?.fit;
            let (fit, cov) = match o.method {
                Method::Wls => (wls, coefficient_covariance(&curve, &wls, basis)),
                Method::Gls => generalized_least_squares(&curve, wls, basis),
            };
            let squares = fit.squares();
            let mut weakest: Option<(usize, f64)> = None;
            let mut zeros = Vec::new();
            for (pos, t) in active.iter().enumerate() {
                let j = index(*t);
                if squares[j] <= 0.0 {
                    zeros.push(pos);
                    continue;
                }
                let z = cov
                    .as_ref()
                    .map(|c| squares[j] / c[j].sqrt())
                    .unwrap_or(f64::INFINITY);
                if weakest.is_none_or(|(_, w)| z < w) {
                    weakest = Some((pos, z));
                }
            }
            if !zeros.is_empty() && zeros.len() < active.len() {
                for pos in zeros.into_iter().rev() {
                    dropped.push(Dropped {
                        term: active.remove(pos),
                        z: 0.0,
                    });
                }
                continue;
            }
            match (weakest, &o.terms) {
                (Some((pos, z)), TermChoice::Select(_)) if z < critical && active.len() > 1 => {
                    dropped.push(Dropped {
                        term: active.remove(pos),
                        z,
                    });
                }
                _ => break (fit, cov),
            }
        };
        let root = scale.sqrt();
        let squares = fit.squares();
        let mut intervals = [None; 5];
        if let Some(var) = &cov {
            for (j, slot) in intervals.iter_mut().enumerate() {
                if squares[j] > 0.0 && var[j] > 0.0 {
                    let nu = 2.0 * squares[j] * squares[j] / var[j];
                    let (lo, hi) = variance_interval(squares[j], nu, o.confidence)
                        .map_err(|e| FitError::Confidence(e.0))?;
                    *slot = Some((lo.sqrt() * root, hi.sqrt() * root));
                }
            }
        }
        let fit = fit.scaled(root);
        let terms = TERMS
            .iter()
            .copied()
            .filter(|t| fit.squares()[index(*t)] > 0.0)
            .collect();
        let edf = avar
            .points
            .iter()
            .map(|p| fit.edf(avar.samples, p.n, p.tau))
            .collect();
        Ok(NoiseIdentification {
            fit,
            read_off: read_off(&curve).scaled(root),
            terms,
            dropped,
            intervals,
            tau_range: (tau_min, tau_max),
            tau_rule,
            edf,
            options: o.clone(),
        })
    }

    /// The τ range and its rule (module documentation, step 1).
    fn tau_range(
        &self,
        avar: &AllanVariance,
        terms: usize,
    ) -> Result<(f64, f64, TauRule), FitError> {
        let o = &self.options;
        let tau_max = o.tau_max.unwrap_or(f64::INFINITY);
        if let Some(t) = o.tau_min {
            if !(t > 0.0 && t <= tau_max) {
                return Err(FitError::TauRange(t, tau_max));
            }
            return Ok((t, tau_max, TauRule::Stated));
        }
        if tau_max.is_nan() || tau_max <= 0.0 {
            return Err(FitError::TauRange(0.0, tau_max));
        }
        let q = o.terms.terms().contains(&NoiseType::Quantization);
        let tau0 = o.sample_interval.unwrap_or(avar.tau0);
        let (mut tau_min, mut rule) = if q {
            (tau0, TauRule::Quantization)
        } else {
            (FIRST_CLUSTER as f64 * tau0, TauRule::FirstOctaves)
        };
        if let Some(f) = o.bandwidth.filter(|f| *f > 0.0 && f.is_finite()) {
            let t = BANDWIDTH_CYCLES / f;
            if t > tau_min {
                tau_min = t;
                rule = TauRule::Bandwidth(f);
            }
        }
        let count = |lo: f64| {
            avar.points
                .iter()
                .filter(|p| in_range(p.tau, lo, tau_max) && p.avar > 0.0)
                .count()
        };
        // widen to the next shorter point until the fit has one point more than terms
        while count(tau_min) <= terms {
            let Some(p) = avar
                .points
                .iter()
                .rev()
                .find(|p| p.tau < tau_min * (1.0 - 1e-9))
            else {
                break;
            };
            tau_min = p.tau;
            rule = TauRule::Widened(p.n);
        }
        Ok((tau_min, tau_max, rule))
    }
}

/// τ inside [lo, hi] to rounding.
fn in_range(tau: f64, lo: f64, hi: f64) -> bool {
    tau >= lo * (1.0 - 1e-9) && tau <= hi * (1.0 + 1e-9)
}

fn index(t: NoiseType) -> usize {
    TERMS.iter().position(|x| *x == t).unwrap_or(0)
}

/// Refits of the generalized least squares, each with Σ at the previous fit.
const GLS_ITERATIONS: usize = 3;

/// [`Method::Gls`] from the weighted fit `start`: ĉ = (AᵀΣ⁻¹A)⁻¹AᵀΣ⁻¹σ̂² over the terms fitted
/// positive, solved in the whitened form (rows divided by √Σ_ii, then by the Cholesky factor of the
/// correlation matrix, so the wide range of the points' variances costs no precision); a negative
/// term is set to zero and the rest refitted. Returns the fit and Var(ĉ_j).
fn generalized_least_squares(
    curve: &AllanVariance,
    start: DriftCoefficients,
    basis: &CovarianceBasis,
) -> (DriftCoefficients, Option<[f64; 5]>) {
    let rows = curve.points.len();
    let mut fit = start;
    let mut var = None;
    for _ in 0..GLS_ITERATIONS {
        let squares = fit.squares();
        let cols: Vec<usize> = (0..5).filter(|&j| squares[j] > 0.0).collect();
        if cols.is_empty() || cols.len() > rows {
            return (fit, None);
        }
        let sigma = DMatrix::from_fn(rows, rows, |i, j| basis.covariance(&squares, i, j));
        let sd: Vec<f64> = (0..rows).map(|i| sigma[(i, i)].max(0.0).sqrt()).collect();
        if sd.iter().any(|v| v.is_nan() || *v <= 0.0) {
            return (fit, var);
        }
        let corr = DMatrix::from_fn(rows, rows, |i, j| sigma[(i, j)] / (sd[i] * sd[j]));
        let Some(chol) = corr.cholesky() else {
            return (fit, var);
        };
        let mut a = DMatrix::from_fn(rows, cols.len(), |i, k| {
            term_basis(curve.points[i].tau)[cols[k]] / sd[i]
        });
        let mut y = DVector::from_fn(rows, |i, _| curve.points[i].avar / sd[i]);
        chol.l().solve_lower_triangular_mut(&mut a);
        chol.l().solve_lower_triangular_mut(&mut y);
        let norms: Vec<f64> = (0..cols.len()).map(|k| a.column(k).norm()).collect();
        for (k, s) in norms.iter().enumerate() {
            a.column_mut(k).unscale_mut(*s);
        }
        let Some(inverse) = (a.transpose() * &a).try_inverse() else {
            return (fit, var);
        };
        let x = &inverse * a.transpose() * y;
        let mut c = [0.0; 5];
        let mut v = [0.0; 5];
        for (k, &j) in cols.iter().enumerate() {
            c[j] = (x[k] / norms[k]).max(0.0);
            v[j] = inverse[(k, k)] / (norms[k] * norms[k]);
        }
        fit = DriftCoefficients::from_squares(c);
        var = Some(v);
    }
    (fit, var)
}

/// Var(ĉ_j) of each coefficient square, from Cov(ĉ) = P·Σ·Pᵀ, P = (AᵀWA)⁻¹AᵀW over the fitted terms,
/// W the fit's final weights ν/(2σ²(τ)²) (model variance and Welch–Satterthwaite EDF) and Σ the joint
/// covariance of the points at the fitted coefficients; `None` when AᵀWA is singular.
fn coefficient_covariance(
    curve: &AllanVariance,
    fit: &DriftCoefficients,
    basis: &CovarianceBasis,
) -> Option<[f64; 5]> {
    let squares = fit.squares();
    let cols: Vec<usize> = (0..5).filter(|&j| squares[j] > 0.0).collect();
    let rows = curve.points.len();
    if cols.is_empty() || cols.len() > rows {
        return None;
    }
    let mut a = DMatrix::<f64>::zeros(rows, cols.len());
    let mut w = DVector::<f64>::zeros(rows);
    for (i, p) in curve.points.iter().enumerate() {
        let f = term_basis(p.tau);
        for (k, &j) in cols.iter().enumerate() {
            a[(i, k)] = f[j];
        }
        let model = fit.avar(p.tau);
        w[i] = fit.edf(curve.samples, p.n, p.tau) / (2.0 * model * model);
    }
    // unit-norm columns: their raw norms span many orders of magnitude
    let norms: Vec<f64> = (0..cols.len()).map(|k| a.column(k).norm()).collect();
    for (k, s) in norms.iter().enumerate() {
        a.column_mut(k).unscale_mut(*s);
    }
    let aw = DMatrix::from_fn(cols.len(), rows, |k, i| a[(i, k)] * w[i]);
    let m = (&aw * &a).try_inverse()?;
    let p = &m * &aw;
    let sigma = DMatrix::from_fn(rows, rows, |i, j| basis.covariance(&squares, i, j));
    let cov = &p * sigma * p.transpose();
    let mut out = [0.0; 5];
    for (k, &j) in cols.iter().enumerate() {
        out[j] = cov[(k, k)] / (norms[k] * norms[k]);
    }
    Some(out)
}
