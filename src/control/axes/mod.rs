//! Many axes at once: each axis a double integrator (second order) or a jerk-limited
//! triple integrator (third order), timed together.
//!
//! Each axis alone has a least time and, in second order with moving ends, spans of
//! longer times in which it cannot arrive at all (`blocked`, see [the second-order
//! axis](mod@second)). Synchronizing:
//!
//! * **time**: every axis arrives at the least time T that is at least every axis's own
//!   least time and inside no axis's blocked span. Each axis then takes the profile
//!   that arrives at exactly T: in second order, full-effort changes to a cruise
//!   velocity and back; in third order (rest to rest), its own fastest move slowed down
//!   in time.
//! * **phase**: the axes follow one profile along the straight line from start to
//!   target, each scaled by its component of the line's direction, so their profiles are
//!   proportional. That needs the start and target velocities along the line (rest to
//!   rest always is); the line is then a one-axis problem whose every limit is the
//!   tightest of the axes' limits scaled to it. Otherwise time synchronization is used,
//!   and the solution says why.
//! * **none**: every axis in its own least time.
//!
//! A given duration replaces T when every axis (or the line) can arrive then.

mod problem;
mod second;
mod solution;
mod sync;
mod third;

pub use problem::{
    AxesError, Axis, AxisInput, MAX_AXES, Order, Parameter, Problem, Synchronization,
};
pub use second::Blocked;
pub use solution::{ArcList, AxisSolution, Solution, Trajectory};
pub use sync::solve;
