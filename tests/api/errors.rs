//! Every class of bad input gets a clear 4xx problem+json naming the parameter.

use crate::support::{expect_problem, spawn_app};

#[tokio::test]
async fn non_finite_numbers_are_rejected_with_422() {
    let app = spawn_app().await;
    app.refusals(
        "
        GET 422 x0 /solve?x0=NaN&v0=0&u_max=1
        GET 422 v0 /solve?x0=1&v0=inf&u_max=1
        GET 422 u_max /solve?x0=1&v0=0&u_max=-infinity
        GET 422 u_max /solve?x0=1&v0=0&u_max=infinity
        ",
    )
    .await;
}

#[tokio::test]
async fn out_of_range_numbers_are_rejected_with_422() {
    let app = spawn_app().await;
    let bodies = app
        .refusals(
            "
            GET 422 u_max /solve?x0=1&v0=0&u_max=0
            GET 422 u_max /solve?x0=1&v0=0&u_max=-3
            GET 422 x0 /solve?x0=2e12&v0=0&u_max=1
            GET 422 v0 /solve?x0=1&v0=-1e13&u_max=1
            GET 422 u_max /solve?x0=1&v0=0&u_max=1e300
            ",
        )
        .await;
    for body in bodies {
        assert!(
            body["detail"].as_str().unwrap().contains(" to "),
            "says what is allowed: {body}"
        );
    }
    let body = app
        .post_problem("/solve", r#"{"x0":1,"v0":0,"u_max":0}"#, 422, Some("u_max"))
        .await;
    assert_eq!(body["type"], "/problems/out-of-range");
}

#[tokio::test]
async fn a_missing_parameter_is_named() {
    let app = spawn_app().await;
    app.refusals(
        r#"
        GET 422 u_max /solve?x0=1&v0=0
        GET 422 x0 /trajectory
        POST 422 v0 /solve {"x0":1,"u_max":2}
        "#,
    )
    .await;
}

#[tokio::test]
async fn an_unknown_parameter_is_named_with_the_accepted_ones() {
    let app = spawn_app().await;
    let bodies = app
        .refusals(
            r#"
            GET 400 umax /solve?x0=1&v0=0&umax=1
            POST 400 extra /trajectory {"x0":1,"v0":0,"u_max":1,"extra":true}
            GET 400 samples /solve?x0=1&v0=0&u_max=1&samples=3
            "#,
        )
        .await;
    assert!(bodies[0]["detail"].as_str().unwrap().contains("u_max"));
}

#[tokio::test]
async fn a_wrong_type_is_rejected_with_422() {
    let app = spawn_app().await;
    app.refusals(
        r#"
        GET 422 x0 /solve?x0=eight&v0=0&u_max=1
        GET 422 x0 /solve?x0=&v0=0&u_max=1
        POST 422 x0 /solve {"x0":"8","v0":2,"u_max":3}
        POST 422 x0 /solve {"x0":null,"v0":2,"u_max":3}
        POST 422 x0 /solve {"x0":[8],"v0":2,"u_max":3}
        POST 422 x0 /solve {"x0":true,"v0":2,"u_max":3}
        POST 422 format /trajectory {"x0":8,"v0":2,"u_max":3,"format":1}
        "#,
    )
    .await;
}

#[tokio::test]
async fn malformed_json_and_non_objects_are_rejected_with_400() {
    let app = spawn_app().await;
    for body in [
        r#"{"x0":8,"v0":2,"#,
        "[8,2,3]",
        "8",
        "",
        r#"{"x0":1e400,"v0":2,"u_max":3}"#,
        "\u{0}",
    ] {
        app.post_problem("/solve", body, 400, None).await;
    }
}

#[tokio::test]
async fn a_wrong_content_type_is_rejected_with_415() {
    let app = spawn_app().await;
    // A JSON body sent as plain text, and sent with no content type at all.
    for (path, content_type) in [("/solve", Some("text/plain")), ("/trajectory", None)] {
        let mut request = app.client.post(app.url(path));
        if let Some(content_type) = content_type {
            request = request.header("content-type", content_type);
        }
        let response = request
            .body(r#"{"x0":8,"v0":2,"u_max":3}"#)
            .send()
            .await
            .unwrap();
        expect_problem(response, 415, None).await;
    }
}

#[tokio::test]
async fn duplicate_keys_are_rejected_in_query_and_json() {
    let app = spawn_app().await;
    app.refusals(
        r#"
        GET 400 x0 /solve?x0=1&x0=2&v0=0&u_max=1
        POST 400 u_max /solve {"x0":1,"v0":0,"u_max":1,"u_max":2}
        "#,
    )
    .await;
}

#[tokio::test]
async fn samples_out_of_range_are_rejected() {
    let app = spawn_app().await;
    for samples in ["1", "0", "10001", "-5", "2.5", "1e3", "many"] {
        app.get_problem(
            &format!("/trajectory?x0=1&v0=0&u_max=1&samples={samples}"),
            422,
            Some("samples"),
        )
        .await;
    }
    app.refusals("GET 422 format /trajectory?x0=1&v0=0&u_max=1&format=xml")
        .await;
    assert_eq!(
        app.get("/trajectory?x0=1&v0=0&u_max=1&samples=10000")
            .await
            .status(),
        200
    );
}

#[tokio::test]
async fn a_body_over_16_kib_gets_413() {
    let app = spawn_app().await;
    let padding = " ".repeat(17 * 1024);
    let body = format!(r#"{{"x0":1,"v0":0,"u_max":1}}{padding}"#);
    app.post_problem("/solve", &body, 413, None).await;
    let small = format!(r#"{{"x0":1,"v0":0,"u_max":1}}{}"#, " ".repeat(15 * 1024));
    assert_eq!(app.post_json("/solve", &small).await.status(), 200);
}

#[tokio::test]
async fn a_wrong_method_gets_405_with_allow() {
    let app = spawn_app().await;
    let response = app.client.delete(app.url("/solve")).send().await.unwrap();
    let allow = response
        .headers()
        .get("allow")
        .map(|v| v.to_str().unwrap().to_owned());
    expect_problem(response, 405, None).await;
    let allow = allow.expect("an Allow header");
    assert!(allow.contains("GET") && allow.contains("POST"), "{allow}");
}

#[tokio::test]
async fn an_unknown_path_gets_404_problem() {
    let app = spawn_app().await;
    app.get_problem("/no/such/thing", 404, None).await;
}

#[tokio::test]
async fn a_query_string_on_a_post_is_refused() {
    let app = spawn_app().await;
    app.refusals(r#"POST 400 x0 /solve?x0=1 {"x0":1,"v0":0,"u_max":1}"#)
        .await;
}

/// Each model's refusals, by GET and by POST (see [`TestApp::refusals`]).
/// (`/jerk/solve?x0=0&v0=5&j_max=1&v_max=0` is a limit of zero, with a moving start.)
const MODEL_REFUSALS: &str = r#"
GET 422 j_max /jerk/solve?x0=1&v0=0
GET 422 j_max /jerk/solve?x0=1&v0=0&j_max=0
GET 422 j_max /jerk/solve?x0=1&v0=0&j_max=-1
GET 422 x0 /jerk/solve?x0=NaN&v0=0&j_max=1
GET 422 a0 /jerk/solve?x0=1&v0=0&j_max=1&a0=inf
GET 422 a_max /jerk/solve?x0=1&v0=0&j_max=1&a_max=0
GET 422 v_max /jerk/solve?x0=1&v0=0&j_max=1&v_max=-2
GET 400 u_max /jerk/solve?x0=1&v0=0&j_max=1&u_max=1
GET 400 j_max /jerk/solve?x0=1&v0=0&j_max=1&j_max=2
GET 422 samples /jerk/trajectory?x0=1&v0=0&j_max=1&samples=1
GET 422 format /jerk/trajectory?x0=1&v0=0&j_max=1&format=xml
GET 422 v_max /jerk/solve?x0=0&v0=5&j_max=1&v_max=0
GET 422 u_max /oscillator/solve?x0=1&v0=0&omega=1
GET 422 omega /oscillator/solve?x0=1&v0=0&u_max=1
GET 422 x0 /oscillator/solve?v0=0&omega=1&u_max=1
GET 422 v0 /oscillator/solve?x0=1&omega=1&u_max=1
GET 422 omega /oscillator/solve?x0=1&v0=0&omega=0&u_max=1
GET 422 omega /oscillator/solve?x0=1&v0=0&omega=-1&u_max=1
GET 422 u_max /oscillator/solve?x0=1&v0=0&omega=1&u_max=0
GET 422 x0 /oscillator/solve?x0=NaN&v0=0&omega=1&u_max=1
GET 422 v0 /oscillator/solve?x0=1&v0=inf&omega=1&u_max=1
GET 422 curve /oscillator/solve?x0=1&v0=0&omega=1&u_max=1&curve=maybe
GET 400 j_max /oscillator/solve?x0=1&v0=0&omega=1&u_max=1&j_max=1
GET 400 x0 /oscillator/solve?x0=1&x0=2&v0=0&omega=1&u_max=1
GET 422 samples /oscillator/trajectory?x0=1&v0=0&omega=1&u_max=1&samples=1
GET 422 format /oscillator/trajectory?x0=1&v0=0&omega=1&u_max=1&format=xml
GET 400 curve /oscillator/trajectory?x0=1&v0=0&omega=1&u_max=1&curve=true
GET 422 x_target /crane/solve?a_max=1&length=1
GET 422 x_target /crane/solve?x_target=0&a_max=1&length=1
GET 422 x_target /crane/solve?x_target=NaN&a_max=1&length=1
GET 422 a_max /crane/solve?x_target=1&length=1
GET 422 a_max /crane/solve?x_target=1&a_max=0&length=1
GET 422 length /crane/solve?x_target=1&a_max=1
GET 422 length /crane/solve?x_target=1&a_max=1&length=1&omega=1
GET 422 length /crane/solve?x_target=1&a_max=1&length=0
GET 422 length /crane/solve?x_target=1&a_max=1&length=-2
GET 422 omega /crane/solve?x_target=1&a_max=1&omega=0
GET 400 u_max /crane/solve?x_target=1&a_max=1&omega=1&u_max=1
GET 400 omega /crane/solve?x_target=1&a_max=1&omega=1&omega=2
GET 422 samples /crane/trajectory?x_target=1&a_max=1&omega=1&samples=0
GET 422 format /crane/trajectory?x_target=1&a_max=1&omega=1&format=pdf
POST 422 j_max /jerk/solve {"x0": 1, "v0": 0, "j_max": "fast"}
POST 422 omega /oscillator/solve {"x0": 1, "v0": 0, "omega": "fast", "u_max": 1}
POST 422 length /crane/solve {"x_target": 1, "a_max": 1, "length": "long"}
"#;

/// Each model's refusals: the status and the parameter named, by GET and by POST.
#[tokio::test]
async fn each_models_bad_input_gets_a_problem_naming_the_parameter() {
    let app = spawn_app().await;
    app.refusals(MODEL_REFUSALS).await;
}
