//! Double-double arithmetic: a number as an unevaluated sum `hi + lo` of two `f64`s with
//! |lo| ≤ ½ ulp(hi), about 106 bits of precision.
//!
//! The general solver carries the end of a braking arc in this form, so that the
//! rounding of that intermediate state costs no accuracy in what is solved from it.
//! Each operation is the textbook error-free transformation (Knuth's two-sum, the
//! fused-multiply-add two-product) followed by a renormalisation; none of them can
//! panic, and non-finite inputs give non-finite outputs.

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
    /// One correction step on the quotient of the leading parts: enough for a divisor
    /// that is a single `f64`.
    #[inline]
    fn div(self, other: f64) -> Dd {
        let q1 = self.hi / other;
        let p = two_prod(q1, other);
        let remainder = ((self.hi - p.hi) - p.lo + self.lo) / other;
        quick_two_sum(q1, remainder)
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
    fn a_quotient_by_one_float_is_accurate_to_about_106_bits() {
        let seventh = Dd::from(1.0) / 7.0;
        let back = seventh * 7.0 - Dd::from(1.0);
        assert!(back.value().abs() < 1e-31, "{back:?}");
        let q = Dd::diff(1e16, 1.0) / 3.0;
        let back = q * 3.0 - Dd::diff(1e16, 1.0);
        assert!(back.value().abs() < 1e-15, "{back:?}");
    }

    #[test]
    fn a_difference_of_nearby_numbers_is_exact() {
        let d = Dd::diff(1.0 + f64::EPSILON, 1.0);
        assert_eq!(d.value(), f64::EPSILON);
        let d = Dd::diff(1e16, 1.0);
        assert_eq!((d.hi, d.lo), (1e16, -1.0));
    }
}
