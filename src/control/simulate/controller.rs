//! The control laws: the blind open-loop schedule and four sampled feedback laws.
//!
//! With U = `u_max` (the authority the controller assumes) and the switching function
//! σ(x, v) = x + v·|v|/(2U) (σ = 0 is the switching curve):
//!
//! * **`switching_curve`** — u = −U·sign(σ); on the curve (σ = 0) u = −U·sign(v), which
//!   is the braking arc the curve is made of; at the origin u = 0. Time-optimal in
//!   continuous time, but under a zero-order hold every crossing of the curve is seen up
//!   to one sample period late, and the state chatters about the origin.
//! * **`boundary_layer`** — u = −U·sat(σ_w/w), w = `width`, sat(s) = max(−1, min(1, s)),
//!   with the layer's own switching function σ_w = σ + c·v, c = 2·√(w/U). Away from the
//!   curve it is the bang-bang law; within |σ_w| < w the control is proportional to σ_w.
//!   The damping term c·v is what makes the layer settle. Without it (sat(σ/w) alone) the
//!   curve the layer follows needs |u| = U, which the layer never applies, so the state
//!   falls behind, passes the origin by about w, and near the origin the law is the
//!   spring u ≈ −(U/w)·x whose only damping is the quadratic v|v| term: it oscillates
//!   for tens of seconds. With c·v the curve σ_w = 0 needs only
//!   |u| = |v|/(|v|/U + c) < U, so the state slides along it inside the layer, and near
//!   the origin the law is u ≈ −(U/w)·x − 2√(U/w)·v: critically damped, ω = √(U/w).
//!   The price is time: σ_w = 0 lies inside the switching curve, so the law brakes
//!   earlier and more gently than the time-optimal one, the more so the wider the
//!   layer. The sampled loop needs ω·h ≲ 0.5, i.e. w ≳ 4·U·h²: a layer too thin for
//!   the sample period chatters like the plain law.
//! * **`hybrid`** — the switching-curve law until the measured state first enters the
//!   ball √(x² + v²) ≤ R, R = `handover_radius`; from then on (a one-way hand-over, so
//!   the law cannot chatter across the boundary) the linear feedback
//!   u = sat_U(−k₁·x − k₂·v). The gains are critically damped, k₁ = ω², k₂ = 2ω (closed
//!   loop (s + ω)²), with ω the largest bandwidth for which the linear law does not
//!   saturate anywhere in the ball: max over the ball of |k₁x + k₂v| = R·√(k₁² + k₂²) =
//!   R·ω·√(ω² + 4) = U, i.e. ω² = q²/(2 + √(4 + q²)) with q = U/R (the stable root of
//!   ω⁴ + 4ω² − q² = 0). The two laws cannot be continuous at the hand-over: outside the
//!   ball |u| = U everywhere, while a linear law reaches |u| = U at only two points of the
//!   circle. The saturation still matters under noise (a measurement outside the ball
//!   after the hand-over) and is globally stabilising for the double integrator. The
//!   sampled linear loop wants ω·h ≲ 0.5.
//! * **`fhan`** — Han's discrete-time time-optimal synthesis function fhan(x, v, r, h₀)
//!   (Han Jingqing, *From PID to active disturbance rejection control*, IEEE TIE 56(3),
//!   2009) with r = U:
//!
//!   ```text
//!   d = r·h₀,  d₀ = h₀·d,  y = x + h₀·v,  a₀ = √(d² + 8r|y|)
//!   a = v + (a₀ − d)/2·sign(y)   if |y| > d₀,   else  a = v + y/h₀
//!   fhan = −r·sign(a)            if |a| > d,    else  fhan = −r·a/d
//!   ```
//!
//!   It is the time-optimal law of the *Euler* double integrator x⁺ = x + h₀v,
//!   v⁺ = v + h₀u: bang-bang far away, linear near the origin, where it is the PD law
//!   u = −x/h₀² − 2v/h₀ (critically damped, ω = 1/h₀). We take h₀ = 2·`sample_period`
//!   ([`FHAN_STEP_FACTOR`]), not h₀ = h: the plant here is the exact zero-order-hold
//!   plant x⁺ = x + hv + h²u/2, on which ω·h = 1 gives the closed-loop eigenvalues
//!   {1/2, −1}, a mode that never decays and flips u every sample (it chatters). With
//!   h₀ = 2h (ω·h = 1/2) they are ≈ {0.70, 0.18}, real and positive: no chattering,
//!   about h of extra time. Han's own "filter factor" h₀ ≥ h is this choice.
//! * **`open_loop`** — the ideal schedule of [`solve`](crate::control::solve) played
//!   blind: the first control until t_switch, the second until t_final, then 0. It is
//!   evaluated in continuous time, not through the zero-order hold: the simulator
//!   splits the steps at t_switch and t_final, so the schedule is honoured exactly for
//!   every sample period.
//!
//! Every feedback law returns a value in [−U, U].

use crate::control::Arcs;
use crate::control::double::Solution;

/// h₀ / sample_period for `fhan`; see the module documentation.
pub const FHAN_STEP_FACTOR: f64 = 2.0;

/// Which controller drives the plant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Controller {
    OpenLoop,
    SwitchingCurve,
    BoundaryLayer,
    Hybrid,
    Fhan,
}

impl Controller {
    /// Every controller, in the order the API documents them.
    pub const ALL: [Controller; 5] = [
        Controller::OpenLoop,
        Controller::SwitchingCurve,
        Controller::BoundaryLayer,
        Controller::Hybrid,
        Controller::Fhan,
    ];

    /// The name the API uses.
    pub const fn name(self) -> &'static str {
        match self {
            Controller::OpenLoop => "open_loop",
            Controller::SwitchingCurve => "switching_curve",
            Controller::BoundaryLayer => "boundary_layer",
            Controller::Hybrid => "hybrid",
            Controller::Fhan => "fhan",
        }
    }

    /// The controller with this API name, if any.
    pub fn from_name(name: &str) -> Option<Controller> {
        Controller::ALL
            .into_iter()
            .find(|controller| controller.name() == name)
    }
}

/// The open-loop schedule: (control, until when) pieces from t = 0, then 0 forever.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Schedule {
    pieces: Vec<(f64, f64)>,
}

impl Schedule {
    pub(super) fn from_solution(solution: &Solution) -> Schedule {
        Schedule {
            pieces: solution
                .arcs()
                .iter()
                .map(|arc| (arc.u, arc.t_end))
                .collect(),
        }
    }

    /// The control commanded from `t` on and the instant it next changes.
    pub(super) fn at(&self, t: f64) -> (f64, f64) {
        self.pieces
            .iter()
            .find(|&&(_, end)| t < end)
            .copied()
            .unwrap_or((0.0, f64::INFINITY))
    }
}

/// A sampled feedback law with its internal state.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Feedback {
    SwitchingCurve {
        u_max: f64,
    },
    BoundaryLayer {
        u_max: f64,
        width: f64,
    },
    Hybrid {
        u_max: f64,
        radius: f64,
        k1: f64,
        k2: f64,
        handed_over: bool,
    },
    Fhan {
        r: f64,
        h: f64,
    },
}

/// sign with sign(0) = 0 (unlike `f64::signum`, which gives ±1 for ±0).
pub(super) fn sign(value: f64) -> f64 {
    if value > 0.0 {
        1.0
    } else if value < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// σ = x + v|v|/(2U), ordered so that v² cannot overflow before the division.
fn switching_function(x: f64, v: f64, u_max: f64) -> f64 {
    x + v * (v.abs() / (2.0 * u_max))
}

fn switching_law(x: f64, v: f64, u_max: f64) -> f64 {
    let sigma = switching_function(x, v, u_max);
    if sigma != 0.0 {
        -u_max * sign(sigma)
    } else {
        -u_max * sign(v)
    }
}

/// Critically damped gains (k₁, k₂) that reach |u| = `u_max` exactly on the circle of
/// `radius`; see the module documentation.
pub(super) fn handover_gains(u_max: f64, radius: f64) -> (f64, f64) {
    let q = u_max / radius;
    let omega_sq = q * (q / (2.0 + q.hypot(2.0)));
    (omega_sq, 2.0 * omega_sq.sqrt())
}

impl Feedback {
    pub(super) fn new(
        controller: Controller,
        u_max: f64,
        width: f64,
        radius: f64,
        h: f64,
    ) -> Option<Feedback> {
        Some(match controller {
            Controller::OpenLoop => return None,
            Controller::SwitchingCurve => Feedback::SwitchingCurve { u_max },
            Controller::BoundaryLayer => Feedback::BoundaryLayer { u_max, width },
            Controller::Hybrid => {
                let (k1, k2) = handover_gains(u_max, radius);
                Feedback::Hybrid {
                    u_max,
                    radius,
                    k1,
                    k2,
                    handed_over: false,
                }
            }
            Controller::Fhan => Feedback::Fhan {
                r: u_max,
                h: FHAN_STEP_FACTOR * h,
            },
        })
    }

    /// The command for the measured state (x, v).
    pub(super) fn command(&mut self, x: f64, v: f64) -> f64 {
        match self {
            Feedback::SwitchingCurve { u_max } => switching_law(x, v, *u_max),
            Feedback::BoundaryLayer { u_max, width } => {
                let damping = 2.0 * (*width / *u_max).sqrt();
                let sigma = switching_function(x, v, *u_max) + damping * v;
                -*u_max * (sigma / *width).clamp(-1.0, 1.0)
            }
            Feedback::Hybrid {
                u_max,
                radius,
                k1,
                k2,
                handed_over,
            } => {
                if !*handed_over && x.hypot(v) <= *radius {
                    *handed_over = true;
                }
                if *handed_over {
                    (-*k1 * x - *k2 * v).clamp(-*u_max, *u_max)
                } else {
                    switching_law(x, v, *u_max)
                }
            }
            Feedback::Fhan { r, h } => fhan(x, v, *r, *h),
        }
    }
}

/// Han's fhan(x₁, x₂, r, h); see the module documentation. |fhan| ≤ r.
pub(super) fn fhan(x1: f64, x2: f64, r: f64, h: f64) -> f64 {
    let d = r * h;
    let d0 = h * d;
    let y = x1 + h * x2;
    let a = if y.abs() > d0 {
        let a0 = (d * d + 8.0 * r * y.abs()).sqrt();
        x2 + 0.5 * (a0 - d) * sign(y)
    } else {
        x2 + y / h
    };
    if a.abs() > d {
        -r * sign(a)
    } else {
        (-r * (a / d)).clamp(-r, r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_controller_name_round_trips() {
        for controller in Controller::ALL {
            assert_eq!(Controller::from_name(controller.name()), Some(controller));
        }
        assert_eq!(Controller::from_name("pid"), None);
    }

    #[test]
    fn the_switching_law_brakes_on_the_curve_and_rests_at_the_origin() {
        // (1/2, −1) is on the curve for U = 1: brake with +1.
        assert_eq!(switching_law(0.5, -1.0, 1.0), 1.0);
        assert_eq!(switching_law(1.0, 0.0, 1.0), -1.0);
        assert_eq!(switching_law(0.0, 0.0, 1.0), 0.0);
    }

    #[test]
    fn handover_gains_saturate_exactly_on_the_circle() {
        for (u_max, radius) in [(1.0, 0.1), (3.0, 2.0), (1000.0, 1e-6), (1e-3, 1000.0)] {
            let (k1, k2) = handover_gains(u_max, radius);
            assert!(
                (k2 * k2 - 4.0 * k1).abs() <= 1e-12 * k1,
                "critically damped"
            );
            let peak = radius * k1.hypot(k2);
            assert!((peak - u_max).abs() <= 1e-12 * u_max, "{peak} vs {u_max}");
        }
    }

    #[test]
    fn fhan_is_bang_bang_far_away_and_linear_near_the_origin() {
        assert_eq!(fhan(10.0, 0.0, 1.0, 0.01), -1.0);
        assert_eq!(fhan(-10.0, 0.0, 1.0, 0.01), 1.0);
        assert_eq!(fhan(0.0, 0.0, 1.0, 0.01), 0.0);
        // Near the origin fhan is the PD law u = −x/h² − 2v/h (critically damped,
        // ω = 1/h): at x = 2e-5, v = 0, h = 0.01 that is −2e-5/1e-4 = −0.2.
        let (x, v, r, h) = (2e-5, 0.0, 1.0, 0.01);
        let expected = -0.2;
        assert!((fhan(x, v, r, h) - expected).abs() < 1e-12);
    }
}
