//! # bangbang
//!
//! The time-optimal (bang-bang) control of the double integrator ẍ = u, |u| ≤ u_max,
//! that drives a state (x0, v0) to the origin in minimum time, computed exactly and
//! served as a JSON API with an interactive page.
//!
//! A tour of the crate:
//!
//! * [`control`] — the pure core: [`control::Problem`] (valid by construction),
//!   [`control::solve()`] (closed form, documented formulas and degenerate cases) and
//!   sampling. No HTTP in it. [`control::jerk`] is the same for jerk-limited motion (the
//!   triple integrator).
//! * [`http`] — the axum application: parameter parsing, the `/solve` and `/trajectory`
//!   handlers, RFC 9457 errors, the OpenAPI document, the embedded static page.
//! * [`server`] — binding, serving and graceful shutdown, shared by `main` and tests.
//!
//! ```
//! use bangbang::control::{solve, Problem};
//!
//! let problem = Problem::new(8.0, 2.0, 3.0)?;
//! let solution = solve(&problem)?;
//! let switch = solution.switch().expect("this state is above the curve");
//! assert!((switch.t - 2.36634).abs() < 1e-5);
//! assert!((solution.t_final() - 4.06601).abs() < 1e-5);
//! assert_eq!((solution.first_control(), solution.second_control()), (Some(-3.0), Some(3.0)));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod control;
pub mod http;
pub mod server;
