//! `/crane/solve` and `/crane/trajectory`: the answers with the plain and shaped moves
//! beside them, theta with a rope length, CSV, and the errors.

use crate::support::{column, number, sampled_columns, spawn_app};
use serde_json::Value;
use std::f64::consts::PI;

#[tokio::test]
async fn a_move_has_three_switches_between_the_plain_and_the_shaped_times() {
    let app = spawn_app().await;
    let by_get = app
        .get_and_post_json("/crane/solve?x_target=10&a_max=1&length=9.80665")
        .await;
    assert_eq!(by_get["omega"], 1.0);
    assert_eq!(by_get["length"], 9.80665);
    assert_eq!(by_get["switches"], 3);
    let t = number(&by_get["t_final"]);
    let plain = number(&by_get["bang_bang"]["t_final"]);
    let shaped = number(&by_get["zv_shaped"]["t_final"]);
    assert!((plain - 2.0 * 10f64.sqrt()).abs() < 1e-14);
    assert!((shaped - plain - PI).abs() < 1e-14);
    assert!(plain < t && t < shaped, "{plain} < {t} < {shaped}");
    // 4·(a/ω²)·sin²(ω·√(d/a)/2), the plain move's sway.
    let sway = 4.0 * (10f64.sqrt() / 2.0).sin().powi(2);
    assert!((number(&by_get["bang_bang"]["residual_sway"]) - sway).abs() < 1e-13);
    let summary = by_get["summary"].as_str().unwrap();
    assert!(summary.contains("longer than the plain") && summary.contains("shorter than the ZV"));
    let arcs = by_get["arcs"].as_array().unwrap();
    assert_eq!(arcs.len(), 4);
    let last = &arcs[3];
    assert_eq!(
        [
            &last["p_end"],
            &last["v_end"],
            &last["q_end"],
            &last["w_end"]
        ],
        [
            &Value::from(10.0),
            &Value::from(0.0),
            &Value::from(0.0),
            &Value::from(0.0)
        ]
    );
    // Antisymmetric about T/2.
    let switches = column(&by_get, "switch_times");
    assert!((switches[1] - t / 2.0).abs() < 1e-13);
    assert!((switches[0] + switches[2] - t).abs() < 1e-13);
}

#[tokio::test]
async fn where_the_plain_move_leaves_no_sway_there_is_one_switch() {
    let app = spawn_app().await;
    // ω = 2π/√(d/a) for d = a = 1: omega = 2π.
    let body = app
        .get_json(&format!(
            "/crane/solve?x_target=-1&a_max=1&omega={}",
            2.0 * PI
        ))
        .await;
    assert_eq!(body["switches"], 1);
    assert!(body["length"].is_null());
    assert!(number(&body["bang_bang"]["residual_sway"]) < 1e-14);
    assert_eq!(body["arcs"][0]["u"], -1.0);
}

#[tokio::test]
async fn the_trajectory_has_theta_with_a_length_and_every_switch() {
    let app = spawn_app().await;
    let body = app
        .get_json("/crane/trajectory?x_target=5&a_max=2&length=3&samples=40")
        .await;
    let [_t, q, theta, ..] = sampled_columns(&body, ["t", "q", "theta", "p", "v", "w", "u"]);
    for (theta, q) in theta.iter().zip(&q) {
        assert_eq!(*theta, q / 3.0);
    }
    let by_omega = app
        .get_json("/crane/trajectory?x_target=5&a_max=2&omega=1.5&samples=10")
        .await;
    assert!(by_omega.get("theta").is_none());
}

#[tokio::test]
async fn trajectory_csv_has_the_header_t_p_v_q_w_u_and_theta_with_a_length() {
    let app = spawn_app().await;
    let (rows, _) = app
        .get_csv(
            "/crane/trajectory?x_target=5&a_max=2&omega=1.5&samples=4&format=csv",
            "t,p,v,q,w,u",
        )
        .await;
    assert_eq!(rows[0], vec![0.0, 0.0, 0.0, 0.0, 0.0, 2.0]);
    let (rows, _) = app
        .get_csv(
            "/crane/trajectory?x_target=5&a_max=2&length=3&samples=4&format=csv",
            "t,p,v,q,w,u,theta",
        )
        .await;
    let last = rows.last().expect("a last row");
    assert_eq!(last[1..], [5.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
}

/// The plain move's state (p, v, q, w) at each of `times` (ascending, from 0), by a
/// fourth-order Runge–Kutta integration of p″ = u, q″ = −ω²·q − u with steps of at most
/// 1 ms, u = ±a_max toward the target until T/2, the opposite until T = 2·√(|x|/a_max),
/// and 0 after; each step lies within one of those pieces.
fn integrated_plain_move(times: &[f64], x_target: f64, a_max: f64, omega: f64) -> Vec<[f64; 4]> {
    let end = 2.0 * (x_target.abs() / a_max).sqrt();
    let push = x_target.signum() * a_max;
    let control = |t: f64| {
        if t < end / 2.0 {
            push
        } else if t < end {
            -push
        } else {
            0.0
        }
    };
    let slope = |s: [f64; 4], u: f64| [s[1], u, s[3], -omega * omega * s[2] - u];
    let mut state = [0.0; 4];
    let mut now = 0.0;
    let mut states = Vec::with_capacity(times.len());
    for &time in times {
        // Pieces end at T/2 and at T, so that u is constant over every step.
        let mut stops: Vec<f64> = [end / 2.0, end]
            .into_iter()
            .filter(|&stop| now < stop && stop < time)
            .collect();
        stops.push(time);
        for stop in stops {
            let span = stop - now;
            let steps = (span / 1e-3).ceil().max(1.0);
            let h = span / steps;
            let u = control(now + span / 2.0);
            for _ in 0..steps as usize {
                let add =
                    |s: [f64; 4], k: [f64; 4], f: f64| std::array::from_fn(|i| s[i] + f * k[i]);
                let k1 = slope(state, u);
                let k2 = slope(add(state, k1, h / 2.0), u);
                let k3 = slope(add(state, k2, h / 2.0), u);
                let k4 = slope(add(state, k3, h), u);
                state = std::array::from_fn(|i| {
                    state[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                });
            }
            now = stop;
        }
        states.push(state);
    }
    states
}

#[tokio::test]
async fn the_trajectory_samples_the_plain_move_and_its_free_swing_as_an_integration_of_the_crane_does()
 {
    let app = spawn_app().await;
    for (query, x_target, a_max, omega, length) in [
        (
            "x_target=10&a_max=1&length=5",
            10.0,
            1.0,
            (9.80665f64 / 5.0).sqrt(),
            Some(5.0),
        ),
        ("x_target=-7&a_max=2&omega=3", -7.0, 2.0, 3.0, None),
    ] {
        let body = app
            .get_json(&format!("/crane/trajectory?{query}&samples=60"))
            .await;
        let plain = &body["bang_bang"];
        let t = column(plain, "t");
        let end = 2.0 * (f64::abs(x_target) / a_max).sqrt();
        assert!(t.len() >= 60, "{query}: {} samples", t.len());
        assert!(t.windows(2).all(|w| w[0] < w[1]), "{query}: ascending");
        assert_eq!(t[0], 0.0);
        // A sway period and a half past the later move's end.
        let t_final = number(&body["solution"]["t_final"]);
        let horizon = t_final.max(end) + 3.0 * PI / omega;
        assert!(
            (t[t.len() - 1] - horizon).abs() < 1e-12 * horizon,
            "{query}"
        );
        for instant in [end / 2.0, end] {
            assert!(
                t.iter().any(|&s| (s - instant).abs() < 1e-12 * end),
                "{query}: {instant} is sampled"
            );
        }
        let (p, v, q, w, u) = (
            column(plain, "p"),
            column(plain, "v"),
            column(plain, "q"),
            column(plain, "w"),
            column(plain, "u"),
        );
        let scale = x_target.abs().max(a_max / (omega * omega));
        for (i, expected) in integrated_plain_move(&t, x_target, a_max, omega)
            .into_iter()
            .enumerate()
        {
            let got = [p[i], v[i], q[i], w[i]];
            for (name, (got, expected)) in ["p", "v", "q", "w"].iter().zip(got.iter().zip(expected))
            {
                assert!(
                    (got - expected).abs() < 1e-8 * scale,
                    "{query}: {name} at t = {}: {got} vs {expected}",
                    t[i]
                );
            }
            let applied = if t[i] < end / 2.0 - 1e-12 {
                x_target.signum() * a_max
            } else if t[i] < end - 1e-12 {
                -x_target.signum() * a_max
            } else {
                0.0
            };
            assert_eq!(u[i], applied, "{query}: u at t = {}", t[i]);
        }
        // After the move the load swings with the residual sway the solution states.
        let sway = number(&body["solution"]["bang_bang"]["residual_sway"]);
        let last = t.len() - 1;
        assert!(
            (q[last].hypot(w[last] / omega) - sway).abs() < 1e-8 * scale,
            "{query}"
        );
        match length {
            Some(length) => {
                let theta = column(plain, "theta");
                assert!(theta.iter().zip(&q).all(|(theta, q)| *theta == q / length));
            }
            None => assert!(plain.get("theta").is_none()),
        }
    }
}
