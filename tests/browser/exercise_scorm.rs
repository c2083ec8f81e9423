//! The SCORM 1.2 package of an exercise (`GET /exercise/scorm.zip`) under a SCORM runtime we did
//! not write: the npm package scorm-again (`.ci/run` installs it into `.ci/node_modules`; the
//! `SCORM_AGAIN_DIR` environment variable may point at another copy of its `dist/`). A learning
//! platform's launch page of the test's own, on another origin, sets `window.API` to scorm-again's
//! `Scorm12API` and frames the unzipped package; the package frames the play page for the
//! learner; the test answers it there and reads the score and the status from the runtime.

use crate::exercise::{check, client, create, exact_answers, type_answers};
use crate::harness::{Page, with_page};
use crate::page::{assert_no_console_errors, find, save_screenshot};
use crate::support::{TestApp, spawn_server};
use serde_json::{Value, json};
use std::collections::HashMap;
use std::io::Read;
use std::path::PathBuf;
use std::sync::Arc;

/// scorm-again's SCORM 1.2 runtime (its `dist/scorm12.min.js`), or `None` with a notice, which
/// under `CI` is a failure.
fn scorm_again() -> Option<String> {
    let dir = std::env::var_os("SCORM_AGAIN_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".ci/node_modules/scorm-again/dist")
        });
    let path = dir.join("scorm12.min.js");
    match std::fs::read_to_string(&path) {
        Ok(source) => Some(source),
        Err(err) => {
            crate::support::missing_tool(&format!(
                "scorm-again is not at {} ({err}): npm install --prefix .ci scorm-again",
                path.display()
            ));
            None
        }
    }
}

/// The files of a zip, by name.
fn unzip(bytes: Vec<u8>) -> HashMap<String, Vec<u8>> {
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("a zip");
    let mut files = HashMap::new();
    for index in 0..archive.len() {
        let mut file = archive.by_index(index).expect("a file of the zip");
        let mut content = Vec::new();
        file.read_to_end(&mut content).expect("the file's bytes");
        let name = file.name().expect("the file's name").into_owned();
        files.insert(name, content);
    }
    files
}

/// Checks the manifest as XML: SCORM 1.2, one SCO, launching index.html, with its files; returns
/// the item's mastery score (an LMS hands it to the runtime), if it has one.
fn assert_manifest(xml: &str) -> Option<String> {
    const ADLCP: &str = "http://www.adlnet.org/xsd/adlcp_rootv1p2";
    let document = roxmltree::Document::parse(xml).expect("the manifest is XML");
    let root = document.root_element();
    assert_eq!(root.tag_name().name(), "manifest");
    let text_of = |name: &str| {
        root.descendants()
            .find(|node| node.tag_name().name() == name)
            .and_then(|node| node.text())
            .map(str::trim)
    };
    assert_eq!(text_of("schema"), Some("ADL SCORM"));
    assert_eq!(text_of("schemaversion"), Some("1.2"));
    let scos: Vec<_> = root
        .descendants()
        .filter(|node| node.tag_name().name() == "resource")
        .filter(|node| node.attribute((ADLCP, "scormtype")) == Some("sco"))
        .collect();
    assert_eq!(scos.len(), 1, "one SCO: {xml}");
    assert_eq!(scos[0].attribute("href"), Some("index.html"));
    let item = root
        .descendants()
        .find(|node| node.tag_name().name() == "item")
        .expect("an item");
    assert_eq!(
        item.attribute("identifierref"),
        scos[0].attribute("identifier")
    );
    let files: Vec<_> = scos[0]
        .children()
        .filter_map(|node| node.attribute("href"))
        .collect();
    assert!(
        files.contains(&"index.html") && files.contains(&"scorm.js"),
        "{files:?}"
    );
    item.children()
        .find(|node| node.tag_name().name() == "masteryscore")
        .and_then(|node| node.text())
        .map(|text| text.trim().to_owned())
}

/// The learning platform: its launch page, scorm-again, and the package's files, on a port (an
/// origin) of their own.
async fn spawn_platform(package: HashMap<String, Vec<u8>>, runtime: String) -> TestApp {
    use axum::extract::Path;
    use axum::http::{StatusCode, header};
    use axum::response::IntoResponse;
    use axum::routing::get;
    let package = Arc::new(package);
    let routes = axum::Router::new()
        .route(
            "/lms.html",
            get(|| async {
                (
                    [(header::CONTENT_TYPE, "text/html; charset=utf-8")],
                    include_str!("fixtures/scorm-lms.html"),
                )
            }),
        )
        .route(
            "/scorm-lms.js",
            get(|| async {
                (
                    [(header::CONTENT_TYPE, "text/javascript")],
                    include_str!("fixtures/scorm-lms.js"),
                )
            }),
        )
        .route(
            "/scorm-again/scorm12.min.js",
            get(move || async move { ([(header::CONTENT_TYPE, "text/javascript")], runtime) }),
        )
        .route(
            "/package/{file}",
            get(move |Path(file): Path<String>| async move {
                let kind = if file.ends_with(".html") {
                    "text/html; charset=utf-8"
                } else if file.ends_with(".js") {
                    "text/javascript"
                } else {
                    "application/xml"
                };
                match package.get(&file) {
                    Some(bytes) => ([(header::CONTENT_TYPE, kind)], bytes.clone()).into_response(),
                    None => StatusCode::NOT_FOUND.into_response(),
                }
            }),
        );
    spawn_server(routes, Default::default()).await
}

/// Back to the platform's window from any frame in it (two deep at most: the SCO, the play
/// page); at the top, going to the parent is a no-op.
async fn to_top(page: &Page) {
    for _ in 0..2 {
        page.client
            .enter_parent_frame()
            .await
            .expect("the parent frame");
    }
}

/// Goes into the SCO's frame and on into the play page it frames.
async fn enter_play(page: &Page) {
    to_top(page).await;
    find(page, "#sco")
        .await
        .enter_frame()
        .await
        .expect("into the SCO");
    page.wait_for(
        "the SCO's frame",
        "document.querySelector('iframe') !== null",
    )
    .await;
    find(page, "iframe")
        .await
        .enter_frame()
        .await
        .expect("into the play page");
    page.wait_for(
        "the form",
        "document.querySelector('form[data-exercise]')?.hidden === false",
    )
    .await;
}

/// Back in the platform's window, waits for the SCO's `count`th LMSCommit and reads the score
/// and the status from the runtime's data model.
async fn committed(page: &Page, count: usize) -> Value {
    to_top(page).await;
    page.wait_for(
        "the commit",
        &format!("window.calls.filter((c) => c.name === 'LMSCommit').length >= {count}"),
    )
    .await;
    page.eval(
        "const core = window.API.cmi.core; \
         return { raw: core.score.raw, min: core.score.min, max: core.score.max, status: core.lesson_status };",
    )
    .await
}

/// The package of the exercise `code`, unzipped: its files (the three it must hold, scorm.js as
/// it is in static/) and the manifest's mastery score.
async fn package(page: &Page, code: &str) -> (HashMap<String, Vec<u8>>, Option<String>) {
    let response = client()
        .get(page.url(&format!("/exercise/scorm.zip?e={code}")))
        .send()
        .await
        .expect("the package");
    assert_eq!(response.status(), 200);
    let files = unzip(response.bytes().await.expect("its bytes").to_vec());
    let names: Vec<&String> = files.keys().collect();
    for name in ["imsmanifest.xml", "index.html", "scorm.js"] {
        assert!(files.contains_key(name), "{name} in {names:?}");
    }
    let mastery = assert_manifest(std::str::from_utf8(&files["imsmanifest.xml"]).expect("UTF-8"));
    assert_eq!(
        files["scorm.js"],
        include_bytes!("../../static/exercise/scorm.js"),
        "scorm.js as it is"
    );
    (files, mastery)
}

#[test]
fn the_scorm_package_reports_the_learners_score_and_status_to_a_scorm_1_2_runtime() {
    let Some(runtime) = scorm_again() else {
        return;
    };
    with_page(|page| async move {
        let definition = json!({
            "model": "double", "ask": ["t_final", "switches"], "ranges": { "x0": [-8, 8], "v0": [-4, 4] },
            "fixed": { "u_max": 2 }, "step": 0.5, "title": "Homework 4: <the cart>"
        });
        let code = create(&page, &definition).await;
        let (files, mastery) = package(&page, &code).await;
        let platform = spawn_platform(files, runtime).await;
        page.client
            .goto(&format!(
                "http://{}/lms.html?mastery={}",
                platform.address,
                mastery.unwrap_or_default()
            ))
            .await
            .expect("the platform's launch page");
        page.wait_for(
            "LMSInitialize",
            "window.calls.some((c) => c.name === 'LMSInitialize' && c.result === 'true')",
        )
        .await;
        // The learner's own problem: the one /exercise/problem gives for the runtime's student_id.
        enter_play(&page).await;
        let learner = page
            .eval("return new URLSearchParams(location.search).get('learner');")
            .await;
        assert_eq!(learner, json!("s-42"));
        let problem = page
            .api_json(&format!("/exercise/problem?e={code}&learner=s-42"))
            .await;
        let exact = exact_answers(&page, &problem["params"]).await;

        // Half right: failed, 50 %.
        let switches = exact["switches"].as_u64().unwrap_or(0);
        type_answers(
            &page,
            &json!({ "t_final": exact["t_final"], "switches": switches + 2 }),
        )
        .await;
        check(&page).await;
        assert_eq!(
            committed(&page, 1).await,
            json!({ "raw": "50", "min": "0", "max": "100", "status": "failed" })
        );

        // Answered again (the page reloaded for the learner), all right: passed, 100 %.
        enter_play(&page).await;
        page.eval("location.reload();").await;
        page.wait_for(
            "the play page again",
            "document.readyState === 'complete' && document.querySelector('[data-score]')?.textContent === '' \
             && document.querySelector('form[data-exercise]')?.hidden === false",
        )
        .await;
        type_answers(
            &page,
            &json!({ "t_final": exact["t_final"], "switches": switches }),
        )
        .await;
        check(&page).await;
        assert_eq!(
            committed(&page, 2).await,
            json!({ "raw": "100", "min": "0", "max": "100", "status": "passed" })
        );
        save_screenshot(&page, "exercise-scorm-passed.png").await;

        // Leaving the SCO finishes the session.
        page.eval("document.querySelector('#sco').remove();").await;
        page.wait_for(
            "LMSFinish",
            "window.calls.some((c) => c.name === 'LMSFinish')",
        )
        .await;
        // What the platform keeps: at LMSFinish the runtime sets the status again from the raw
        // score against the manifest's mastery score.
        let kept = page
            .eval("const core = window.API.cmi.core; return { raw: core.score.raw, status: core.lesson_status };")
            .await;
        assert_eq!(kept, json!({ "raw": "100", "status": "passed" }));
        let order: Vec<String> = serde_json::from_value(
            page.eval("return window.calls.map((c) => c.name).filter((n) => n !== 'LMSGetValue' && n !== 'LMSSetValue');")
                .await,
        )
        .expect("the calls");
        assert_eq!(
            order,
            ["LMSInitialize", "LMSCommit", "LMSCommit", "LMSFinish"],
            "the calls in order"
        );
        assert_no_console_errors(&page).await;
        platform.stop().await;
    });
}
