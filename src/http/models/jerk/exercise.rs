//! What an exercise may ask of the jerk-limited model, and the exact answers.

use super::{jerk_problem, jerk_solved};
use crate::control::Arcs;
use crate::control::jerk::{Problem, Solution};
use crate::http::exercise::Exercise;
use crate::http::exercise::parts::{Answer, Part, Value, answered, shown, switched};

pub static EXERCISE: Exercise = Exercise {
    key: "jerk",
    parts: &[
        Part::t_final("The least time to rest at the target"),
        Part::count("switches", "How many times the jerk changes"),
    ],
    answers: |params| answered(params, jerk_problem, jerk_solved, answers),
};

fn answers(_problem: &Problem, solution: &Solution) -> Vec<Answer> {
    let t_final = solution.t_final();
    let profile = solution.profile();
    let arcs = solution.arcs().len();
    let switches = solution.switches();
    vec![
        Answer::new(
            "t_final",
            Value::Number(t_final),
            format!(
                "The jerk profile {profile} ({arcs} constant-jerk arcs) brings the load to rest \
                 at the target at t = {} s.",
                shown(t_final)
            ),
        ),
        Answer::new(
            "switches",
            Value::Count(switches as u64),
            format!(
                "The jerk follows the profile {profile}, so it changes {}.",
                switched(switches, solution.switch_times()),
            ),
        )
        .slip(
            arcs as f64,
            "that counts the arcs; a switch is where one arc ends and the next begins",
        ),
    ]
}
