//! Confidence intervals of overlapping Allan variance estimates (12.11.4.1.2 b)): equivalent degrees of
//! freedom by noise type and χ² quantiles.
//!
//! EDF: the approximations of Howe, Allan and Barnes, "Properties of signal sources and measurement
//! methods" (35th Freq. Control Symp., 1981), as tabulated in Riley, NIST SP 1065 (2008), §5.2.4, with
//! N = M + 1 phase (angle) points and averaging factor m = n. Gyro noise terms map onto the clock noise
//! types: quantization (white angle) = white PM, angle random walk = white FM, bias instability =
//! flicker FM, rate random walk = random-walk FM; rate ramp uses the random-walk FM formula (a
//! conservative choice, its spectrum is steeper still).
//!
//! With ν degrees of freedom, ν·s²/σ² is χ²(ν) distributed, so the two-sided interval of confidence
//! 1 − a is [ν s² / χ²_{1−a/2}(ν), ν s² / χ²_{a/2}(ν)].

use std::fmt;

/// The noise type that dominates an Allan variance point (its EDF formula).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NoiseType {
    /// Q, quantization / white angle noise (σ² ∝ τ⁻²).
    Quantization,
    /// N, angle random walk / white rate noise (σ² ∝ τ⁻¹).
    AngleRandomWalk,
    /// B, bias instability / flicker rate noise (σ² flat).
    BiasInstability,
    /// K, rate random walk (σ² ∝ τ).
    RateRandomWalk,
    /// R, rate ramp (σ² ∝ τ²).
    RateRamp,
}

impl NoiseType {
    /// The coefficient's symbol (5.3.3.2 a)–e)).
    pub fn symbol(self) -> &'static str {
        match self {
            NoiseType::AngleRandomWalk => "N",
            NoiseType::BiasInstability => "B",
            NoiseType::RateRandomWalk => "K",
            NoiseType::RateRamp => "R",
            NoiseType::Quantization => "Q",
        }
    }
}

/// Equivalent degrees of freedom of the overlapping Allan variance of M rate samples at cluster size n.
pub fn edf(noise: NoiseType, samples: usize, n: usize) -> f64 {
    let big_n = samples as f64 + 1.0;
    let m = n as f64;
    let v = match noise {
        NoiseType::Quantization => (big_n + 1.0) * (big_n - 2.0 * m) / (2.0 * (big_n - m)),
        NoiseType::AngleRandomWalk => {
            (3.0 * (big_n - 1.0) / (2.0 * m) - 2.0 * (big_n - 2.0) / big_n) * 4.0 * m * m
                / (4.0 * m * m + 5.0)
        }
        NoiseType::BiasInstability => {
            if n == 1 {
                2.0 * (big_n - 2.0).powi(2) / (2.3 * big_n - 4.9)
            } else {
                5.0 * big_n * big_n / (4.0 * m * (big_n + 3.0 * m))
            }
        }
        NoiseType::RateRandomWalk | NoiseType::RateRamp => {
            (big_n - 2.0) / m * ((big_n - 1.0).powi(2) - 3.0 * m * (big_n - 1.0) + 4.0 * m * m)
                / (big_n - 3.0).powi(2)
        }
    };
    // the approximations can dip below one degree of freedom at n ≈ M/2; one is the floor of a variance
    v.max(1.0)
}

/// A confidence level outside (0, 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BadConfidence(pub f64);

impl fmt::Display for BadConfidence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "confidence level {} is not between 0 and 1", self.0)
    }
}

impl std::error::Error for BadConfidence {}

/// The two-sided interval of a variance estimate `variance` with `edf` degrees of freedom.
pub fn variance_interval(
    variance: f64,
    edf: f64,
    confidence: f64,
) -> Result<(f64, f64), BadConfidence> {
    if !(confidence > 0.0 && confidence < 1.0) {
        return Err(BadConfidence(confidence));
    }
    let a = 1.0 - confidence;
    let upper = chi_square_quantile(1.0 - a / 2.0, edf);
    let lower = chi_square_quantile(a / 2.0, edf);
    Ok((edf * variance / upper, edf * variance / lower))
}

/// The p-quantile of the χ² distribution with ν degrees of freedom (0 < p < 1, ν > 0): the root of
/// P(ν/2, x/2) = p by bisection on a bracket around the Wilson–Hilferty approximation, to a relative
/// width of 1e-14.
pub fn chi_square_quantile(p: f64, nu: f64) -> f64 {
    let z = normal_quantile(p);
    let h = 2.0 / (9.0 * nu);
    let guess = (nu * (1.0 - h + z * h.sqrt()).powi(3)).max(1e-300);
    let cdf = |x: f64| regularized_lower_gamma(nu / 2.0, x / 2.0);
    let (mut lo, mut hi) = (guess, guess);
    while cdf(lo) > p && lo > 1e-300 {
        lo *= 0.5;
    }
    while cdf(hi) < p {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if cdf(mid) < p {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-14 * hi {
            break;
        }
    }
    0.5 * (lo + hi)
}

/// The standard normal quantile by Acklam's rational approximation (relative error < 1.2e-9),
/// the starting point of the χ² bisection and the critical value of a significance test.
pub(crate) fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969683028665376e1,
        2.209460984245205e2,
        -2.759285104469687e2,
        1.38357751867269e2,
        -3.066479806614716e1,
        2.506628277459239,
    ];
    const B: [f64; 5] = [
        -5.447609879822406e1,
        1.615858368580409e2,
        -1.556989798598866e2,
        6.680131188771972e1,
        -1.328068155288572e1,
    ];
    const C: [f64; 6] = [
        -7.784894002430293e-3,
        -3.223964580411365e-1,
        -2.400758277161838,
        -2.549732539343734,
        4.374664141464968,
        2.938163982698783,
    ];
    const D: [f64; 4] = [
        7.784695709041462e-3,
        3.224671290700398e-1,
        2.445134137142996,
        3.754408661907416,
    ];
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    if p < 0.02425 {
        tail((-2.0 * p.ln()).sqrt())
    } else if p > 1.0 - 0.02425 {
        -tail((-2.0 * (1.0 - p).ln()).sqrt())
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    }
}

/// ln Γ(a) for a > 0: Lanczos approximation (g = 7, nine terms; relative error ~1e-15), with the
/// reflection-free shift Γ(a) = Γ(a + 1)/a below 0.5.
fn ln_gamma(a: f64) -> f64 {
    const G: f64 = 7.0;
    const COEF: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if a < 0.5 {
        return ln_gamma(a + 1.0) - a.ln();
    }
    let x = a - 1.0;
    let mut s = COEF[0];
    for (i, c) in COEF.iter().enumerate().skip(1) {
        s += c / (x + i as f64);
    }
    let t = x + G + 0.5;
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + s.ln()
}

/// The regularized lower incomplete gamma function P(a, x): its power series below x = a + 1, the
/// continued fraction of Q = 1 − P (modified Lentz) above.
fn regularized_lower_gamma(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let log_prefactor = -x + a * x.ln() - ln_gamma(a);
    if x < a + 1.0 {
        let mut term = 1.0 / a;
        let mut sum = term;
        let mut k = 1.0;
        while term > sum * 1e-17 {
            term *= x / (a + k);
            sum += term;
            k += 1.0;
        }
        (sum.ln() + log_prefactor).exp().min(1.0)
    } else {
        const TINY: f64 = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / TINY;
        let mut d = 1.0 / b;
        let mut h = d;
        let mut i = 1.0;
        loop {
            let an = -i * (i - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < TINY {
                d = TINY;
            }
            c = b + an / c;
            if c.abs() < TINY {
                c = TINY;
            }
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-16 || i > 1e7 {
                break;
            }
            i += 1.0;
        }
        1.0 - (h.ln() + log_prefactor).exp()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chi_square_quantiles_match_tables() {
        // Tabulated values (Abramowitz & Stegun table 26.8), 5 significant digits.
        for (p, nu, x) in [
            (0.025, 1.0, 0.000_982_07),
            (0.975, 1.0, 5.023_9),
            (0.025, 10.0, 3.247_0),
            (0.975, 10.0, 20.483),
            (0.5, 2.0, 1.386_3),
            (0.975, 100.0, 129.56),
            (0.025, 100.0, 74.222),
        ] {
            let q = chi_square_quantile(p, nu);
            assert!((q - x).abs() < 5e-5 * x, "p {p} nu {nu}: {q} vs {x}");
        }
    }

    #[test]
    fn large_edf_interval_is_normal_limit() {
        // for ν → ∞, χ²_p ≈ ν + z_p √(2ν); at ν = 1e6 the relative difference is below 1e-5
        let nu = 1e6;
        let q = chi_square_quantile(0.975, nu);
        let approx = nu + 1.959_964 * (2.0 * nu).sqrt();
        assert!((q - approx).abs() < 1e-5 * nu, "{q} vs {approx}");
    }

    #[test]
    fn flicker_fm_edf_at_unit_cluster_is_sp1065() {
        // SP 1065 §5.2.4, flicker FM at m = 1: 2(N − 2)²/(2.3N − 4.9); M = 100 rate samples, N = 101:
        // 2·99²/(2.3·101 − 4.9) = 19602/227.4 = 86.2005 (by hand)
        let v = edf(NoiseType::BiasInstability, 100, 1);
        assert!((v - 86.2005).abs() < 1e-4, "{v}");
    }

    #[test]
    fn white_fm_edf_is_two_thirds_of_n_at_unit_cluster() {
        // consecutive first differences of white noise correlate at −1/2, which gives ν → 2N/3
        let v = edf(NoiseType::AngleRandomWalk, 1_000_000, 1);
        assert!((v / (2.0 / 3.0 * 1_000_001.0) - 1.0).abs() < 1e-5);
    }
}
