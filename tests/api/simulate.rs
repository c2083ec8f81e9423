//! `/simulate` against the real server on port 0, and the ranges its OpenAPI document states.

use crate::support::{expect_problem, number, spawn_app};
use bangbang::control::simulate::{MAX_STEPS, MAX_STEPS_WITH_FRICTION, Param};

const START: &str = "x0=8&v0=2&u_max=3";

#[tokio::test]
async fn get_answers_equal_columns_and_the_metrics() {
    let app = spawn_app().await;
    let body = app
        .get_json(&format!("/simulate?{START}&controller=hybrid&samples=50"))
        .await;
    assert_eq!(body["controller"], "hybrid");
    for column in ["t", "x", "v", "u"] {
        assert_eq!(body[column].as_array().map(Vec::len), Some(50), "{column}");
    }
    let metrics = &body["metrics"];
    assert!((number(&metrics["ideal_t_final"]) - 4.06601).abs() < 1e-5);
    assert!(number(&metrics["settle_time"]) > 4.0);
    // The default duration 2·t_final + 2 s at the default 1 ms period.
    let duration = number(&metrics["duration"]);
    assert!((duration - (2.0 * 4.06601 + 2.0)).abs() < 1e-4);
    assert_eq!(number(&metrics["steps"]), (duration / 0.001).ceil());
}

#[tokio::test]
async fn post_gives_the_same_answer_as_get() {
    let app = spawn_app().await;
    app.get_and_post_json(&format!(
        "/simulate?{START}&controller=fhan&noise_std=0.001&seed=3&samples=20"
    ))
    .await;
}

#[tokio::test]
async fn a_bad_gain_or_noise_or_an_unknown_parameter_is_rejected_naming_it() {
    let app = spawn_app().await;
    app.refusals(&format!(
        "
        GET 422 gain /simulate?{START}&gain=11
        GET 422 noise_std /simulate?{START}&noise_std=NaN
        GET 400 friction /simulate?{START}&friction=1
        "
    ))
    .await;
}

#[tokio::test]
async fn an_unknown_controller_is_rejected_naming_the_parameter() {
    let app = spawn_app().await;
    let problems = app
        .refusals(r#"POST 422 controller /simulate {"x0":1,"v0":0,"u_max":1,"controller":"pid"}"#)
        .await;
    let detail = problems[0]["detail"].as_str().unwrap_or("");
    assert!(detail.contains("boundary_layer"), "{detail}");
}

#[tokio::test]
async fn too_many_steps_are_rejected_naming_the_sample_period() {
    let app = spawn_app().await;
    let response = app
        .get(&format!(
            "/simulate?{START}&sample_period=0.00001&duration=60"
        ))
        .await;
    let body = expect_problem(response, 422, Some("sample_period")).await;
    assert!(body["detail"].as_str().unwrap_or("").contains("2000000"));
}

#[tokio::test]
async fn a_request_at_the_step_limit_completes() {
    let app = spawn_app().await;
    let started = std::time::Instant::now();
    let body = app
        .get_json(&format!(
            "/simulate?{START}&sample_period=0.00001&duration=20&noise_std=0.01&rate_limit=100&delay=0.01"
        ))
        .await;
    eprintln!(
        "{} steps answered in {:?} (this build's profile; measure in release)",
        body["metrics"]["steps"],
        started.elapsed()
    );
    assert_eq!(body["metrics"]["steps"], MAX_STEPS);
    // With friction the limit is lower; a request at it completes too.
    let body = app
        .get_json(&format!(
            "/simulate?{START}&sample_period=0.0001&duration=25&coulomb=0.5&viscous=0.3&noise_std=0.01&rate_limit=100&delay=0.01"
        ))
        .await;
    assert_eq!(body["metrics"]["steps"], MAX_STEPS_WITH_FRICTION);
}

#[test]
fn the_openapi_document_states_the_core_ranges() {
    let doc = serde_json::to_value(bangbang::http::openapi()).expect("serializable");
    let parameters = doc["paths"]["/simulate"]["get"]["parameters"]
        .as_array()
        .expect("GET parameters")
        .clone();
    let body = &doc["components"]["schemas"]["SimulateRequest"]["properties"];
    for param in Param::ALL {
        let Some(range) = param.range() else { continue };
        let query = parameters
            .iter()
            .find(|p| p["name"] == param.name())
            .unwrap_or_else(|| panic!("{} is documented", param.name()));
        for schema in [&query["schema"], &body[param.name()]] {
            assert_eq!(
                number(&schema["minimum"]),
                range.min,
                "{} minimum",
                param.name()
            );
            assert_eq!(
                number(&schema["maximum"]),
                range.max,
                "{} maximum",
                param.name()
            );
        }
    }
    assert_eq!(parameters.len(), Param::ALL.len());
}
