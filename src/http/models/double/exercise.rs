//! What an exercise may ask of the double integrator, and the exact answers.

use crate::control::Arcs;
use crate::control::double::{Case, Problem, Solution};
use crate::http::contract::problem::{problem_params, solved};
use crate::http::exercise::Exercise;
use crate::http::exercise::parts::{
    Answer, Part, PartKind, SWITCHES, Value, answered, shown, switched,
};

pub static EXERCISE: Exercise = Exercise {
    key: "double",
    parts: &[
        Part {
            ask: "first_control",
            kind: PartKind::Sign,
            label: "The sign of the first push",
            unit: None,
        },
        Part::number("t_switch", "When the control first switches", "s"),
        Part::t_final("The least time to the target"),
        SWITCHES,
        Part {
            ask: "switch_point",
            kind: PartKind::Point,
            label: "Where the control first switches (x, v)",
            unit: Some("m, m/s"),
        },
    ],
    answers: |params| answered(params, problem_params, solved, answers),
};

/// The arcs in words: "u = −2.000 for 2.366 s, then u = 2.000 for 1.414 s".
fn arcs_in_words(solution: &Solution) -> String {
    let arcs: Vec<String> = solution
        .arcs()
        .iter()
        .map(|arc| {
            format!(
                "u = {} for {} s",
                shown(arc.u),
                shown(arc.t_end - arc.t_start)
            )
        })
        .collect();
    arcs.join(", then ")
}

fn answers(problem: &Problem, solution: &Solution) -> Vec<Answer> {
    let t_final = solution.t_final();
    let start = format!("({}, {})", shown(problem.x0()), shown(problem.v0()));
    let mut answers = vec![
        Answer::new(
            "t_final",
            Value::Number(t_final),
            format!(
                "The arcs, {}, reach the target at t = {} s.",
                arcs_in_words(solution),
                shown(t_final)
            ),
        ),
        Answer::new(
            "switches",
            Value::Count(solution.switches() as u64),
            format!(
                "The control switches {}: the arcs are {}.",
                switched(solution.switches(), solution.switches_iter().map(|s| s.t)),
                arcs_in_words(solution)
            ),
        ),
    ];
    let first = solution.first_control().unwrap_or(0.0);
    let side = match solution.case() {
        Case::AboveCurve => Some("above"),
        Case::BelowCurve => Some("below"),
        Case::Origin | Case::OnCurve => None,
    };
    if let Some(side) = side {
        let push = if first > 0.0 { "positive" } else { "negative" };
        answers.push(Answer::new(
            "first_control",
            Value::Sign(first > 0.0),
            format!(
                "The start {start} lies {side} the switching curve through the target, so the \
                 first push is {push}: u = {} until the path meets the curve.",
                shown(first)
            ),
        ));
    }
    if let Some(switch) = solution.switch() {
        let next = solution.second_control().unwrap_or(0.0);
        let meets = if next == 0.0 {
            "reaches the velocity limit and coasts"
        } else {
            "meets the switching curve"
        };
        answers.push(
            Answer::new(
                "t_switch",
                Value::Number(switch.t),
                format!(
                    "Under u = {} the path from {start} {meets} at t = {} s; then u = {}.",
                    shown(first),
                    shown(switch.t),
                    shown(next)
                ),
            )
            .slip(
                t_final - switch.t,
                "that is how long the move lasts after the switch; t_switch counts from the start",
            )
            .slip(t_final, "that is when the whole move ends"),
        );
        answers[0] = answers[0].clone().slip(
            switch.t,
            "that is when the control first switches, not when the move ends",
        );
        let mut point = Answer::new(
            "switch_point",
            Value::Point {
                x: switch.x,
                v: switch.v,
            },
            format!(
                "Under u = {} the path from {start} {meets} at (x, v) = ({}, {}), at t = {} s.",
                shown(first),
                shown(switch.x),
                shown(switch.v),
                shown(switch.t)
            ),
        );
        point.scale = [problem.x0().abs(), problem.v0().abs()];
        answers.push(point);
    }
    answers
}
