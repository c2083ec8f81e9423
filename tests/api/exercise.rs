//! Exercises: a definition's code, each seed's problem on the grid, the exact check with
//! its feedback, receipts, the SCORM package, and every bad definition refused by name.

use crate::support::{expect_problem, number, spawn_app, spawn_app_with};
use bangbang::http::Config;
use bangbang::http::exercise::Settings;
use bangbang::http::exercise::receipt::ReceiptKey;
use serde_json::{Value, json};
use std::collections::HashSet;
use std::io::Read;

const DOUBLE: &str = r#"{"model":"double","ask":["first_control","t_switch","t_final","switches","switch_point"],
    "ranges":{"x0":[-10,10],"v0":[-5,5]},"fixed":{"u_max":2},"step":0.5,"title":"Stop the cart"}"#;

async fn create(app: &crate::support::TestApp, definition: &str) -> Value {
    let response = app.post_json("/exercise", definition).await;
    assert_eq!(response.status(), 200, "{definition}");
    response.json().await.expect("JSON")
}

/// The code of the exercise `definition` defines (see [`create`]).
async fn exercise_code(app: &crate::support::TestApp, definition: &str) -> String {
    let created = create(app, definition).await;
    created["code"].as_str().expect("a code").to_owned()
}

async fn problem(app: &crate::support::TestApp, code: &str, seed: u64) -> Value {
    app.get_json(&format!("/exercise/problem?e={code}&seed={seed}"))
        .await
}

async fn check(app: &crate::support::TestApp, body: Value) -> Value {
    let response = app.post_json("/exercise/check", &body.to_string()).await;
    assert_eq!(response.status(), 200, "{body}");
    response.json().await.expect("JSON")
}

/// The double integrator's answers as `/solve` gives them for `params`: the first arc's
/// sign, the first switch's time and point, t_final and the switch count.
async fn solved(app: &crate::support::TestApp, params: &Value) -> Value {
    let response = app.post_json("/solve", &params.to_string()).await;
    assert_eq!(response.status(), 200);
    let body: Value = response.json().await.expect("JSON");
    let first = &body["arcs"][0];
    json!({
        "first_control": if number(&first["u"]) > 0.0 { "+" } else { "-" },
        "t_switch": first["t_end"],
        "t_final": body["t_final"],
        "switches": body["switches"],
        "switch_point": {"x": first["x_end"], "v": first["v_end"]},
    })
}

#[tokio::test]
async fn each_seed_draws_its_own_problem_on_the_grid_and_the_same_seed_the_same() {
    let app = spawn_app().await;
    let created = create(&app, DOUBLE).await;
    let code = created["code"].as_str().expect("a code");
    assert!(
        code.bytes()
            .all(|b| b.is_ascii_alphanumeric() || b"-_.".contains(&b)),
        "{code}"
    );
    for (field, path) in [
        ("url", "/exercise/play?e="),
        ("scorm", "/exercise/scorm.zip?e="),
    ] {
        assert_eq!(created[field], app.url(&format!("{path}{code}")));
    }
    assert!(
        created["embed"]
            .as_str()
            .unwrap()
            .starts_with(&format!("<iframe src=\"{}", app.url("/exercise/play?e=")))
    );
    let mut distinct = HashSet::new();
    for seed in 0..200 {
        let body = problem(&app, code, seed).await;
        let keys: HashSet<&str> = body
            .as_object()
            .unwrap()
            .keys()
            .map(String::as_str)
            .collect();
        let expected: HashSet<&str> = [
            "model",
            "title",
            "params",
            "ask",
            "parts",
            "tolerance",
            "seed",
        ]
        .into();
        assert_eq!(keys, expected, "nothing that gives the answer away");
        assert_eq!(body["seed"], seed);
        assert_eq!(body["params"]["u_max"], 2.0);
        let (x0, v0) = (number(&body["params"]["x0"]), number(&body["params"]["v0"]));
        assert!(
            (-10.0..=10.0).contains(&x0) && (-5.0..=5.0).contains(&v0),
            "{body}"
        );
        for value in [x0, v0] {
            assert_eq!(
                value * 2.0,
                (value * 2.0).round(),
                "on the 0.5 grid: {value}"
            );
        }
        assert_eq!(body, problem(&app, code, seed).await);
        // Never degenerate where first_control is asked: off the switching curve
        // (x = −v|v|/(2·u_max) through the origin), so the first push has a sign.
        assert_ne!(x0, -v0 * v0.abs() / 4.0, "{body}");
        distinct.insert((x0.to_bits(), v0.to_bits()));
    }
    assert!(distinct.len() > 100, "{} distinct problems", distinct.len());
    let by_learner = app
        .get_json(&format!("/exercise/problem?e={code}&learner=ada"))
        .await;
    let seed = by_learner["seed"].as_u64().expect("a seed");
    assert_eq!(by_learner, problem(&app, code, seed).await);
    let other = app
        .get_json(&format!("/exercise/problem?e={code}&learner=grace"))
        .await;
    assert_ne!(other["seed"], by_learner["seed"]);
}

#[tokio::test]
async fn the_exact_answers_score_full_marks_and_wrong_ones_zero_part_by_part() {
    let app = spawn_app().await;
    let code = exercise_code(&app, DOUBLE).await;
    for seed in [0, 7, 99, 4_000_000_000] {
        let params = problem(&app, &code, seed).await["params"].clone();
        let exact = solved(&app, &params).await;
        let checked = check(&app, json!({"e": code, "seed": seed, "answers": exact})).await;
        assert_eq!(
            (checked["score"].clone(), checked["max"].clone()),
            (json!(5), json!(5)),
            "{checked}"
        );
        assert_eq!(checked["scaled"], 1.0);
        assert_eq!(checked["params"], params);
        for part in checked["parts"].as_array().unwrap() {
            assert!(
                part["feedback"].as_str().unwrap().starts_with("Right."),
                "{part}"
            );
        }
        // Each answer three tolerances off (1 %), the sign flipped, one switch more.
        let off = |value: &Value| json!(number(value) * 1.03);
        let wrong = json!({
            "first_control": if exact["first_control"] == "+" { "-" } else { "+" },
            "t_switch": off(&exact["t_switch"]),
            "t_final": off(&exact["t_final"]),
            "switches": exact["switches"].as_u64().unwrap() + 1,
            "switch_point": {"x": number(&exact["switch_point"]["x"]) + 0.03 * number(&params["x0"]).abs().max(number(&exact["switch_point"]["x"]).abs()), "v": exact["switch_point"]["v"]},
        });
        let checked = check(&app, json!({"e": code, "seed": seed, "answers": wrong})).await;
        assert_eq!(checked["score"], 0, "{checked}");
        for part in checked["parts"].as_array().unwrap() {
            assert_eq!(part["correct"], false, "{part}");
            assert!(
                part["feedback"].as_str().unwrap().starts_with("Not quite"),
                "{part}"
            );
            assert_eq!(
                part["given"],
                wrong[part["ask"].as_str().unwrap()],
                "{part}"
            );
        }
        // Within the tolerance is right: half a tolerance off.
        let near = json!({"t_final": number(&exact["t_final"]) * 1.005});
        let checked = check(&app, json!({"e": code, "seed": seed, "answers": near})).await;
        assert_eq!(checked["score"], 1, "{checked}");
        assert_eq!(
            checked["parts"][0]["feedback"]
                .as_str()
                .unwrap()
                .split('.')
                .next(),
            Some("No answer given")
        );
    }
}

#[tokio::test]
async fn feedback_names_the_slip_and_the_side_of_the_curve() {
    let app = spawn_app().await;
    let code = exercise_code(&app, DOUBLE).await;
    let params = problem(&app, &code, 3).await["params"].clone();
    let exact = solved(&app, &params).await;
    let answers = json!({"t_switch": exact["t_final"], "t_final": exact["t_switch"], "first_control": exact["first_control"]});
    let checked = check(&app, json!({"e": code, "seed": 3, "answers": answers})).await;
    let feedback = |ask: &str| {
        checked["parts"]
            .as_array()
            .unwrap()
            .iter()
            .find(|part| part["ask"] == ask)
            .unwrap()["feedback"]
            .as_str()
            .unwrap()
            .to_owned()
    };
    assert!(
        feedback("t_switch").contains("when the whole move ends"),
        "{}",
        feedback("t_switch")
    );
    assert!(
        feedback("t_final").contains("when the control first switches"),
        "{}",
        feedback("t_final")
    );
    let side = if exact["first_control"] == "+" {
        "below"
    } else {
        "above"
    };
    assert!(
        feedback("first_control").contains(side),
        "{}",
        feedback("first_control")
    );
}

#[tokio::test]
async fn every_model_takes_an_exercise_of_its_own_parts() {
    let app = spawn_app().await;
    let models = app.get_json("/exercise/models").await;
    let keys: Vec<&str> = models
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["model"].as_str().unwrap())
        .collect();
    assert_eq!(keys, ["double", "jerk", "oscillator", "crane"]);
    for (definition, solve, compared) in [
        (
            r#"{"model":"jerk","ask":["t_final","switches"],"ranges":{"x0":[-5,5]},"fixed":{"v0":0,"j_max":3,"a_max":2,"v_max":2},"step":0.5}"#,
            "/jerk/solve",
            ["t_final", "switches"],
        ),
        (
            r#"{"model":"oscillator","ask":["t_final","switches"],"ranges":{"x0":[-6,6],"v0":[-3,3]},"fixed":{"omega":1,"u_max":1},"step":0.5}"#,
            "/oscillator/solve",
            ["t_final", "switches"],
        ),
        (
            r#"{"model":"crane","ask":["t_final","residual_sway"],"ranges":{"x_target":[1,8]},"fixed":{"a_max":1,"length":9.80665},"step":0.5}"#,
            "/crane/solve",
            ["t_final", "bang_bang"],
        ),
    ] {
        let code = exercise_code(&app, definition).await;
        for seed in [1, 2, 3] {
            let params = problem(&app, &code, seed).await["params"].clone();
            let response = app.post_json(solve, &params.to_string()).await;
            let body: Value = response.json().await.unwrap();
            let answers = json!({
                "t_final": body[compared[0]],
                compared[1]: if compared[1] == "bang_bang" { body["bang_bang"]["residual_sway"].clone() } else { body["switches"].clone() },
            });
            let answers = if compared[1] == "bang_bang" {
                json!({"t_final": answers["t_final"], "residual_sway": answers["bang_bang"]})
            } else {
                answers
            };
            let checked = check(&app, json!({"e": code, "seed": seed, "answers": answers})).await;
            assert_eq!(checked["score"], checked["max"], "{definition} {checked}");
        }
    }
}

async fn verify(app: &crate::support::TestApp, receipt: &str) -> Value {
    let body = json!({ "receipt": receipt }).to_string();
    let response = app.post_json("/exercise/verify", &body).await;
    assert_eq!(response.status(), 200);
    response.json().await.expect("JSON")
}

#[tokio::test]
async fn a_receipt_verifies_where_the_secret_is_shared_and_nowhere_once_altered() {
    let secret = || Config {
        exercise: Settings {
            receipt_key: ReceiptKey::from_secret("a secret the replicas share"),
            public_url: Some("https://bangbang.school.example".to_owned()),
            lti: None,
        },
        ..Config::default()
    };
    let (app, replica, stranger) = (
        spawn_app_with(secret()).await,
        spawn_app_with(secret()).await,
        spawn_app().await,
    );
    let created = create(&app, DOUBLE).await;
    assert!(
        created["url"]
            .as_str()
            .unwrap()
            .starts_with("https://bangbang.school.example/exercise/play?e=")
    );
    let code = created["code"].as_str().unwrap();
    let checked = check(
        &app,
        json!({"e": code, "learner": "ada", "answers": {"t_final": 1}}),
    )
    .await;
    let receipt = checked["receipt"].as_str().unwrap();
    let verified = verify(&replica, receipt).await;
    assert_eq!(verified["valid"], true, "{verified}");
    assert_eq!(verified["claims"]["code"], code);
    assert_eq!(verified["claims"]["seed"], checked["seed"]);
    assert_eq!(
        (
            verified["claims"]["score"].clone(),
            verified["claims"]["max"].clone()
        ),
        (checked["score"].clone(), json!(5))
    );
    assert_eq!(verify(&stranger, receipt).await, json!({"valid": false}));
    let mut altered = receipt.to_owned();
    let middle = altered.find('.').unwrap() + 5;
    let swapped = if &altered[middle..=middle] == "A" {
        "B"
    } else {
        "A"
    };
    altered.replace_range(middle..=middle, swapped);
    assert_eq!(verify(&app, &altered).await, json!({"valid": false}));
    assert_eq!(verify(&app, "not.a.receipt").await, json!({"valid": false}));
}

#[tokio::test]
async fn the_scorm_package_has_a_manifest_a_page_that_frames_the_exercise_and_the_script() {
    let app = spawn_app().await;
    let code = exercise_code(&app, DOUBLE).await;
    let response = app.get(&format!("/exercise/scorm.zip?e={code}")).await;
    assert_eq!(response.status(), 200);
    assert_eq!(response.headers()["content-type"], "application/zip");
    let bytes = response.bytes().await.unwrap();
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes.to_vec())).expect("a zip");
    let mut read = |name: &str| {
        let mut text = String::new();
        zip.by_name(name)
            .unwrap_or_else(|_| panic!("{name}"))
            .read_to_string(&mut text)
            .unwrap();
        text
    };
    let manifest = read("imsmanifest.xml");
    let index = read("index.html");
    let script = read("scorm.js");
    let xml = roxmltree::Document::parse(&manifest).expect("the manifest is XML");
    let find = |name: &str| {
        xml.descendants()
            .find(|node| node.tag_name().name() == name)
    };
    assert_eq!(
        find("schemaversion").and_then(|node| node.text()),
        Some("1.2")
    );
    let resource = find("resource").expect("a resource");
    assert_eq!(resource.attribute("href"), Some("index.html"));
    assert_eq!(
        resource.attribute(("http://www.adlnet.org/xsd/adlcp_rootv1p2", "scormtype")),
        Some("sco")
    );
    assert_eq!(
        find("title").and_then(|node| node.text()),
        Some("Stop the cart")
    );
    let play = app.url(&format!("/exercise/play?e={code}"));
    assert!(index.contains(&format!("data-play=\"{play}\"")), "{index}");
    assert!(index.contains("<script src=\"scorm.js\"></script>"));
    assert_eq!(
        script,
        app.get("/exercise/scorm.js").await.text().await.unwrap()
    );
}

#[tokio::test]
async fn bad_definitions_are_refused_naming_the_field() {
    let app = spawn_app().await;
    let base: Value = serde_json::from_str(DOUBLE).unwrap();
    let with = |field: &str, value: Value| {
        let mut definition = base.clone();
        definition[field] = value;
        definition
    };
    let without = |field: &str| {
        let mut definition = base.clone();
        definition.as_object_mut().unwrap().remove(field);
        definition
    };
    let cases: Vec<(Value, u16, &str)> = vec![
        (without("model"), 422, "model"),
        (with("model", json!("pendulum")), 422, "model"),
        (with("model", json!(3)), 422, "model"),
        (without("ask"), 422, "ask"),
        (with("ask", json!([])), 422, "ask"),
        (with("ask", json!(["t_final", "t_final"])), 422, "ask"),
        (with("ask", json!(["residual_sway"])), 422, "ask"),
        (
            with("ranges", json!({"x0": [5, -5], "v0": [0, 1]})),
            422,
            "ranges.x0",
        ),
        (
            with("ranges", json!({"x0": [-1e13, 0], "v0": [0, 1]})),
            422,
            "ranges.x0",
        ),
        (
            with("ranges", json!({"x0": [0.1, 0.2], "v0": [0, 1]})),
            422,
            "ranges.x0",
        ),
        (
            with("ranges", json!({"x0": 3, "v0": [0, 1]})),
            422,
            "ranges.x0",
        ),
        (
            with(
                "ranges",
                json!({"x0": [0, 1], "v0": [0, 1], "omega": [1, 2]}),
            ),
            400,
            "ranges.omega",
        ),
        (with("fixed", json!({"u_max": -1})), 422, "fixed.u_max"),
        (with("fixed", json!({"u_max": 2, "x0": 1})), 422, "fixed.x0"),
        (with("fixed", json!({})), 422, "ranges"),
        (
            with("fixed", json!({"u_max": 2, "v_min": -1})),
            422,
            "fixed.v_min",
        ),
        (
            with("ranges", json!({"x0": [0, 0], "v0": [0, 0]})),
            422,
            "ranges",
        ),
        (with("step", json!(0)), 422, "step"),
        (with("step", json!("half")), 422, "step"),
        (without("step"), 422, "step"),
        (with("tolerance", json!(0)), 422, "tolerance"),
        (with("tolerance", json!(0.6)), 422, "tolerance"),
        (with("title", json!("x".repeat(121))), 422, "title"),
        (with("title", json!("")), 422, "title"),
        (with("colour", json!("red")), 400, "colour"),
    ];
    for (definition, status, field) in cases {
        let response = app.post_json("/exercise", &definition.to_string()).await;
        expect_problem(response, status, Some(field)).await;
    }
    let crane = r#"{"model":"crane","ask":["t_final"],"ranges":{"x_target":[1,2]},"fixed":{"a_max":1,"length":2,"omega":2},"step":0.5}"#;
    expect_problem(
        app.post_json("/exercise", crane).await,
        422,
        Some("fixed.length"),
    )
    .await;
    let response = app
        .client
        .post(app.url("/exercise"))
        .body(DOUBLE)
        .send()
        .await
        .unwrap();
    expect_problem(response, 415, None).await;
    expect_problem(app.post_json("/exercise", "{\"model\":").await, 400, None).await;
}

#[tokio::test]
async fn bad_problem_and_check_requests_are_refused_naming_the_parameter() {
    let app = spawn_app().await;
    let code = exercise_code(&app, DOUBLE).await;
    for (query, status, parameter) in [
        (String::from("seed=1"), 422, "e"),
        (format!("e={code}"), 422, "seed"),
        (format!("e={code}&seed=1&learner=ada"), 422, "learner"),
        (format!("e={code}&seed=4294967296"), 422, "seed"),
        (format!("e={code}&seed=-1"), 422, "seed"),
        ("e=1.notacode&seed=1".to_owned(), 422, "e"),
        (format!("e=2{}&seed=1", &code[1..]), 422, "e"),
        (format!("e={code}&seed=1&colour=red"), 400, "colour"),
    ] {
        expect_problem(
            app.get(&format!("/exercise/problem?{query}")).await,
            status,
            Some(parameter),
        )
        .await;
    }
    for (answers, status, parameter) in [
        (json!({"t_switch": "soon"}), 422, "answers.t_switch"),
        (json!({"first_control": "up"}), 422, "answers.first_control"),
        (json!({"switches": 1.5}), 422, "answers.switches"),
        (
            json!({"switch_point": {"x": 1}}),
            422,
            "answers.switch_point",
        ),
        (json!({"residual_sway": 1}), 400, "answers.residual_sway"),
        (json!([1, 2]), 422, "answers"),
    ] {
        let body = json!({"e": code, "seed": 1, "answers": answers}).to_string();
        expect_problem(
            app.post_json("/exercise/check", &body).await,
            status,
            Some(parameter),
        )
        .await;
    }
    let body = json!({"e": code, "seed": 1}).to_string();
    expect_problem(
        app.post_json("/exercise/check", &body).await,
        422,
        Some("answers"),
    )
    .await;
    let body = json!({"receipt": 5}).to_string();
    expect_problem(
        app.post_json("/exercise/verify", &body).await,
        422,
        Some("receipt"),
    )
    .await;
}
