//! The gyro's dynamic response for the transfer function test (12.15): the second-order low pass
//! `ωn²/(s² + 2ζωn·s + ωn²)` of [`crate::model::Bandwidth`], discretized exactly for an input that
//! is linear between samples (first-order hold): with state x = (y, ẏ),
//! `x(k+1) = Φ·x(k) + Γa·u(k) + Γb·(u(k+1) − u(k))/Δt`, where `[Φ Γa Γb]` is the top block row of
//! `exp(M·Δt)`, `M = [[A, B, 0], [0, 0, 1], [0, 0, 0]]` (C. Van Loan, "Computing integrals involving
//! the matrix exponential", IEEE Trans. Automatic Control 23(3), 1978). A sinusoid is linear between
//! samples to O(Δt²), so phase and amplitude carry no half-sample delay.

use nalgebra::Matrix4;

use crate::model::Bandwidth;

/// The filter state.
pub struct SecondOrder {
    phi: [[f64; 2]; 2],
    gamma_a: [f64; 2],
    gamma_b: [f64; 2],
    inv_dt: f64,
    state: [f64; 2],
}

impl SecondOrder {
    /// The filter for `bandwidth` at sample interval `dt`, at rest at input `u0`.
    pub fn new(bandwidth: &Bandwidth, dt: f64, u0: f64) -> SecondOrder {
        let wn = std::f64::consts::TAU * bandwidth.natural_frequency;
        let z = bandwidth.damping;
        let m = Matrix4::new(
            0.0,
            1.0,
            0.0,
            0.0, //
            -wn * wn,
            -2.0 * z * wn,
            wn * wn,
            0.0, //
            0.0,
            0.0,
            0.0,
            1.0, //
            0.0,
            0.0,
            0.0,
            0.0,
        ) * dt;
        let e = m.exp();
        SecondOrder {
            phi: [[e[(0, 0)], e[(0, 1)]], [e[(1, 0)], e[(1, 1)]]],
            gamma_a: [e[(0, 2)], e[(1, 2)]],
            gamma_b: [e[(0, 3)], e[(1, 3)]],
            inv_dt: 1.0 / dt,
            state: [u0, 0.0],
        }
    }

    /// The output now.
    pub fn output(&self) -> f64 {
        self.state[0]
    }

    /// Advances one sample, the input going linearly from `u` to `u_next`.
    pub fn step(&mut self, u: f64, u_next: f64) {
        let v = (u_next - u) * self.inv_dt;
        let [y, dy] = self.state;
        self.state = [
            self.phi[0][0] * y + self.phi[0][1] * dy + self.gamma_a[0] * u + self.gamma_b[0] * v,
            self.phi[1][0] * y + self.phi[1][1] * dy + self.gamma_a[1] * u + self.gamma_b[1] * v,
        ];
    }
}
