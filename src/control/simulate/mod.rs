//! A fixed-step closed-loop simulation of the real plant under a sampled controller.
//!
//! # The model
//!
//! ```text
//! ẍ = g·u + d − c·v − μ·sign(v)
//! ```
//!
//! with g = `gain` (actual / assumed authority), d = `disturbance`, c = `viscous`,
//! μ = `coulomb`; at v = 0 the mass sticks while |g·u + d| ≤ μ. Every `sample_period`
//! h the controller reads a measurement of the state and holds its command until the
//! next sample (zero-order hold). The measurement is the true state plus independent
//! Gaussian noise N(0, `noise_std`²) on x and on v, drawn from a SplitMix64 stream seeded
//! by `seed` (one pair per sample, so a seed fixes the run), and delayed by `delay`
//! rounded to whole sample periods D = round(delay/h): a ring buffer of the last D + 1
//! measurements hands the controller the one taken D samples earlier (the first one
//! while fewer exist). With a `rate_limit` R the applied control moves towards the
//! command at |du/dt| = R and starts from 0 at t = 0; without one it follows the command
//! at once.
//!
//! # Integration
//!
//! Between events the control is constant or a linear ramp, and the plant is
//! integrated exactly over each such piece (the formulas are in `plant.rs`): parabolas
//! with no friction, the closed form with φ-functions (stable `expm1` and Taylor forms)
//! under viscous friction, and under Coulomb friction the instant v reaches 0 is found
//! inside the piece, where the mass sticks or continues with the new sign. A step is
//! split at the end of a rate-limit ramp, at the output instants (so every output point
//! is the exact state at its time, not an interpolation), and for `open_loop` at
//! t_switch and t_final, which the schedule honours exactly whatever the sample period.
//! States below 1e-200 in magnitude are flushed to 0 (they would otherwise sink into
//! slow subnormal arithmetic). Steps are k·h for k < n and the last one ends at the duration exactly; a duration
//! within 1e-9 of a whole number of periods takes that number.
//!
//! # Metrics (on the full-resolution simulation)
//!
//! * `switches` — sign changes of the applied u: each change between strictly positive
//!   and strictly negative, zero being no sign (+, 0, − is one switch; +, 0, + none).
//!   Under a ramp, a pass through zero is one switch.
//! * `settle_time` — the first instant after which √(x² + v²) ≤ `tolerance` at every
//!   integration point (each step end and each split point) to the end; `None` if the
//!   final state is outside. Its resolution is one sample period.
//! * `overshoot` — the largest excursion past the origin on the far side from the one the
//!   ideal trajectory arrives from, max(0, max −s·x(t)) with s = sign(σ(x0, v0)) (the
//!   side of the switching curve the start is on, also the side of the final arc; the
//!   side of x0 on the curve; for a start at the origin max |x|). Zero for the ideal
//!   trajectory, even when it must cross the origin to brake. The turning points of x
//!   inside a piece are located exactly.
//! * `effort` — ∫|u| dt of the applied control, exact for constant and ramp pieces.
//! * `time_penalty` — settle_time − ideal_t_final. It can be slightly negative: the
//!   ideal trajectory itself enters the tolerance ball before t_final.
//!
//! # Bounds
//!
//! Within the ranges of [`Param::range`] the acceleration is at most
//! 10·1000 + 1000 + 1000 + 1000·v in magnitude, the velocity at most about 7·10⁵ and the
//! position about 2·10⁷ over 60 s, so every output is finite; nothing here panics.

mod config;
mod controller;
mod noise;
mod plant;

pub use config::{
    MAX_DURATION, MAX_SAMPLES, MAX_SEED, MAX_STEPS, MAX_STEPS_WITH_FRICTION, Param, Range,
    Settings, SimConfig, SimError,
};
pub use controller::{Controller, FHAN_STEP_FACTOR};

use crate::control::double::Samples;
use controller::Feedback;
use noise::Gaussian;
use plant::{Motion, PhiCache, Plant};

/// What the simulation measured, on its full resolution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metrics {
    /// Sign changes of the applied control.
    pub switches: u64,
    /// When the state entered the goal region for good; `None` if it never did.
    pub settle_time: Option<f64>,
    pub final_x: f64,
    pub final_v: f64,
    /// Largest excursion past the origin, ≥ 0.
    pub overshoot: f64,
    /// ∫|u| dt.
    pub effort: f64,
    /// Minimum time of the ideal problem.
    pub ideal_t_final: f64,
    /// settle_time − ideal_t_final.
    pub time_penalty: Option<f64>,
    /// The simulated time.
    pub duration: f64,
    /// Integration steps (controller updates).
    pub steps: u64,
    /// The measurement delay in sample periods.
    pub delay_steps: u64,
}

/// A finished simulation: the downsampled trajectory (`u[i]` is the control applied at
/// `t[i]`; at the last point, the one applied just before) and the metrics.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    pub samples: Samples,
    pub metrics: Metrics,
}

/// Runs the simulation. It cannot fail: a [`SimConfig`] is valid by construction.
///
/// ```
/// use bangbang::control::simulate::{Controller, SimConfig, Settings, simulate};
/// let settings = Settings {
///     controller: Controller::OpenLoop,
///     ..Settings::new(1.0, 0.0, 1.0)
/// };
/// let run = simulate(&SimConfig::new(settings)?);
/// // The ideal schedule (brake at t = 1, arrive at t = 2) lands on the origin.
/// assert!(run.metrics.final_x.abs() < 1e-12 && run.metrics.final_v.abs() < 1e-12);
/// assert_eq!(run.metrics.switches, 1);
/// # Ok::<(), bangbang::control::simulate::SimError>(())
/// ```
pub fn simulate(config: &SimConfig) -> Simulation {
    let mut run = Run::new(config);
    run.run_steps();
    let mut simulation = run.finish();
    // The run went to the origin from x0 − x_target; put it back where the target is.
    let offset = config.x_target;
    if offset != 0.0 {
        for x in &mut simulation.samples.state.x {
            *x += offset;
        }
        simulation.metrics.final_x += offset;
    }
    simulation
}

/// States smaller than this (m, m/s) are taken as exactly 0. A law that converges
/// geometrically (fhan, the linear hand-over) would otherwise leave the state in the
/// subnormal range, where arithmetic is about a hundred times slower, for the rest of
/// the run; nothing physical is that small.
const FLUSH_BELOW: f64 = 1e-200;

fn flush(value: f64) -> f64 {
    if value.abs() < FLUSH_BELOW {
        0.0
    } else {
        value
    }
}

/// The running simulation: plant, controller, and the metrics gathered so far.
struct Run<'a> {
    config: &'a SimConfig,
    plant: Plant,
    cache: PhiCache,
    t: f64,
    state: Motion,
    applied: f64,
    outputs: Samples,
    next_output: usize,
    switches: u64,
    last_sign: f64,
    settled_since: Option<f64>,
    approach_side: f64,
    overshoot: f64,
    effort: f64,
}

impl<'a> Run<'a> {
    fn new(config: &'a SimConfig) -> Run<'a> {
        let s = &config.settings;
        let samples = s.samples.max(2);
        let approach_side = config.approach_side;
        let mut run = Run {
            config,
            plant: Plant {
                gain: s.gain,
                disturbance: s.disturbance,
                viscous: s.viscous,
                coulomb: s.coulomb,
            },
            cache: PhiCache::new(),
            t: 0.0,
            state: Motion { x: s.x0, v: s.v0 },
            applied: 0.0,
            outputs: Samples::with_capacity(samples),
            next_output: 0,
            switches: 0,
            last_sign: 0.0,
            settled_since: None,
            approach_side,
            overshoot: 0.0,
            effort: 0.0,
        };
        run.check_settled();
        run.note_x(s.x0, s.x0);
        run
    }

    fn output_time(&self, i: usize) -> f64 {
        let last = self.config.settings.samples.max(2) - 1;
        if i >= last {
            self.config.duration
        } else {
            self.config.duration * (i as f64 / last as f64)
        }
    }

    fn step_time(&self, k: u64) -> f64 {
        if k >= self.config.steps {
            self.config.duration
        } else {
            k as f64 * self.config.settings.sample_period
        }
    }

    /// Every step: sample, command, hold.
    fn run_steps(&mut self) {
        let config = self.config;
        let s = &config.settings;
        let feedback = Feedback::new(
            s.controller,
            s.u_max,
            s.width,
            s.handover_radius,
            s.sample_period,
        );
        let Some(mut feedback) = feedback else {
            for k in 0..config.steps {
                let (mut t, end) = (self.step_time(k), self.step_time(k + 1));
                while t < end {
                    let (command, change) = config.schedule.at(t);
                    let until = change.min(end);
                    self.hold(command, until);
                    t = until;
                }
            }
            return;
        };

        let buffer_len = (config.delay_steps + 1) as usize;
        let mut measurements = vec![(s.x0, s.v0); buffer_len];
        let mut noise = Gaussian::new(s.seed);
        for k in 0..config.steps {
            let end = self.step_time(k + 1);
            let (mut x, mut v) = (self.state.x, self.state.v);
            if s.noise_std > 0.0 {
                let (nx, nv) = noise.pair();
                x += s.noise_std * nx;
                v += s.noise_std * nv;
            }
            let slot = (k % buffer_len as u64) as usize;
            measurements[slot] = (x, v);
            let read = if k >= config.delay_steps {
                ((k - config.delay_steps) % buffer_len as u64) as usize
            } else {
                0
            };
            let (x, v) = measurements[read];
            let command = feedback.command(x, v);
            self.hold(command, end);
        }
    }

    /// Holds `command` from the current time until `end`, recording the output points
    /// that fall in [t, end).
    fn hold(&mut self, command: f64, end: f64) {
        if self.config.settings.rate_limit.is_none() {
            self.applied = command;
        }
        loop {
            let output = self.output_time(self.next_output);
            if self.next_output + 1 >= self.config.settings.samples.max(2) || output >= end {
                break;
            }
            self.integrate(command, output);
            self.record();
            self.next_output += 1;
        }
        self.integrate(command, end);
    }

    fn record(&mut self) {
        self.outputs.t.push(self.t);
        self.outputs.state.x.push(self.state.x);
        self.outputs.state.v.push(self.state.v);
        self.outputs.u.push(self.applied);
    }

    /// Integrates from the current time to `end` under `command`, through the rate
    /// limiter.
    fn integrate(&mut self, command: f64, end: f64) {
        let tau = end - self.t;
        if tau.is_nan() || tau <= 0.0 {
            return;
        }
        match self.config.settings.rate_limit {
            Some(rate) if self.applied != command => {
                let gap = command - self.applied;
                let ramp_time = gap.abs() / rate;
                let slope = rate.copysign(gap);
                if ramp_time < tau {
                    self.piece(self.applied, slope, ramp_time);
                    self.applied = command;
                    self.piece(command, 0.0, tau - ramp_time);
                } else {
                    self.piece(self.applied, slope, tau);
                    self.applied += slope * tau;
                }
            }
            _ => self.piece(self.applied, 0.0, tau),
        }
        self.t = end;
        self.check_settled();
    }

    /// One piece of constant or ramped control: integrate and gather the metrics.
    fn piece(&mut self, u: f64, slope: f64, tau: f64) {
        let travel = self
            .plant
            .advance(self.state, u, slope, tau, &mut self.cache);
        self.state = Motion {
            x: flush(travel.end.x),
            v: flush(travel.end.v),
        };
        self.note_x(flush(travel.x_min), flush(travel.x_max));
        let u_end = u + slope * tau;
        self.note_sign(u);
        self.note_sign(u_end);
        self.effort += if u * u_end >= 0.0 {
            0.5 * (u.abs() + u_end.abs()) * tau
        } else {
            // The ramp crosses zero: two triangles, u²/(2|slope|) each.
            0.5 * (u * u + u_end * u_end) / (u - u_end).abs() * tau
        };
    }

    fn note_sign(&mut self, u: f64) {
        let sign = if u > 0.0 {
            1.0
        } else if u < 0.0 {
            -1.0
        } else {
            return;
        };
        if self.last_sign != 0.0 && sign != self.last_sign {
            self.switches += 1;
        }
        self.last_sign = sign;
    }

    fn note_x(&mut self, x_min: f64, x_max: f64) {
        let past = if self.approach_side > 0.0 {
            -x_min
        } else if self.approach_side < 0.0 {
            x_max
        } else {
            x_max.max(-x_min)
        };
        self.overshoot = self.overshoot.max(past);
    }

    fn check_settled(&mut self) {
        let inside = self.state.x.hypot(self.state.v) <= self.config.settings.tolerance;
        match (inside, self.settled_since) {
            (true, None) => self.settled_since = Some(self.t),
            (false, _) => self.settled_since = None,
            (true, Some(_)) => {}
        }
    }

    fn finish(mut self) -> Simulation {
        let config = self.config;
        self.t = config.duration;
        self.record();
        let settle_time = self.settled_since;
        Simulation {
            samples: self.outputs,
            metrics: Metrics {
                switches: self.switches,
                settle_time,
                final_x: self.state.x,
                final_v: self.state.v,
                overshoot: self.overshoot,
                effort: self.effort,
                ideal_t_final: config.ideal_t_final,
                time_penalty: settle_time.map(|t| t - config.ideal_t_final),
                duration: config.duration,
                steps: config.steps,
                delay_steps: config.delay_steps,
            },
        }
    }
}
