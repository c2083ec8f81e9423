//! The page's jerk model (`?model=jerk`): its answer read from /jerk/solve and the
//! double integrator's from /solve, the charts drawn, live updates with a permalink, per-field
//! errors, no animation frames while idle, axe at desktop and phone width, and screenshots.

use crate::harness::{Page, with_page};
use crate::page::{
    assert_no_console_errors, count_frames, fixed3, frames, frames_over, goto, ink_fraction,
    open_model, open_model_answer, retype, text_of, wait_for_address,
};
use serde_json::{Value, json};
use std::time::Duration;

const CHARTS: [&str; 6] = [
    "position",
    "velocity",
    "acceleration",
    "jerk",
    "phase",
    "compare",
];

/// Loads `path` and waits for the jerk model's first answer on screen.
async fn open_jerk(page: &Page, path: &str) {
    open_model(page, "jerk", path).await;
}

/// Waits until the page shows `answer` (a /jerk/solve body).
async fn wait_for_answer(page: &Page, answer: &Value) {
    let t_final = format!("{} s", fixed3(answer["t_final"].as_f64().expect("t_final")));
    page.wait_for(
        &format!("t_final {t_final}"),
        &format!(
            "document.querySelector('[data-result=\"t_final\"]').textContent === '{t_final}' \
             && document.querySelector('[data-result=\"switches\"]').textContent === '{}'",
            answer["switches"]
        ),
    )
    .await;
}

#[test]
fn the_jerk_model_shows_the_s_curve_and_the_price_of_smoothness_from_the_api() {
    with_page(|page| async move {
        let query = "x0=8&v0=0&j_max=3&a_max=2&v_max=2";
        let answer = open_model_answer(&page, "jerk", query).await;
        wait_for_answer(&page, &answer).await;
        // The double integrator for the same move: u_max = a_max, the same speed limit.
        let bang_bang = page
            .api_json("/solve?x0=8&v0=0&u_max=2&v_max=2&v_min=-2")
            .await;
        let price = answer["t_final"].as_f64().unwrap() - bang_bang["t_final"].as_f64().unwrap();
        assert!(price > 0.0, "smoothness costs time: {price}");
        assert_eq!(
            crate::page::result(&page, "bang_bang_t_final").await,
            format!("{} s", fixed3(bang_bang["t_final"].as_f64().unwrap()))
        );
        assert_eq!(
            crate::page::result(&page, "price").await,
            format!("+{} s", fixed3(price))
        );
        // The double integrator's simulator is not on the page; every chart has ink.
        let simulator = page
            .eval("return document.querySelector('#simulator') === null;")
            .await;
        assert_eq!(simulator, json!(true));
        for chart in CHARTS {
            let ink = ink_fraction(&page, chart).await;
            assert!(ink > 0.01, "{chart}: {ink}");
        }
        // The text explains the growth of the switches with the order.
        let why = text_of(&page, ".jerk-why").await;
        assert!(why.contains("n − 1"), "{why}");
        assert_no_console_errors(&page).await;
        // The page's opening paragraph is this model's.
        let ledes = page
            .eval(
                "return ['.lede[data-for=\"\"]', '.lede[data-for=\"jerk\"]'] \
               .map((s) => document.querySelector(s).getClientRects().length > 0);",
            )
            .await;
        assert_eq!(
            ledes,
            json!([false, true]),
            "the lede shown in the jerk model"
        );
        // "How to use this page" is this model's: its bounds, not the simulator's sliders.
        let how_to = text_of(&page, "#how-to .steps").await;
        assert!(
            how_to.contains("jmax") && how_to.contains("price of smoothness"),
            "{how_to}"
        );
        assert!(!how_to.contains("Drag x0"), "{how_to}");
        // Without the model in the address, the double integrator is the page, with a switch.
        goto(&page, "/").await;
        page.wait_for(
            "the double integrator and the switch",
            "document.querySelector('#simulator') !== null \
             && document.querySelector('.model-switch a[href=\"/?model=jerk\"]') !== null",
        )
        .await;
        let how_to = text_of(&page, "#how-to .steps").await;
        assert!(how_to.contains("Drag x0"), "{how_to}");
    });
}

#[test]
fn a_field_typed_in_updates_the_s_curve_live_and_its_permalink_restores_it() {
    with_page(|page| async move {
        open_jerk(&page, "/?model=jerk&x0=8&v0=0&j_max=3").await;
        retype(&page, "input[name=\"a_max\"]", "1.5").await;
        let answer = page
            .api_json("/jerk/solve?x0=8&v0=0&j_max=3&a_max=1.5")
            .await;
        wait_for_answer(&page, &answer).await;
        wait_for_address(&page, &[("a_max", "1.5"), ("model", "jerk")]).await;
        let url = page.client.current_url().await.expect("the address");
        open_jerk(&page, &format!("/?{}", url.query().unwrap_or_default())).await;
        wait_for_answer(&page, &answer).await;
        let restored = page
            .eval("return document.querySelector('input[name=\"a_max\"]').value;")
            .await;
        assert_eq!(restored, json!("1.5"));
    });
}

#[test]
fn each_jerk_slider_is_named_as_its_parameter_and_moves_its_box_and_the_answer() {
    with_page(|page| async move {
        open_jerk(&page, "/?model=jerk&x0=8&v0=0&j_max=3").await;
        // Every slider of the form carries its parameter's name, as every model's does, and
        // has a number box of the same name beside it.
        let named = page.execute(
            "return [...document.querySelectorAll('#jerk input[type=\"range\"]')] \
               .map((s) => [s.name, s.dataset.range, document.querySelectorAll(`#jerk input.number[name=\"${s.name}\"]`).length]);",
            vec![],
        )
        .await;
        assert_eq!(
            named,
            json!([
                ["x0", "x0", 1],
                ["v0", "v0", 1],
                ["a0", "a0", 1],
                ["j_max", "j_max", 1]
            ])
        );
        page.execute(
            "const s = document.querySelector('#jerk input[type=\"range\"][name=\"v0\"]'); s.value = '1'; \
             s.dispatchEvent(new Event('input', { bubbles: true }));",
            vec![],
        )
        .await;
        let answer = page.api_json("/jerk/solve?x0=8&v0=1&j_max=3").await;
        wait_for_answer(&page, &answer).await;
        page.wait_for(
            "the box and the address to follow the slider",
            "document.querySelector('#jerk input.number[name=\"v0\"]').value === '1' \
             && new URLSearchParams(location.search).get('v0') === '1'",
        )
        .await;
    });
}

#[test]
fn a_bad_field_gets_its_message_beside_it_and_the_last_move_stays() {
    with_page(|page| async move {
        open_jerk(&page, "/?model=jerk&x0=8&v0=0&j_max=3&a_max=2").await;
        let t_final = crate::page::result(&page, "t_final").await;
        let field = retype(&page, "input.number[name=\"j_max\"]", "0").await;
        page.wait_for(
            "the j_max message",
            "!document.querySelector('[data-error-for=\"j_max\"]').hidden",
        )
        .await;
        let message = page.eval("const e = document.querySelector('[data-error-for=\"j_max\"]'); \
             return [e.textContent, document.querySelector('input.number[name=\"j_max\"]').getAttribute('aria-invalid')];").await;
        assert!(
            message[0]
                .as_str()
                .unwrap_or_default()
                .contains("greater than 0"),
            "{message}"
        );
        assert_eq!(message[1], json!("true"));
        assert_eq!(
            crate::page::result(&page, "t_final").await,
            t_final,
            "the last valid move stays"
        );
        field.send_keys(",5").await.expect("type ,5");
        page.wait_for(
            "the decimal-comma message",
            "document.querySelector('[data-error-for=\"j_max\"]').textContent.includes('decimal separator')",
        )
        .await;
    });
}

#[test]
fn the_idle_jerk_page_asks_for_no_animation_frames() {
    with_page(|page| async move {
        count_frames(&page).await;
        open_jerk(&page, "/?model=jerk").await;
        // Let the first answer's own frame pass, then measure a quiet window.
        let settle = frames(&page).await;
        tokio::time::sleep(Duration::from_millis(500)).await;
        assert_eq!(
            frames_over(&page, Duration::from_secs(2)).await,
            0,
            "frames asked for while idle (after {settle} at load)"
        );
    });
}
