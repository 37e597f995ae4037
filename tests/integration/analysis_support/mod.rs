//! Double-double arithmetic (Dekker 1971; Knuth TwoSum, FMA TwoProduct), ~106-bit significands, for the
//! independent references the analysis tests compare against.
#![allow(dead_code)] // each test binary uses the part it needs

#[derive(Clone, Copy, Debug)]
pub struct Dd(pub f64, pub f64);

impl Dd {
    pub const ZERO: Dd = Dd(0.0, 0.0);

    pub fn from(v: f64) -> Dd {
        Dd(v, 0.0)
    }

    pub fn add(self, o: Dd) -> Dd {
        let s = self.0 + o.0;
        let bp = s - self.0;
        let e = (self.0 - (s - bp)) + (o.0 - bp) + self.1 + o.1;
        let hi = s + e;
        Dd(hi, e - (hi - s))
    }

    pub fn sub(self, o: Dd) -> Dd {
        self.add(o.neg())
    }

    pub fn neg(self) -> Dd {
        Dd(-self.0, -self.1)
    }

    pub fn mul(self, o: Dd) -> Dd {
        let p = self.0 * o.0;
        let e = self.0.mul_add(o.0, -p) + (self.0 * o.1 + self.1 * o.0);
        let hi = p + e;
        Dd(hi, e - (hi - p))
    }

    pub fn div(self, o: Dd) -> Dd {
        let q1 = self.0 / o.0;
        let r = self.sub(o.mul(Dd::from(q1)));
        let q2 = r.0 / o.0;
        let r = r.sub(o.mul(Dd::from(q2)));
        let q3 = r.0 / o.0;
        Dd::from(q1).add(Dd::from(q2)).add(Dd::from(q3))
    }

    pub fn f64(self) -> f64 {
        self.0 + self.1
    }
}

/// σ²(τ) of the 12.11.4.1.2 b) definition at cluster size `n` in double-double arithmetic, streaming
/// the window sums S_A, S_B (no θ array: O(1) memory beside the record).
pub fn streamed_avar<T: cvgspec::analysis::Sample>(rate: &[T], n: usize) -> f64 {
    let x = |i: usize| Dd::from(rate[i].to_f64());
    let (mut a, mut b) = (Dd::ZERO, Dd::ZERO);
    for i in 0..n {
        a = a.add(x(i));
        b = b.add(x(i + n));
    }
    let terms = rate.len() + 1 - 2 * n;
    let mut sum = Dd::ZERO;
    for k in 0..terms {
        let d = b.sub(a);
        sum = sum.add(d.mul(d));
        if k + 1 < terms {
            a = a.add(x(k + n)).sub(x(k));
            b = b.add(x(k + 2 * n)).sub(x(k + n));
        }
    }
    sum.div(Dd::from(2.0 * (n as f64) * (n as f64) * terms as f64))
        .f64()
}
