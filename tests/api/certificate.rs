//! `certificate=true` on every model's solve and trajectory: the costate λ(0), checked
//! here by the model's own adjoint written out by hand (σ zero at every switch, H = 0),
//! the costate and σ as trajectory columns (σ's sign against u at every sample), CSV,
//! the null certificate and its reason, and the errors. The 30-digit check over random
//! cases is `tests/oracle/certificate.rs`.

use crate::support::{number, spawn_app};
use serde_json::Value;

fn numbers(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .unwrap_or_else(|| panic!("an array, got {value}"))
        .iter()
        .map(number)
        .collect()
}

/// The largest |value| of a column.
fn largest(column: &[f64]) -> f64 {
    column.iter().fold(0.0, |m: f64, v| m.max(v.abs()))
}

/// σ against u over a certified trajectory: zero at each switch instant, of the sign
/// opposite to u everywhere else, and `sigma` equal to the model's switching function.
fn check_columns(body: &Value, names: &[&str], sigma_of: impl Fn(&[f64]) -> f64) {
    let t = numbers(&body["t"]);
    let u = numbers(&body[if body["j"].is_array() { "j" } else { "u" }]);
    let sigma = numbers(&body["sigma"]);
    let lambdas: Vec<Vec<f64>> = names.iter().map(|name| numbers(&body[*name])).collect();
    assert_eq!(sigma.len(), t.len());
    let scale = largest(&sigma);
    let switches = numbers(&body["solution"]["switch_times"]);
    for (index, &time) in t.iter().enumerate() {
        let lambda: Vec<f64> = lambdas.iter().map(|column| column[index]).collect();
        assert!((sigma_of(&lambda) - sigma[index]).abs() <= 1e-12 * scale);
        if switches.contains(&time) {
            assert!(
                sigma[index].abs() <= 1e-12 * scale,
                "σ({time}) = {}",
                sigma[index]
            );
        } else if index + 1 < t.len() {
            assert!(
                sigma[index] * u[index] < 0.0,
                "σ({time}) against u = {}",
                u[index]
            );
        }
    }
    let curve = &body["sigma_curve"];
    let ends = numbers(&curve["x1"]);
    for switch in &switches {
        assert!(
            ends.contains(switch),
            "a piece of σ ends at the switch {switch}"
        );
    }
    assert_eq!(numbers(&curve["x0"])[0], 0.0);
    assert_eq!(ends.last().copied(), t.last().copied());
}

#[tokio::test]
async fn the_seed_example_carries_a_costate_whose_sigma_is_zero_at_the_switch_and_h_zero() {
    let app = spawn_app().await;
    let body = app
        .get_json("/solve?x0=8&v0=2&u_max=3&certificate=true")
        .await;
    let certificate = &body["certificate"];
    assert_eq!(certificate["state"], serde_json::json!(["x", "v"]));
    assert_eq!(certificate["switching_function"], "lambda_v");
    let costate = numbers(&certificate["costate"]);
    let (lambda_x, lambda_v) = (costate[0], costate[1]);
    // λ̇x = 0, λ̇v = −λx: σ(t) = λv − λx·t.
    let t_switch = number(&body["t_switch"]);
    assert!((lambda_v - lambda_x * t_switch).abs() < 1e-14 * lambda_v.abs());
    // H(0) = 1 + λx·v0 + λv·u0 with u0 = −3 (σ > 0 on the first arc).
    assert_eq!(body["first_control"], -3.0);
    assert!(lambda_v > 0.0);
    assert!((1.0 + lambda_x * 2.0 + lambda_v * -3.0).abs() < 1e-14);
    assert!(body.get("certificate_reason").is_none());
}

#[tokio::test]
async fn without_the_flag_no_answer_mentions_a_certificate() {
    let app = spawn_app().await;
    for path in [
        "/solve?x0=8&v0=2&u_max=3",
        "/trajectory?x0=8&v0=2&u_max=3&samples=3",
        "/oscillator/solve?x0=5&v0=0&omega=1&u_max=1",
        "/crane/solve?x_target=4&a_max=1&length=9.80665",
        "/jerk/trajectory?x0=-4&v0=0&a0=0&j_max=1&samples=3",
    ] {
        let text = app.get(path).await.text().await.unwrap();
        for word in ["certificate", "sigma", "lambda_"] {
            assert!(!text.contains(word), "{path} mentions {word}");
        }
    }
}

#[tokio::test]
async fn by_post_the_certificate_is_the_same_as_by_get() {
    let app = spawn_app().await;
    let by_get = app
        .get_and_post_json("/crane/solve?x_target=4&a_max=1&length=9.80665&certificate=true")
        .await;
    assert_eq!(
        by_get["certificate"]["switching_function"],
        "lambda_v - lambda_w"
    );
}

#[tokio::test]
async fn the_double_integrators_trajectory_has_the_costate_and_sigma_as_columns() {
    let app = spawn_app().await;
    let body = app
        .get_json("/trajectory?x0=-5&v0=-1&u_max=10&certificate=true&samples=40")
        .await;
    assert_eq!(body["solution"]["certificate"]["state"][1], "v");
    check_columns(&body, &["lambda_x", "lambda_v"], |l| l[1]);
}

#[tokio::test]
async fn the_oscillators_sigma_is_a_sinusoid_zero_every_pi_over_omega() {
    let app = spawn_app().await;
    let body = app
        .get_json("/oscillator/trajectory?x0=9&v0=1&omega=2&u_max=3&certificate=true&samples=60")
        .await;
    assert!(number(&body["solution"]["switches"]) >= 2.0);
    check_columns(&body, &["lambda_x", "lambda_v"], |l| l[1]);
    // Between samples σ'' = −ω²σ: the costate's adjoint, by finite differences.
    let (t, lambda_x) = (numbers(&body["t"]), numbers(&body["lambda_x"]));
    let sigma = numbers(&body["sigma"]);
    for i in 1..t.len() - 1 {
        // λ̇x = ω²·λv = 4σ, with central differences on an uneven grid.
        let slope = (lambda_x[i + 1] - lambda_x[i - 1]) / (t[i + 1] - t[i - 1]);
        let spacing = (t[i + 1] - t[i - 1]).abs();
        assert!((slope - 4.0 * sigma[i]).abs() < 2.0 * spacing * largest(&lambda_x));
    }
}

#[tokio::test]
async fn the_cranes_and_the_jerk_models_trajectories_carry_their_own_names() {
    let app = spawn_app().await;
    let crane = app
        .get_json("/crane/trajectory?x_target=4&a_max=1&length=9.80665&certificate=true&samples=50")
        .await;
    let names = ["lambda_p", "lambda_v", "lambda_q", "lambda_w"];
    check_columns(&crane, &names, |l| l[1] - l[3]);
    let jerk = app
        .get_json("/jerk/trajectory?x0=-4&v0=1&a0=0.5&j_max=1&certificate=true&samples=50")
        .await;
    check_columns(&jerk, &["lambda_x", "lambda_v", "lambda_a"], |l| l[2]);
}

#[tokio::test]
async fn csv_puts_the_costate_and_sigma_after_the_other_columns() {
    let app = spawn_app().await;
    for (path, header) in [
        (
            "/trajectory?x0=8&v0=2&u_max=3&samples=4&format=csv&certificate=true",
            "t,x,v,u,lambda_x,lambda_v,sigma",
        ),
        (
            "/crane/trajectory?x_target=4&a_max=1&length=9.80665&samples=4&format=csv&certificate=true",
            "t,p,v,q,w,u,theta,lambda_p,lambda_v,lambda_q,lambda_w,sigma",
        ),
        (
            "/jerk/trajectory?x0=-4&v0=0&a0=0&j_max=1&samples=4&format=csv&certificate=true",
            "t,x,v,a,j,lambda_x,lambda_v,lambda_a,sigma",
        ),
        (
            "/oscillator/trajectory?x0=5&v0=0&omega=1&u_max=1&samples=4&format=csv&certificate=true",
            "t,x,v,u,lambda_x,lambda_v,sigma",
        ),
    ] {
        let text = app.get(path).await.text().await.unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some(header), "{path}");
        let width = header.split(',').count();
        assert!(lines.all(|line| line.split(',').count() == width), "{path}");
    }
}

#[tokio::test]
async fn an_active_limit_or_a_start_at_the_target_gives_a_null_certificate_and_why() {
    let app = spawn_app().await;
    for (path, says) in [
        ("/solve?x0=8&v0=2&u_max=3&v_max=1", "velocity"),
        ("/solve?x0=0&v0=0&u_max=3", "already the target"),
        (
            "/jerk/solve?x0=-4&v0=0&a0=0&j_max=1&a_max=0.5",
            "acceleration",
        ),
        ("/jerk/solve?x0=-40&v0=0&a0=0&j_max=1&v_max=1", "velocity"),
        (
            "/oscillator/solve?x0=0&v0=0&omega=1&u_max=1",
            "already the target",
        ),
    ] {
        let body = app.get_json(&format!("{path}&certificate=true")).await;
        assert!(body["certificate"].is_null(), "{path}: {body}");
        let reason = body["certificate_reason"].as_str().unwrap_or_default();
        assert!(reason.contains(says), "{path}: {reason}");
    }
    // A limit that is given but never reached does not stop the certificate.
    let body = app
        .get_json("/solve?x0=8&v0=2&u_max=3&v_max=50&certificate=true")
        .await;
    assert!(body["certificate"].is_object(), "{body}");
    // A trajectory without a certificate has no costate columns.
    let body = app
        .get_json("/trajectory?x0=8&v0=2&u_max=3&v_max=1&samples=3&certificate=true")
        .await;
    assert!(body["solution"]["certificate"].is_null());
    assert!(body.get("sigma").is_none() && body.get("sigma_curve").is_none());
}

#[tokio::test]
async fn a_batch_item_may_ask_for_its_certificate() {
    let app = spawn_app().await;
    let response = app
        .post_json(
            "/solve/batch",
            r#"{"items": [{"x0": 8, "v0": 2, "u_max": 3, "certificate": true}, {"x0": 8, "v0": 2, "u_max": 3}]}"#,
        )
        .await;
    assert_eq!(response.status(), 200);
    let body: Value = response.json().await.unwrap();
    let single = app
        .get_json("/solve?x0=8&v0=2&u_max=3&certificate=true")
        .await;
    assert_eq!(body["results"][0]["solution"], single, "{body}");
    assert!(body["results"][1]["solution"].get("certificate").is_none());
}

#[tokio::test]
async fn a_certificate_that_is_not_a_boolean_is_refused_naming_it() {
    let app = spawn_app().await;
    app.refusals(
        r#"
        GET 422 certificate /solve?x0=8&v0=2&u_max=3&certificate=yes
        GET 422 certificate /oscillator/trajectory?x0=5&v0=0&omega=1&u_max=1&certificate=2
        GET 422 certificate /crane/solve?x_target=4&a_max=1&length=9.8&certificate=
        POST 422 certificate /jerk/solve {"x0": -4, "v0": 0, "a0": 0, "j_max": 1, "certificate": "true"}
        GET 400 certificate /solve?x0=8&v0=2&u_max=3&certificate=true&certificate=false
        "#,
    )
    .await;
}

/// At scales far from 1 (every parameter at 1e-300, 1e-12, 1 or 1e12, at or beyond the
/// ends of what is accepted) every certificate is finite numbers, or null with the reason that floating
/// point cannot hold it; never a null inside the costate (which the schema does not
/// allow).
#[tokio::test]
async fn at_extreme_scales_a_certificate_is_finite_or_null_with_its_reason() {
    let app = spawn_app().await;
    let scales = ["1e-300", "1e-12", "1", "1e12", "-1e-300", "-1e-12", "-1e12"];
    let positive = &scales[..4];
    let mut paths = vec![
        "/crane/solve?x_target=4.2472586458395854e-67&omega=520111495641.231\
         &a_max=800705957943.1897"
            .to_owned(),
    ];
    for a in scales {
        for b in positive {
            for c in positive {
                paths.push(format!("/crane/solve?x_target={a}&omega={b}&a_max={c}"));
                paths.push(format!("/solve?x0={a}&v0={b}&u_max={c}"));
                paths.push(format!("/solve?x0={a}&v0=-{b}&u_max={c}"));
                for d in positive {
                    paths.push(format!(
                        "/oscillator/solve?x0={a}&v0={b}&omega={c}&u_max={d}"
                    ));
                    paths.push(format!(
                        "/jerk/solve?x0={a}&v0={b}&a0=0&j_max={d}&a_max={c}"
                    ));
                    paths.push(format!("/jerk/solve?x0={a}&v0=0&a0=-{b}&j_max={d}"));
                }
            }
        }
    }
    let mut certified = 0;
    for path in &paths {
        let response = app.get(&format!("{path}&certificate=true")).await;
        assert!(response.status().as_u16() < 500, "{path}");
        if !response.status().is_success() {
            continue;
        }
        let body: Value = response.json().await.expect("a JSON answer");
        match &body["certificate"] {
            Value::Null => {
                let reason = body["certificate_reason"].as_str().unwrap_or_default();
                assert!(!reason.is_empty(), "{path}: {body}");
            }
            certificate => {
                certified += 1;
                for entry in certificate["costate"].as_array().expect("a costate") {
                    assert!(entry.as_f64().is_some_and(f64::is_finite), "{path}: {body}");
                }
            }
        }
    }
    assert!(
        certified > paths.len() / 4,
        "{certified} of {}",
        paths.len()
    );
}

/// The crane at a phase of 1e-14 rad: σ = α·(s − ρ·sin s) keeps its digits where its two
/// terms agree to 28 of them, so H(0) = 1 + σ(0)·u0 = 0 and σ's sign is against u on
/// every sample.
#[tokio::test]
async fn the_crane_at_a_tiny_phase_keeps_h_zero_and_sigmas_sign() {
    let app = spawn_app().await;
    let body = app
        .get_json(
            "/crane/trajectory?x_target=4.2472586458395854e-67&omega=520111495641.231\
             &a_max=800705957943.1897&samples=41&certificate=true",
        )
        .await;
    let u = numbers(&body["u"]);
    let sigma = numbers(&body["sigma"]);
    assert!(
        (1.0 + sigma[0] * u[0]).abs() <= 1e-9,
        "σ(0)·u0 = {}",
        sigma[0] * u[0]
    );
    let t = numbers(&body["t"]);
    let switches = numbers(&body["solution"]["switch_times"]);
    for index in 0..t.len() - 1 {
        if !switches.contains(&t[index]) {
            assert!(sigma[index] * u[index] < 0.0, "σ({}) against u", t[index]);
        }
    }
}
