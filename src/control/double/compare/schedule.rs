//! A schedule over [0, T] as the comparison returns it: its arcs (u linear in t on
//! each), what is measured on them (fuel, energy, the arrival time), its samples, and
//! how pieces of control are placed from the start into arcs.

use crate::control::arc::Sample;
use crate::control::double::solution::SolveError;
use crate::control::double::trajectory::{DoubleState, Samples};
use crate::control::numeric::sampler;

/// A piece of a schedule on which the control is linear in t, from `u_start` at
/// `t_start` to `u_end` at `t_end` (equal for a bang, a coast or a rest).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearArc {
    pub u_start: f64,
    pub u_end: f64,
    pub t_start: f64,
    pub t_end: f64,
    pub x_start: f64,
    pub v_start: f64,
    pub x_end: f64,
    pub v_end: f64,
}

impl LinearArc {
    /// A piece under the constant control `u` over `(t_start, t_end)`, from the state
    /// `(x, v)` `start` to `end`.
    pub(super) fn constant(
        u: f64,
        times: (f64, f64),
        start: (f64, f64),
        end: (f64, f64),
    ) -> LinearArc {
        LinearArc {
            u_start: u,
            u_end: u,
            t_start: times.0,
            t_end: times.1,
            x_start: start.0,
            v_start: start.1,
            x_end: end.0,
            v_end: end.1,
        }
    }

    fn duration(&self) -> f64 {
        self.t_end - self.t_start
    }

    /// The slope du/dt (0 on an arc of zero length).
    fn slope(&self) -> f64 {
        let h = self.duration();
        if h > 0.0 {
            (self.u_end - self.u_start) / h
        } else {
            0.0
        }
    }

    /// (x, v, u) at time `t` within the arc, integrated exactly: forward from the start
    /// in the first half, backward from the end in the second, so both ends are met.
    pub fn state_at(&self, t: f64) -> (f64, f64, f64) {
        let k = self.slope();
        let midpoint = self.t_start + 0.5 * self.duration();
        if t <= midpoint {
            let tau = t - self.t_start;
            let (u, v) = (self.u_start, self.v_start);
            (
                self.x_start + tau * (v + tau * (0.5 * u + tau * k / 6.0)),
                v + tau * (u + 0.5 * k * tau),
                u + k * tau,
            )
        } else {
            let tau = self.t_end - t;
            let (u, v) = (self.u_end, self.v_end);
            (
                self.x_end - tau * (v - tau * (0.5 * u - tau * k / 6.0)),
                v - tau * (u - 0.5 * k * tau),
                u - k * tau,
            )
        }
    }

    /// ∫|u| dt over the arc (u may cross zero inside it).
    fn fuel(&self) -> f64 {
        let (p, q, h) = (self.u_start, self.u_end, self.duration());
        if p * q >= 0.0 {
            0.5 * h * (p + q).abs()
        } else {
            0.5 * h * (p * p + q * q) / (p - q).abs()
        }
    }

    /// ∫u² dt over the arc.
    fn energy(&self) -> f64 {
        let (p, q, h) = (self.u_start, self.u_end, self.duration());
        h * (p * p + p * q + q * q) / 3.0
    }

    /// Whether the arc is a rest: no control and no motion.
    fn rests(&self) -> bool {
        self.u_start == 0.0 && self.u_end == 0.0 && self.v_start == 0.0 && self.v_end == 0.0
    }
}

/// Which criterion a schedule minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Criterion {
    /// The arrival time t_final (bang-bang), then rest.
    TimeOptimal,
    /// ∫|u| dt over [0, T].
    MinFuel,
    /// ∫u² dt over [0, T].
    MinEnergy,
}

impl Criterion {
    /// The name the API uses.
    pub fn name(self) -> &'static str {
        match self {
            Criterion::TimeOptimal => "time_optimal",
            Criterion::MinFuel => "min_fuel",
            Criterion::MinEnergy => "min_energy",
        }
    }
}

/// One schedule over [0, T]: its arcs, and how they were found.
#[derive(Debug, Clone, PartialEq)]
pub struct Schedule {
    pub(super) criterion: Criterion,
    pub(super) method: &'static str,
    pub(super) duration: f64,
    pub(super) start: (f64, f64),
    pub(super) arcs: Vec<LinearArc>,
}

impl Schedule {
    pub fn criterion(&self) -> Criterion {
        self.criterion
    }

    /// How the schedule was computed, in a few words.
    pub fn method(&self) -> &'static str {
        self.method
    }

    /// The arcs, contiguous from 0 to T; empty when T = 0 at the target.
    pub fn arcs(&self) -> &[LinearArc] {
        &self.arcs
    }

    /// The arrival time: the end of the last arc that moves or pushes (0 at the target).
    pub fn t_final(&self) -> f64 {
        self.arcs
            .iter()
            .rev()
            .find(|arc| !arc.rests())
            .map_or(0.0, |arc| arc.t_end)
    }

    /// ∫|u| dt over [0, T].
    pub fn fuel(&self) -> f64 {
        self.arcs.iter().map(LinearArc::fuel).sum()
    }

    /// ∫u² dt over [0, T].
    pub fn energy(&self) -> f64 {
        self.arcs.iter().map(LinearArc::energy).sum()
    }

    /// The largest |u|.
    pub fn peak_u(&self) -> f64 {
        self.arcs
            .iter()
            .map(|arc| arc.u_start.abs().max(arc.u_end.abs()))
            .fold(0.0, f64::max)
    }

    /// (x, v, u) at time `t`, clamped to [0, T]; u at T is the last arc's final value.
    pub fn state_at(&self, t: f64) -> (f64, f64, f64) {
        let t = if t.is_nan() {
            0.0
        } else {
            t.clamp(0.0, self.duration)
        };
        match self
            .arcs
            .iter()
            .find(|arc| t < arc.t_end)
            .or(self.arcs.last())
        {
            Some(arc) => arc.state_at(t),
            None => (self.start.0, self.start.1, 0.0),
        }
    }

    /// `n` samples evenly spaced over [0, T] plus every arc boundary exactly (an
    /// interior grid time within rounding of one is replaced by it), strictly
    /// ascending; at a boundary the control is the next arc's. `n` below 2 is taken as
    /// 2; a schedule of no arcs (T = 0) is the single point t = 0.
    pub fn sample(&self, n: usize) -> Samples {
        let mut samples = Samples::default();
        let boundaries = self
            .arcs
            .iter()
            .skip(1)
            .map(|arc| (arc.t_start, (arc.x_start, arc.v_start, arc.u_start)));
        sampler::sample(
            n,
            self.duration,
            !self.arcs.is_empty(),
            boundaries,
            |t| self.state_at(t),
            |t, (x, v, u)| {
                let state = DoubleState { x, v };
                samples.push(t, Sample { state, u });
            },
        );
        samples
    }
}

/// A piece before it is placed: linear control from `u_start` to `u_end` over
/// `duration`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Piece {
    pub(super) u_start: f64,
    pub(super) u_end: f64,
    pub(super) duration: f64,
}

impl Piece {
    pub(super) fn constant(u: f64, duration: f64) -> Piece {
        Piece::linear(u, u, duration)
    }

    pub(super) fn linear(u_start: f64, u_end: f64, duration: f64) -> Piece {
        Piece {
            u_start,
            u_end,
            duration,
        }
    }

    /// The piece in the other orientation (u → −u); a coast stays +0, not −0.
    pub(super) fn mirrored(self, sign: f64) -> Piece {
        Piece::linear(
            sign * self.u_start + 0.0,
            sign * self.u_end + 0.0,
            self.duration,
        )
    }
}

/// Places the pieces from the start: each arc integrated exactly from the one before;
/// pieces of no (or, by rounding, negative) duration left out; the last arc that moves
/// ending exactly at the target, every arc after it resting there, the last ending
/// exactly at T.
pub(super) fn build(
    criterion: Criterion,
    method: &'static str,
    (x0, v0): (f64, f64),
    target: f64,
    duration: f64,
    pieces: &[Piece],
) -> Result<Schedule, SolveError> {
    let mut arcs: Vec<LinearArc> = Vec::with_capacity(pieces.len());
    let (mut t, mut x, mut v) = (0.0, x0, v0);
    if pieces.iter().any(|piece| {
        [piece.u_start, piece.u_end, piece.duration]
            .iter()
            .any(|value| value.is_nan())
    }) {
        // Not an input's fault: refused rather than answered wrong.
        return Err(SolveError::Overflow {
            quantity: "an intermediate of the schedule",
        });
    }
    for piece in pieces.iter().filter(|piece| piece.duration > 0.0) {
        let (p, q) = (piece.u_start, piece.u_end);
        let t_end = (t + piece.duration).min(duration);
        let h = t_end - t;
        if h <= 0.0 {
            continue;
        }
        let x_end = x + h * (v + h * (2.0 * p + q) / 6.0);
        let v_end = v + h * (p + q) / 2.0;
        arcs.push(LinearArc {
            u_start: p,
            u_end: q,
            t_start: t,
            t_end,
            x_start: x,
            v_start: v,
            x_end,
            v_end,
        });
        (t, x, v) = (t_end, x_end, v_end);
    }
    if let Some(last) = arcs.last_mut() {
        last.t_end = duration;
    }
    if let Some(moving) = arcs
        .iter()
        .rposition(|arc| !(arc.u_start == 0.0 && arc.u_end == 0.0 && arc.v_start == 0.0))
    {
        arcs[moving].x_end = target;
        arcs[moving].v_end = 0.0;
        for arc in &mut arcs[moving + 1..] {
            (arc.x_start, arc.v_start, arc.x_end, arc.v_end) = (target, 0.0, target, 0.0);
        }
    }
    let finite = arcs.iter().all(|arc| {
        [
            arc.u_start,
            arc.u_end,
            arc.t_start,
            arc.t_end,
            arc.x_start,
            arc.v_start,
            arc.x_end,
            arc.v_end,
        ]
        .iter()
        .all(|value| value.is_finite())
    });
    if !finite {
        return Err(SolveError::Overflow {
            quantity: "a state of the schedule",
        });
    }
    Ok(Schedule {
        criterion,
        method,
        duration,
        start: (x0, v0),
        arcs,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_linear_arc_meets_both_ends_and_integrates_fuel_across_zero() {
        let arc = LinearArc {
            u_start: 2.0,
            u_end: -2.0,
            t_start: 1.0,
            t_end: 3.0,
            x_start: 0.0,
            v_start: 0.0,
            // x = t² − t³/6 (τ from the start): x(2) = 4 − 8/6, v(2) = 0.
            x_end: 4.0 - 8.0 / 6.0,
            v_end: 0.0,
        };
        assert_eq!(arc.state_at(1.0), (0.0, 0.0, 2.0));
        assert_eq!(arc.state_at(3.0), (4.0 - 8.0 / 6.0, 0.0, -2.0));
        // |u| is two triangles of height 2 and base 1; u² integrates to 8/3.
        assert!((arc.fuel() - 2.0).abs() < 1e-15);
        assert!((arc.energy() - 8.0 / 3.0).abs() < 1e-15);
    }
}
