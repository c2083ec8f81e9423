//! The exercises' answers against `tests/oracle/exercise.py`, which computes every part of
//! every model from a drawn problem's parameters alone (mpmath, Ruckig; see the script).
//! For each model an exercise asks every part; for each of [`SEEDS`] seeds (drawn over the
//! 32-bit range) the student's problem is drawn (GET /exercise/problem) and its parameters
//! sent to the oracle. Then POST /exercise/check scores the oracle's answers full marks,
//! agrees with them to [`AGREE`] relative in `expected`, and scores zero for answers three
//! tolerances off (every number and point coordinate moved by 3·tolerance of its scale, the
//! sign flipped, the count one more).
//!
//! Needs python3 with `mpmath`, `ruckig` and `scipy` (crane.py, whose integration it uses,
//! imports scipy). Without them the test prints a notice and passes, unless `CI` is set:
//! then it fails.

use crate::driver::{Draw, ask, python_has};
use crate::support::{TestApp, spawn_app};
use serde_json::{Map, Value, json};
use std::collections::BTreeMap;

/// The seeds drawn for each exercise.
const SEEDS: u64 = 25;
/// How close `expected` must be to the oracle's value, relative to the part's scale.
const AGREE: f64 = 1e-9;
/// How many tolerances off a wrong answer is.
const OFF: f64 = 3.0;

/// Exercises asking every part of each model: with the round numbers a teacher picks (and
/// starts on the grid that lie on a border between two shapes of answer), and with
/// bounds apart from 1, so that no factor of a bound can hide; the double integrator
/// also with asymmetric bounds and a moving target.
fn definitions() -> Vec<Value> {
    let double = [
        "first_control",
        "t_switch",
        "t_final",
        "switches",
        "switch_point",
    ];
    vec![
        json!({"model": "double", "ask": double, "ranges": {"x0": [-10, 10], "v0": [-5, 5]},
               "fixed": {"u_max": 2}, "step": 0.5, "tolerance": 0.01}),
        json!({"model": "double", "ask": double, "ranges": {"x0": [-10, 10], "v0": [-4, 4]},
               "fixed": {"u_max": 2, "u_min": -1, "v_target": 1}, "step": 0.5,
               "tolerance": 0.02}),
        json!({"model": "jerk", "ask": ["t_final", "switches"],
               "ranges": {"x0": [-10, 10], "v0": [-2, 2]},
               "fixed": {"j_max": 1, "a_max": 1, "v_max": 2}, "step": 0.5, "tolerance": 0.01}),
        json!({"model": "jerk", "ask": ["switches", "t_final"],
               "ranges": {"x0": [-10, 10], "v0": [-2.5, 2.5]},
               "fixed": {"j_max": 2, "a_max": 1.5, "v_max": 2.5}, "step": 0.25,
               "tolerance": 0.01}),
        json!({"model": "oscillator", "ask": ["t_final", "switches"],
               "ranges": {"x0": [-5, 5], "v0": [-5, 5]}, "fixed": {"omega": 1, "u_max": 1},
               "step": 0.5, "tolerance": 0.01}),
        json!({"model": "oscillator", "ask": ["switches", "t_final"],
               "ranges": {"x0": [-3, 3], "v0": [-6, 6]}, "fixed": {"omega": 2, "u_max": 3},
               "step": 0.25, "tolerance": 0.01}),
        json!({"model": "crane", "ask": ["t_final", "residual_sway"],
               "ranges": {"x_target": [-20, 20]}, "fixed": {"a_max": 1, "length": 5},
               "step": 0.5, "tolerance": 0.05}),
        json!({"model": "crane", "ask": ["residual_sway", "t_final"],
               "ranges": {"x_target": [-40, 40]}, "fixed": {"a_max": 0.6, "length": 12},
               "step": 0.1, "tolerance": 0.01}),
    ]
}

/// A student's problem: its exercise's code, its seed, and GET /exercise/problem's answer.
struct Drawn {
    code: String,
    seed: u64,
    problem: Value,
}

impl Drawn {
    fn param(&self, name: &str) -> f64 {
        self.problem["params"][name].as_f64().unwrap_or(0.0)
    }

    fn tolerance(&self) -> f64 {
        self.problem["tolerance"].as_f64().expect("a tolerance")
    }

    fn asked(&self) -> Vec<String> {
        let ask = self.problem["ask"].as_array().expect("the asked parts");
        ask.iter()
            .map(|part| part.as_str().expect("a part's name").to_owned())
            .collect()
    }

    /// The scale of each coordinate's tolerance beyond its own magnitude (the start's, for
    /// the switch point).
    fn scale(&self, part: &str) -> [f64; 2] {
        match part {
            "switch_point" => [self.param("x0").abs(), self.param("v0").abs()],
            _ => [0.0, 0.0],
        }
    }

    async fn check(&self, app: &TestApp, answers: &Map<String, Value>) -> Value {
        let body = json!({"e": self.code, "seed": self.seed, "answers": answers});
        let response = app.post_json("/exercise/check", &body.to_string()).await;
        assert_eq!(response.status(), 200, "POST /exercise/check {body}");
        response.json().await.expect("a JSON body")
    }
}

/// `value` moved by `OFF` tolerances of `scale` (the larger of its magnitude and `floor`).
fn off(value: f64, floor: f64, tolerance: f64) -> f64 {
    value + OFF * tolerance * value.abs().max(floor)
}

/// A wrong answer to each part: three tolerances off, the other sign, one more.
fn wrong(part: &str, right: &Value, scale: [f64; 2], tolerance: f64) -> Value {
    let number = |value: &Value| value.as_f64().expect("a number");
    match right {
        Value::String(sign) => json!(if sign == "+" { "-" } else { "+" }),
        Value::Number(count) if part == "switches" => json!(count.as_u64().expect("a count") + 1),
        Value::Number(_) => json!(off(number(right), scale[0], tolerance)),
        Value::Object(point) => json!({
            "x": off(number(&point["x"]), scale[0], tolerance),
            "v": off(number(&point["v"]), scale[1], tolerance),
        }),
        _ => panic!("no answer of this shape: {part} {right}"),
    }
}

/// How far `expected` is from the oracle's `want`, relative to each coordinate's scale
/// (infinite when the shapes or a sign or count differ).
fn disagreement(expected: &Value, want: &Value, scale: [f64; 2]) -> f64 {
    let relative = |got: &Value, want: &Value, floor: f64| match (got.as_f64(), want.as_f64()) {
        (Some(got), Some(want)) => (got - want).abs() / want.abs().max(floor).max(1e-300),
        _ => f64::INFINITY,
    };
    match want {
        Value::Object(point) => relative(&expected["x"], &point["x"], scale[0]).max(relative(
            &expected["v"],
            &point["v"],
            scale[1],
        )),
        Value::Number(number) if number.is_f64() => relative(expected, want, 0.0),
        _ if expected == want => 0.0,
        _ => f64::INFINITY,
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_part_scores_the_oracles_answer_and_not_one_three_tolerances_off() {
    if !python_has(
        "mpmath, ruckig, numpy, scipy",
        "pip install mpmath ruckig scipy",
    ) {
        return;
    }
    let started = std::time::Instant::now();
    let app = spawn_app().await;
    let mut seeds = Draw(0xE8E2_C15E_0000_0026);
    let mut drawn = Vec::new();
    for definition in definitions() {
        let response = app.post_json("/exercise", &definition.to_string()).await;
        assert_eq!(response.status(), 200, "POST /exercise {definition}");
        let created: Value = response.json().await.expect("a JSON body");
        let code = created["code"].as_str().expect("a code").to_owned();
        for _ in 0..SEEDS {
            // Anywhere in the 32-bit seeds a student may get.
            let seed = seeds.next() >> 32;
            let problem = app
                .get_json(&format!("/exercise/problem?e={code}&seed={seed}"))
                .await;
            drawn.push(Drawn {
                code: code.clone(),
                seed,
                problem,
            });
        }
    }
    let cases: Vec<Value> = drawn
        .iter()
        .map(|d| json!({"model": d.problem["model"], "params": d.problem["params"]}))
        .collect();
    let report = tokio::task::spawn_blocking(move || ask("exercise.py", &cases))
        .await
        .expect("the oracle finishes");
    let failing = &report.summary["failing"];
    assert!(report.agreed, "the oracle answers every case: {failing}");
    let answers = report.summary["answers"].as_array().expect("the answers");
    assert_eq!(answers.len(), drawn.len(), "{}", report.text);

    let mut faults = Vec::new();
    // The worst disagreement of each model's part, with the problem it came from.
    let mut worst: BTreeMap<String, (f64, Value)> = BTreeMap::new();
    let mut per_model: BTreeMap<String, usize> = BTreeMap::new();
    for (d, oracle) in drawn.iter().zip(answers) {
        let model = d.problem["model"].as_str().expect("a model").to_owned();
        *per_model.entry(model.clone()).or_default() += 1;
        let params = &d.problem["params"];
        let (asked, tolerance) = (d.asked(), d.tolerance());
        let mut right = Map::new();
        let mut off = Map::new();
        for part in &asked {
            let Some(value) = oracle.get(part) else {
                faults.push(format!(
                    "{model} {params}: the oracle has no {part}: {oracle}"
                ));
                continue;
            };
            right.insert(part.clone(), value.clone());
            off.insert(part.clone(), wrong(part, value, d.scale(part), tolerance));
        }
        let checked = d.check(&app, &right).await;
        if checked["score"] != checked["max"] {
            faults.push(format!(
                "{model} {params}: the oracle's answers {right:?} scored {} of {}: {checked}",
                checked["score"], checked["max"]
            ));
        }
        for result in checked["parts"].as_array().expect("the parts") {
            let part = result["ask"].as_str().expect("a part").to_owned();
            let Some(want) = right.get(&part) else {
                continue;
            };
            let apart = disagreement(&result["expected"], want, d.scale(&part));
            if apart > AGREE {
                faults.push(format!(
                    "{model} {params}: {part} expected {} but the oracle has {want}",
                    result["expected"]
                ));
            }
            let entry = worst
                .entry(format!("{model} {part}"))
                .or_insert((0.0, Value::Null));
            if apart > entry.0 || entry.1.is_null() {
                *entry = (apart, params.clone());
            }
        }
        let missed = d.check(&app, &off).await;
        if missed["score"] != 0 {
            faults.push(format!(
                "{model} {params}: answers {OFF} tolerances off {off:?} scored {}: {missed}",
                missed["score"]
            ));
        }
    }
    println!("cases per model: {per_model:?}");
    for (part, (apart, params)) in &worst {
        println!("worst relative disagreement, {part}: {apart:.3e} at {params}");
    }
    println!("{:.1} s in all", started.elapsed().as_secs_f64());
    assert!(faults.is_empty(), "{}", faults.join("\n"));
}
