//! An exercise in a course page's frame: the play page posts bangbang:score (an xAPI-shaped
//! statement and the server's receipt) to the page that frames it, a teaching site of another
//! origin (tests/browser/fixtures/embed-parent.*), both to a plain iframe and through embed.js's
//! `BangBang.exercise` and its "score" event.

use crate::embed::spawn_parent_site;
use crate::exercise::{PLAY, check, create, exact_answers, post, type_answers};
use crate::harness::{Page, with_page};
use crate::page::{assert_no_console_errors, find};
use serde_json::{Value, json};

/// Checks a bangbang:score message's statement against the check: the verb, the score, the
/// success, the response, and a receipt the server says is genuine.
async fn assert_score_message(page: &Page, message: &Value, max: u64) {
    let statement = &message["statement"];
    assert_eq!(
        statement["verb"]["id"],
        json!("http://adlnet.gov/expapi/verbs/answered")
    );
    let score = &statement["result"]["score"];
    assert_eq!(score["max"], json!(max), "{message}");
    assert_eq!(score["min"], json!(0), "{message}");
    assert_eq!(
        statement["result"]["success"],
        json!(score["raw"] == score["max"])
    );
    let response: Value = serde_json::from_str(
        statement["result"]["response"]
            .as_str()
            .expect("the response as a JSON string"),
    )
    .expect("the response is JSON");
    assert!(response.is_object(), "{response}");
    let (status, verified) = post(
        page,
        "/exercise/verify",
        &json!({ "receipt": message["receipt"] }),
    )
    .await;
    assert_eq!(status, 200);
    assert_eq!(verified["valid"], json!(true), "{verified}");
    assert_eq!(verified["claims"]["score"], score["raw"], "{verified}");
}

/// An exercise of two parts (t_final, switches) for the teaching site.
async fn homework(page: &Page) -> String {
    let definition = json!({
        "model": "double", "ask": ["t_final", "switches"], "ranges": { "x0": [-8, 8], "v0": [-4, 4] },
        "fixed": { "u_max": 2 }, "step": 0.5, "title": "Homework 3"
    });
    create(page, &definition).await
}

/// In the frame `selector` of the parent page, answers the problem of `who` (a query such as
/// "seed=99") with the exact least time and the switch count off by `miscount`, checks, and
/// goes back to the parent.
async fn answer_in_frame(page: &Page, selector: &str, code: &str, who: &str, miscount: u64) {
    find(page, selector)
        .await
        .enter_frame()
        .await
        .expect("into the exercise's frame");
    page.wait_for(
        "the form",
        "document.querySelector('form[data-exercise]')?.hidden === false",
    )
    .await;
    let problem = page
        .api_json(&format!("/exercise/problem?e={code}&{who}"))
        .await;
    let exact = exact_answers(page, &problem["params"]).await;
    let switches = exact["switches"].as_u64().unwrap_or(0) + miscount;
    type_answers(
        page,
        &json!({ "t_final": exact["t_final"], "switches": switches }),
    )
    .await;
    check(page).await;
    page.client
        .enter_parent_frame()
        .await
        .expect("back to the parent");
}

#[test]
fn the_score_is_posted_to_the_page_that_frames_the_exercise() {
    with_page(|page| async move {
        let parent = spawn_parent_site().await;
        let code = homework(&page).await;
        let play = page.url(&format!("{PLAY}?e={code}&seed=99"));
        page.client
            .goto(&format!(
                "http://{}/parent.html?frame={}",
                parent.address,
                urlencode(&play)
            ))
            .await
            .expect("the parent page");
        // One right, one wrong: 1 of 2.
        answer_in_frame(&page, "#frame", &code, "seed=99", 1).await;
        page.wait_for(
            "the score message",
            "window.received.some((m) => m.data && m.data.type === 'bangbang:score')",
        )
        .await;
        let message = page
            .eval("return window.received.find((m) => m.data.type === 'bangbang:score');")
            .await;
        assert_eq!(message["origin"], json!(page.base));
        let data = &message["data"];
        assert_eq!(
            data["statement"]["result"]["score"]["raw"],
            json!(1),
            "{data}"
        );
        assert_eq!(data["statement"]["object"]["id"], json!(play), "{data}");
        assert_score_message(&page, data, 2).await;
        assert_no_console_errors(&page).await;
        parent.stop().await;
    });
}

#[test]
fn embed_js_frames_an_exercise_for_a_learner_and_reports_its_score() {
    with_page(|page| async move {
        let parent = spawn_parent_site().await;
        let code = homework(&page).await;
        page.client
            .goto(&format!(
                "http://{}/parent.html?exercise={}&code={code}&learner=s-42",
                parent.address,
                urlencode(&page.base)
            ))
            .await
            .expect("the parent page with embed.js");
        page.wait_for(
            "the exercise's frame",
            "document.querySelector('iframe') !== null",
        )
        .await;
        let src = page
            .eval("return document.querySelector('iframe').src;")
            .await;
        assert_eq!(
            src,
            json!(format!("{}{PLAY}?e={code}&learner=s-42", page.base))
        );
        answer_in_frame(&page, "iframe", &code, "learner=s-42", 0).await;
        page.wait_for(
            "the score event",
            "window.events.some((e) => e.name === 'score')",
        )
        .await;
        let event = page
            .eval("return window.events.find((e) => e.name === 'score').detail;")
            .await;
        assert_eq!(
            event["statement"]["result"]["score"]["raw"],
            json!(2),
            "{event}"
        );
        assert_eq!(
            event["statement"]["result"]["success"],
            json!(true),
            "{event}"
        );
        assert_score_message(&page, &event, 2).await;
        assert_no_console_errors(&page).await;
        parent.stop().await;
    });
}

/// `text` as a query value.
fn urlencode(text: &str) -> String {
    form_urlencoded::byte_serialize(text.as_bytes()).collect()
}
