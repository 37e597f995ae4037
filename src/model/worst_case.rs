//! The worst case of the 8.3 model equation over an environment: the largest |indicated rate − ωIRA|
//! over a box of inputs, found exactly.
//!
//! The error is `e = G·N/Q − ωIRA` with N = I + D, I = ωIRA + ωXRA·sinΘY − ωYRA·sinΘX, D linear in
//! every input but for DRI·aVOF·(ωXRA + ωYRA), Q = 1 + εK = q + asymmetry·sgn(I)/2 + nonlinearity·I²
//! with q = 1 + εK0 + εT·ΔT + Sa·a, and G = 1 but for the ratiometric form's [1 + Kr·(Vref/Vp)].
//! Two facts make the extremum a finite search:
//!
//! 1. With the rates fixed, e is linear-fractional in each other input separately (ΔT and a enter N
//!    and q linearly; the vibration levels, ∇T, Ṫ and aVOF enter N alone; Vp enters G alone), so
//!    where Q > 0 it is monotone in each, and a function monotone in each coordinate reaches its
//!    extremes over a box at a vertex: those inputs are taken at their ends.
//! 2. On a level set of I within the rate box, Q and sgn(I) are constant and e is affine in the
//!    rates, so its extremes lie where at least all but one ranged rate is at an end of its range:
//!    on the edges of the rate box.
//!
//! Along an edge (rate t free), on each stretch where sgn(I) is constant, e(t) = G·N(t)/Q(t) − δ·t
//! with N linear and Q quadratic, and e′(t) = 0 is the polynomial G·(N′Q − N·Q′) − δ·Q² = 0 of
//! degree at most four, whose real roots in the stretch are isolated between the roots of its
//! derivatives and bisected to full precision. The extremum is the largest |e| over the stretch ends
//! (at I = 0, the one-sided limits of the asymmetry's jump as well as the value there), the roots,
//! and the edge ends. Q > 0 is checked over the whole box first (its minimum over I is at an end of
//! I's range or at I = 0), else the scale factor collapses somewhere in the environment.

use super::{Coefficients, Inputs, ModelError};

/// Most ranged variables a worst case enumerates (2^16 corners).
pub const MAX_RANGED_VARIABLES: usize = 16;

/// An input of the model equation that an environment may range over.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variable {
    /// ωIRA, ωXRA or ωYRA (index 0, 1, 2), rad/s.
    Rate(usize),
    /// ΔT, K.
    DeltaTemperature,
    /// ∇T, K/m.
    TemperatureGradient,
    /// Ṫ, K/s.
    TemperatureRate,
    /// Acceleration along IRA, XRA or YRA (index 0, 1, 2), m/s².
    Acceleration(usize),
    /// aVR.
    VibrationResonance,
    /// aVΔF.
    VibrationDifferenceFrequency,
    /// aVD.
    VibrationDrive,
    /// aVP.
    VibrationPickoff,
    /// aVSR.
    VibrationStructuralResonance,
    /// aVOF.
    VibrationOperatingFrequency,
    /// aVBB.
    VibrationBroadband,
    /// Vp, V.
    SupplyVoltage,
}

impl Variable {
    /// A short name for messages and reports.
    pub fn name(self) -> &'static str {
        match self {
            Variable::Rate(0) => "ωIRA",
            Variable::Rate(1) => "ωXRA",
            Variable::Rate(_) => "ωYRA",
            Variable::DeltaTemperature => "ΔT",
            Variable::TemperatureGradient => "∇T",
            Variable::TemperatureRate => "Ṫ",
            Variable::Acceleration(0) => "a(IRA)",
            Variable::Acceleration(1) => "a(XRA)",
            Variable::Acceleration(_) => "a(YRA)",
            Variable::VibrationResonance => "aVR",
            Variable::VibrationDifferenceFrequency => "aVΔF",
            Variable::VibrationDrive => "aVD",
            Variable::VibrationPickoff => "aVP",
            Variable::VibrationStructuralResonance => "aVSR",
            Variable::VibrationOperatingFrequency => "aVOF",
            Variable::VibrationBroadband => "aVBB",
            Variable::SupplyVoltage => "Vp",
        }
    }

    /// The input's value in `x` (an absent Vp reads as 0).
    fn get(self, x: &Inputs) -> f64 {
        match self {
            Variable::Rate(i) => x.omega[i.min(2)],
            Variable::DeltaTemperature => x.delta_temperature,
            Variable::TemperatureGradient => x.temperature_gradient,
            Variable::TemperatureRate => x.temperature_rate,
            Variable::Acceleration(i) => x.acceleration[i.min(2)],
            Variable::VibrationResonance => x.vibration.resonance,
            Variable::VibrationDifferenceFrequency => x.vibration.difference_frequency,
            Variable::VibrationDrive => x.vibration.drive,
            Variable::VibrationPickoff => x.vibration.pickoff,
            Variable::VibrationStructuralResonance => x.vibration.structural_resonance,
            Variable::VibrationOperatingFrequency => x.vibration.operating_frequency,
            Variable::VibrationBroadband => x.vibration.broadband,
            Variable::SupplyVoltage => x.supply_voltage.unwrap_or(0.0),
        }
    }

    fn set(self, x: &mut Inputs, v: f64) {
        match self {
            Variable::Rate(i) => x.omega[i.min(2)] = v,
            Variable::DeltaTemperature => x.delta_temperature = v,
            Variable::TemperatureGradient => x.temperature_gradient = v,
            Variable::TemperatureRate => x.temperature_rate = v,
            Variable::Acceleration(i) => x.acceleration[i.min(2)] = v,
            Variable::VibrationResonance => x.vibration.resonance = v,
            Variable::VibrationDifferenceFrequency => x.vibration.difference_frequency = v,
            Variable::VibrationDrive => x.vibration.drive = v,
            Variable::VibrationPickoff => x.vibration.pickoff = v,
            Variable::VibrationStructuralResonance => x.vibration.structural_resonance = v,
            Variable::VibrationOperatingFrequency => x.vibration.operating_frequency = v,
            Variable::VibrationBroadband => x.vibration.broadband = v,
            Variable::SupplyVoltage => x.supply_voltage = Some(v),
        }
    }
}

/// One stated range of an environment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvironmentRange {
    /// The input the range applies to.
    pub variable: Variable,
    /// Low end (SI).
    pub low: f64,
    /// High end (SI).
    pub high: f64,
}

/// The extreme output error over an environment and the point that produces it.
#[derive(Clone, Debug, PartialEq)]
pub struct WorstCase {
    /// The indicated rate minus the true ωIRA at that point (rad/s); its magnitude is the largest.
    pub error: f64,
    /// The value of each ranged variable at that point, in the order the ranges were given.
    pub corner: Vec<(Variable, f64)>,
    /// When the extreme is the limit of the asymmetry's jump as I → 0 from one side (+1 or −1),
    /// approached but not reached at `corner` (where sgn(I) = 0).
    pub limit: Option<f64>,
}

/// The largest |indicated rate − ωIRA| over the box `ranges`, the other inputs taken from `base`
/// (with `base.random_drift` as given, normally zero).
pub fn worst_case(
    coefficients: &Coefficients,
    base: &Inputs,
    ranges: &[EnvironmentRange],
) -> Result<WorstCase, ModelError> {
    if ranges.len() > MAX_RANGED_VARIABLES {
        return Err(ModelError::TooManyRanges {
            found: ranges.len(),
            max: MAX_RANGED_VARIABLES,
        });
    }
    for (i, r) in ranges.iter().enumerate() {
        if !(r.low.is_finite() && r.high.is_finite() && r.low <= r.high)
            || ranges[..i].iter().any(|o| o.variable == r.variable)
        {
            return Err(ModelError::BadRange {
                variable: r.variable.name(),
                low: r.low,
                high: r.high,
            });
        }
    }
    let (rates, others): (Vec<&EnvironmentRange>, Vec<&EnvironmentRange>) = ranges
        .iter()
        .partition(|r| matches!(r.variable, Variable::Rate(_)));
    let mut best: Option<Candidate> = None;
    let mut x = base.clone();
    for vertex in 0..1usize << others.len() {
        for (bit, r) in others.iter().enumerate() {
            let v = if vertex >> bit & 1 == 0 {
                r.low
            } else {
                r.high
            };
            r.variable.set(&mut x, v);
        }
        let form = Form::at(coefficients, &x)?;
        form.check_positive(&x, &rates)?;
        let found = form.extreme_over_rates(&x, &rates);
        if best
            .as_ref()
            .is_none_or(|b| found.error.abs() > b.error.abs())
        {
            best = Some(Candidate {
                omega: found.omega,
                error: found.error,
                limit: found.limit,
                others: x.clone(),
            });
        }
    }
    let best = best.ok_or(ModelError::Missing {
        what: "a point of the environment",
    })?;
    let mut at = best.others.clone();
    at.omega = best.omega;
    // an attained extreme is reported as the model evaluates it there
    let error = match best.limit {
        None => coefficients.indicated_rate(coefficients.output(&at)?, &at)? - at.omega[0],
        Some(_) => best.error,
    };
    let corner = ranges
        .iter()
        .map(|r| (r.variable, r.variable.get(&at)))
        .collect();
    Ok(WorstCase {
        error,
        corner,
        limit: best.limit,
    })
}

/// The best point found so far.
struct Candidate {
    omega: [f64; 3],
    error: f64,
    limit: Option<f64>,
    others: Inputs,
}

/// The extreme over the rates at one vertex of the other inputs.
struct RateExtreme {
    omega: [f64; 3],
    error: f64,
    limit: Option<f64>,
}

/// The error as a function of the rates, the other inputs fixed (see the module documentation).
struct Form {
    /// G.
    gain: f64,
    /// D with every rate at zero.
    drift: f64,
    /// q = 1 + εK0 + εT·ΔT + Sa·a.
    q: f64,
    asymmetry: f64,
    nonlinearity: f64,
    /// dI/dω for ωIRA, ωXRA, ωYRA: 1, sinΘY, −sinΘX.
    di: [f64; 3],
    /// DRI·aVOF, the cross-axis vibration term per rad/s of ωXRA and of ωYRA.
    cross: f64,
}

impl Form {
    fn at(c: &Coefficients, x: &Inputs) -> Result<Form, ModelError> {
        Ok(Form {
            gain: c.form_gain(x)?,
            drift: c.drift_without_rates(x),
            q: c.scale_factor_without_rates(x),
            asymmetry: c.scale_factor_asymmetry,
            nonlinearity: c.scale_factor_nonlinearity,
            di: [1.0, c.misalignment_y.sin(), -c.misalignment_x.sin()],
            cross: c.vibration.cross_axis * x.vibration.operating_frequency,
        })
    }

    fn inertial(&self, omega: &[f64; 3]) -> f64 {
        self.di[0] * omega[0] + self.di[1] * omega[1] + self.di[2] * omega[2]
    }

    /// Q = q + asymmetry·side/2 + nonlinearity·I², with `side` the sign of I (or of the limit).
    fn q_of(&self, i: f64, side: f64) -> f64 {
        self.q + 0.5 * self.asymmetry * side + self.nonlinearity * i * i
    }

    /// e on the side `side` of I = 0 (the value itself where `side` is sgn(I)).
    fn error(&self, omega: &[f64; 3], side: f64) -> f64 {
        let i = self.inertial(omega);
        let n = self.drift + i + self.cross * (omega[1] + omega[2]);
        self.gain * n / self.q_of(i, side) - omega[0]
    }

    /// Q > 0 over the rate box, or the collapse at its smallest value.
    fn check_positive(&self, x: &Inputs, rates: &[&EnvironmentRange]) -> Result<(), ModelError> {
        let (mut lo, mut hi) = (self.inertial(&x.omega), self.inertial(&x.omega));
        for r in rates {
            let Variable::Rate(j) = r.variable else {
                continue;
            };
            let (a, b) = (
                self.di[j] * (r.low - x.omega[j]),
                self.di[j] * (r.high - x.omega[j]),
            );
            lo += a.min(b);
            hi += a.max(b);
        }
        let mut candidates = vec![(lo, sign(lo)), (hi, sign(hi))];
        if lo <= 0.0 && hi >= 0.0 {
            candidates.push((0.0, 0.0));
            if lo < 0.0 {
                candidates.push((0.0, -1.0));
            }
            if hi > 0.0 {
                candidates.push((0.0, 1.0));
            }
        }
        for (i, side) in candidates {
            let q = self.q_of(i, side);
            if !(q > 0.0 && q.is_finite()) {
                return Err(ModelError::ScaleFactorCollapsed { epsilon: q - 1.0 });
            }
        }
        Ok(())
    }

    /// The extreme of e over the edges of the rate box (the point `x.omega` when no rate is ranged).
    fn extreme_over_rates(&self, x: &Inputs, rates: &[&EnvironmentRange]) -> RateExtreme {
        let mut best = RateExtreme {
            omega: x.omega,
            error: self.error(&x.omega, sign(self.inertial(&x.omega))),
            limit: None,
        };
        for (free, edge) in rates.iter().enumerate() {
            let Variable::Rate(j) = edge.variable else {
                continue;
            };
            let fixed: Vec<&&EnvironmentRange> = rates
                .iter()
                .enumerate()
                .filter(|(k, _)| *k != free)
                .map(|p| p.1)
                .collect();
            for ends in 0..1usize << fixed.len() {
                let mut omega = x.omega;
                for (bit, r) in fixed.iter().enumerate() {
                    if let Variable::Rate(k) = r.variable {
                        omega[k] = if ends >> bit & 1 == 0 { r.low } else { r.high };
                    }
                }
                self.along_edge(omega, j, edge.low, edge.high, &mut best);
            }
        }
        best
    }

    /// The extreme of e for ω_j in [lo, hi], the other rates as in `omega`.
    fn along_edge(&self, mut omega: [f64; 3], j: usize, lo: f64, hi: f64, best: &mut RateExtreme) {
        omega[j] = 0.0;
        let k = self.di[j];
        let i0 = self.inertial(&omega);
        // the stretches of constant sgn(I) and where I = 0 between them
        let mut stretches = vec![(lo, hi)];
        let mut zero = None;
        if k != 0.0 {
            let t0 = -i0 / k;
            if t0 > lo && t0 < hi {
                stretches = vec![(lo, t0), (t0, hi)];
            }
            if t0 >= lo && t0 <= hi {
                zero = Some(t0);
            }
        }
        let consider = |t: f64, side: f64, limit: bool, best: &mut RateExtreme| {
            let mut w = omega;
            w[j] = t;
            let e = self.error(&w, side);
            if e.is_finite() && e.abs() > best.error.abs() {
                *best = RateExtreme {
                    omega: w,
                    error: e,
                    limit: limit.then_some(side),
                };
            }
        };
        if let Some(t0) = zero {
            consider(t0, 0.0, false, best);
        }
        for (a, b) in stretches {
            let mid = 0.5 * (a + b);
            let side = sign(i0 + k * mid);
            let at_zero = |t: f64| zero == Some(t) && side != 0.0;
            for t in [a, b] {
                consider(t, side, at_zero(t), best);
            }
            for t in self.stationary(&omega, j, side, a, b) {
                consider(t, side, false, best);
            }
        }
    }

    /// The roots in (a, b) of e′ along ω_j on the stretch of sgn(I) = `side`:
    /// G·(N′·Q − N·Q′) − δ·Q² with N = n0 + m·t, I = i0 + k·t, Q = qs + nl·I².
    fn stationary(&self, omega: &[f64; 3], j: usize, side: f64, a: f64, b: f64) -> Vec<f64> {
        let k = self.di[j];
        let i0 = self.inertial(omega);
        let n0 = self.drift + i0 + self.cross * (omega[1] + omega[2]);
        let m = k + if j == 0 { 0.0 } else { self.cross };
        let delta = if j == 0 { 1.0 } else { 0.0 };
        let nl = self.nonlinearity;
        let q = Poly::new(&[self.q_of(i0, side), 2.0 * nl * i0 * k, nl * k * k]);
        let n = Poly::new(&[n0, m]);
        let p = q
            .scale(m)
            .sub(&n.mul(&q.derivative()))
            .scale(self.gain)
            .sub(&q.mul(&q).scale(delta));
        p.roots(a, b)
    }
}

fn sign(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// A polynomial of degree at most 4, coefficients from the constant term up.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Poly([f64; 5]);

impl Poly {
    fn new(c: &[f64]) -> Poly {
        let mut p = [0.0; 5];
        p[..c.len()].copy_from_slice(c);
        Poly(p)
    }

    fn degree(&self) -> usize {
        self.0.iter().rposition(|&c| c != 0.0).unwrap_or(0)
    }

    fn eval(&self, t: f64) -> f64 {
        self.0.iter().rev().fold(0.0, |acc, &c| acc.mul_add(t, c))
    }

    fn scale(&self, f: f64) -> Poly {
        Poly(self.0.map(|c| c * f))
    }

    fn sub(&self, o: &Poly) -> Poly {
        Poly(std::array::from_fn(|i| self.0[i] - o.0[i]))
    }

    /// The product, whose degree the callers keep within 4.
    fn mul(&self, o: &Poly) -> Poly {
        let mut p = [0.0; 5];
        for (i, a) in self.0.iter().enumerate() {
            for (j, b) in o.0.iter().enumerate() {
                if *a != 0.0 && *b != 0.0 && i + j < 5 {
                    p[i + j] += a * b;
                }
            }
        }
        Poly(p)
    }

    fn derivative(&self) -> Poly {
        Poly(std::array::from_fn(|i| {
            if i < 4 {
                self.0[i + 1] * (i + 1) as f64
            } else {
                0.0
            }
        }))
    }

    /// The real roots in [a, b]: between consecutive roots of the derivative the polynomial is
    /// monotone, so each sign change there brackets exactly one root, bisected until the bracket
    /// is two neighbouring floats.
    fn roots(&self, a: f64, b: f64) -> Vec<f64> {
        match self.degree() {
            0 => Vec::new(),
            1 => {
                let t = -self.0[0] / self.0[1];
                if t >= a && t <= b {
                    vec![t]
                } else {
                    Vec::new()
                }
            }
            _ => {
                let mut knots = vec![a];
                knots.extend(self.derivative().roots(a, b));
                knots.push(b);
                let mut out = Vec::new();
                for w in knots.windows(2) {
                    let (mut u, mut v) = (w[0], w[1]);
                    let (fu, fv) = (self.eval(u), self.eval(v));
                    if fu == 0.0 {
                        out.push(u);
                        continue;
                    }
                    if fu.signum() == fv.signum() {
                        continue;
                    }
                    let rising = fv > fu;
                    for _ in 0..200 {
                        let mid = 0.5 * (u + v);
                        if mid <= u || mid >= v {
                            break;
                        }
                        if (self.eval(mid) < 0.0) == rising {
                            u = mid;
                        } else {
                            v = mid;
                        }
                    }
                    out.push(0.5 * (u + v));
                }
                if self.eval(b) == 0.0 {
                    out.push(b);
                }
                out
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polynomial_roots_are_isolated_and_bisected() {
        // (t − 1)(t + 2)(t − 3)(t − 0.5) = t⁴ − 2.5t³ − 4t² + 8.5t − 3
        let p = Poly::new(&[-3.0, 8.5, -4.0, -2.5, 1.0]);
        let r = p.roots(-5.0, 5.0);
        let want = [-2.0, 0.5, 1.0, 3.0];
        assert_eq!(r.len(), 4, "{r:?}");
        for (a, b) in r.iter().zip(want) {
            assert!(
                (a - b).abs() <= 4.0 * f64::EPSILON * b.abs().max(1.0),
                "{r:?}"
            );
        }
        assert_eq!(
            Poly::new(&[1.0, 0.0, 1.0]).roots(-3.0, 3.0),
            Vec::<f64>::new()
        );
        assert_eq!(Poly::new(&[2.0, -1.0]).roots(0.0, 5.0), vec![2.0]);
    }
}
