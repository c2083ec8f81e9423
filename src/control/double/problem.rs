//! The problem: a start state, a target state, the control bounds and optional velocity
//! limits, each valid by construction.

use crate::control::numeric::checks::{finite, negative, positive};
use crate::control::problem::ProblemParameter;

/// A point of the phase plane: position `x` and velocity `v`, both finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhaseState {
    x: f64,
    v: f64,
}

/// The control bounds u_min ≤ u ≤ u_max, with u_min < 0 < u_max, both finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlBounds {
    u_min: f64,
    u_max: f64,
}

/// The velocity limits v_min ≤ v ≤ v_max, with v_min < 0 < v_max, both finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityLimits {
    v_min: f64,
    v_max: f64,
}

/// A time-optimal control problem for the double integrator ẍ = u,
/// u_min ≤ u ≤ u_max, optionally v_min ≤ v ≤ v_max: drive the state from `start` to
/// `target` in minimum time.
///
/// A `Problem` can only be built from parts that are each valid by construction, and
/// [`Problem::general`] also checks that the target velocity is within the limits, so a
/// solver can rely on all of it. A start velocity outside the limits is allowed: the
/// solution brakes back to the limit first.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Problem {
    start: PhaseState,
    target: PhaseState,
    bounds: ControlBounds,
    limits: Option<VelocityLimits>,
}

/// The fields of a [`Problem`], used to name which one an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parameter {
    X0,
    V0,
    UMax,
    UMin,
    XTarget,
    VTarget,
    VMax,
    VMin,
}

impl ProblemParameter for Parameter {
    fn name(self) -> &'static str {
        match self {
            Parameter::X0 => "x0",
            Parameter::V0 => "v0",
            Parameter::UMax => "u_max",
            Parameter::UMin => "u_min",
            Parameter::XTarget => "x_target",
            Parameter::VTarget => "v_target",
            Parameter::VMax => "v_max",
            Parameter::VMin => "v_min",
        }
    }
}

/// Why a part of a [`Problem`] could not be built: which field, and the rule it broke.
pub type ProblemError = crate::control::problem::ProblemError<Parameter>;

impl PhaseState {
    /// A start state: `x` and `v` must be finite (reported as `x0`, `v0`).
    pub fn start(x: f64, v: f64) -> Result<PhaseState, ProblemError> {
        Ok(PhaseState {
            x: finite(Parameter::X0, x)?,
            v: finite(Parameter::V0, v)?,
        })
    }

    /// A target state: `x` and `v` must be finite (reported as `x_target`, `v_target`).
    pub fn target(x: f64, v: f64) -> Result<PhaseState, ProblemError> {
        Ok(PhaseState {
            x: finite(Parameter::XTarget, x)?,
            v: finite(Parameter::VTarget, v)?,
        })
    }

    /// The origin at rest.
    pub const ORIGIN: PhaseState = PhaseState { x: 0.0, v: 0.0 };

    pub fn x(&self) -> f64 {
        self.x
    }

    pub fn v(&self) -> f64 {
        self.v
    }
}

impl ControlBounds {
    /// u_min < 0 < u_max, both finite.
    pub fn new(u_min: f64, u_max: f64) -> Result<ControlBounds, ProblemError> {
        let u_max = positive(Parameter::UMax, u_max)?;
        let u_min = negative(Parameter::UMin, u_min)?;
        Ok(ControlBounds { u_min, u_max })
    }

    /// The symmetric bounds −u_max ≤ u ≤ u_max.
    pub fn symmetric(u_max: f64) -> Result<ControlBounds, ProblemError> {
        let u_max = positive(Parameter::UMax, u_max)?;
        Ok(ControlBounds {
            u_min: -u_max,
            u_max,
        })
    }

    pub fn u_min(&self) -> f64 {
        self.u_min
    }

    pub fn u_max(&self) -> f64 {
        self.u_max
    }

    pub fn is_symmetric(&self) -> bool {
        self.u_min == -self.u_max
    }
}

impl VelocityLimits {
    /// v_min < 0 < v_max, both finite.
    pub fn new(v_min: f64, v_max: f64) -> Result<VelocityLimits, ProblemError> {
        let v_max = positive(Parameter::VMax, v_max)?;
        let v_min = negative(Parameter::VMin, v_min)?;
        Ok(VelocityLimits { v_min, v_max })
    }

    pub fn v_min(&self) -> f64 {
        self.v_min
    }

    pub fn v_max(&self) -> f64 {
        self.v_max
    }

    /// Whether `v` is within [v_min, v_max].
    pub fn contains(&self, v: f64) -> bool {
        self.v_min <= v && v <= self.v_max
    }
}

impl Problem {
    /// The textbook problem: from (`x0`, `v0`) to rest at the origin under
    /// |u| ≤ `u_max`, with no velocity limit. Rejects non-finite numbers and a bound
    /// that is not strictly positive.
    ///
    /// ```
    /// use bangbang::control::Problem;
    /// assert!(Problem::new(8.0, 2.0, 3.0).is_ok());
    /// assert!(Problem::new(8.0, 2.0, 0.0).is_err());
    /// assert!(Problem::new(f64::NAN, 2.0, 3.0).is_err());
    /// ```
    pub fn new(x0: f64, v0: f64, u_max: f64) -> Result<Problem, ProblemError> {
        let start = PhaseState::start(x0, v0)?;
        Problem::general(
            start,
            PhaseState::ORIGIN,
            ControlBounds::symmetric(u_max)?,
            None,
        )
    }

    /// The general problem. The target velocity must be within the limits (when there
    /// are limits); the start velocity may be outside them.
    ///
    /// ```
    /// use bangbang::control::{ControlBounds, PhaseState, Problem, VelocityLimits};
    /// let start = PhaseState::start(0.0, 0.0)?;
    /// let target = PhaseState::target(10.0, 0.0)?;
    /// let bounds = ControlBounds::new(-1.0, 2.0)?;
    /// let limits = VelocityLimits::new(-1.5, 1.5)?;
    /// assert!(Problem::general(start, target, bounds, Some(limits)).is_ok());
    /// let too_fast = PhaseState::target(10.0, 2.0)?;
    /// assert!(Problem::general(start, too_fast, bounds, Some(limits)).is_err());
    /// # Ok::<(), bangbang::control::ProblemError>(())
    /// ```
    pub fn general(
        start: PhaseState,
        target: PhaseState,
        bounds: ControlBounds,
        limits: Option<VelocityLimits>,
    ) -> Result<Problem, ProblemError> {
        if let Some(limits) = limits
            && !limits.contains(target.v)
        {
            let (value, v_min, v_max) = (target.v, limits.v_min, limits.v_max);
            return Err(ProblemError::Rule {
                field: Parameter::VTarget,
                value,
                message: format!(
                    "v_target must be within the velocity limits [v_min, v_max] = [{v_min}, {v_max}] (got {value})"
                ),
            });
        }
        Ok(Problem {
            start,
            target,
            bounds,
            limits,
        })
    }

    pub fn start(&self) -> PhaseState {
        self.start
    }

    /// The same problem from another start (the target, bounds and limits are already
    /// checked, and any finite start is allowed).
    pub fn with_start(&self, start: PhaseState) -> Problem {
        Problem { start, ..*self }
    }

    pub fn target(&self) -> PhaseState {
        self.target
    }

    pub fn bounds(&self) -> ControlBounds {
        self.bounds
    }

    pub fn limits(&self) -> Option<VelocityLimits> {
        self.limits
    }

    /// Initial position.
    pub fn x0(&self) -> f64 {
        self.start.x
    }

    /// Initial velocity.
    pub fn v0(&self) -> f64 {
        self.start.v
    }

    /// Upper control bound.
    pub fn u_max(&self) -> f64 {
        self.bounds.u_max
    }

    /// Lower control bound (negative).
    pub fn u_min(&self) -> f64 {
        self.bounds.u_min
    }

    /// Whether this is the textbook problem: rest at the origin, symmetric bounds, no
    /// velocity limit.
    pub fn is_classic(&self) -> bool {
        self.target == PhaseState::ORIGIN && self.bounds.is_symmetric() && self.limits.is_none()
    }
}
