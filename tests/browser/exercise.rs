//! The exercise pages (issue #26): the student's `/exercise/play` and the teacher's
//! `/exercise/new`, against the real server. The play page asks nothing that gives the answer
//! away before "Check", takes the switch point by a click on the plane and by the keyboard, fits
//! a course page's 800×600 frame and a phone. The score posted to a framing page is in
//! [`crate::exercise_frame`], the builder and axe in [`crate::exercise_builder`], the SCORM
//! package under a real runtime in [`crate::exercise_scorm`]; their shared steps are here.

use crate::axe::set_viewport;
use crate::harness::{Page, with_page};
use crate::page::{
    assert_no_console_errors, assert_no_sideways_scroll, click, emulate_media, goto, retype,
    save_screenshot, text_of,
};
use fantoccini::actions::{InputSource, MOUSE_BUTTON_LEFT, MouseActions, PointerAction};
use serde_json::{Value, json};
use std::time::Duration;

pub const PLAY: &str = "/exercise/play";

/// Every part of the double integrator, the contract's example otherwise.
pub fn double_definition() -> Value {
    json!({
        "model": "double",
        "ask": ["first_control", "t_switch", "t_final", "switches", "switch_point"],
        "ranges": { "x0": [-8, 8], "v0": [-4, 4] },
        "fixed": { "u_max": 2 },
        "step": 0.5,
        "tolerance": 0.01,
        "title": "Stop the cart"
    })
}

/// An HTTP client for the application, outside the browser (no proxy: it is on loopback).
pub fn client() -> reqwest::Client {
    reqwest::Client::builder()
        .no_proxy()
        .build()
        .expect("an HTTP client")
}

/// POST `body` to `path` of the application; the status and the JSON answer.
pub async fn post(page: &Page, path: &str, body: &Value) -> (u16, Value) {
    let response = client()
        .post(page.url(path))
        .json(body)
        .send()
        .await
        .unwrap_or_else(|error| panic!("POST {path}: {error}"));
    let status = response.status().as_u16();
    (status, response.json().await.expect("a JSON answer"))
}

/// The code of a new exercise of `definition`.
pub async fn create(page: &Page, definition: &Value) -> String {
    let (status, created) = post(page, "/exercise", definition).await;
    assert_eq!(status, 200, "POST /exercise {definition}: {created}");
    created["code"]
        .as_str()
        .expect("the exercise's code")
        .to_owned()
}

/// Loads the play page at `path_and_query` and waits until its form is there.
pub async fn open_play(page: &Page, path_and_query: &str) {
    goto(page, path_and_query).await;
    page.wait_for(
        "the problem and its form",
        "document.querySelector('form[data-exercise]')?.hidden === false \
         && document.querySelectorAll('.exercise-part').length > 0",
    )
    .await;
}

/// The paths of every request the page has made so far, its own load included.
async fn requested_paths(page: &Page) -> Vec<String> {
    let paths = page
        .eval(
            "return performance.getEntriesByType('navigation').concat(performance.getEntriesByType('resource')) \
               .map((entry) => new URL(entry.name).pathname);",
        )
        .await;
    serde_json::from_value(paths).expect("a list of paths")
}

/// Whether a request to `path` would tell the answer: any model's solve, trajectory or figure,
/// the time-to-go field, the comparison or a simulation.
fn reveals_answer(path: &str) -> bool {
    path.ends_with("/solve")
        || path.ends_with("/trajectory")
        || path.contains("/figure/")
        || ["/field", "/compare", "/simulate", "/solve/batch"].contains(&path)
}

/// The exact answers of a double-integrator problem, read off /solve's arcs for its params.
pub async fn exact_answers(page: &Page, params: &Value) -> Value {
    let query: Vec<String> = params
        .as_object()
        .expect("params")
        .iter()
        .map(|(name, value)| format!("{name}={value}"))
        .collect();
    let solution = page.api_json(&format!("/solve?{}", query.join("&"))).await;
    let arcs = solution["arcs"].as_array().expect("arcs").clone();
    let u = |k: usize| arcs[k]["u"].as_f64().unwrap_or(0.0);
    let switches: Vec<usize> = (1..arcs.len()).filter(|&k| u(k) != u(k - 1)).collect();
    let first = switches.first().copied().expect("a problem with a switch");
    json!({
        "first_control": if u(0) > 0.0 { "+" } else { "-" },
        "t_switch": arcs[first]["t_start"],
        "t_final": solution["t_final"],
        "switches": switches.len(),
        "switch_point": { "x": arcs[first]["x_start"], "v": arcs[first]["v_start"] },
    })
}

/// Types `answers` (the check's shapes) into the play page's form, key by key.
pub async fn type_answers(page: &Page, answers: &Value) {
    for (ask, value) in answers.as_object().expect("answers") {
        match value {
            Value::String(sign) => {
                click(page, &format!("input[name=\"{ask}\"][value=\"{sign}\"]")).await;
            }
            Value::Object(point) => {
                for axis in ["x", "v"] {
                    let text = point[axis].to_string();
                    retype(page, &format!("input[name=\"{ask}_{axis}\"]"), &text).await;
                }
            }
            other => {
                retype(page, &format!("input[name=\"{ask}\"]"), &other.to_string()).await;
            }
        }
    }
}

/// Clicks Check and waits until every part has its verdict.
pub async fn check(page: &Page) {
    click(page, "[data-check]").await;
    page.wait_for(
        "the verdicts",
        "[...document.querySelectorAll('[data-part-result]')].every((box) => !box.hidden && box.querySelector('[data-verdict]'))",
    )
    .await;
}

/// The verdict of each part, { ask: "right" | "wrong" }.
async fn verdicts(page: &Page) -> Value {
    page.eval(
        "return Object.fromEntries([...document.querySelectorAll('[data-part-result]')].map((box) => \
           [box.dataset.partResult, box.querySelector('[data-verdict]').dataset.verdict]));",
    )
    .await
}

#[test]
fn the_play_page_asks_nothing_that_gives_the_answer_away_before_check_and_exact_answers_score_full_marks()
 {
    with_page(|page| async move {
        let code = create(&page, &double_definition()).await;
        open_play(&page, &format!("{PLAY}?e={code}")).await;
        // A seed was drawn and written into the address.
        let seed = page
            .eval("return new URLSearchParams(location.search).get('seed');")
            .await;
        let seed = seed.as_str().expect("a seed in the address").to_owned();
        assert!(seed.parse::<u32>().is_ok(), "{seed}");
        let params_shown = text_of(&page, ".exercise-params").await;
        // One input per part, named after it.
        let names = page
            .eval(
                "return [...document.querySelectorAll('form[data-exercise] input')].map((i) => `${i.name}:${i.type}:${i.value}`);",
            )
            .await;
        assert_eq!(
            names,
            json!([
                "first_control:radio:+",
                "first_control:radio:-",
                "t_switch:text:",
                "t_final:text:",
                "switches:text:",
                "switch_point_x:text:",
                "switch_point_v:text:"
            ])
        );
        // The page drew the plane (its start and target) without asking for any answer.
        page.wait_for(
            "the plane",
            "Number(document.documentElement.dataset.renderCount || 0) > 0",
        )
        .await;
        let before = requested_paths(&page).await;
        let revealing: Vec<&String> = before.iter().filter(|p| reveals_answer(p)).collect();
        assert!(
            revealing.is_empty(),
            "before Check: {revealing:?} in {before:?}"
        );
        assert!(
            before.iter().any(|p| p == "/exercise/problem"),
            "{before:?}"
        );

        // A reload gives the same problem.
        page.client.refresh().await.expect("a reload");
        open_play(&page, &format!("{PLAY}?e={code}&seed={seed}")).await;
        assert_eq!(text_of(&page, ".exercise-params").await, params_shown);

        // The exact answers, typed in, score full marks; then the solution plays.
        let problem = page
            .api_json(&format!("/exercise/problem?e={code}&seed={seed}"))
            .await;
        let answers = exact_answers(&page, &problem["params"]).await;
        type_answers(&page, &answers).await;
        check(&page).await;
        assert_eq!(
            verdicts(&page).await,
            json!({ "first_control": "right", "t_switch": "right", "t_final": "right", "switches": "right", "switch_point": "right" })
        );
        assert_eq!(
            text_of(&page, "[data-score]").await,
            "Score 5 of 5: 5 parts right, 0 wrong."
        );
        page.wait_for(
            "the solution's /solve",
            "performance.getEntriesByType('resource').some((e) => new URL(e.name).pathname === '/solve')",
        )
        .await;
        let live = page
            .eval("return document.querySelector('[data-score]').closest('[aria-live]') !== null;")
            .await;
        assert_eq!(live, json!(true), "the score is announced");
        assert_no_console_errors(&page).await;

        // "Another problem" draws a new seed.
        click(&page, "[data-another]").await;
        page.wait_for(
            "a new seed",
            &format!("new URLSearchParams(location.search).get('seed') !== '{seed}' && document.querySelector('form[data-exercise]')?.hidden === false"),
        )
        .await;
    });
}

#[test]
fn a_model_without_a_plane_of_its_problem_shows_its_figures_only_after_the_check() {
    with_page(|page| async move {
        let definition = json!({
            "model": "jerk", "ask": ["t_final", "switches"], "ranges": { "x0": [-10, 10] },
            "fixed": { "v0": 0, "j_max": 3, "a_max": 2, "v_max": 2 }, "step": 0.5
        });
        let code = create(&page, &definition).await;
        open_play(&page, &format!("{PLAY}?e={code}&seed=5")).await;
        let plane = page
            .eval("return document.querySelector('.exercise-plane').hidden;")
            .await;
        assert_eq!(plane, json!(true), "no phase plane of a jerk problem");
        let before = requested_paths(&page).await;
        let revealing: Vec<&String> = before.iter().filter(|p| reveals_answer(p)).collect();
        assert!(revealing.is_empty(), "before Check: {revealing:?}");
        type_answers(&page, &json!({ "t_final": 1, "switches": 1 })).await;
        check(&page).await;
        page.wait_for(
            "the figures, loaded",
            "document.querySelectorAll('img[data-figure]').length > 0 \
             && [...document.querySelectorAll('img[data-figure]')].every((img) => img.complete && img.naturalWidth > 0)",
        )
        .await;
        let figures = requested_paths(&page).await;
        assert!(
            figures.iter().any(|p| p.starts_with("/jerk/figure/")),
            "{figures:?}"
        );
        assert_no_console_errors(&page).await;
    });
}

fn move_to(x: f64, y: f64) -> PointerAction {
    PointerAction::MoveTo {
        duration: Some(Duration::from_millis(20)),
        x: x.round(),
        y: y.round(),
    }
}

/// Clicks the phase plane at the fractions (`fx`, `fy`) of its box (from the top left); the
/// switch point's boxes then.
async fn click_plane(page: &Page, fx: f64, fy: f64) -> (f64, f64) {
    let at = page
        .execute(
            "const r = document.querySelector('canvas[data-chart=\"phase\"]').getBoundingClientRect(); \
             return [r.left + r.width * arguments[0], r.top + r.height * arguments[1]];",
            vec![json!(fx), json!(fy)],
        )
        .await;
    let (x, y) = (at[0].as_f64().unwrap_or(0.0), at[1].as_f64().unwrap_or(0.0));
    let gesture = MouseActions::new("mouse".into())
        .then(move_to(x, y))
        .then(PointerAction::Down {
            button: MOUSE_BUTTON_LEFT,
        })
        .then(PointerAction::Up {
            button: MOUSE_BUTTON_LEFT,
        });
    page.client
        .perform_actions(gesture)
        .await
        .expect("a click on the plane");
    page.client.release_actions().await.expect("let go");
    let values = page
        .eval(
            "return ['x', 'v'].map((axis) => Number(document.querySelector(`input[name=\"switch_point_${axis}\"]`).value));",
        )
        .await;
    (
        values[0].as_f64().unwrap_or(f64::NAN),
        values[1].as_f64().unwrap_or(f64::NAN),
    )
}

#[test]
fn the_switch_point_is_answered_by_a_click_on_the_plane_or_by_the_keyboard() {
    with_page(|page| async move {
        let definition = json!({
            "model": "double", "ask": ["switch_point"], "ranges": { "x0": [-8, 8], "v0": [-4, 4] },
            "fixed": { "u_max": 2 }, "step": 0.5, "title": "Where to switch"
        });
        let code = create(&page, &definition).await;
        open_play(&page, &format!("{PLAY}?e={code}&seed=7")).await;
        // The plane's view, as the chart writes it: x from, x to, v from, v to.
        let view: Vec<f64> = page
            .eval("return document.querySelector('canvas[data-chart=\"phase\"]').dataset.view.split(' ').map(Number);")
            .await
            .as_array()
            .expect("the plane's view")
            .iter()
            .filter_map(Value::as_f64)
            .collect();
        let (x1, v1) = click_plane(&page, 0.4, 0.6).await;
        let (x2, v2) = click_plane(&page, 0.7, 0.3).await;
        for (x, v) in [(x1, v1), (x2, v2)] {
            assert!(
                x > view[0] && x < view[1] && v > view[2] && v < view[3],
                "({x}, {v}) in {view:?}"
            );
        }
        // Further right is a larger x, higher up a larger v.
        assert!(x2 > x1 && v2 > v1, "({x1}, {v1}) then ({x2}, {v2})");
        let drawn = page
            .eval("return Number(document.documentElement.dataset.renderCount);")
            .await;

        // By the keyboard: Tab from the x box to the v box, typing each.
        let x_box = retype(&page, "input[name=\"switch_point_x\"]", "1.5").await;
        x_box
            .send_keys("\u{E004}")
            .await
            .expect("Tab to the next box");
        let focused = page.eval("return document.activeElement.name;").await;
        assert_eq!(focused, json!("switch_point_v"), "the focus order");
        page.eval("document.activeElement.select();").await;
        find_active_and_type(&page, "\u{2212}2.25").await;
        // The typed point is drawn on the plane.
        page.wait_for(
            "the typed point drawn",
            &format!("Number(document.documentElement.dataset.renderCount) > {drawn}"),
        )
        .await;
        check(&page).await;
        assert_eq!(
            text_of(&page, "[data-part-result=\"switch_point\"] [data-given]").await,
            "(1.500 m, \u{2212}2.250 m/s)"
        );
        assert_no_console_errors(&page).await;
    });
}

/// Types `text` into the focused element, key by key.
async fn find_active_and_type(page: &Page, text: &str) {
    let active = page
        .client
        .active_element()
        .await
        .expect("the focused element");
    active.send_keys(text).await.expect("typing");
}

/// The boxes that must be in view in a frame, and the page's scroll size.
const FRAME_LAYOUT: &str = "const box = (e) => { const r = e.getBoundingClientRect(); \
       return [r.left, r.top, r.right, r.bottom]; }; \
     return { parts: [...document.querySelectorAll('form[data-exercise] input, [data-check]')].map(box), \
              title: box(document.querySelector('#exercise-title')), \
              plane: box(document.querySelector('canvas[data-chart=\"phase\"]')), \
              scroll: [document.documentElement.scrollWidth, document.documentElement.scrollHeight], \
              view: [innerWidth, innerHeight] };";

#[test]
fn the_play_page_fits_an_800_by_600_frame_and_a_phone_in_light_and_dark() {
    with_page(|page| async move {
        let definition = json!({
            "model": "double", "ask": ["first_control", "t_switch", "t_final"],
            "ranges": { "x0": [-10, 10], "v0": [-5, 5] }, "fixed": { "u_max": 2 }, "step": 0.5, "title": "Stop the cart"
        });
        let code = create(&page, &definition).await;
        let path = format!("{PLAY}?e={code}&seed=12345");
        for scheme in ["light", "dark"] {
            emulate_media(&page, "prefers-color-scheme", scheme).await;
            set_viewport(&page, 800, 600, false).await;
            open_play(&page, &path).await;
            let layout = page.eval(FRAME_LAYOUT).await;
            let inside = |b: &Value| {
                b[0].as_f64() >= Some(0.0)
                    && b[1].as_f64() >= Some(0.0)
                    && b[2].as_f64() <= Some(800.0)
                    && b[3].as_f64() <= Some(600.0)
            };
            assert_eq!(layout["view"], json!([800, 600]), "{layout}");
            assert_eq!(layout["scroll"], json!([800, 600]), "{scheme}: {layout}");
            assert!(
                inside(&layout["title"]) && inside(&layout["plane"]),
                "{scheme}: {layout}"
            );
            let parts = layout["parts"].as_array().expect("the inputs");
            assert!(parts.iter().all(inside), "{scheme}: {layout}");
            save_screenshot(&page, &format!("exercise-800x600-{scheme}.png")).await;
            let problem = page
                .api_json(&format!("/exercise/problem?e={code}&seed=12345"))
                .await;
            let exact = exact_answers(&page, &problem["params"]).await;
            type_answers(&page, &json!({ "first_control": exact["first_control"], "t_switch": 0.1, "t_final": exact["t_final"] })).await;
            check(&page).await;
            let layout = page.eval(FRAME_LAYOUT).await;
            assert_eq!(
                layout["scroll"],
                json!([800, 600]),
                "{scheme}, checked: {layout}"
            );
            save_screenshot(&page, &format!("exercise-800x600-{scheme}-checked.png")).await;

            set_viewport(&page, 390, 844, true).await;
            open_play(&page, &path).await;
            assert_no_sideways_scroll(&page, "a phone").await;
            save_screenshot(&page, &format!("exercise-phone-{scheme}.png")).await;
        }
        assert_no_console_errors(&page).await;
    });
}
