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
