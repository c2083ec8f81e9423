//! The simulation's parameters, their defaults and ranges, and the validated
//! [`SimConfig`] built from them.

use super::controller::{Controller, Schedule};
use crate::control::Arcs;
use crate::control::double::{Problem, ProblemError, SolveError, solve};
use std::fmt;

/// The most integration steps, duration / sample_period, one simulation may take, so
/// that the longest run without friction stays short.
pub const MAX_STEPS: u64 = 2_000_000;

/// The step limit when the plant has viscous or Coulomb friction. Each step then
/// evaluates exponentials and may hold several stop/stick events, many times the work
/// of a frictionless step, so the limit is lower to keep the worst request (every
/// friction event at every step) short.
pub const MAX_STEPS_WITH_FRICTION: u64 = 250_000;

/// The most output points.
pub const MAX_SAMPLES: usize = 10_000;

/// The longest simulated time, and the cap of the default duration.
pub const MAX_DURATION: f64 = 60.0;

/// A parameter of the simulation, to name which one an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Param {
    X0,
    V0,
    UMax,
    XTarget,
    Controller,
    SamplePeriod,
    Gain,
    Disturbance,
    Viscous,
    Coulomb,
    Delay,
    NoiseStd,
    Seed,
    RateLimit,
    Duration,
    Tolerance,
    Samples,
    Width,
    HandoverRadius,
}

/// An inclusive range [min, max].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub min: f64,
    pub max: f64,
}

impl Param {
    /// Every parameter, in the order the API documents them.
    pub const ALL: [Param; 19] = [
        Param::X0,
        Param::V0,
        Param::UMax,
        Param::XTarget,
        Param::Controller,
        Param::SamplePeriod,
        Param::Gain,
        Param::Disturbance,
        Param::Viscous,
        Param::Coulomb,
        Param::Delay,
        Param::NoiseStd,
        Param::Seed,
        Param::RateLimit,
        Param::Duration,
        Param::Tolerance,
        Param::Samples,
        Param::Width,
        Param::HandoverRadius,
    ];

    /// The parameter name as the API spells it.
    pub const fn name(self) -> &'static str {
        match self {
            Param::X0 => "x0",
            Param::V0 => "v0",
            Param::UMax => "u_max",
            Param::XTarget => "x_target",
            Param::Controller => "controller",
            Param::SamplePeriod => "sample_period",
            Param::Gain => "gain",
            Param::Disturbance => "disturbance",
            Param::Viscous => "viscous",
            Param::Coulomb => "coulomb",
            Param::Delay => "delay",
            Param::NoiseStd => "noise_std",
            Param::Seed => "seed",
            Param::RateLimit => "rate_limit",
            Param::Duration => "duration",
            Param::Tolerance => "tolerance",
            Param::Samples => "samples",
            Param::Width => "width",
            Param::HandoverRadius => "handover_radius",
        }
    }

    /// The allowed values of a numeric parameter (`None` for `controller`). `seed` takes
    /// the integers up to 2⁵³ − 1, the ones every JSON reader represents exactly;
    /// `samples` takes integers.
    pub const fn range(self) -> Option<Range> {
        let (min, max) = match self {
            Param::X0 | Param::V0 | Param::XTarget => (-1e3, 1e3),
            Param::UMax => (1e-3, 1e3),
            Param::Controller => return None,
            Param::SamplePeriod => (1e-5, 1.0),
            Param::Gain => (0.0, 10.0),
            Param::Disturbance => (-1e3, 1e3),
            Param::Viscous | Param::Coulomb => (0.0, 1e3),
            Param::Delay => (0.0, 1.0),
            Param::NoiseStd => (0.0, 1e3),
            Param::Seed => (0.0, MAX_SEED as f64),
            Param::RateLimit => (1e-3, 1e9),
            Param::Duration => (1e-3, MAX_DURATION),
            Param::Tolerance => (1e-6, 1e3),
            Param::Samples => (2.0, MAX_SAMPLES as f64),
            Param::Width | Param::HandoverRadius => (1e-6, 1e3),
        };
        Some(Range { min, max })
    }
}

/// The largest seed: 2⁵³ − 1.
pub const MAX_SEED: u64 = (1 << 53) - 1;

/// Why a simulation could not be configured: which parameter, and the rule it broke.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SimError {
    /// The parameter is NaN or infinite.
    NotFinite { param: Param, value: f64 },
    /// The parameter is outside its documented range.
    OutOfRange {
        param: Param,
        value: f64,
        range: Range,
    },
    /// duration / sample_period exceeds the step limit ([`MAX_STEPS`], or
    /// [`MAX_STEPS_WITH_FRICTION`] with friction).
    TooManySteps { steps: f64, limit: u64 },
    /// The ideal schedule cannot be represented (unreachable within the ranges).
    Solve(SolveError),
}

impl SimError {
    /// The parameter the error is about (`sample_period` for too many steps).
    pub fn param(&self) -> Param {
        match self {
            SimError::NotFinite { param, .. } | SimError::OutOfRange { param, .. } => *param,
            SimError::TooManySteps { .. } => Param::SamplePeriod,
            SimError::Solve(_) => Param::X0,
        }
    }
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::NotFinite { param, value } => {
                write!(f, "{} must be a finite number (got {value})", param.name())
            }
            SimError::OutOfRange {
                param,
                value,
                range,
            } => write!(
                f,
                "{} must be between {} and {} (got {value})",
                param.name(),
                range.min,
                range.max
            ),
            SimError::TooManySteps { steps, limit } => write!(
                f,
                "sample_period is too small for the duration: duration / sample_period must \
                 not exceed {limit} steps ({MAX_STEPS} without friction, \
                 {MAX_STEPS_WITH_FRICTION} with viscous or coulomb friction; got {steps})"
            ),
            SimError::Solve(error) => error.fmt(f),
        }
    }
}

impl std::error::Error for SimError {}

impl From<ProblemError> for SimError {
    /// The simulation builds only the textbook problem, so only x0, v0 and u_max can
    /// be at fault.
    fn from(error: ProblemError) -> SimError {
        let param = match error.field() {
            crate::control::double::Parameter::X0 => Param::X0,
            crate::control::double::Parameter::V0 => Param::V0,
            _ => Param::UMax,
        };
        let value = error.value();
        match error {
            ProblemError::NotFinite { .. } => SimError::NotFinite { param, value },
            ProblemError::NotPositive { .. }
            | ProblemError::NotNegative { .. }
            | ProblemError::Rule { .. } => SimError::OutOfRange {
                param,
                value,
                range: param.range().unwrap_or(Range {
                    min: 0.0,
                    max: f64::MAX,
                }),
            },
        }
    }
}

/// Everything a simulation can be told, with public fields. [`Settings::new`] fills in
/// the defaults, which reproduce the ideal plant; [`SimConfig::new`] checks every field
/// against [`Param::range`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Initial position (m).
    pub x0: f64,
    /// Initial velocity (m/s).
    pub v0: f64,
    /// The actuator bound the controller assumes: commands lie in [−u_max, u_max] (m/s²).
    pub u_max: f64,
    /// Target position (m): the plant is translation-invariant, so the run is the one
    /// from (x0 − x_target, v0) to the origin, shifted by x_target. Default 0.
    pub x_target: f64,
    /// Default [`Controller::SwitchingCurve`].
    pub controller: Controller,
    /// Controller sampling period h (s); default 0.001.
    pub sample_period: f64,
    /// Actual / assumed authority: the plant sees gain·u. Default 1.
    pub gain: f64,
    /// Constant acceleration added to the plant (m/s²). Default 0.
    pub disturbance: f64,
    /// Viscous friction coefficient c in −c·v (1/s). Default 0.
    pub viscous: f64,
    /// Coulomb friction μ in −μ·sign(v), also the static friction (m/s²). Default 0.
    pub coulomb: f64,
    /// Measurement delay (s), rounded to whole sample periods. Default 0.
    pub delay: f64,
    /// Standard deviation of the Gaussian noise added to measured x and v. Default 0.
    pub noise_std: f64,
    /// Seed of the noise. Default 0.
    pub seed: u64,
    /// Largest |du/dt| of the applied control (m/s³); `None` (default) for no limit.
    pub rate_limit: Option<f64>,
    /// Simulated time (s); `None` (default) for min(2·t_final + 2, 60).
    pub duration: Option<f64>,
    /// Radius of the goal region √(x² + v²) ≤ tolerance. Default 0.01.
    pub tolerance: f64,
    /// Output points, evenly spaced over the duration, both ends included. Default 1000.
    pub samples: usize,
    /// Boundary-layer width w in σ units (m), for `boundary_layer`. Default 0.05.
    pub width: f64,
    /// Hand-over radius R, for `hybrid`. Default 0.1.
    pub handover_radius: f64,
}

impl Settings {
    /// The plain numeric settings with their parameters: everything but the start,
    /// `controller`, `seed`, `samples` and the optional `rate_limit` and `duration`.
    pub fn numeric_fields_mut(&mut self) -> [(Param, &mut f64); 10] {
        [
            (Param::SamplePeriod, &mut self.sample_period),
            (Param::Gain, &mut self.gain),
            (Param::Disturbance, &mut self.disturbance),
            (Param::Viscous, &mut self.viscous),
            (Param::Coulomb, &mut self.coulomb),
            (Param::Delay, &mut self.delay),
            (Param::NoiseStd, &mut self.noise_std),
            (Param::Tolerance, &mut self.tolerance),
            (Param::Width, &mut self.width),
            (Param::HandoverRadius, &mut self.handover_radius),
        ]
    }

    /// The ideal case for this start state and bound: every other field at its default.
    pub const fn new(x0: f64, v0: f64, u_max: f64) -> Settings {
        Settings {
            x0,
            v0,
            u_max,
            x_target: 0.0,
            controller: Controller::SwitchingCurve,
            sample_period: 1e-3,
            gain: 1.0,
            disturbance: 0.0,
            viscous: 0.0,
            coulomb: 0.0,
            delay: 0.0,
            noise_std: 0.0,
            seed: 0,
            rate_limit: None,
            duration: None,
            tolerance: 0.01,
            samples: 1000,
            width: 0.05,
            handover_radius: 0.1,
        }
    }
}

/// A simulation that can run: every parameter in range, the step count within
/// [`MAX_STEPS`], and the ideal solution computed.
#[derive(Debug, Clone, PartialEq)]
pub struct SimConfig {
    /// The settings as run: toward the origin, from x0 − x_target.
    pub(super) settings: Settings,
    /// The target position the run is shifted back by.
    pub(super) x_target: f64,
    pub(super) problem: Problem,
    pub(super) ideal_t_final: f64,
    /// The side of x the ideal final arc approaches the origin from (+1, −1, or 0 at
    /// the origin), taken from the solver's case so that a start on the curve is
    /// classified as the solver classifies it.
    pub(super) approach_side: f64,
    pub(super) schedule: Schedule,
    pub(super) duration: f64,
    pub(super) steps: u64,
    pub(super) delay_steps: u64,
}

fn check(param: Param, value: f64) -> Result<f64, SimError> {
    if !value.is_finite() {
        return Err(SimError::NotFinite { param, value });
    }
    match param.range() {
        Some(range) if !(range.min..=range.max).contains(&value) => Err(SimError::OutOfRange {
            param,
            value,
            range,
        }),
        _ => Ok(value),
    }
}

/// The number of steps of length `h` that cover `duration`: a ratio within 1e-9 of an
/// integer is taken as that integer (so 1 s at 1 ms is 1000 steps, not 1001), anything
/// else is rounded up and the last step is shorter.
fn step_count(duration: f64, h: f64) -> f64 {
    let ratio = duration / h;
    let nearest = ratio.round();
    let steps = if (ratio - nearest).abs() <= 1e-9 * ratio.max(1.0) {
        nearest
    } else {
        ratio.ceil()
    };
    steps.max(1.0)
}

impl SimConfig {
    /// Checks every parameter against its range (see [`Param::range`]), solves the
    /// ideal problem, fixes the duration and checks the step count.
    ///
    /// ```
    /// use bangbang::control::simulate::{Param, SimConfig, Settings};
    /// assert!(SimConfig::new(Settings::new(1.0, 0.0, 1.0)).is_ok());
    /// let too_fast = Settings { sample_period: 0.0, ..Settings::new(1.0, 0.0, 1.0) };
    /// assert_eq!(SimConfig::new(too_fast).unwrap_err().param(), Param::SamplePeriod);
    /// ```
    pub fn new(settings: Settings) -> Result<SimConfig, SimError> {
        let s = &settings;
        for (param, value) in [
            (Param::X0, s.x0),
            (Param::XTarget, s.x_target),
            (Param::V0, s.v0),
            (Param::UMax, s.u_max),
            (Param::SamplePeriod, s.sample_period),
            (Param::Gain, s.gain),
            (Param::Disturbance, s.disturbance),
            (Param::Viscous, s.viscous),
            (Param::Coulomb, s.coulomb),
            (Param::Delay, s.delay),
            (Param::NoiseStd, s.noise_std),
            (Param::Tolerance, s.tolerance),
            (Param::Width, s.width),
            (Param::HandoverRadius, s.handover_radius),
            (Param::Samples, s.samples as f64),
            (Param::Seed, s.seed as f64),
        ] {
            check(param, value)?;
        }
        if s.seed > MAX_SEED {
            return Err(SimError::OutOfRange {
                param: Param::Seed,
                value: s.seed as f64,
                range: Range {
                    min: 0.0,
                    max: MAX_SEED as f64,
                },
            });
        }
        if let Some(rate_limit) = s.rate_limit {
            check(Param::RateLimit, rate_limit)?;
        }
        if let Some(duration) = s.duration {
            check(Param::Duration, duration)?;
        }

        let x_target = s.x_target;
        let mut settings = settings;
        settings.x0 -= x_target;
        settings.x_target = 0.0;
        let s = &settings;
        let problem = Problem::new(s.x0, s.v0, s.u_max)?;
        let solution = solve(&problem).map_err(SimError::Solve)?;
        let ideal_t_final = solution.t_final();
        let approach_side = match solution.case() {
            crate::control::double::Case::AboveCurve => 1.0,
            crate::control::double::Case::BelowCurve => -1.0,
            crate::control::double::Case::OnCurve => s.x0.signum(),
            crate::control::double::Case::Origin => 0.0,
        };
        let duration = s
            .duration
            .unwrap_or_else(|| (2.0 * ideal_t_final + 2.0).min(MAX_DURATION));
        let steps = step_count(duration, s.sample_period);
        let limit = if s.viscous > 0.0 || s.coulomb > 0.0 {
            MAX_STEPS_WITH_FRICTION
        } else {
            MAX_STEPS
        };
        if steps > limit as f64 {
            return Err(SimError::TooManySteps { steps, limit });
        }
        let steps = steps as u64;
        let delay_steps = ((s.delay / s.sample_period).round() as u64).min(steps);
        Ok(SimConfig {
            settings,
            x_target,
            problem,
            ideal_t_final,
            approach_side,
            schedule: Schedule::from_solution(&solution),
            duration,
            steps,
            delay_steps,
        })
    }

    /// The settings as run: toward the origin, from x0 − x_target (see
    /// [`SimConfig::x_target`]).
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The target position: the run is the one to the origin, shifted by it.
    pub fn x_target(&self) -> f64 {
        self.x_target
    }

    /// The simulated time: as given, or the default min(2·t_final + 2, 60).
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The number of integration steps (controller updates).
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The measurement delay in whole sample periods.
    pub fn delay_steps(&self) -> u64 {
        self.delay_steps
    }

    /// The minimum time of the ideal problem.
    pub fn ideal_t_final(&self) -> f64 {
        self.ideal_t_final
    }
}
