//! LTI 1.3 against an independent platform on loopback (`lti_platform.py`, PyJWT and
//! cryptography): login, authorization, launch, the student's problem, the check and the
//! score in the platform's gradebook; deep linking verified by the platform against the
//! tool's key set; and every refusal a 401 that posts nothing.

use crate::support::{TestApp, number, spawn_app_with, tool_runs};
use bangbang::http::Config;
use bangbang::http::exercise::Settings;
use bangbang::http::exercise::receipt::ReceiptKey;
use bangbang::http::lti::{Lti, config};
use serde_json::{Value, json};
use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::Arc;

const DEFINITION: &str = r#"{"model":"double","ask":["first_control","t_switch","t_final"],
    "ranges":{"x0":[-8,8],"v0":[-4,4]},"fixed":{"u_max":2},"step":0.5,"title":"Stop the cart"}"#;

struct Platform {
    child: Child,
    base: String,
    client: reqwest::Client,
    _dir: TempDir,
}

impl Drop for Platform {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

struct TempDir(std::path::PathBuf);

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

impl Platform {
    async fn get(&self, path: &str) -> Value {
        let response = self
            .client
            .get(format!("{}{path}", self.base))
            .send()
            .await
            .unwrap();
        assert!(
            response.status().is_success(),
            "GET {path}: {}",
            response.status()
        );
        response.json().await.unwrap()
    }

    async fn post(&self, path: &str, body: Value) -> (u16, Value) {
        let response = self
            .client
            .post(format!("{}{path}", self.base))
            .json(&body)
            .send()
            .await
            .unwrap();
        (response.status().as_u16(), response.json().await.unwrap())
    }

    async fn scores(&self) -> Vec<Value> {
        self.get("/scores").await.as_array().unwrap().clone()
    }
}

/// The platform and the tool, registered with each other; `None` (after a notice) when
/// python3 lacks PyJWT or cryptography outside CI.
async fn start() -> Option<(Platform, TestApp)> {
    if !tool_runs(
        "python3",
        &["-c", "import jwt, cryptography"],
        "python3 with PyJWT and cryptography is needed for the LTI platform (pip install pyjwt cryptography)",
    ) {
        return None;
    }
    let dir = std::env::temp_dir().join(format!(
        "bangbang-lti-test-{}-{}",
        std::process::id(),
        rand_suffix()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/api/lti_platform.py");
    let mut child = Command::new("python3")
        .arg(script)
        .arg(&dir)
        .stdout(Stdio::piped())
        .spawn()
        .expect("python3 starts");
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    let port = serde_json::from_str::<Value>(&line).expect("the platform's port")["port"]
        .as_u64()
        .unwrap();
    let base = format!("http://127.0.0.1:{port}");
    std::fs::write(
        dir.join("lti.toml"),
        format!(
            "[tool]\nprivate_key = \"tool.pem\"\nkey_id = \"tool-1\"\n\n[[platform]]\nissuer = \"{base}\"\nclient_id = \"bangbang\"\n\
             deployment_ids = [\"deployment-1\"]\nauth_login_url = \"{base}/auth\"\nauth_token_url = \"{base}/token\"\nkey_set_url = \"{base}/jwks\"\n"
        ),
    )
    .unwrap();
    let lti = Lti::new(config::load(&dir.join("lti.toml")).expect("the config loads")).unwrap();
    let app = spawn_app_with(Config {
        exercise: Settings {
            receipt_key: ReceiptKey::random(),
            public_url: None,
            lti: Some(Arc::new(lti)),
        },
        ..Config::default()
    })
    .await;
    let client = reqwest::Client::builder()
        .redirect(reqwest::redirect::Policy::none())
        .build()
        .unwrap();
    let platform = Platform {
        child,
        base,
        client,
        _dir: TempDir(dir),
    };
    let (status, _) = platform.post("/setup", json!({"tool": app.url("")})).await;
    assert_eq!(status, 200);
    Some((platform, app))
}

fn rand_suffix() -> u64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .subsec_nanos()
        .into()
}

/// A launch as a browser makes it: login, the platform's authorization, the form post.
/// Returns the launch's status and page.
async fn launch(platform: &Platform, app: &TestApp, user: &str, hint: Value) -> (u16, String) {
    let (status, body, _) = launch_with(platform, app, user, hint, |form| form).await;
    (status, body)
}

async fn launch_with(
    platform: &Platform,
    app: &TestApp,
    user: &str,
    hint: Value,
    change: impl FnOnce(Vec<(String, String)>) -> Vec<(String, String)>,
) -> (u16, String, Vec<(String, String)>) {
    let login = format!(
        "/lti/login?iss={}&login_hint={user}&target_link_uri={}&lti_message_hint={}&client_id=bangbang",
        urlencode(&platform.base),
        urlencode(&app.url("/lti/launch")),
        urlencode(&hint.to_string())
    );
    let response = platform.client.get(app.url(&login)).send().await.unwrap();
    assert_eq!(response.status(), 302, "the login redirects");
    let location = response.headers()["location"].to_str().unwrap().to_owned();
    assert!(
        location.starts_with(&format!("{}/auth?", platform.base)),
        "{location}"
    );
    let cookie = response.headers()["set-cookie"]
        .to_str()
        .unwrap()
        .split(';')
        .next()
        .unwrap()
        .to_owned();
    let authorized = platform.client.get(&location).send().await.unwrap();
    assert_eq!(
        authorized.status(),
        200,
        "the platform accepts the authorization request"
    );
    let authorized: Value = authorized.json().await.unwrap();
    assert_eq!(authorized["redirect_uri"], app.url("/lti/launch"));
    let form = vec![
        (
            "id_token".to_owned(),
            authorized["id_token"].as_str().unwrap().to_owned(),
        ),
        (
            "state".to_owned(),
            authorized["state"].as_str().unwrap().to_owned(),
        ),
    ];
    let form = change(form);
    let response = platform
        .client
        .post(app.url("/lti/launch"))
        .header("cookie", cookie)
        .form(&form)
        .send()
        .await
        .unwrap();
    (
        response.status().as_u16(),
        response.text().await.unwrap(),
        form,
    )
}

fn urlencode(text: &str) -> String {
    form_urlencoded::byte_serialize(text.as_bytes()).collect()
}

fn meta(page: &str, name: &str) -> Option<String> {
    let prefix = format!("<meta name=\"{name}\" content=\"");
    let start = page.find(&prefix)? + prefix.len();
    let end = start + page[start..].find('"')?;
    Some(page[start..end].to_owned())
}

async fn code(app: &TestApp) -> String {
    let response = app.post_json("/exercise", DEFINITION).await;
    response.json::<Value>().await.unwrap()["code"]
        .as_str()
        .unwrap()
        .to_owned()
}

fn resource(app: &TestApp, code: &str) -> Value {
    json!({"type": "resource", "target": app.url(&format!("/exercise/play?e={code}"))})
}

async fn exact_answers(app: &TestApp, params: &Value) -> Value {
    let body: Value = app
        .post_json("/solve", &params.to_string())
        .await
        .json()
        .await
        .unwrap();
    let first = &body["arcs"][0];
    json!({
        "first_control": if number(&first["u"]) > 0.0 { "+" } else { "-" },
        "t_switch": first["t_end"],
        "t_final": body["t_final"],
    })
}

#[tokio::test]
async fn a_launched_student_solves_their_own_problem_and_the_score_reaches_the_gradebook() {
    let Some((platform, app)) = start().await else {
        return;
    };
    let code = code(&app).await;
    let (status, page) = launch(&platform, &app, "student-1", resource(&app, &code)).await;
    assert_eq!(status, 200, "{page}");
    let session = meta(&page, "bangbang-session").expect("a session on the page");
    assert_eq!(meta(&page, "bangbang-role").as_deref(), Some("learner"));
    let problem = app
        .get_json(&format!("/exercise/problem?session={session}"))
        .await;
    let answers = exact_answers(&app, &problem["params"]).await;
    let checked: Value = app
        .post_json(
            "/exercise/check",
            &json!({"session": session, "answers": answers}).to_string(),
        )
        .await
        .json()
        .await
        .unwrap();
    assert_eq!(
        (checked["score"].clone(), checked["max"].clone()),
        (json!(3), json!(3)),
        "{checked}"
    );
    assert_eq!(checked["lms"], json!({"posted": true}), "{checked}");
    let scores = platform.scores().await;
    assert_eq!(scores.len(), 1, "{scores:?}");
    let score = &scores[0];
    assert_eq!(
        (
            score["userId"].clone(),
            score["scoreGiven"].clone(),
            score["scoreMaximum"].clone()
        ),
        (json!("student-1"), json!(3), json!(3))
    );
    assert_eq!(
        (
            score["activityProgress"].clone(),
            score["gradingProgress"].clone()
        ),
        (json!("Completed"), json!("FullyGraded"))
    );
    assert!(score["timestamp"].as_str().unwrap().ends_with('Z'));

    // The same student again: the same problem; another student: another.
    let (_, again) = launch(&platform, &app, "student-1", resource(&app, &code)).await;
    let again = app
        .get_json(&format!(
            "/exercise/problem?session={}",
            meta(&again, "bangbang-session").unwrap()
        ))
        .await;
    assert_eq!(again, problem);
    let mut others = Vec::new();
    for user in ["student-2", "student-3", "student-4"] {
        let (_, page) = launch(&platform, &app, user, resource(&app, &code)).await;
        let other = app
            .get_json(&format!(
                "/exercise/problem?session={}",
                meta(&page, "bangbang-session").unwrap()
            ))
            .await;
        others.push(other["params"].clone());
    }
    assert!(
        others.iter().any(|params| *params != problem["params"]),
        "{others:?}"
    );
}

/// An attribute of the page's body, unescaped.
fn attribute(page: &str, name: &str) -> Option<String> {
    let prefix = format!("{name}=\"");
    let start = page.find(&prefix)? + prefix.len();
    let end = start + page[start..].find('"')?;
    Some(page[start..end].replace("&amp;", "&"))
}

/// Where the browser blocks the tool's cookie in the platform's frame, the login's nonce
/// goes through the platform's postMessage storage: the login's page stores it, the launch
/// without the cookie gets a page that reads it back, and the launch posted again with it
/// goes through; with another value, or none, it is refused.
#[tokio::test]
async fn without_the_cookie_the_platforms_storage_binds_the_launch() {
    let Some((platform, app)) = start().await else {
        return;
    };
    let code = code(&app).await;
    let login = format!(
        "/lti/login?iss={}&login_hint=student-5&target_link_uri=x&lti_message_hint={}&lti_storage_target=_parent",
        urlencode(&platform.base),
        urlencode(&resource(&app, &code).to_string())
    );
    let response = platform.client.get(app.url(&login)).send().await.unwrap();
    assert_eq!(response.status(), 200);
    let page = response.text().await.unwrap();
    assert_eq!(
        attribute(&page, "data-storage").as_deref(),
        Some("put"),
        "{page}"
    );
    assert_eq!(attribute(&page, "data-origin"), Some(platform.base.clone()));
    assert!(page.contains("<script src=\"/lti/storage.js\"></script>"));
    let nonce = attribute(&page, "data-value").unwrap();
    let next = attribute(&page, "data-next").unwrap();
    assert!(next.contains(&format!("nonce={nonce}")), "{next}");
    let authorized: Value = platform
        .client
        .get(&next)
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    let (token, state) = (
        authorized["id_token"].as_str().unwrap(),
        authorized["state"].as_str().unwrap(),
    );
    let post = |extra: Vec<(&'static str, String)>| {
        let mut form = vec![("id_token", token.to_owned()), ("state", state.to_owned())];
        form.extend(extra);
        platform
            .client
            .post(app.url("/lti/launch"))
            .form(&form)
            .send()
    };
    let first = post(vec![]).await.unwrap().text().await.unwrap();
    assert_eq!(
        attribute(&first, "data-storage").as_deref(),
        Some("get"),
        "{first}"
    );
    assert!(first.contains("name=\"lti_storage_nonce\""));
    let tried = ("lti_storage_tried", "1".to_owned());
    for (stored, reason) in [(Some("another"), "another login"), (None, "neither")] {
        let mut extra = vec![tried.clone()];
        extra.extend(stored.map(|value| ("lti_storage_nonce", value.to_owned())));
        let refused = post(extra).await.unwrap();
        assert_eq!(refused.status(), 401);
        assert!(refused.text().await.unwrap().contains(reason));
    }
    let launched = post(vec![tried, ("lti_storage_nonce", nonce)])
        .await
        .unwrap();
    assert_eq!(launched.status(), 200);
    assert!(meta(&launched.text().await.unwrap(), "bangbang-session").is_some());
}

/// A gradebook that fails never fails the student's check: the answer says it was not
/// posted, and why.
#[tokio::test]
async fn a_failing_gradebook_leaves_the_check_whole_and_says_so() {
    let Some((platform, app)) = start().await else {
        return;
    };
    let code = code(&app).await;
    let (status, page) = launch(&platform, &app, "broken-1", resource(&app, &code)).await;
    assert_eq!(status, 200, "{page}");
    let session = meta(&page, "bangbang-session").unwrap();
    let answers = json!({"t_final": 1.0});
    let response = app
        .post_json(
            "/exercise/check",
            &json!({"session": session, "answers": answers}).to_string(),
        )
        .await;
    assert_eq!(response.status(), 200);
    let checked: Value = response.json().await.unwrap();
    assert_eq!(checked["max"], 3, "{checked}");
    assert_eq!(checked["lms"]["posted"], false, "{checked}");
    assert!(
        checked["lms"]["status"].as_str().unwrap().contains("503"),
        "{checked}"
    );
    assert!(platform.scores().await.is_empty());
}

#[tokio::test]
async fn every_bad_launch_is_refused_with_401_and_nothing_is_posted() {
    let Some((platform, app)) = start().await else {
        return;
    };
    let code = code(&app).await;
    let tampered = |tamper: Value| {
        let mut hint = resource(&app, &code);
        hint["tamper"] = tamper;
        hint
    };
    let cases = [
        (tampered(json!({"key": "other"})), "signature"),
        (tampered(json!({"exp": -120})), "expired"),
        (
            tampered(json!({"aud": "someone-else"})),
            "not for this tool",
        ),
        (
            tampered(json!({"iss": "https://lms.elsewhere.example"})),
            "issuer",
        ),
        (
            tampered(json!({"deployment": "deployment-9"})),
            "deployment",
        ),
        (tampered(json!({"nonce": "another-nonce"})), "nonce"),
    ];
    for (hint, reason) in cases {
        let (status, page) = launch(&platform, &app, "student-1", hint).await;
        assert_eq!(status, 401, "{reason}: {page}");
        assert!(page.contains(reason), "{reason}: {page}");
        assert!(meta(&page, "bangbang-session").is_none());
    }
    // A replayed launch: the same id_token and state a second time.
    let (status, _, form) = launch_with(
        &platform,
        &app,
        "student-1",
        resource(&app, &code),
        |form| form,
    )
    .await;
    assert_eq!(status, 200);
    let replay = platform
        .client
        .post(app.url("/lti/launch"))
        .form(&form)
        .send()
        .await
        .unwrap();
    assert_eq!(replay.status(), 401);
    assert!(replay.text().await.unwrap().contains("already used"));
    // A missing state, and a state this tool did not sign.
    let foreign = ReceiptKey::random().sign(
        "lti-state",
        &json!({"nonce": "n", "platform": platform.base, "client_id": "bangbang", "exp": u64::MAX / 2}),
    );
    for (state, reason) in [(None, "no state"), (Some(foreign), "not this tool")] {
        let (status, page, _) = launch_with(
            &platform,
            &app,
            "student-1",
            resource(&app, &code),
            |form| {
                let form = form.into_iter().filter(|(name, _)| name != "state");
                form.chain(state.map(|state| ("state".to_owned(), state)))
                    .collect()
            },
        )
        .await;
        assert_eq!((status, page.contains(reason)), (401, true), "{page}");
    }
    // An unknown issuer at login.
    let response = platform
        .client
        .get(app.url("/lti/login?iss=https%3A%2F%2Fnowhere.example&login_hint=a&target_link_uri=x"))
        .send()
        .await
        .unwrap();
    assert_eq!(response.status(), 401);
    assert!(platform.scores().await.is_empty(), "nothing posted");
}

#[tokio::test]
async fn deep_linking_returns_an_exercise_that_the_platform_verifies_against_the_tools_keys() {
    let Some((platform, app)) = start().await else {
        return;
    };
    let code = code(&app).await;
    let (status, page) = launch(&platform, &app, "teacher-1", json!({"type": "deep"})).await;
    assert_eq!(status, 200, "{page}");
    assert_eq!(meta(&page, "bangbang-deep-link").as_deref(), Some("true"));
    let session = meta(&page, "bangbang-session").unwrap();
    let response = platform
        .client
        .post(app.url("/lti/deep-link"))
        .form(&[("session", session.as_str()), ("code", code.as_str())])
        .send()
        .await
        .unwrap();
    assert_eq!(response.status(), 200);
    let csp = response.headers()["content-security-policy"]
        .to_str()
        .unwrap()
        .to_owned();
    assert!(
        csp.contains(&format!("form-action 'self' {}", platform.base)),
        "{csp}"
    );
    let form = response.text().await.unwrap();
    assert!(
        form.contains(&format!("action=\"{}/deep-link-return\"", platform.base)),
        "{form}"
    );
    let start = form.find("name=\"JWT\" value=\"").unwrap() + 18;
    let jwt = &form[start..start + form[start..].find('"').unwrap()];
    let (status, claims) = platform
        .post("/verify-deep-link", json!({"jwt": jwt}))
        .await;
    assert_eq!(status, 200, "{claims}");
    let lti = "https://purl.imsglobal.org/spec/lti/claim/";
    assert_eq!(
        claims[format!("{lti}message_type")],
        "LtiDeepLinkingResponse"
    );
    assert_eq!(claims[format!("{lti}deployment_id")], "deployment-1");
    assert_eq!(
        claims["https://purl.imsglobal.org/spec/lti-dl/claim/data"],
        "course-42-context"
    );
    let item = &claims["https://purl.imsglobal.org/spec/lti-dl/claim/content_items"][0];
    assert_eq!(
        (item["type"].clone(), item["custom"]["exercise"].clone()),
        (json!("ltiResourceLink"), json!(code))
    );
    assert_eq!(item["lineItem"]["scoreMaximum"], 3);
    assert_eq!(item["title"], "Stop the cart");
    // The link it made launches the exercise (its code in the custom claim).
    let (status, page) = launch(
        &platform,
        &app,
        "student-9",
        json!({"type": "resource", "custom": {"exercise": code}}),
    )
    .await;
    assert_eq!(status, 200, "{page}");
    // A forged session adds nothing.
    let forged = platform
        .client
        .post(app.url("/lti/deep-link"))
        .form(&[("session", "x.y.z"), ("code", code.as_str())])
        .send()
        .await
        .unwrap();
    assert_eq!(forged.status(), 401);
}

#[tokio::test]
async fn the_tool_publishes_its_key_and_registration_and_without_a_config_lti_is_404() {
    let Some((_platform, app)) = start().await else {
        return;
    };
    let keys = app.get_json("/lti/jwks.json").await;
    assert_eq!(
        (
            keys["keys"][0]["kid"].clone(),
            keys["keys"][0]["alg"].clone()
        ),
        (json!("tool-1"), json!("RS256"))
    );
    let registration = app.get_json("/lti/config").await;
    assert_eq!(registration["oidc_initiation_url"], app.url("/lti/login"));
    assert_eq!(registration["jwks_url"], app.url("/lti/jwks.json"));
    let plain = crate::support::spawn_app().await;
    for path in ["/lti/login", "/lti/jwks.json", "/lti/config"] {
        assert_eq!(plain.get(path).await.status(), 404, "{path}");
    }
}
