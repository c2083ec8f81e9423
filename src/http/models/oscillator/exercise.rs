//! What an exercise may ask of the harmonic oscillator, and the exact answers.

use super::{oscillator_problem, oscillator_solved};
use crate::control::Arcs;
use crate::control::oscillator::{Problem, Solution};
use crate::http::exercise::Exercise;
use crate::http::exercise::parts::{
    Answer, Part, SWITCHES, Value, answered, how_often, shown, switched,
};
use std::f64::consts::PI;

pub static EXERCISE: Exercise = Exercise {
    key: "oscillator",
    parts: &[
        Part::t_final("The least time to rest at the origin"),
        SWITCHES,
    ],
    answers: |params| answered(params, oscillator_problem, oscillator_solved, answers),
};

fn answers(problem: &Problem, solution: &Solution) -> Vec<Answer> {
    let t_final = solution.t_final();
    let half_period = PI / problem.omega();
    let switches = solution.switches();
    let between = format!(
        "between two switches the control holds for exactly half a period, π/ω = {} s",
        shown(half_period)
    );
    vec![
        Answer::new(
            "t_final",
            Value::Number(t_final),
            format!(
                "The control switches {}, and {between}; the first and last arcs are shorter. \
                 The state reaches rest at the origin at t = {} s.",
                how_often(switches),
                shown(t_final)
            ),
        ),
        Answer::new(
            "switches",
            Value::Count(switches as u64),
            format!(
                "The control switches {}: {between}, so the farther from rest, the more switches.",
                switched(switches, solution.switch_times()),
            ),
        ),
    ]
}
