//! What an exercise may ask of the swing-free crane, and the exact answers.

use super::{crane_problem, crane_solved};
use crate::control::Arcs;
use crate::control::crane::{Problem, Solution};
use crate::http::exercise::Exercise;
use crate::http::exercise::parts::{Answer, Part, Value, answered, how_often, shown};

pub static EXERCISE: Exercise = Exercise {
    key: "crane",
    parts: &[
        Part::t_final("The least time of a swing-free move"),
        Part::number(
            "residual_sway",
            "The sway the plain bang-bang move leaves",
            "m",
        ),
    ],
    answers: |params| answered(params, crane_problem, crane_solved, answers),
};

/// Below this fraction of a_max/ω² the plain move's sway is treated as none, and the
/// part is not asked (a relative tolerance around 0 would ask for exactly 0).
const NO_SWAY: f64 = 1e-9;

fn answers(problem: &Problem, solution: &Solution) -> Vec<Answer> {
    let t_final = solution.t_final();
    let plain = solution.bang_bang();
    let plain_move = format!(
        "The plain bang-bang move (full push, then full braking) takes {} s",
        shown(plain.t_final)
    );
    let mut answers = vec![
        Answer::new(
            "t_final",
            Value::Number(t_final),
            format!(
                "{plain_move} but leaves the load swinging ±{} m. The swing-free move switches {} \
                 and takes {} s, {}% longer.",
                shown(plain.residual_sway),
                how_often(solution.switches()),
                shown(t_final),
                shown(100.0 * (t_final / plain.t_final - 1.0))
            ),
        )
        .slip(plain.t_final, "that is the plain bang-bang move's time, which leaves the load swinging")
        .slip(
            solution.zv_shaped_time(),
            "that is the plain move shaped by a zero-vibration shaper: swing-free, but not the quickest",
        ),
    ];
    let offset = problem.a_max() / (problem.omega() * problem.omega());
    if plain.residual_sway > NO_SWAY * offset {
        answers.push(
            Answer::new(
                "residual_sway",
                Value::Number(plain.residual_sway),
                format!(
                    "{plain_move}; while it pushes, the load hangs back a_max/ω² = {} m, and the \
                     swing that the push and the braking start is left at the end: ±{} m.",
                    shown(offset),
                    shown(plain.residual_sway)
                ),
            )
            .slip(
                0.0,
                "the swing-free move leaves none, but the plain bang-bang move does",
            )
            .slip(
                offset,
                "that is how far the load hangs back while the trolley accelerates",
            ),
        );
    }
    answers
}
