//! Double-double arithmetic: a number as an unevaluated sum `hi + lo` of two `f64`s with
//! |lo| ≤ ½ ulp(hi), about 106 bits of precision.
//!
//! The general solver computes its few key quantities (σ, the peak speed, the arc
//! durations) in this form, so that the cancellations of the general problem (a start
//! near the switching curve, a target near the start's braking parabola, a peak just
//! at the velocity limit) cost bits of a 106-bit number, not of a 53-bit one. Each
//! operation is the textbook error-free transformation (Knuth's two-sum, the
//! fused-multiply-add two-product) followed by a renormalisation; none of them can
//! panic, and non-finite inputs give non-finite outputs, which the solver reports as
//! an overflow.

use std::ops::{Add, Div, Mul, Neg, Sub};

#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Dd {
    pub hi: f64,
    pub lo: f64,
}

/// a + b = s + e exactly (Knuth).
#[inline]
fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    Dd { hi: s, lo: e }
}

/// a + b = s + e exactly, when |a| ≥ |b| (or a = 0).
#[inline]
fn quick_two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    Dd {
        hi: s,
        lo: b - (s - a),
    }
}

/// a · b = p + e exactly (fused multiply-add), barring overflow and underflow.
#[inline]
fn two_prod(a: f64, b: f64) -> Dd {
    let p = a * b;
    Dd {
        hi: p,
        lo: a.mul_add(b, -p),
    }
}

impl Dd {
    pub const ZERO: Dd = Dd { hi: 0.0, lo: 0.0 };

    #[inline]
    pub fn from(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }

    /// The exact difference of two `f64`s.
    #[inline]
    pub fn diff(a: f64, b: f64) -> Dd {
        two_sum(a, -b)
    }

    /// The exact sum of two `f64`s.
    #[inline]
    pub fn sum(a: f64, b: f64) -> Dd {
        two_sum(a, b)
    }

    /// The nearest `f64`.
    #[inline]
    pub fn value(self) -> f64 {
        self.hi + self.lo
    }

    #[inline]
    pub fn is_finite(self) -> bool {
        self.hi.is_finite() && self.lo.is_finite()
    }

    #[inline]
    pub fn is_zero(self) -> bool {
        self.hi == 0.0
    }

    /// The square root, by one Newton step on the `f64` root; √ of a negative number
    /// (a rounding artefact of a quantity that is ≥ 0 in exact arithmetic) is 0.
    #[inline]
    pub fn sqrt(self) -> Dd {
        if self.hi <= 0.0 {
            return Dd::ZERO;
        }
        let root = self.hi.sqrt();
        let square = two_prod(root, root);
        let residual = (self - square).value();
        quick_two_sum(root, residual / (2.0 * root))
    }

    #[inline]
    pub fn scale(self, k: f64) -> Dd {
        // Only ever called with powers of two, so the scaling is exact.
        Dd {
            hi: self.hi * k,
            lo: self.lo * k,
        }
    }

    #[inline]
    pub fn max(self, other: Dd) -> Dd {
        if (self - other).hi >= 0.0 {
            self
        } else {
            other
        }
    }
}

impl Add for Dd {
    type Output = Dd;
    #[inline]
    fn add(self, other: Dd) -> Dd {
        let s = two_sum(self.hi, other.hi);
        let t = two_sum(self.lo, other.lo);
        let s = quick_two_sum(s.hi, s.lo + t.hi);
        quick_two_sum(s.hi, s.lo + t.lo)
    }
}

impl Neg for Dd {
    type Output = Dd;
    #[inline]
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Sub for Dd {
    type Output = Dd;
    #[inline]
    fn sub(self, other: Dd) -> Dd {
        self + (-other)
    }
}

impl Mul for Dd {
    type Output = Dd;
    #[inline]
    fn mul(self, other: Dd) -> Dd {
        let p = two_prod(self.hi, other.hi);
        let lo = p.lo + (self.hi * other.lo + self.lo * other.hi);
        quick_two_sum(p.hi, lo)
    }
}

impl Mul<f64> for Dd {
    type Output = Dd;
    #[inline]
    fn mul(self, other: f64) -> Dd {
        let p = two_prod(self.hi, other);
        quick_two_sum(p.hi, p.lo + self.lo * other)
    }
}

impl Div for Dd {
    type Output = Dd;
    #[inline]
    fn div(self, other: Dd) -> Dd {
        let q1 = self.hi / other.hi;
        let r = self - other * q1;
        let q2 = r.hi / other.hi;
        let r = r - other * q2;
        let q3 = r.hi / other.hi;
        let q = quick_two_sum(q1, q2);
        q + Dd::from(q3)
    }
}

impl Div<f64> for Dd {
    type Output = Dd;
    #[inline]
    fn div(self, other: f64) -> Dd {
        self / Dd::from(other)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_third_is_accurate_to_about_106_bits() {
        let third = Dd::from(1.0) / Dd::from(3.0);
        let back = third * 3.0 - Dd::from(1.0);
        assert!(back.value().abs() < 1e-31, "{back:?}");
    }

    #[test]
    fn the_square_root_of_two_squares_back_to_two() {
        let root = Dd::from(2.0).sqrt();
        let error = (root * root - Dd::from(2.0)).value();
        assert!(error.abs() < 1e-31, "{error}");
        assert_eq!(Dd::from(-1e-300).sqrt(), Dd::ZERO);
    }

    #[test]
    fn a_difference_of_nearby_numbers_is_exact() {
        let d = Dd::diff(1.0 + f64::EPSILON, 1.0);
        assert_eq!(d.value(), f64::EPSILON);
        let d = Dd::diff(1e16, 1.0);
        assert_eq!((d.hi, d.lo), (1e16, -1.0));
    }
}
