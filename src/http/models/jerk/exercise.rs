//! What an exercise may ask of the jerk-limited model, and the exact answers.

use super::{jerk_problem, jerk_solved};
use crate::control::Arcs;
use crate::http::contract::error::ApiError;
use crate::http::contract::params::Params;
use crate::http::exercise::Exercise;
use crate::http::exercise::parts::{Answer, Part, PartKind, Value, how_often, instants, shown};

pub static EXERCISE: Exercise = Exercise {
    key: "jerk",
    parts: &[
        Part {
            ask: "t_final",
            kind: PartKind::Number,
            label: "The least time to rest at the target",
            unit: Some("s"),
        },
        Part {
            ask: "switches",
            kind: PartKind::Count,
            label: "How many times the jerk changes",
            unit: None,
        },
    ],
    answers,
};

fn answers(params: &mut Params) -> Result<Vec<Answer>, ApiError> {
    let solution = jerk_solved(&jerk_problem(params)?)?;
    let t_final = solution.t_final();
    if t_final <= 0.0 {
        return Ok(Vec::new());
    }
    let profile = solution.profile();
    let arcs = solution.arcs().len();
    let switches = solution.switches();
    Ok(vec![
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
                "The jerk follows the profile {profile}, so it changes {}{}.",
                how_often(switches),
                if switches > 0 {
                    format!(", at {}", instants(solution.switch_times()))
                } else {
                    String::new()
                }
            ),
        )
        .slip(
            arcs as f64,
            "that counts the arcs; a switch is where one arc ends and the next begins",
        ),
    ])
}
