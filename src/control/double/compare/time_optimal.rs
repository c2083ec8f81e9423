//! The time-optimal schedule as the comparison sees it: the solver's bang-bang arcs
//! followed by rest at the target, and the reference the other two schedules are
//! written in (the orientation in which it pushes first).

use super::schedule::{Criterion, LinearArc, Schedule};
use crate::control::Arcs;
use crate::control::double::problem::Problem;
use crate::control::double::solution::{Case, Solution};

/// The solver's own arcs, then rest at the target until `duration`.
pub(super) fn schedule(solution: &Solution, target: f64, duration: f64) -> Schedule {
    let t_min = solution.t_final();
    let problem = solution.problem();
    let mut arcs: Vec<LinearArc> = solution
        .arcs()
        .iter()
        .map(|arc| {
            let (start, end) = ((arc.start.x, arc.start.v), (arc.end.x, arc.end.v));
            LinearArc::constant(arc.u, (arc.t_start, arc.t_end), start, end)
        })
        .collect();
    if duration > t_min {
        let rest = (target, 0.0);
        arcs.push(LinearArc::constant(0.0, (t_min, duration), rest, rest));
    }
    Schedule {
        criterion: Criterion::TimeOptimal,
        method: "bang-bang in closed form (the time-optimal solver), then rest at the target",
        duration,
        start: (problem.x0(), problem.v0()),
        arcs,
    }
}

/// The bounds seen from one orientation: `a` the push magnitude, `b` the brake
/// magnitude, `sign` +1, or −1 for the mirror image (x → −x, v → −v, a ↔ b).
#[derive(Debug, Clone, Copy)]
pub(super) struct Frame {
    pub(super) a: f64,
    pub(super) b: f64,
    pub(super) sign: f64,
}

impl Frame {
    fn both(problem: &Problem) -> [Frame; 2] {
        let (a, b) = (problem.u_max(), -problem.u_min());
        [
            Frame { a, b, sign: 1.0 },
            Frame {
                a: b,
                b: a,
                sign: -1.0,
            },
        ]
    }
}

/// The time-optimal schedule seen from the orientation in which it pushes first: the
/// frame, the peak speed R, the push's duration and the spare time ΔT = T − t_min.
#[derive(Debug, Clone, Copy)]
pub(super) struct Reference {
    pub(super) frame: Frame,
    pub(super) peak: f64,
    pub(super) push: f64,
    pub(super) brake: f64,
    pub(super) spare: f64,
}

impl Reference {
    pub(super) fn new(problem: &Problem, solution: &Solution, duration: f64) -> Reference {
        let [plain, mirror] = Frame::both(problem);
        let arcs = solution.arcs();
        let t_min = solution.t_final();
        let (frame, peak, push) = match (solution.case(), arcs) {
            (Case::AboveCurve, [first, ..]) => (mirror, -first.end.v, first.t_end),
            (Case::BelowCurve, [first, ..]) => (plain, first.end.v, first.t_end),
            // On the curve: one arc into the target, a push from v0 ≤ 0 (peak 0) or a
            // brake from v0 > 0 (peak v0, nothing pushed): both push-first.
            (_, [arc]) if arc.u > 0.0 => (plain, 0.0, arc.t_end),
            _ => (plain, problem.v0().max(0.0), 0.0),
        };
        Reference {
            frame,
            peak,
            push,
            brake: t_min - push,
            spare: (duration - t_min).max(0.0),
        }
    }
}
