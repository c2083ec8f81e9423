//! `/jerk/solve` and `/jerk/trajectory`: the answers, the samples, CSV, and the errors.

use crate::support::{number, sampled_columns, spawn_app};

#[tokio::test]
async fn rest_to_rest_takes_the_cube_root_of_32_d_over_j_by_get_and_post() {
    let app = spawn_app().await;
    // d = 4, j_max = 2: T = ∛(32·4/2) = 4.
    let by_get = app
        .get_and_post_json("/jerk/solve?x0=-4&v0=0&j_max=2")
        .await;
    assert!((number(&by_get["t_final"]) - 4.0).abs() < 1e-12);
    assert_eq!(by_get["switches"], 2);
    assert_eq!(by_get["profile"], "+-+");
    assert_eq!(by_get["a0"], 0.0);
    assert_eq!(by_get["x_target"], 0.0);
    assert!(by_get["a_max"].is_null() && by_get["v_max"].is_null());
    let arcs = by_get["arcs"].as_array().unwrap();
    assert_eq!(arcs.len(), 3);
    assert_eq!(arcs[0]["j"], 2.0);
    assert_eq!(arcs[2]["x_end"], 0.0);
    assert_eq!(arcs[2]["v_end"], 0.0);
    assert_eq!(arcs[2]["a_end"], 0.0);
}

#[tokio::test]
async fn an_s_curve_has_seven_arcs_with_zero_jerk_only_at_the_limits() {
    let app = spawn_app().await;
    // By hand: tj = 1, tc = 1, ramp distance 6, cruise (10 − 6)/2 = 2; T = 8.
    let body = app
        .get_json("/jerk/solve?x0=0&v0=0&j_max=1&x_target=10&a_max=1&v_max=2")
        .await;
    assert!((number(&body["t_final"]) - 8.0).abs() < 1e-12);
    assert_eq!(body["profile"], "+0-0-0+");
    for arc in body["arcs"].as_array().unwrap() {
        if arc["j"] == 0.0 {
            let a = number(&arc["a_start"]).abs();
            let v = number(&arc["v_start"]).abs();
            assert!((a - 1.0).abs() < 1e-12 || (a == 0.0 && (v - 2.0).abs() < 1e-12));
        }
    }
}

#[tokio::test]
async fn a_start_on_the_acceleration_limit_holds_it_then_cruises_at_v_max() {
    let app = spawn_app().await;
    // By hand (tests/jerk.rs has the working): hold a = 1 for 1.5 s, ramp down 1 s to
    // v = 2 (71/24 covered), cruise 97/48 s, stop in 3 s over 3: T = 361/48.
    let body = app
        .get_json("/jerk/solve?x0=0&v0=0&a0=1&j_max=1&x_target=10&a_max=1&v_max=2")
        .await;
    assert!((number(&body["t_final"]) - 361.0 / 48.0).abs() < 1e-12);
    assert_eq!(body["profile"], "0-0-0+");
}

#[tokio::test]
async fn a_start_beyond_v_max_is_braked_first() {
    let app = spawn_app().await;
    // v0 = 2 over v_max = 1, j = 1: jerk −1 for √2 s brings v to 1.
    let body = app
        .get_json("/jerk/solve?x0=0&v0=2&j_max=1&x_target=50&v_max=1")
        .await;
    let first = &body["arcs"][0];
    assert_eq!(first["j"], -1.0);
    assert!((number(&first["t_end"]) - 2f64.sqrt()).abs() < 1e-12);
    assert!((number(&first["v_end"]) - 1.0).abs() < 1e-12);
}

#[tokio::test]
async fn trajectory_samples_include_every_switch_and_reach_rest() {
    let app = spawn_app().await;
    let body = app
        .get_json("/jerk/trajectory?x0=1&v0=0.5&a0=-1&j_max=3&samples=50")
        .await;
    let [t, x, v, a, j] = sampled_columns(&body, ["t", "x", "v", "a", "j"]);
    assert!(t.len() >= 50);
    assert_eq!(*t.last().unwrap(), number(&body["solution"]["t_final"]));
    assert_eq!(
        (x[x.len() - 1], v[v.len() - 1], a[a.len() - 1]),
        (0.0, 0.0, 0.0)
    );
    assert_eq!(j[j.len() - 1], 0.0);
    // Each sample follows from the one before under its jerk (Taylor, integrated here).
    for i in 1..t.len() {
        let tau = t[i] - t[i - 1];
        let expected = x[i - 1]
            + v[i - 1] * tau
            + a[i - 1] * tau * tau / 2.0
            + j[i - 1] * tau * tau * tau / 6.0;
        assert!((x[i] - expected).abs() < 1e-9, "x at {}", t[i]);
    }
}

#[tokio::test]
async fn trajectory_csv_has_the_header_t_x_v_a_j() {
    let app = spawn_app().await;
    let (rows, _) = app
        .get_csv(
            "/jerk/trajectory?x0=-4&v0=0&j_max=2&samples=5&format=csv",
            "t,x,v,a,j",
        )
        .await;
    // 5 grid points; the switches at 1 and 3 s are grid points of [0, 4].
    assert_eq!(rows.len(), 5);
    assert!(rows.iter().all(|row| row.len() == 5));
    assert_eq!(rows[0], vec![0.0, -4.0, 0.0, 0.0, 2.0]);
}
