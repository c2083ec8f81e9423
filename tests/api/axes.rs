//! `/axes/solve`, `/axes/trajectory` and `/axes/figure`: answers worked by hand, the
//! arcs integrated again here, the GET list rules, and every refusal naming its
//! parameter.

use crate::support::{column, number, spawn_app};
use serde_json::{Value, json};

/// The issue's two axes in second order: axis 1 rests and moves 3 with v_max 1, a 2;
/// axis 2 starts at 1 moving at +0.5 and goes to −1.
const SECOND: &str = "x0=0,1&v0=0,0.5&x_target=3,-1&v_max=1&a_max=2";

fn body_of(axes: Value, rest: Value) -> String {
    let mut body = json!({ "axes": axes });
    if let (Some(body), Some(rest)) = (body.as_object_mut(), rest.as_object()) {
        body.extend(rest.clone());
    }
    body.to_string()
}

/// Integrates one axis's arcs from its start with only their controls and durations
/// (the acceleration u in second order, the jerk j in third) and returns (x, v, a) at
/// the end, checking every arc's reported states on the way.
fn integrate(axis: &Value, x0: f64, v0: f64) -> (f64, f64, f64) {
    let (mut x, mut v, mut a) = (x0, v0, 0.0);
    let mut t = 0.0;
    for arc in axis["arcs"].as_array().expect("arcs") {
        assert_eq!(number(&arc["t_start"]), t, "contiguous: {arc}");
        let d = number(&arc["t_end"]) - t;
        let j = if arc["u"].is_number() {
            a = number(&arc["u"]);
            0.0
        } else {
            number(&arc["j"])
        };
        let close = |got: f64, want: f64| (got - want).abs() <= 1e-12 * (1.0 + want.abs());
        assert!(
            close(number(&arc["x_start"]), x) && close(number(&arc["v_start"]), v),
            "{arc}"
        );
        x += d * (v + d * (a / 2.0 + j * d / 6.0));
        v += d * (a + j * d / 2.0);
        a += j * d;
        t = number(&arc["t_end"]);
        assert!(
            close(number(&arc["x_end"]), x) && close(number(&arc["v_end"]), v),
            "{arc}"
        );
    }
    (x, v, a)
}

#[tokio::test]
async fn time_synchronization_slows_the_faster_axis_to_the_slower_ones_least_time() {
    let app = spawn_app().await;
    let body = app.get_json(&format!("/axes/solve?{SECOND}")).await;
    // By hand. Axis 1: push 0.5 s to v_max (0.25 covered), cruise 2.5 s, brake 0.5 s: 3.5 s.
    // Axis 2: brake 0.25 s from 0.5 to 0 (0.0625 on), push back 0.5 s to −1 (0.25),
    // cruise (2.0625 − 0.5)/1 = 1.5625 s, brake 0.5 s (0.25): 2.8125 s.
    assert_eq!(body["order"], 2);
    assert_eq!(body["synchronization"], "time");
    assert!(body["reason"].is_null());
    let axes = body["axes"].as_array().expect("axes");
    assert!((number(&axes[0]["t_min"]) - 3.5).abs() < 1e-12);
    assert!((number(&axes[1]["t_min"]) - 2.8125).abs() < 1e-12);
    assert_eq!(number(&body["t_final"]), 3.5);
    assert_eq!(body["limiting_axis"], 1);
    for (axis, (x0, v0, target)) in axes.iter().zip([(0.0, 0.0, 3.0), (1.0, 0.5, -1.0)]) {
        let arcs = axis["arcs"].as_array().expect("arcs");
        assert_eq!(
            number(&arcs[arcs.len() - 1]["t_end"]),
            3.5,
            "every axis arrives at t_final"
        );
        let (x, v, _) = integrate(axis, x0, v0);
        assert!((x - target).abs() < 1e-12 && v.abs() < 1e-12, "{x} {v}");
        for arc in arcs {
            assert!(number(&arc["u"]).abs() <= 2.0 && number(&arc["v_end"]).abs() <= 1.0 + 1e-12);
        }
    }
    // The same problem as a JSON body, the axes as objects.
    let posted = app
        .post_json(
            "/axes/solve",
            &body_of(
                json!([{"x0": 0, "x_target": 3, "v_max": 1, "a_max": 2},
                       {"x0": 1, "v0": 0.5, "x_target": -1, "v_max": 1, "a_max": 2}]),
                json!({}),
            ),
        )
        .await;
    assert_eq!(posted.status(), 200);
    assert_eq!(posted.json::<Value>().await.expect("JSON"), body);
}

#[tokio::test]
async fn phase_synchronization_keeps_to_the_line_and_none_lets_each_axis_finish_alone() {
    let app = spawn_app().await;
    let third = "x0=0,1&x_target=3,-1&v_max=1,2&a_max=2,1&j_max=5";
    let phase = app
        .get_json(&format!(
            "/axes/trajectory?{third}&synchronization=phase&samples=50"
        ))
        .await;
    assert_eq!(phase["solution"]["synchronization"], "phase");
    assert_eq!(phase["solution"]["order"], 3);
    let (x1, x2) = (column(&phase, "x_1"), column(&phase, "x_2"));
    // On the line from (0, 1) to (3, −1): x2 − 1 = −(2/3)·x1 at every sample.
    for (a, b) in x1.iter().zip(&x2) {
        assert!((b - 1.0 + 2.0 / 3.0 * a).abs() < 1e-12, "{a} {b}");
    }
    let time = app.get_json(&format!("/axes/solve?{third}")).await;
    let none = app
        .get_json(&format!("/axes/solve?{third}&synchronization=none"))
        .await;
    // The straight line costs time; none ends when its slowest axis does.
    assert!(number(&phase["solution"]["t_final"]) > number(&time["t_final"]));
    assert_eq!(none["t_final"], time["t_final"]);
    for axis in none["axes"].as_array().expect("axes") {
        let arcs = axis["arcs"].as_array().expect("arcs");
        assert_eq!(arcs[arcs.len() - 1]["t_end"], axis["t_min"]);
        assert!(
            arcs.iter()
                .all(|arc| number(&arc["j"]).abs() == 5.0 || arc["j"] == 0.0)
        );
    }
    // Moving starts not along the line fall back to time, and say why.
    let fallback = app
        .get_json("/axes/solve?x0=0,0&v0=1,0&x_target=3,3&a_max=1&synchronization=phase")
        .await;
    assert_eq!(fallback["synchronization"], "time");
    assert!(
        fallback["reason"]
            .as_str()
            .unwrap_or("")
            .contains("start velocity"),
        "{fallback}"
    );
    // Along the line they do not.
    let along = app
        .get_json("/axes/solve?x0=0,0&v0=0.5,1&x_target=1,2&a_max=1&synchronization=phase")
        .await;
    assert_eq!(along["synchronization"], "phase", "{along}");
}

#[tokio::test]
async fn a_synchronized_move_waits_past_a_blocked_span_and_a_duration_inside_one_is_refused() {
    let app = spawn_app().await;
    // Axis 1 moves backward at 2 with a = 1 and must end 1 further on, still at −2: it can
    // arrive from √20 − 4 until 4 − √12, then again from 4 + √12 (the farthest reach
    // T²/4 − 2T of a peak w = T/2 − 2 passes the target and comes back).
    let blocked = "x0=0&v0=-2&x_target=-1&v_target=-2&a_max=1";
    let alone = app.get_json(&format!("/axes/solve?{blocked}")).await;
    let span = &alone["axes"][0]["blocked"][0];
    assert!(
        (number(&span[0]) - (4.0 - 12f64.sqrt())).abs() < 1e-12,
        "{alone}"
    );
    assert!(
        (number(&span[1]) - (4.0 + 12f64.sqrt())).abs() < 1e-12,
        "{alone}"
    );
    assert!((number(&alone["t_final"]) - (20f64.sqrt() - 4.0)).abs() < 1e-12);
    // Axis 2 alone takes 2 s (rest to rest over 1 with a = 1): inside axis 1's span, so
    // both arrive when the span ends.
    let both = app
        .get_json("/axes/solve?x0=0,0&v0=-2,0&x_target=-1,1&v_target=-2,0&a_max=1")
        .await;
    assert!(
        (number(&both["t_final"]) - (4.0 + 12f64.sqrt())).abs() < 1e-12,
        "{both}"
    );
    assert_eq!(both["limiting_axis"], 1);
    let (x, v, _) = integrate(&both["axes"][0], 0.0, -2.0);
    assert!((x + 1.0).abs() < 1e-12 && (v + 2.0).abs() < 1e-12);
    let refused = app
        .refusals(&format!(
            "GET 422 duration /axes/solve?{blocked}&duration=1"
        ))
        .await;
    let detail = refused[0]["detail"].as_str().unwrap_or("");
    assert!(detail.contains("cannot arrive between"), "{detail}");
    // Any other duration at least the least one is kept exactly.
    let kept = app
        .get_json(&format!("/axes/solve?{SECOND}&duration=5"))
        .await;
    assert_eq!(number(&kept["t_final"]), 5.0);
    for (axis, (x0, v0, target)) in kept["axes"]
        .as_array()
        .expect("axes")
        .iter()
        .zip([(0.0, 0.0, 3.0), (1.0, 0.5, -1.0)])
    {
        let (x, v, _) = integrate(axis, x0, v0);
        assert!((x - target).abs() < 1e-12 && v.abs() < 1e-12, "{x} {v}");
    }
}

#[tokio::test]
async fn the_trajectory_lists_every_axis_on_one_grid_with_every_switch_in_json_and_csv() {
    let app = spawn_app().await;
    let body = app
        .get_json(&format!("/axes/trajectory?{SECOND}&samples=20"))
        .await;
    let t = column(&body, "t");
    for name in ["x_1", "v_1", "a_1", "x_2", "v_2", "a_2"] {
        assert_eq!(column(&body, name).len(), t.len(), "{name}");
    }
    assert!(body["x_3"].is_null());
    for axis in body["solution"]["axes"].as_array().expect("axes") {
        for switch in axis["switch_times"].as_array().expect("switches") {
            assert!(t.contains(&number(switch)), "{switch} among the samples");
        }
    }
    let (rows, _) = app
        .get_csv(
            &format!("/axes/trajectory?{SECOND}&samples=20&format=csv"),
            "t,x_1,v_1,a_1,x_2,v_2,a_2",
        )
        .await;
    assert_eq!(rows.len(), t.len());
    assert_eq!(rows.iter().map(|row| row[0]).collect::<Vec<_>>(), t);
}

#[tokio::test]
async fn the_get_lists_give_one_value_per_axis_or_one_for_all() {
    let app = spawn_app().await;
    let broadcast = app
        .get_json("/axes/solve?x0=0,1,2&x_target=3&a_max=2")
        .await;
    assert_eq!(broadcast["axes"].as_array().map(Vec::len), Some(3));
    let problem = app
        .get_problem("/axes/solve?x0=0,1&x_target=3,2,1&a_max=2", 422, Some("x0"))
        .await;
    assert!(
        problem["detail"]
            .as_str()
            .unwrap_or("")
            .contains("one value per axis")
    );
    app.get_problem("/axes/solve?x_target=3&a_max=2", 422, Some("x0"))
        .await;
    app.get_problem("/axes/solve?x0=&x_target=3&a_max=2", 422, Some("x0"))
        .await;
    let seventeen = vec!["0"; 17].join(",");
    app.get_problem(
        &format!("/axes/solve?x0={seventeen}&x_target=1&a_max=2"),
        422,
        Some("x0"),
    )
    .await;
    app.get_problem("/axes/solve?x0=0,a&x_target=1&a_max=2", 422, Some("x0"))
        .await;
}

#[tokio::test]
async fn every_rule_is_a_422_naming_its_parameter_by_get_and_by_post() {
    let app = spawn_app().await;
    // Mixed orders, a moving start or a target acceleration in third order, a start
    // acceleration in second, no bound, starts and targets outside the limits, bounds of
    // the wrong sign, an unknown word, durations too short, negative or with none.
    app.refusals(
        r#"
        GET 422 j_max /axes/solve?x0=0,1&x_target=3,-1&a_max=2&j_max=5,
        GET 422 v0 /axes/solve?x0=0,1&x_target=3,-1&a_max=2&j_max=5,5&v0=0,0.5
        GET 422 a_target /axes/solve?x0=0,1&x_target=3,-1&a_max=2&j_max=5&a_target=0,1
        GET 422 a0 /axes/solve?x0=0,1&x_target=3,-1&a_max=2&a0=1
        GET 422 a_max /axes/solve?x0=0,1&x_target=3,-1&v_max=1
        GET 422 v0 /axes/solve?x0=0,1&x_target=3,-1&a_max=2&v0=2,0&v_max=1
        GET 422 v_target /axes/solve?x0=0,1&x_target=3,-1&a_max=2&v_target=0,-3&v_max=1
        GET 422 v_min /axes/solve?x0=0,1&x_target=3,-1&a_max=2&v_min=1
        GET 422 a_min /axes/solve?x0=0,1&x_target=3,-1&a_max=2&a_min=0
        GET 422 a_max /axes/solve?x0=0,1&x_target=3,-1&a_max=0
        GET 422 j_max /axes/solve?x0=0,1&x_target=3,-1&a_max=2&j_max=0
        GET 422 synchronization /axes/solve?x0=0,1&x_target=3,-1&a_max=2&synchronization=fast
        GET 422 duration /axes/solve?x0=0,1&x_target=3,-1&a_max=2&duration=-1
        GET 422 duration /axes/solve?x0=0,1&x_target=3,-1&a_max=2&duration=0.5
        GET 422 duration /axes/solve?x0=0,1&x_target=3,-1&a_max=2&duration=9&synchronization=none
        GET 422 v_max /axes/solve?x0=0,1&x_target=3,-1&a_max=2&v_max=1e13
        GET 400 speed /axes/solve?x0=0,1&x_target=3,-1&a_max=2&speed=1
        POST 422 axes[1].j_max /axes/solve {"axes": [{"x0": 0, "x_target": 3, "a_max": 2}, {"x0": 0, "x_target": 3, "a_max": 2, "j_max": 5}]}
        POST 422 axes[0].v0 /axes/solve {"axes": [{"x0": 0, "x_target": 3, "a_max": 2, "v0": "fast"}]}
        POST 422 axes[0].x0 /axes/solve {"axes": [{"x0": null, "x_target": 3, "a_max": 2}]}
        POST 400 axes[0].speed /axes/solve {"axes": [{"x0": 0, "x_target": 3, "a_max": 2, "speed": 1}]}
        POST 422 axes[0].v_target /axes/solve {"axes": [{"x0": 0, "x_target": 3, "a_max": 2, "v_max": 1, "v_target": 2}]}
        POST 422 axes[0] /axes/solve {"axes": [1]}
        POST 422 axes /axes/solve {"axes": []}
        POST 422 axes /axes/solve {"axes": {"x0": 0}}
        POST 422 axes /axes/solve {"synchronization": "time"}
        POST 422 duration /axes/solve {"axes": [{"x0": 0, "x_target": 3, "a_max": 2}], "duration": 0.1}
        POST 400 x0 /axes/solve {"axes": [{"x0": 0, "x_target": 3, "a_max": 2}], "x0": [0]}
        "#,
    )
    .await;
}

#[tokio::test]
async fn the_figures_draw_the_three_paths_and_the_velocities() {
    let app = spawn_app().await;
    let query = "x0=0,1&x_target=3,-1&v_max=1,2&a_max=2,1&j_max=5";
    // The path names the three synchronizations; the velocities, the one asked.
    for (file, words) in [
        ("path.svg", vec!["none", "time", "phase"]),
        ("motion.svg", vec!["phase synchronization", "axis 2"]),
    ] {
        let sync = if file == "motion.svg" {
            "&synchronization=phase"
        } else {
            ""
        };
        let response = app.get(&format!("/axes/figure/{file}?{query}{sync}")).await;
        let kind = response.headers()["content-type"].clone();
        assert_eq!(
            (response.status().as_u16(), kind.to_str().ok()),
            (200, Some("image/svg+xml"))
        );
        let svg = response.text().await.expect("SVG");
        assert!(
            words.iter().all(|word| svg.contains(word)),
            "{file}: {words:?}"
        );
    }
    app.refusals(&format!("GET 404 file /axes/figure/phase.svg?{query}"))
        .await;
}
