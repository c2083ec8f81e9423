//! The plain bang-bang move, which ignores the load, as arcs and samples: full push for
//! half of its time, full brake for the other half, from rest at 0 to rest at x_target;
//! then the trolley rests there and the load swings freely (u = 0) with the sway the move
//! leaves. Each arc's states come from the exact solution under constant u
//! ([`CraneState::after`]), forward from rest; the move's end is snapped to rest at
//! x_target, which it reaches in exact arithmetic.

use super::solve::Solution;
use super::trajectory::{Arc, CraneState, Samples, State, along};
use crate::control::arc::{Arcs, sample_arcs};
use std::f64::consts::TAU;

/// How long the crane's moves are watched after the later of them ends, in sway periods:
/// long enough to see the whole swing the plain move leaves, and more.
pub const WATCH_PERIODS: f64 = 1.5;

impl Solution {
    /// The end of the watch window: the later of the swing-free and the plain move's end,
    /// and [`WATCH_PERIODS`] sway periods 2π/ω after it.
    pub fn watch_horizon(&self) -> f64 {
        let end = self.t_final().max(self.bang_bang().t_final);
        end + WATCH_PERIODS * TAU / self.problem().omega()
    }

    /// The plain move's arcs: u = ±a_max toward x_target until half its time, the opposite
    /// until its end, and then u = 0 (the free swing) until `until` when that is later.
    pub fn bang_bang_arcs(&self, until: f64) -> Vec<Arc> {
        let problem = self.problem();
        let omega = problem.omega();
        let end = self.bang_bang().t_final;
        let half = 0.5 * end;
        let push = problem.x_target().signum() * problem.a_max();
        let rest = CraneState::default();
        let middle = rest.after(push, half, omega);
        let stop = CraneState {
            p: problem.x_target(),
            v: 0.0,
            ..middle.after(-push, end - half, omega)
        };
        let arc = |u: f64, t_start: f64, t_end: f64, start: CraneState, end: CraneState| Arc {
            u,
            t_start,
            t_end,
            start,
            end,
        };
        let mut arcs = vec![
            arc(push, 0.0, half, rest, middle),
            arc(-push, half, end, middle, stop),
        ];
        if until > end {
            arcs.push(arc(
                0.0,
                end,
                until,
                stop,
                stop.after(0.0, until - end, omega),
            ));
        }
        arcs
    }

    /// The plain move and the free swing after it over [0, `watch_horizon`]: `n` evenly
    /// spaced instants plus its switch and its end exactly (the shared sampler's rule), with
    /// the acceleration applied from each instant on (0 from the move's end).
    pub fn sample_bang_bang(&self, n: usize) -> Samples {
        let horizon = self.watch_horizon();
        let arcs = self.bang_bang_arcs(horizon);
        let omega = self.problem().omega();
        let samples = sample_arcs(&arcs, horizon, n, |t| {
            match arcs.iter().find(|arc| t < arc.t_end).or(arcs.last()) {
                Some(arc) => State {
                    state: along(arc, t, omega),
                    u: arc.u,
                },
                None => State {
                    state: CraneState::default(),
                    u: 0.0,
                },
            }
        });
        self.with_theta(samples)
    }
}
