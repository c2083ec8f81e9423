//! Power-of-two units of length and time in which a problem is moderate, and the exact
//! scaling by powers of two they rest on.
//!
//! Multiplying by 2^k changes only the exponent, so a problem converted into such units,
//! solved there and converted back loses nothing, while no intermediate overflows or
//! underflows unless the answer itself does.

/// Power-of-two units of length (2^p) and time (2^q) in which the problem is moderate:
/// U ≈ 1 and max(|x0|, v0²/(2U)) ≈ 1. Converting is exact (only the exponent changes)
/// unless the converted value leaves the range of `f64`, which only happens for values
/// negligible next to the others (underflow) or for answers that do not fit (overflow).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Units {
    p: i32,
    q: i32,
}

impl Units {
    pub(crate) fn for_problem(x0: f64, v0: f64, u_max: f64) -> Units {
        let lu = u_max.log2();
        let lx = if x0 == 0.0 {
            f64::NEG_INFINITY
        } else {
            x0.abs().log2()
        };
        let ld = if v0 == 0.0 {
            f64::NEG_INFINITY
        } else {
            2.0 * v0.abs().log2() - lu - 1.0
        };
        // At least one of the two is finite: the origin is handled before.
        let length = lx.max(ld);
        let length = if length.is_finite() { length } else { 0.0 };
        let p = length.round() as i32;
        let q = ((f64::from(p) - lu) / 2.0).round() as i32;
        Units { p, q }
    }

    /// Units for the general problem, with push and brake magnitudes `a` and `b` and
    /// start and target states (x, v): the larger bound ≈ 1, and the largest of |x0|,
    /// |xT| and the braking distances v²/(2·min(a, b)) of v0 and vT ≈ 1.
    pub(crate) fn for_general(a: f64, b: f64, start: (f64, f64), target: (f64, f64)) -> Units {
        let u_big = exponent(a.max(b));
        let u_small = exponent(a.min(b));
        // Not the limits: one far beyond the path would shrink every other number to
        // nothing; the path's own speeds (start, target, peak) are what matter.
        let mut length = exponent(start.0).max(exponent(target.0));
        for v in [start.1, target.1] {
            if v != 0.0 {
                length = length.max(2 * exponent(v) - u_small - 1);
            }
        }
        if length == i32::MIN {
            length = 0;
        }
        let p = length.clamp(-3200, 3200);
        // p − u_big is within about ±6300: no overflow, and halving rounds toward −∞,
        // which only changes the time unit by a factor of two.
        let q = (p - u_big).div_euclid(2);
        Units { p, q }
    }

    pub(crate) fn to_x(self, x: f64) -> f64 {
        ldexp(x, -self.p)
    }
    pub(crate) fn to_v(self, v: f64) -> f64 {
        ldexp(v, self.q - self.p)
    }
    pub(crate) fn to_u(self, u: f64) -> f64 {
        ldexp(u, 2 * self.q - self.p)
    }
    pub(crate) fn restore_x(self, x: f64) -> f64 {
        ldexp(x, self.p)
    }
    pub(crate) fn restore_v(self, v: f64) -> f64 {
        ldexp(v, self.p - self.q)
    }
    pub(crate) fn restore_t(self, t: f64) -> f64 {
        ldexp(t, self.q)
    }
}

/// ⌊log₂|x|⌋ for a finite non-zero x (subnormals included), `i32::MIN` for 0, read
/// off the bits: the general solver's units need no more than the binary exponent.
pub(crate) fn exponent(x: f64) -> i32 {
    let bits = x.to_bits() & !(1 << 63);
    if bits == 0 {
        return i32::MIN;
    }
    let biased = (bits >> 52) as i32;
    if biased == 0 {
        // Subnormal: the exponent of the leading set bit of the fraction.
        -1011 - (bits.leading_zeros() as i32)
    } else {
        biased - 1023
    }
}

/// x · 2^k, in steps that stay inside the normal range, so the only rounding is the
/// final one (into the subnormals or to infinity).
pub(crate) fn ldexp(mut x: f64, mut k: i32) -> f64 {
    const STEP: i32 = 1000;
    let up = f64::from_bits(((1023 + STEP) as u64) << 52);
    let down = f64::from_bits(((1023 - STEP) as u64) << 52);
    while k > STEP {
        x *= up;
        k -= STEP;
    }
    while k < -STEP {
        x *= down;
        k += STEP;
    }
    x * f64::from_bits(((1023 + k) as u64) << 52)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_exponent_is_the_floor_of_the_binary_logarithm() {
        for x in [1.0, 1.5, 2.0, 3.0, 0.75, 1e300, 1e-300, f64::MIN_POSITIVE] {
            assert_eq!(exponent(x), x.log2().floor() as i32, "{x}");
            assert_eq!(exponent(-x), exponent(x));
        }
        assert_eq!(exponent(f64::MAX), 1023);
        assert_eq!(exponent(f64::from_bits(1)), -1074);
        assert_eq!(exponent(f64::from_bits(3)), -1073);
        assert_eq!(exponent(0.0), i32::MIN);
    }

    #[test]
    fn ldexp_is_exact_across_the_range() {
        assert_eq!(ldexp(1.5, 3), 12.0);
        assert_eq!(ldexp(1.0, -1074), f64::from_bits(1));
        assert_eq!(ldexp(2f64.powi(-1000), 2000), 2f64.powi(1000));
        assert_eq!(ldexp(2f64.powi(1000), -2000), 2f64.powi(-1000));
        assert_eq!(ldexp(1.0, 1024), f64::INFINITY);
        assert_eq!(ldexp(f64::MAX, -1023), f64::MAX / 2f64.powi(1023));
    }
}
