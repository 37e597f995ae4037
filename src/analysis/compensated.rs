//! Error-free transformations and compensated sums (Knuth's TwoSum, FMA TwoProduct; Ogita, Rump and
//! Oishi, "Accurate sum and dot product", SIAM J. Sci. Comput. 26 (2005)), used wherever an estimate
//! must not lose digits to cancellation.

/// Knuth's TwoSum: `a + b = s + e` exactly, with `s = fl(a + b)`.
#[inline]
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bp = s - a;
    let e = (a - (s - bp)) + (b - bp);
    (s, e)
}

/// TwoProduct with a fused multiply-add: `a · b = p + e` exactly.
#[inline]
pub(crate) fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// A running sum carried as an unevaluated pair `hi + lo` (Neumaier/Ogita–Rump–Oishi Sum2): the result
/// is as accurate as if computed in twice the working precision, then rounded.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct CompensatedSum {
    hi: f64,
    lo: f64,
}

impl CompensatedSum {
    #[inline]
    pub(crate) fn add(&mut self, v: f64) {
        let (s, e) = two_sum(self.hi, v);
        self.hi = s;
        self.lo += e;
    }

    /// Adds the exact product `a · b` (Ogita–Rump–Oishi Dot2).
    #[inline]
    pub(crate) fn add_product(&mut self, a: f64, b: f64) {
        let (p, ep) = two_prod(a, b);
        self.add(p);
        self.lo += ep;
    }

    #[inline]
    pub(crate) fn value(&self) -> f64 {
        self.hi + self.lo
    }

    /// The sum as a normalized pair (`hi` is the rounded value, `lo` the remainder).
    #[inline]
    pub(crate) fn pair(&self) -> (f64, f64) {
        two_sum(self.hi, self.lo)
    }
}

/// The compensated sum of a sequence.
pub(crate) fn sum(values: impl IntoIterator<Item = f64>) -> f64 {
    let mut acc = CompensatedSum::default();
    for v in values {
        acc.add(v);
    }
    acc.value()
}

/// The compensated mean of a non-empty slice.
pub(crate) fn mean(values: &[f64]) -> f64 {
    sum(values.iter().copied()) / values.len() as f64
}
