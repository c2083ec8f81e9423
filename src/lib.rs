//! # bangbang
//!
//! The time-optimal control of the double integrator ẍ = u, u_min ≤ u ≤ u_max,
//! optionally v_min ≤ v ≤ v_max, that drives a state (x0, v0) to a target state in
//! minimum time — bang-bang, or bang-coast-bang at a velocity limit — computed exactly
//! and served as a JSON API with an interactive page.
//!
//! A tour of the crate:
//!
//! * [`control`] — the pure core, no HTTP in it, a folder per model:
//!   [`control::double`] is the double integrator — [`control::Problem`] (start, target,
//!   bounds and limits, each valid by construction), [`control::solve()`] (closed forms,
//!   documented formulas and degenerate cases; the textbook case in `solve`, the general
//!   one in `general`), a [`control::Solution`] that is its list of arcs, its sampling,
//!   the time-to-go field and [`control::double::compare`], which sets the other
//!   criteria (minimum fuel, minimum energy) beside the time-optimal schedule at a
//!   chosen duration; [`control::jerk`] is the same for jerk-limited motion (the triple
//!   integrator); [`control::oscillator`] the harmonic oscillator (many switches) and
//!   [`control::crane`] the swing-free crane (three); [`control::simulate`] runs the
//!   closed loop on a plant unlike the model. [`control::certificate`] is the maximum
//!   principle's proof that an answer is optimal: every model's `Solution::certificate`
//!   gives the costate λ(0). The numerics the models share live in `control/numeric/`.
//!   A new model is a folder beside these.
//! * [`figure`] — a chart of a solution as an SVG of exact Bézier pieces, and as a PNG.
//! * [`http`] — the axum application, split by role: [`http::models`] (the registry of
//!   models, and a folder per model beside the double integrator: its parameters,
//!   endpoints and charts), [`http::endpoints`] (a file per other operation family; a
//!   new endpoint goes there), [`http::middleware`] (the layers
//!   every response passes through) and [`http::contract`] (the parameter table, every
//!   parameter stated once; strict parsing behind typed extractors; RFC 9457 errors; the
//!   JSON writer and the OpenAPI document). [`http::app`] composes them.
//! * [`server`] — binding, serving and graceful shutdown, shared by `main` and tests.
//!
//! ```
//! use bangbang::control::{Arcs, ControlBounds, PhaseState, Problem, VelocityLimits, solve};
//!
//! // The textbook problem: from (8, 2) to rest at the origin under |u| ≤ 3.
//! let solution = solve(&Problem::new(8.0, 2.0, 3.0)?)?;
//! let switch = solution.switch().expect("this state is above the curve");
//! assert!((switch.t - 2.36634).abs() < 1e-5);
//! assert!((solution.t_final() - 4.06601).abs() < 1e-5);
//! assert_eq!((solution.first_control(), solution.second_control()), (Some(-3.0), Some(3.0)));
//!
//! // Its certificate: σ(t) = λv(0) − λx·t is zero at the switch, and H(0) = 0.
//! use bangbang::control::certificate::Costate;
//! let [lambda_x, lambda_v] = solution.certificate()?.initial();
//! assert!((lambda_v - lambda_x * switch.t).abs() < 1e-12);
//! assert!((1.0 + lambda_x * 2.0 + lambda_v * -3.0).abs() < 1e-12);
//!
//! // A lift: 10 m up from rest to rest, |u| ≤ 1 m/s², at most 2 m/s: a trapezoid.
//! let lift = Problem::general(
//!     PhaseState::start(0.0, 0.0)?,
//!     PhaseState::target(10.0, 0.0)?,
//!     ControlBounds::new(-1.0, 1.0)?,
//!     Some(VelocityLimits::new(-2.0, 2.0)?),
//! )?;
//! let trapezoid = solve(&lift)?;
//! assert_eq!(trapezoid.profile(), "bang_coast_bang");
//! assert_eq!(trapezoid.t_final(), 7.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod control;
pub mod figure;
pub mod http;
pub mod server;
