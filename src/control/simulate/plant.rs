//! Exact integration of the plant ẍ = g·u + d − c·v − μ·sign(v) over one piece of
//! control that is constant or a linear ramp.
//!
//! # Free motion (v ≠ 0, or μ = 0)
//!
//! With u(s) = u_a + j·s, direction σ_v = sign(v) and f = g·u_a + d − μ·σ_v, the
//! velocity obeys v' = f + k·s − c·v with k = g·j. With z = −c·s and the entire
//! functions φ₁(z) = (eᶻ − 1)/z, φ₂(z) = (eᶻ − 1 − z)/z², φ₃(z) = (eᶻ − 1 − z − z²/2)/z³,
//!
//! ```text
//! v(s) = v₀·eᶻ + f·s·φ₁(z) + k·s²·φ₂(z)
//! x(s) = x₀ + v₀·s·φ₁(z) + f·s²·φ₂(z) + k·s³·φ₃(z)
//! ```
//!
//! which is exact for every c ≥ 0; at c = 0 (φ = 1, 1/2, 1/6) it is the parabola (cubic
//! under a ramp). The φ are evaluated by their Taylor series for |z| ≤ 1 (no
//! cancellation) and from `expm1` above, so small c·s loses nothing.
//!
//! # Coulomb friction (μ > 0)
//!
//! The friction force flips with the sign of v, so a piece is split at the first
//! instant v returns to 0. On a piece v is convex or concave (v'' = (k − c·v'(0))·eᶻ
//! keeps its sign), so that instant is found in closed form under constant control,
//! s* = (−v₀/f)·log1p(w)/w with w = −c·v₀/f (the limit −v₀/f at c = 0), and otherwise by
//! bisection on a bracket where v is monotone, to the last bit. At v = 0 the mass
//! **sticks** while the applied force F = g·u + d satisfies |F| ≤ μ (static friction
//! equals kinetic friction); under a ramp it breaks away at the instant |F| = μ; when
//! |F| > μ it moves in the direction of F with f = F − μ·sign(F).

use super::controller::sign;

/// The physical plant: actual authority, constant disturbance and friction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Plant {
    pub(super) gain: f64,
    pub(super) disturbance: f64,
    pub(super) viscous: f64,
    pub(super) coulomb: f64,
}

/// The plant state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Motion {
    pub(super) x: f64,
    pub(super) v: f64,
}

/// What happened over a piece: where it ended and the extreme positions it reached.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Travel {
    pub(super) end: Motion,
    pub(super) x_min: f64,
    pub(super) x_max: f64,
}

/// Friction events on one piece: a stop and a breakaway alternate, and each reversal
/// needs the force to change by 2μ, so a handful is the most a piece can hold. The
/// cap only guards against a loop that rounding could otherwise keep alive.
const MAX_EVENTS: usize = 16;

/// eᶻ and φ₁, φ₂, φ₃ at one z ≤ 0.
#[derive(Debug, Clone, Copy)]
struct Phi {
    z: f64,
    e: f64,
    p1: f64,
    p2: f64,
    p3: f64,
}

impl Phi {
    fn at(z: f64) -> Phi {
        if z == 0.0 {
            return Phi {
                z,
                e: 1.0,
                p1: 1.0,
                p2: 0.5,
                p3: 1.0 / 6.0,
            };
        }
        if z.abs() <= 1.0 {
            Phi::by_series(z)
        } else {
            Phi::by_expm1(z)
        }
    }

    fn by_series(z: f64) -> Phi {
        Phi {
            z,
            e: z.exp(),
            p1: series(z, 1),
            p2: series(z, 2),
            p3: series(z, 3),
        }
    }

    /// For |z| ≥ 1, where each subtraction loses at most two bits.
    fn by_expm1(z: f64) -> Phi {
        let p1 = z.exp_m1() / z;
        let p2 = (p1 - 1.0) / z;
        let p3 = (p2 - 0.5) / z;
        Phi {
            z,
            e: z.exp(),
            p1,
            p2,
            p3,
        }
    }
}

/// φ_k(z) = Σₙ zⁿ/(n + k)! for |z| ≤ 1, by Horner's rule; 20 terms leave a remainder
/// below 1/23! ≈ 4e-23.
fn series(z: f64, k: u32) -> f64 {
    let mut sum = 1.0;
    for n in (1..=20u32).rev() {
        sum = 1.0 + z * sum / f64::from(n + k);
    }
    let factorial: f64 = (1..=k).map(f64::from).product();
    sum / factorial
}

/// log1p(w)/w, with its limit 1 at w = 0; w > −1.
fn log1p_ratio(w: f64) -> f64 {
    if w.abs() < 1e-8 {
        1.0 - 0.5 * w
    } else {
        w.ln_1p() / w
    }
}

/// Free motion on one piece: v' = f + k·s − c·v from (x₀, v₀).
#[derive(Debug, Clone, Copy)]
struct Free {
    x0: f64,
    v0: f64,
    f: f64,
    k: f64,
    c: f64,
}

impl Free {
    fn state(&self, s: f64, phi: &Phi) -> Motion {
        let s2 = s * s;
        Motion {
            x: self.x0 + self.v0 * s * phi.p1 + self.f * s2 * phi.p2 + self.k * s2 * s * phi.p3,
            v: self.v0 * phi.e + self.f * s * phi.p1 + self.k * s2 * phi.p2,
        }
    }

    fn state_at(&self, s: f64) -> Motion {
        self.state(s, &Phi::at(-self.c * s))
    }

    /// v'(0).
    fn slope(&self) -> f64 {
        self.f - self.c * self.v0
    }

    /// The first s in (0, `tau`] with dir·v(s) ≤ 0, where `dir` is the direction of
    /// motion just after 0 (dir·v₀ > 0, or v₀ = 0 and dir·v'(0) > 0). `None` if the
    /// velocity keeps its sign over the piece.
    fn first_stop(&self, tau: f64, dir: f64) -> Option<f64> {
        let slope = dir * self.slope();
        if self.k == 0.0 {
            // Constant force: v moves monotonically towards f/c.
            if dir * self.f >= 0.0 || (self.v0 == 0.0 && slope > 0.0) {
                return None;
            }
            let w = -self.c * self.v0 / self.f;
            let s = (-self.v0 / self.f) * log1p_ratio(w);
            return (s <= tau).then_some(s.max(0.0));
        }
        let convex = dir * (self.k - self.c * self.slope()) >= 0.0;
        let end = if convex {
            if slope >= 0.0 {
                return None;
            }
            // dir·v falls until v' = 0: e^{−cs} = k/(k − c·v'(0)).
            let q = -self.c * self.slope() / self.k;
            let turn = if 1.0 + q <= 0.0 {
                f64::INFINITY
            } else {
                (-self.slope() / self.k) * log1p_ratio(q)
            };
            turn.min(tau)
        } else {
            tau
        };
        if dir * self.state_at(end).v > 0.0 {
            return None;
        }
        // dir·v > 0 on (0, s*) and ≤ 0 at `end`: Newton's method on v(s), with
        // v'(s) = f + k·s − c·v(s), kept inside the bracket [lo, hi] (bisecting when a
        // step would leave it). It converges in a handful of evaluations where plain
        // bisection takes ~55; this runs on nearly every step of a sticking plant.
        let (mut lo, mut hi) = (0.0_f64, end);
        let mut s = end;
        for _ in 0..100 {
            let v = self.state_at(s).v;
            if dir * v > 0.0 {
                lo = s;
            } else {
                hi = s;
            }
            let accel = self.f + self.k * s - self.c * v;
            let newton = s - v / accel;
            let next = if accel != 0.0 && newton > lo && newton < hi {
                newton
            } else {
                lo + 0.5 * (hi - lo)
            };
            if (next - s).abs() <= 4.0 * f64::EPSILON * hi || next <= lo || next >= hi {
                break;
            }
            s = next;
        }
        Some(hi)
    }
}

/// A small memo of φ at the last z: almost every piece has the length of a sample
/// period, so the exponentials are computed once.
#[derive(Debug, Clone, Copy)]
pub(super) struct PhiCache {
    last: Option<Phi>,
}

impl PhiCache {
    pub(super) fn new() -> PhiCache {
        PhiCache { last: None }
    }

    fn at(&mut self, z: f64) -> Phi {
        match self.last {
            Some(phi) if phi.z == z => phi,
            _ => {
                let phi = Phi::at(z);
                self.last = Some(phi);
                phi
            }
        }
    }
}

impl Plant {
    /// Integrates exactly over `tau` ≥ 0 seconds from `start`, with the applied control
    /// u(s) = `u` + `ramp`·s.
    pub(super) fn advance(
        &self,
        start: Motion,
        u: f64,
        ramp: f64,
        tau: f64,
        cache: &mut PhiCache,
    ) -> Travel {
        let mut travel = Travel {
            end: start,
            x_min: start.x,
            x_max: start.x,
        };
        if tau.is_nan() || tau <= 0.0 {
            return travel;
        }
        let k = self.gain * ramp;
        if self.coulomb == 0.0 {
            let free = Free {
                x0: start.x,
                v0: start.v,
                f: self.gain * u + self.disturbance,
                k,
                c: self.viscous,
            };
            self.finish(&free, tau, cache, &mut travel);
            return travel;
        }

        let mu = self.coulomb;
        let (mut elapsed, mut state) = (0.0, start);
        for _ in 0..MAX_EVENTS {
            let left = tau - elapsed;
            if left.is_nan() || left <= 0.0 {
                break;
            }
            let force = self.gain * (u + ramp * elapsed) + self.disturbance;
            let (dir, f) = if state.v != 0.0 {
                let dir = sign(state.v);
                (dir, force - mu * dir)
            } else if force.abs() > mu {
                let dir = sign(force);
                (dir, dir * (force.abs() - mu))
            } else {
                // Stuck. The force is linear in s: it leaves [−μ, μ] once, if ever.
                let breakaway = if k > 0.0 {
                    (mu - force) / k
                } else if k < 0.0 {
                    (-mu - force) / k
                } else {
                    f64::INFINITY
                };
                if breakaway >= left {
                    break;
                }
                elapsed += breakaway.max(0.0);
                let dir = sign(k);
                // At the breakaway instant the net force is 0 and grows in the
                // direction of the ramp; rounding must not start it the other way.
                let net = self.gain * (u + ramp * elapsed) + self.disturbance - mu * dir;
                (dir, dir * (dir * net).max(0.0))
            };
            let free = Free {
                x0: state.x,
                v0: state.v,
                f,
                k,
                c: self.viscous,
            };
            match self.step_or_stop(&free, tau - elapsed, dir, cache, &mut travel) {
                Some(stop) => {
                    elapsed += stop;
                    state = travel.end;
                }
                None => return travel,
            }
        }
        let left = tau - elapsed;
        if left > 0.0 && state.v != 0.0 {
            // Only reached if the event cap is hit: finish the piece without
            // further friction events rather than lose time.
            let dir = sign(state.v);
            let free = Free {
                x0: state.x,
                v0: state.v,
                f: self.gain * (u + ramp * elapsed) + self.disturbance - mu * dir,
                k,
                c: self.viscous,
            };
            self.finish(&free, left, cache, &mut travel);
            return travel;
        }
        travel.end = state;
        travel
    }

    /// Moves under `free` for up to `left` seconds; if the velocity reaches 0 first,
    /// stops there (v set to exactly 0) and returns the time taken.
    fn step_or_stop(
        &self,
        free: &Free,
        left: f64,
        dir: f64,
        cache: &mut PhiCache,
        travel: &mut Travel,
    ) -> Option<f64> {
        match free.first_stop(left, dir) {
            Some(stop) if stop < left => {
                let mut end = free.state_at(stop);
                end.v = 0.0;
                include(travel, end);
                Some(stop)
            }
            Some(_) => {
                let mut end = free.state(left, &cache.at(-free.c * left));
                end.v = 0.0;
                include(travel, end);
                None
            }
            None => {
                let end = free.state(left, &cache.at(-free.c * left));
                include(travel, end);
                None
            }
        }
    }

    /// Free motion over the whole piece (no friction events), including the turning
    /// point of x if v changes sign inside.
    fn finish(&self, free: &Free, tau: f64, cache: &mut PhiCache, travel: &mut Travel) {
        let end = free.state(tau, &cache.at(-free.c * tau));
        // The direction just after 0: that of v₀, or at rest that of the force.
        let dir = [free.v0, free.f, free.k]
            .into_iter()
            .map(sign)
            .find(|&dir| dir != 0.0)
            .unwrap_or(0.0);
        let may_turn = free.k != 0.0 || free.v0 * end.v <= 0.0;
        if dir != 0.0
            && may_turn
            && let Some(turn) = free.first_stop(tau, dir)
        {
            include(travel, free.state_at(turn));
        }
        include(travel, end);
    }
}

fn include(travel: &mut Travel, state: Motion) {
    travel.end = state;
    travel.x_min = travel.x_min.min(state.x);
    travel.x_max = travel.x_max.max(state.x);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_series_and_the_closed_form_agree_where_they_meet() {
        let (series, closed) = (Phi::by_series(-1.0), Phi::by_expm1(-1.0));
        let e = (-1.0f64).exp();
        for (a, b, exact) in [
            (series.p1, closed.p1, 1.0 - e),
            (series.p2, closed.p2, e),
            (series.p3, closed.p3, 0.5 - e),
        ] {
            assert!((a - exact).abs() <= 2e-16 * exact, "series {a} vs {exact}");
            assert!((b - exact).abs() <= 8e-16 * exact, "closed {b} vs {exact}");
        }
    }

    #[test]
    fn a_parabola_is_reproduced_without_friction() {
        let plant = Plant {
            gain: 1.0,
            disturbance: 0.0,
            viscous: 0.0,
            coulomb: 0.0,
        };
        let travel = plant.advance(
            Motion { x: 1.0, v: 1.0 },
            -2.0,
            0.0,
            1.5,
            &mut PhiCache::new(),
        );
        assert_eq!(
            travel.end,
            Motion {
                x: 1.0 + 1.5 - 2.25,
                v: -2.0
            }
        );
        // The turning point x = 1 + 1/4 at s = 1/2 is found inside the piece.
        assert!((travel.x_max - 1.25).abs() < 1e-15);
    }
}
