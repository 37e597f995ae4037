//! The joint covariance of overlapping Allan variance estimates across τ (12.11.4.1.2 b)) under the
//! IEEE Std 952 Annex C noise model, in closed form.
//!
//! With θ the angle (the running sum of rate samples times T0) and d_n(k) = θ(k+2n) − 2θ(k+n) + θ(k)
//! its second difference, the estimate at cluster size n is σ̂²(n) = Σ_k d_n(k)² / (2τ²·T_n), T_n =
//! M + 1 − 2n terms. For a Gaussian process, Cov(d_a(k)², d_b(l)²) = 2·g(l − k)², g(h) =
//! Cov(d_a(k), d_b(k + h)), and a deterministic part μ of each difference adds 4·μ_a·μ_b·g. So
//!
//! Cov(σ̂²(a), σ̂²(b)) = Σ_h C(h)·[2·g(h)² + 4·μ_a·μ_b·g(h)] / (4·τ_a²·τ_b²·T_a·T_b),
//!
//! C(h) the number of index pairs (k, k + h) inside both sums (an exact identity: Isserlis' theorem).
//! Every term of the model is a process of stationary second differences, with a generalized
//! covariance G (Matheron's intrinsic random functions of order 1): Cov(Σ w_i θ(x_i), Σ v_j θ(y_j)) =
//! Σ w_i v_j G(x_i − y_j) for weights that cancel constants and slopes. In samples x (t = x·T0):
//!
//! - angle random walk N (white rate): G = −N²·T0·|x|/2;
//! - bias instability B (flicker rate): G = B²·T0²·x²·ln|x| / (2π);
//! - rate random walk K: G = K²·T0³·|x|³/12;
//! - quantization Q (white angle): G = Q² at x = 0, zero elsewhere;
//! - rate ramp R: no random part; μ_n = R·τ².
//!
//! Each G gives back its term's Allan variance (N²/τ, (2 ln 2/π)·B², K²τ/3, 3Q²/τ²) through
//! E[d²] = Σ w_i w_j G(x_i − x_j), which fixes the constants. The covariance is quadratic in the
//! squares c = (N², B², K², R², Q²), so [`CovarianceBasis`] stores, for each pair of points, the sums
//! of the products of the terms' g and evaluates Σ(c) for any coefficients without a new pass.
//!
//! The sum over the lag h runs over integers where a cluster is shorter than 16 samples. Above that
//! it is a midpoint rule over blocks of 1/16 of the cluster size, fine (the shorter cluster's) within
//! its span of the kinks of g and coarse (the longer one's) elsewhere: g is a polynomial (or, for
//! flicker, a smooth function) between kinks, so the rule's relative error is of order (1/16)²/24.
//! Outside the lags where the two differences overlap, g of the polynomial terms is exactly zero and
//! is not evaluated (cancellation would only add noise); the flicker g decays as h⁻² and is summed to
//! 16 longer-cluster sizes beyond the overlap.

/// Terms with a random part, in the order of the basis: N, B, K, Q.
const RANDOM_TERMS: usize = 4;

/// Blocks per cluster size of the midpoint rule.
const BLOCKS: usize = 16;

/// Longer-cluster sizes the flicker tail is summed beyond the overlap.
const FLICKER_TAIL: f64 = 16.0;

/// The second-difference weights (1, −2, 1).
const W: [f64; 3] = [1.0, -2.0, 1.0];

/// The covariance of one pair of points per coefficient product: Σ = Σ_jk c_j·c_k·S_jk +
/// c_R·Σ_j c_j·L_j, j and k over N, B, K, Q.
#[derive(Clone, Copy, Debug, Default)]
struct PairBasis {
    s: [[f64; RANDOM_TERMS]; RANDOM_TERMS],
    l: [f64; RANDOM_TERMS],
}

/// The covariance of the Allan variance estimates at a set of cluster sizes of one record layout,
/// for any coefficients.
#[derive(Clone, Debug)]
pub struct CovarianceBasis {
    samples: usize,
    tau0: f64,
    clusters: Vec<usize>,
    pairs: Vec<PairBasis>,
}

/// Generalized covariances of the random terms per unit coefficient square, at lag `x` samples.
fn generalized(x: f64, tau0: f64) -> [f64; 3] {
    let ax = x.abs();
    let flicker = if ax > 0.0 { x * x * ax.ln() } else { 0.0 };
    [
        -tau0 * ax / 2.0,
        tau0 * tau0 * flicker / (2.0 * std::f64::consts::PI),
        tau0 * tau0 * tau0 * ax * ax * ax / 12.0,
    ]
}

/// g_j(h) of the N, B, K terms for differences of cluster sizes a (at k) and b (at k + h); the
/// polynomial terms only inside the overlap `inside`.
fn cross(h: f64, a: f64, b: f64, tau0: f64, inside: bool) -> [f64; 3] {
    let mut g = [0.0; 3];
    for (i, wi) in W.iter().enumerate() {
        for (j, wj) in W.iter().enumerate() {
            let v = generalized(h + j as f64 * b - i as f64 * a, tau0);
            let w = wi * wj;
            g[0] += w * v[0];
            g[1] += w * v[1];
            g[2] += w * v[2];
        }
    }
    if !inside {
        g[0] = 0.0;
        g[2] = 0.0;
    }
    g
}

/// The number of k with 0 ≤ k < ta and 0 ≤ k + h < tb (linear between integers).
fn count(h: f64, ta: f64, tb: f64) -> f64 {
    (ta.min(tb - h) - (-h).max(0.0)).max(0.0)
}

/// The basis of the pair of cluster sizes a ≤ b with ta, tb terms.
fn pair(a: usize, ta: usize, b: usize, tb: usize, tau0: f64) -> PairBasis {
    debug_assert!(a <= b);
    let (af, bf, taf, tbf) = (a as f64, b as f64, ta as f64, tb as f64);
    let mut out = PairBasis::default();
    let add = |h: f64, weight: f64, inside: bool, out: &mut PairBasis| {
        let c = count(h, taf, tbf) * weight;
        if c == 0.0 {
            return;
        }
        let g = cross(h, af, bf, tau0, inside);
        for j in 0..3 {
            out.l[j] += c * g[j];
            for k in 0..3 {
                out.s[j][k] += 2.0 * c * g[j] * g[k];
            }
        }
    };
    // lags with any pair of the sums: −ta < h < tb; the polynomial terms overlap for −2b < h < 2a
    let lo = (-(ta as i64) + 1).max(-2 * b as i64 - (FLICKER_TAIL * bf) as i64);
    let hi = (tb as i64 - 1).min(2 * a as i64 + (FLICKER_TAIL * bf) as i64);
    let fine = (a / BLOCKS).max(1) as i64;
    let coarse = (b / BLOCKS).max(1) as i64;
    // the kinks of g lie at h = i·a − j·b: around each j, a window of the shorter cluster's scale
    let (ai, bi) = (a as i64, b as i64);
    let windows: Vec<(i64, i64)> = (0..3)
        .map(|j| (-j * bi - 2 * ai, -j * bi + 4 * ai))
        .collect();
    let mut h = lo;
    while h <= hi {
        let in_window = windows.iter().any(|&(s, e)| h >= s && h < e);
        let mut step = if in_window { fine } else { coarse };
        if !in_window && let Some(next) = windows.iter().map(|w| w.0).filter(|&s| s > h).min() {
            step = step.min(next - h);
        }
        step = step.min(hi + 1 - h).max(1);
        let centre = h as f64 + (step - 1) as f64 / 2.0;
        let inside = h + step > -2 * bi && h < 2 * ai;
        add(centre, step as f64, inside, &mut out);
        h += step;
    }
    // quantization: its G is a point mass, so its g is non-zero only at the lags h = i·a − j·b
    let mut lags: Vec<i64> = Vec::with_capacity(9);
    for i in 0..3 {
        for j in 0..3 {
            let lag = i * ai - j * bi;
            if !lags.contains(&lag) {
                lags.push(lag);
            }
        }
    }
    for lag in lags {
        let hf = lag as f64;
        let c = count(hf, taf, tbf);
        if c == 0.0 {
            continue;
        }
        let mut gq = 0.0;
        for (i, wi) in W.iter().enumerate() {
            for (j, wj) in W.iter().enumerate() {
                if i as i64 * ai - j as i64 * bi == lag {
                    gq += wi * wj;
                }
            }
        }
        let g = cross(hf, af, bf, tau0, true);
        out.l[3] += c * gq;
        out.s[3][3] += 2.0 * c * gq * gq;
        for (j, gj) in g.iter().enumerate() {
            out.s[3][j] += 2.0 * c * gq * gj;
            out.s[j][3] += 2.0 * c * gq * gj;
        }
    }
    let (tau_a, tau_b) = (af * tau0, bf * tau0);
    let norm = 4.0 * tau_a * tau_a * tau_b * tau_b * taf * tbf;
    for row in &mut out.s {
        for v in row.iter_mut() {
            *v /= norm;
        }
    }
    for v in &mut out.l {
        *v /= taf * tbf;
    }
    out
}

impl CovarianceBasis {
    /// The basis for the points at cluster sizes `clusters` of a record of `samples` rate samples
    /// every `tau0` s (T_n = M + 1 − 2n).
    pub fn new(samples: usize, tau0: f64, clusters: &[usize]) -> CovarianceBasis {
        let len = clusters.len();
        let terms = |n: usize| (samples + 1).saturating_sub(2 * n);
        let mut pairs = vec![PairBasis::default(); len * len];
        for i in 0..len {
            for j in i..len {
                let (a, b) = (clusters[i], clusters[j]);
                let p = if a <= b {
                    pair(a, terms(a), b, terms(b), tau0)
                } else {
                    pair(b, terms(b), a, terms(a), tau0)
                };
                pairs[i * len + j] = p;
                pairs[j * len + i] = p;
            }
        }
        CovarianceBasis {
            samples,
            tau0,
            clusters: clusters.to_vec(),
            pairs,
        }
    }

    /// True when the basis is for this record layout.
    pub fn matches(&self, samples: usize, tau0: f64, clusters: &[usize]) -> bool {
        self.samples == samples && self.tau0 == tau0 && self.clusters == clusters
    }

    /// The cluster sizes of the points.
    pub fn clusters(&self) -> &[usize] {
        &self.clusters
    }

    /// Cov(σ̂²_i, σ̂²_j) for coefficient squares `c` = (N², B², K², R², Q²).
    pub fn covariance(&self, c: &[f64; 5], i: usize, j: usize) -> f64 {
        let p = &self.pairs[i * self.clusters.len() + j];
        let r = [c[0], c[1], c[2], c[4]];
        let mut v = 0.0;
        for (a, ra) in r.iter().enumerate() {
            for (b, rb) in r.iter().enumerate() {
                v += ra * rb * p.s[a][b];
            }
            v += c[3] * ra * p.l[a];
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// The angle covariance of the continuous-time model at sample times x, y (T0 = `tau0`):
    /// Brownian angle N²·min(t, s), integrated Brownian rate K²·(s²t/2 − s³/6) for s ≤ t, and Q²
    /// white angle; written from the processes' definitions, independent of the generalized
    /// covariances of the module.
    fn angle_covariance(c: &[f64; 5], tau0: f64, x: usize, y: usize) -> f64 {
        let (s, t) = ((x.min(y)) as f64 * tau0, (x.max(y)) as f64 * tau0);
        let white = c[0] * s;
        let walk = c[2] * (s * s * t / 2.0 - s * s * s / 6.0);
        let angle = if x == y { c[4] } else { 0.0 };
        white + walk + angle
    }

    /// The estimator's quadratic form σ̂²(n) = θᵀ A θ on M + 1 angle points.
    fn form(samples: usize, tau0: f64, n: usize) -> DMatrix<f64> {
        let points = samples + 1;
        let terms = points - 2 * n;
        let mut a = DMatrix::zeros(points, points);
        let tau = n as f64 * tau0;
        for k in 0..terms {
            let idx = [k, k + n, k + 2 * n];
            for (i, wi) in idx.iter().zip(W) {
                for (j, wj) in idx.iter().zip(W) {
                    a[(*i, *j)] += wi * wj / (2.0 * tau * tau * terms as f64);
                }
            }
        }
        a
    }

    #[test]
    fn matches_the_quadratic_form_of_a_short_record() {
        // Cov(θᵀAθ, θᵀBθ) = 2·tr(A C B C) for a Gaussian θ of covariance C, here with N, K and Q
        // (flicker has no closed-form angle covariance, see the next test): M = 24, every pair of
        // cluster sizes 1..6, all lags summed exactly (clusters below 16 samples)
        let (samples, tau0) = (24, 0.1);
        let c = [2.0, 0.0, 0.7, 0.0, 0.05];
        let points = samples + 1;
        let cov = DMatrix::from_fn(points, points, |x, y| angle_covariance(&c, tau0, x, y));
        let clusters: Vec<usize> = (1..=6).collect();
        let basis = CovarianceBasis::new(samples, tau0, &clusters);
        for (i, &a) in clusters.iter().enumerate() {
            for (j, &b) in clusters.iter().enumerate() {
                let fa = form(samples, tau0, a);
                let fb = form(samples, tau0, b);
                let exact = 2.0 * (&fa * &cov * &fb * &cov).trace();
                let v = basis.covariance(&c, i, j);
                assert!(
                    (v - exact).abs() <= 1e-9 * exact.abs(),
                    "a {a} b {b}: {v} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn flicker_variance_has_the_tabulated_edf() {
        // SP 1065 §5.2.4 flicker FM: ν = 5N²/(4m(N + 3m)) for m ≥ 2, an empirical fit good to a few
        // per cent; the closed form's ν = 2σ⁴/Var must agree to that
        let samples = 1 << 14;
        let c = [0.0, 1.0, 0.0, 0.0, 0.0];
        let clusters = [4, 16, 64, 256];
        let basis = CovarianceBasis::new(samples, 1.0, &clusters);
        let sigma2 = 2.0 * std::f64::consts::LN_2 / std::f64::consts::PI;
        for (i, &m) in clusters.iter().enumerate() {
            let nu = 2.0 * sigma2 * sigma2 / basis.covariance(&c, i, i);
            let big_n = samples as f64 + 1.0;
            let m = m as f64;
            let table = 5.0 * big_n * big_n / (4.0 * m * (big_n + 3.0 * m));
            assert!((nu / table - 1.0).abs() < 0.1, "m {m}: {nu} vs {table}");
        }
    }
}
