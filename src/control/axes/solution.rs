//! The many-axes solution: each axis's arcs, least time and blocked spans, the time the
//! axes end at, and samples on one time grid for every axis.

use super::problem::{Axis, Order, Synchronization};
use super::second::Blocked;
use crate::control::jerk::advance as jerk_advance;
use crate::control::jerk::{Arc, JerkColumns, JerkState};
use crate::control::numeric::sampler;

/// A profile's (control, duration) pieces, at most seven, kept inline (a solve makes
/// several per axis).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(super) struct Pieces {
    items: [(f64, f64); 7],
    len: usize,
}

impl FromIterator<(f64, f64)> for Pieces {
    fn from_iter<I: IntoIterator<Item = (f64, f64)>>(iter: I) -> Pieces {
        let mut pieces = Pieces::default();
        for piece in iter.into_iter().take(pieces.items.len()) {
            pieces.items[pieces.len] = piece;
            pieces.len += 1;
        }
        pieces
    }
}

impl std::ops::Deref for Pieces {
    type Target = [(f64, f64)];
    fn deref(&self) -> &[(f64, f64)] {
        &self.items[..self.len]
    }
}

/// An axis's arcs, at most seven, kept inline: a solve of many axes allocates once for
/// the axes, not once per axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArcList {
    items: [Arc; 7],
    len: usize,
}

impl ArcList {
    const EMPTY: Arc = Arc {
        u: 0.0,
        t_start: 0.0,
        t_end: 0.0,
        start: JerkState {
            x: 0.0,
            v: 0.0,
            a: 0.0,
        },
        end: JerkState {
            x: 0.0,
            v: 0.0,
            a: 0.0,
        },
    };

    fn push(&mut self, arc: Arc) {
        if self.len < self.items.len() {
            self.items[self.len] = arc;
            self.len += 1;
        }
    }
}

impl Default for ArcList {
    fn default() -> ArcList {
        ArcList {
            items: [ArcList::EMPTY; 7],
            len: 0,
        }
    }
}

impl std::ops::Deref for ArcList {
    type Target = [Arc];
    fn deref(&self) -> &[Arc] {
        &self.items[..self.len]
    }
}

impl<'a> IntoIterator for &'a ArcList {
    type Item = &'a Arc;
    type IntoIter = std::slice::Iter<'a, Arc>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

/// One axis's part of the solution.
#[derive(Debug, Clone, PartialEq)]
pub struct AxisSolution {
    /// Its own least time, alone.
    pub t_min: f64,
    /// The spans of time longer than `t_min` in which it cannot arrive.
    pub blocked: Vec<Blocked>,
    /// Its constant-jerk arcs, contiguous from 0: in third order `u` is the jerk; in
    /// second order `u` is 0 and the acceleration `a`, constant on each arc, is the
    /// control.
    pub arcs: ArcList,
    pub(super) order: Order,
    pub(super) axis: Axis,
}

impl AxisSolution {
    /// Builds the arcs of `pieces`, (control, duration), from the axis's start; the last
    /// ends at exactly `t_end`.
    pub(super) fn new(
        axis: Axis,
        order: Order,
        t_min: f64,
        blocked: Vec<Blocked>,
        pieces: &[(f64, f64)],
        t_end: f64,
    ) -> Self {
        let mut arcs = ArcList::default();
        let mut state = (axis.x0, axis.v0, 0.0);
        let mut t = 0.0;
        for (i, &(u, duration)) in pieces.iter().enumerate() {
            let (jerk, start) = match order {
                Order::Third => (u, state),
                Order::Second => (0.0, (state.0, state.1, u)),
            };
            let end = jerk_advance(start, jerk, duration);
            let t_next = if i + 1 == pieces.len() {
                t_end
            } else {
                t + duration
            };
            arcs.push(Arc {
                u: jerk,
                t_start: t,
                t_end: t_next,
                start: JerkState::from_tuple(start),
                end: JerkState::from_tuple(end),
            });
            state = end;
            t = t_next;
        }
        AxisSolution {
            t_min,
            blocked,
            arcs,
            order,
            axis,
        }
    }

    /// The control on an arc: the jerk in third order, the acceleration in second.
    pub fn control(&self, arc: &Arc) -> f64 {
        match self.order {
            Order::Third => arc.u,
            Order::Second => arc.start.a,
        }
    }

    /// When the axis arrives (0 when it does not move).
    pub fn t_end(&self) -> f64 {
        self.arcs.last().map_or(0.0, |arc| arc.t_end)
    }

    /// The instants at which its control changes, ascending.
    pub fn switch_times(&self) -> Vec<f64> {
        self.arcs
            .windows(2)
            .filter(|pair| self.control(&pair[0]) != self.control(&pair[1]))
            .map(|pair| pair[0].t_end)
            .collect()
    }

    /// (x, v, a) at `t`: on its arcs until it arrives, then at its target velocity.
    pub fn state_at(&self, t: f64) -> JerkState {
        let t = if t.is_nan() { 0.0 } else { t.max(0.0) };
        match self.arcs.iter().find(|arc| t < arc.t_end) {
            Some(arc) => JerkState::from_tuple(arc.state_at(t)),
            None => {
                let late = t - self.t_end();
                JerkState {
                    x: self.axis.x_target + self.axis.v_target * late,
                    v: self.axis.v_target,
                    a: 0.0,
                }
            }
        }
    }
}

/// The solution of a many-axes problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    pub order: Order,
    /// The synchronization asked for.
    pub requested: Synchronization,
    /// The one used: `time` when `phase` was asked for and the start or target does not
    /// allow a straight line.
    pub synchronization: Synchronization,
    /// Why `phase` fell back to `time`.
    pub reason: Option<String>,
    /// When the last axis arrives.
    pub t_final: f64,
    /// The axis (from 0) that sets `t_final`.
    pub limiting_axis: usize,
    pub axes: Vec<AxisSolution>,
}

/// Samples of every axis on one grid: `t`, and per axis its `x`, `v` and `a` columns.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trajectory {
    pub t: Vec<f64>,
    pub axes: Vec<JerkColumns>,
}

impl Solution {
    /// `n` instants evenly spaced over [0, t_final] plus every arc boundary of every axis,
    /// exactly, and each axis's state at each of them (at a boundary, the state that the
    /// next arc starts from).
    pub fn sample(&self, n: usize) -> Trajectory {
        let mut boundaries: Vec<f64> = self
            .axes
            .iter()
            .flat_map(|axis| {
                axis.arcs
                    .iter()
                    .skip(1)
                    .map(|arc| arc.t_start)
                    .chain(axis.arcs.last().map(|arc| arc.t_end))
            })
            .collect();
        boundaries.sort_by(f64::total_cmp);
        boundaries.dedup();
        let mut t = Vec::with_capacity(n.max(2) + boundaries.len());
        sampler::sample(
            n,
            self.t_final,
            self.t_final > 0.0,
            boundaries.into_iter().map(|t| (t, ())),
            |_| (),
            |instant, ()| t.push(instant),
        );
        let axes = self
            .axes
            .iter()
            .map(|axis| {
                let mut columns = <JerkState as crate::control::ModelState>::columns(t.len());
                for &instant in &t {
                    crate::control::ModelState::push_to(axis.state_at(instant), &mut columns);
                }
                columns
            })
            .collect();
        Trajectory { t, axes }
    }
}
