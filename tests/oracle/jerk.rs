//! bangbang's jerk-limited answers against `tests/oracle/jerk.py`: mpmath at 50 digits
//! (the textbook S-curve candidates from rest, t_final within 1e-12 relative; from a
//! moving start a scan over the first arc's duration refined by findroot, within 1e-11),
//! and Ruckig (third order), whose agreement is counted and printed.
//!
//! Moving starts with limits (level 3) have no closed form to hold them to: they are
//! compared with Ruckig alone, counted apart (agree to 1e-9 relative on t_final, differ,
//! refused by Ruckig, with the reasons), and must never be slower than Ruckig.
//!
//! Ruckig's reported failures are among the cases: pantor/ruckig#141 (a valid profile
//! dropped by a 1-ulp comparison), #27 and #194 (large limits), #100 (a moving start
//! with limits), and #80/#109/#201 (durations past Ruckig's 7.6e3 s cap).

use crate::driver::{Draw, ask, python_has};
use bangbang::control::Arcs;
use bangbang::control::jerk::{Problem, Solution, solve};

const INSTALL: &str = "pip install mpmath ruckig";

/// Random cases per run; `JERK_ORACLE_CASES` asks for more (a third of them level 3).
const CASES: usize = 1500;

/// A third moving starts without limits (level 1), a third rests with limits (level 2,
/// each limit present or not), a third moving starts with limits (level 3): a0 and v0
/// drawn up to 1.5 times the limits, so that some starts are outside them and braked.
fn random_problem(draw: &mut Draw) -> Problem {
    let j = draw.wide(2.0).abs();
    let x0 = draw.wide(2.0);
    let xt = if draw.next().is_multiple_of(3) {
        0.0
    } else {
        draw.wide(2.0)
    };
    let kind = draw.next() % 3;
    if kind == 2 {
        let a = draw.wide(1.5).abs();
        let v = draw.wide(1.5).abs();
        let a0 = a * 1.5 * (2.0 * draw.unit() - 1.0);
        let v0 = v * 1.5 * (2.0 * draw.unit() - 1.0);
        let (a_max, v_max) = match draw.next() % 8 {
            0 => (Some(a), None),
            1 => (None, Some(v)),
            _ => (Some(a), Some(v)),
        };
        Problem::general(x0, v0, a0, j, xt, a_max, v_max).expect("valid")
    } else if kind == 0 {
        let v0 = draw.wide(1.5);
        let a0 = if draw.next().is_multiple_of(4) {
            0.0
        } else {
            draw.wide(1.5)
        };
        Problem::general(x0, v0, a0, j, xt, None, None).expect("valid")
    } else {
        let a_max = (!draw.next().is_multiple_of(4)).then(|| draw.wide(1.5).abs());
        let v_max = (!draw.next().is_multiple_of(4)).then(|| draw.wide(1.5).abs());
        Problem::general(x0, 0.0, 0.0, j, xt, a_max, v_max).expect("valid")
    }
}

/// Ruckig's reported failures, with their inputs (one degree of freedom each).
// The inputs as the issues print them (more digits than an f64 keeps).
#[allow(clippy::excessive_precision)]
fn ruckig_issues() -> Vec<Problem> {
    let rest = |x0: f64, xt: f64, v: f64, a: f64, j: f64| {
        Problem::general(x0, 0.0, 0.0, j, xt, Some(a), Some(v)).expect("valid")
    };
    vec![
        // pantor/ruckig#141: a valid profile dropped by a 1-ulp comparison.
        rest(0.0049921875, 0.005, 0.1, 2.5, 2000.0),
        // pantor/ruckig#194: large limits (the fourth axis).
        rest(
            0.0,
            719.0,
            546.454545454545,
            27272.72727272725,
            1363636.363636363,
        ),
        // pantor/ruckig#201 (and the 7.6e3 s cap of #80, #109): v = a = j = 1 over
        // 7599 takes 7599 + 2 s, past the cap.
        rest(0.0, 7599.0, 1.0, 1.0, 1.0),
        // pantor/ruckig#27: large limits, outside Ruckig's numerically stable range then.
        rest(100.0, 1000.0, 2000.0, 18000.0, 190000.0),
        // pantor/ruckig#100: a moving start with limits (fixed in Ruckig 0.6).
        Problem::general(
            0.02853333333333339,
            0.6800000000000006,
            7.999999999999993,
            100.0,
            0.0,
            Some(10.0),
            Some(1.0),
        )
        .expect("valid"),
        // pantor/ruckig#80: its first axis without the limits its start breaks,
        // 51 km away with j = 1.
        Problem::general(
            0.0,
            -6.6706965561032989,
            0.21350997812776198,
            1.0000000000000004,
            51002.562712464198,
            None,
            None,
        )
        .expect("valid"),
    ]
}

fn peaks(solution: &Solution) -> (f64, f64) {
    let problem = solution.problem();
    let mut a = problem.a0().abs();
    let mut v = problem.v0().abs();
    for arc in solution.arcs() {
        a = a.max(arc.end.a.abs());
        v = v.max(arc.end.v.abs());
        if arc.start.a * arc.end.a < 0.0 {
            let (_, v_turn, _) = arc.state_at(arc.t_start - arc.start.a / arc.u);
            v = v.max(v_turn.abs());
        }
    }
    (a, v)
}

#[test]
fn jerk_answers_agree_with_a_50_digit_computation_and_with_ruckig() {
    if !python_has("mpmath, ruckig", INSTALL) {
        return;
    }
    let mut draw = Draw(0x7E4C_0001_5EED_0003);
    let mut problems = ruckig_issues();
    let count = std::env::var("JERK_ORACLE_CASES")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(CASES);
    problems.extend((0..count).map(|_| random_problem(&mut draw)));
    let mut cases = Vec::new();
    let mut answered = 0;
    let mut refused = Vec::new();
    for problem in &problems {
        let solution = match solve(problem) {
            Ok(solution) => solution,
            Err(err) => {
                refused.push(format!("{problem:?}: {err}"));
                continue;
            }
        };
        answered += 1;
        let (peak_a, peak_v) = peaks(&solution);
        let case = serde_json::json!({
            "problem": {
                "x0": problem.x0(), "v0": problem.v0(), "a0": problem.a0(),
                "j_max": problem.j_max(), "x_target": problem.x_target(),
                "a_max": problem.a_max(), "v_max": problem.v_max(),
            },
            "t_final": solution.t_final(),
            "peak_a": peak_a,
            "peak_v": peak_v,
        });
        cases.push(case);
    }
    let answer = ask("jerk.py", &cases);
    println!("refused by bangbang: {}", refused.len());
    for case in refused.iter().take(10) {
        println!("  {case}");
    }
    answer.assert_agreed(answered, "failures");
    let (summary, report) = (&answer.summary, &answer.text);
    assert_eq!(summary["ruckig"]["missing"], 0, "{report}");
    assert!(refused.is_empty(), "{refused:#?}");
    // Level 3 is held to Ruckig: never slower than it (a profile we missed); where we
    // are faster, the property tests hold our path to the limits.
    assert_eq!(summary["level3"]["ruckig_faster"], 0, "{report}");
}
