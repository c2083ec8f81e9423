//! What an exercise may ask of the harmonic oscillator, and the exact answers.

use super::{oscillator_problem, oscillator_solved};
use crate::control::Arcs;
use crate::http::contract::error::ApiError;
use crate::http::contract::params::Params;
use crate::http::exercise::Exercise;
use crate::http::exercise::parts::{Answer, Part, PartKind, Value, how_often, instants, shown};
use std::f64::consts::PI;

pub static EXERCISE: Exercise = Exercise {
    key: "oscillator",
    parts: &[
        Part {
            ask: "t_final",
            kind: PartKind::Number,
            label: "The least time to rest at the origin",
            unit: Some("s"),
        },
        Part {
            ask: "switches",
            kind: PartKind::Count,
            label: "How many times the control switches",
            unit: None,
        },
    ],
    answers,
};

fn answers(params: &mut Params) -> Result<Vec<Answer>, ApiError> {
    let problem = oscillator_problem(params)?;
    let solution = oscillator_solved(&problem)?;
    let t_final = solution.t_final();
    if t_final <= 0.0 {
        return Ok(Vec::new());
    }
    let half_period = PI / problem.omega();
    let switches = solution.switches();
    let between = format!(
        "between two switches the control holds for exactly half a period, π/ω = {} s",
        shown(half_period)
    );
    Ok(vec![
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
                "The control switches {}{}: {between}, so the farther from rest, the more switches.",
                how_often(switches),
                if switches > 0 {
                    format!(", at {}", instants(solution.switch_times()))
                } else {
                    String::new()
                }
            ),
        ),
    ])
}
