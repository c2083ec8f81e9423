//! The control core: one folder per model, and the numerics they share.
//!
//! Nothing here knows about HTTP. [`double`] is the double integrator ẍ = u: a
//! [`Problem`] valid by construction, [`solve()`] returning the closed-form [`Solution`]
//! as a list of constant-control arcs, [`time_to_go`], the time-to-go [`double::field`]
//! with its exact isochrones, and [`double::compare`], which puts the minimum-fuel and
//! minimum-energy schedules beside the time-optimal one at a chosen duration. [`jerk`] is
//! the jerk-limited problem (the triple integrator), in the same style; [`simulate`] runs
//! the closed loop on a plant that is not the model. [`oscillator`] is the harmonic
//! oscillator, where a second-order system needs many switches, and [`crane`] the
//! swing-free crane (a trolley with a pendulum load). Every model's solution is a list
//! of [`arc::Arc`]s over its own state, read through the one [`Arcs`] interface (the
//! final time, the switches, the state at any time, [`arc::Samples`]), and every
//! model's problem is refused with the one [`problem::ProblemError`]. `numeric` holds
//! the numerics the models share: double-double arithmetic, power-of-two units, the
//! sampler and the checks that make a value valid.
//!
//! The double integrator's types are also re-exported here, as the crate's first model.

pub mod arc;
pub mod axes;
pub mod certificate;
pub mod crane;
pub mod double;
pub mod jerk;
pub(crate) mod numeric;
pub mod oscillator;
pub mod problem;
pub mod simulate;

pub use arc::{Arcs, ModelState, Sample};
pub use problem::ProblemParameter;

pub use double::{
    Arc, Case, ControlBounds, CurvePoints, MAX_ARCS, Parameter, PathBox, PhaseState, Piece,
    Problem, ProblemError, Samples, Solution, SolveError, State, Switch, VelocityLimits, solve,
    time_to_go,
};
