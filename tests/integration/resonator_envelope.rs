//! The averaged-model core: the closed-form 2×2 propagator and the pendulum-variable transform.

use cvgspec::resonator::envelope::{C, CMat2, Pendulum, Propagator};
use nalgebra::{Matrix2, Matrix3};
use proptest::prelude::*;

/// Reference: the 3×3 exponential of [[N·h, g·h], [0, 0]] holds e^{Nh} and ∫₀ʰ e^{Ns} ds·g
/// (nalgebra's Padé scaling and squaring).
fn reference(n: &CMat2, g: [C; 2], h: f64) -> ([C; 2], [C; 2]) {
    let mut m = Matrix3::<C>::zeros();
    for r in 0..2 {
        for c in 0..2 {
            m[(r, c)] = n[r][c] * h;
        }
        m[(r, 2)] = g[r] * h;
    }
    let e = m.exp();
    let z0 = [C::new(0.3, -0.2), C::new(-0.1, 0.4)];
    let free = Matrix2::new(e[(0, 0)], e[(0, 1)], e[(1, 0)], e[(1, 1)]);
    let zf = free * nalgebra::Vector2::new(z0[0], z0[1]);
    ([zf[0] + e[(0, 2)], zf[1] + e[(1, 2)]], z0)
}

fn close(a: C, b: C, tol: f64) -> bool {
    (a - b).norm() <= tol * (1.0 + b.norm())
}

proptest! {
    /// Random matrices with eigenvalue gaps from zero (degenerate, the series branch) to large:
    /// both methods are accurate to about 1e-13 for ‖Nh‖ ≤ 3, so 1e-11 leaves room for the
    /// reference's own scaling-and-squaring error.
    #[test]
    fn propagator_matches_the_matrix_exponential(
        re in prop::array::uniform4(-1.0f64..1.0),
        im in prop::array::uniform4(-1.0f64..1.0),
        g in prop::array::uniform4(-1.0f64..1.0),
        scale in prop_oneof![Just(0.0), Just(1e-9), Just(1e-5), Just(1.0)],
        h in 0.01f64..1.5,
    ) {
        // A diagonal part plus an off-diagonal part scaled to make μ as small as `scale` asks.
        let d = C::new(re[0], im[0]);
        let n: CMat2 = [
            [d + C::new(re[1], im[1]) * scale, C::new(re[2], im[2]) * scale],
            [C::new(re[3], im[3]) * scale, d - C::new(re[1], im[1]) * scale],
        ];
        let gv = [C::new(g[0], g[1]), C::new(g[2], g[3])];
        let (expected, z0) = reference(&n, gv, h);
        let got = Propagator::new(&n, h).apply(&z0, &gv);
        prop_assert!(close(got[0], expected[0], 1e-11), "{:?} vs {:?}", got, expected);
        prop_assert!(close(got[1], expected[1], 1e-11), "{:?} vs {:?}", got, expected);
    }

    /// envelope → pendulum variables → envelope is the identity (to rounding) for a > |q|.
    #[test]
    fn pendulum_round_trip(
        a in 0.1f64..2.0,
        frac in -0.99f64..0.99,
        theta in -3.0f64..3.0,
        phase in -3.0f64..3.0,
    ) {
        let p = Pendulum { a, q: frac * a, theta, phase };
        let back = Pendulum::from_envelope(&p.envelope(), theta);
        prop_assert!((back.a - a).abs() < 1e-12 * a);
        prop_assert!((back.q - p.q).abs() < 1e-12 * a);
        prop_assert!((back.theta - theta).abs() < 1e-10);
        let dphase = (back.phase - phase + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
        prop_assert!(dphase.abs() < 1e-10);
    }
}
