//! `/oscillator/solve` and `/oscillator/trajectory`: the answers, the switching curve,
//! the samples, CSV, caching, and the errors.

use crate::support::{column, number, sampled_columns, spawn_app};
use std::f64::consts::PI;

#[tokio::test]
async fn from_4_0_it_takes_a_full_period_with_one_switch_by_get_and_post() {
    let app = spawn_app().await;
    // By hand: half a turn about (1, 0) to (−2, 0), then the upper semicircle about
    // (−1, 0) to the origin: 2π, one switch at π.
    let by_get = app
        .get_and_post_json("/oscillator/solve?x0=4&v0=0&omega=1&u_max=1")
        .await;
    assert!((number(&by_get["t_final"]) - 2.0 * PI).abs() < 1e-14);
    assert_eq!(by_get["switches"], 1);
    assert!((number(&by_get["switch_times"][0]) - PI).abs() < 1e-14);
    let arcs = by_get["arcs"].as_array().unwrap();
    assert_eq!(arcs.len(), 2);
    assert_eq!(arcs[0]["u"], 1.0);
    assert_eq!(arcs[1]["u"], -1.0);
    assert_eq!(
        (arcs[1]["x_end"].clone(), arcs[1]["v_end"].clone()),
        (0.0.into(), 0.0.into())
    );
    assert!(by_get.get("switching_curve").is_none());
}

#[tokio::test]
async fn a_far_start_needs_many_switches_pi_over_omega_apart() {
    let app = spawn_app().await;
    let body = app
        .get_json("/oscillator/solve?x0=30&v0=-5&omega=2&u_max=4&curve=true")
        .await;
    let switches = column(&body, "switch_times");
    assert_eq!(body["switches"], switches.len());
    // R = u_max/ω² = 1; the start is about 30.4 R from the origin: about 15 switches.
    assert!((14..=16).contains(&switches.len()), "{}", switches.len());
    for pair in switches.windows(2) {
        assert!((pair[1] - pair[0] - PI / 2.0).abs() < 1e-12);
    }
    let curve = body["switching_curve"].as_array().unwrap();
    let reach = curve
        .iter()
        .map(|arc| number(&arc["x_center"]).abs() + number(&arc["radius"]))
        .fold(0.0, f64::max);
    assert!(reach >= 30.0);
    assert_eq!(curve[0]["radius"], 1.0);
}

#[tokio::test]
async fn trajectory_samples_include_every_switch_and_reach_the_origin() {
    let app = spawn_app().await;
    let body = app
        .get_json("/oscillator/trajectory?x0=7&v0=3&omega=1.5&u_max=2&samples=60")
        .await;
    let [t, x, v, u] = sampled_columns(&body, ["t", "x", "v", "u"]);
    assert!(t.len() >= 60);
    assert_eq!(
        (x[x.len() - 1], v[v.len() - 1], u[u.len() - 1]),
        (0.0, 0.0, 0.0)
    );
    // Each sample follows from the one before under its control (the textbook solution).
    let omega: f64 = 1.5;
    for i in 1..t.len() {
        let tau = t[i] - t[i - 1];
        let c = u[i - 1] / (omega * omega);
        let expected =
            c + (x[i - 1] - c) * (omega * tau).cos() + v[i - 1] / omega * (omega * tau).sin();
        assert!((x[i] - expected).abs() < 1e-9, "x at {}", t[i]);
    }
}

#[tokio::test]
async fn trajectory_csv_has_the_header_t_x_v_u() {
    let app = spawn_app().await;
    let (rows, headers) = app
        .get_csv(
            "/oscillator/trajectory?x0=2&v0=0&omega=1&u_max=1&samples=3&format=csv",
            "t,x,v,u",
        )
        .await;
    assert!(headers.get("etag").is_some(), "a GET answer has an ETag");
    assert_eq!(rows.len(), 3);
    assert_eq!(rows[0], vec![0.0, 2.0, 0.0, 1.0]);
    assert_eq!(rows[2][1..], [0.0, 0.0, 0.0]);
}

#[tokio::test]
async fn a_start_needing_more_than_100000_switches_is_refused_with_the_count() {
    let app = spawn_app().await;
    // About one switch per 2·u_max/ω² = 2 of distance.
    let body = app
        .get_problem(
            "/oscillator/solve?x0=1e6&v0=0&omega=1&u_max=1",
            422,
            Some("x0"),
        )
        .await;
    let detail = body["detail"].as_str().unwrap();
    assert!(
        detail.contains("v0") && detail.contains("499999"),
        "{detail}"
    );
    let ok = app
        .get("/oscillator/solve?x0=1e5&v0=0&omega=1&u_max=1")
        .await;
    assert_eq!(ok.status(), 200);
}
