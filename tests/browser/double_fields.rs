//! The double integrator's start boxes: a value out of range, every invalid field with its own
//! message, and the arrow keys.

use crate::harness::{Page, with_page};
use crate::page::{
    assert_no_console_errors, chart_hashes, expected_result, find, goto, open, pause, result,
    retype, wait_for_address,
};
use serde_json::{Value, json};

#[test]
fn an_out_of_range_value_shows_an_error_next_to_its_field_and_the_charts_keep_the_last_answer() {
    with_page(|page| async move {
        crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3").await;
        let charts = chart_hashes(&page).await;
        let t_final = result(&page, "t_final").await;
        let rejected = page.api_json("/solve?x0=8&v0=2&u_max=0").await;
        assert_eq!(rejected["parameter"], json!("u_max"));

        let field = retype(&page, "#u_max-number", "0").await;
        page.eval(
            "document.querySelector('#u_max-number') \
               .dispatchEvent(new Event('change', { bubbles: true }));",
        )
        .await;
        // The page checks the start against the API's rules itself, so that every bad field is
        // flagged at once. Clearing the field already fired a change (an empty u_max, also
        // rejected), so wait for the message about the 0.
        let shows_detail = "!document.querySelector('[data-error-for=\"u_max\"]').hidden \
             && document.querySelector('[data-error-for=\"u_max\"]').textContent.includes('“0”')";
        page.wait_for("the u_max error", shows_detail).await;
        let error = page.eval("const error = document.querySelector('[data-error-for=\"u_max\"]'); \
             const field = document.querySelector('#u_max-number'); \
             return { text: error.textContent, \
                      beside: error.closest('.field') === field.closest('.field'), \
                      invalid: field.getAttribute('aria-invalid'), \
                      described: field.getAttribute('aria-describedby').includes(error.id), \
                      others: [...document.querySelectorAll('[data-error-for]')].filter((e) => !e.hidden).length };").await;
        let text = error["text"].as_str().unwrap_or_default();
        assert!(
            text.contains("control bound") && text.contains("greater than 0"),
            "{error}"
        );
        assert_eq!(error["beside"], json!(true));
        assert_eq!(error["invalid"], json!("true"));
        assert_eq!(error["described"], json!(true));
        assert_eq!(error["others"], json!(1));
        assert_eq!(chart_hashes(&page).await, charts, "the charts changed");
        assert_eq!(result(&page, "t_final").await, t_final);

        // A value beyond the slider that the API accepts is shown, the slider pinned at its end.
        field.clear().await.expect("clear");
        field
            .send_keys("100\u{E007}")
            .await
            .expect("type 100 and Enter");
        crate::page::shows_solve(&page, "8", "2", "100").await;
        let state = page
            .eval(
                "return [document.querySelector('[data-error-for=\"u_max\"]').hidden, \
                     document.querySelector('input[type=\"range\"][name=\"u_max\"]').value];",
            )
            .await;
        assert_eq!(state, json!([true, "50"]));
    });
}

/// What the page shows about the start fields: each box as typed, each message, the status line
/// and the case line.
async fn start_fields(page: &Page) -> Value {
    page.eval("const read = (name) => { \
           const box = document.querySelector(`#${name}-number`); \
           const error = document.querySelector(`[data-error-for=\"${name}\"]`); \
           return { value: box.value, invalid: box.getAttribute('aria-invalid'), shown: !error.hidden, \
                    text: error.textContent, beside: error.closest('.field') === box.closest('.field'), \
                    described: (box.getAttribute('aria-describedby') || '').split(' ').includes(error.id) }; }; \
         return { x0: read('x0'), v0: read('v0'), u_max: read('u_max'), \
                  status: document.querySelector('#status').textContent, \
                  case: document.querySelector('[data-result=\"case\"]').textContent, \
                  stale: document.querySelector('#results-live').classList.contains('is-stale') };").await
}

fn assert_flagged(fields: &Value, name: &str, value: &str, mentions: &str) {
    let field = &fields[name];
    assert_eq!(
        field["value"],
        json!(value),
        "{name}: the box keeps what was typed: {fields}"
    );
    assert_eq!(field["shown"], json!(true), "{name}: no message: {fields}");
    assert_eq!(
        field["invalid"],
        json!("true"),
        "{name}: not marked invalid: {fields}"
    );
    assert_eq!(
        field["beside"],
        json!(true),
        "{name}: message not beside its field: {fields}"
    );
    assert_eq!(
        field["described"],
        json!(true),
        "{name}: message not tied to the box: {fields}"
    );
    let text = field["text"].as_str().unwrap_or_default();
    assert!(
        text.contains(mentions),
        "{name}: the message should mention {mentions:?}: {fields}"
    );
}

/// Clears a start box, types `value` and presses Enter.
async fn type_into_box(page: &Page, name: &str, value: &str) {
    retype(
        page,
        &format!("#{name}-number"),
        &format!("{value}\u{E007}"),
    )
    .await;
}

#[test]
fn every_invalid_start_field_gets_its_own_message_and_the_status_says_what_to_do() {
    with_page(|page| async move {
        // Nothing valid shown yet: two bad fields in the address.
        goto(&page, "/?x0=abc&v0=2&u_max=-1").await;
        page.wait_for(
            "a message for x0",
            "!document.querySelector('[data-error-for=\"x0\"]').hidden",
        )
        .await;
        let fields = start_fields(&page).await;
        assert_flagged(&fields, "x0", "abc", "abc");
        assert_flagged(&fields, "u_max", "-1", "-1");
        assert_eq!(fields["v0"]["shown"], json!(false), "v0 is fine: {fields}");
        assert_eq!(fields["v0"]["invalid"], Value::Null, "v0 is fine: {fields}");
        let case = fields["case"].as_str().unwrap_or_default();
        assert!(
            !case.contains("Computing"),
            "nothing is being computed: {fields}"
        );
        assert!(!case.is_empty(), "the case line says something: {fields}");
        let status = fields["status"].as_str().unwrap_or_default();
        assert!(
            status.contains("fix"),
            "the status asks for a fix: {fields}"
        );
        assert_eq!(
            result(&page, "t_final").await,
            "—",
            "no time without a case: {fields}"
        );

        // Fixing them shows the case.
        for (name, value) in [("x0", "8"), ("u_max", "3")] {
            type_into_box(&page, name, value).await;
        }
        let solution = crate::page::shows_solve(&page, "8", "2", "3").await;
        let fields = start_fields(&page).await;
        for name in ["x0", "v0", "u_max"] {
            assert_eq!(fields[name]["shown"], json!(false), "{name}: {fields}");
        }
        assert_eq!(fields["status"], json!(""), "{fields}");
        pause(&page).await;
        let charts = chart_hashes(&page).await;

        // With a good answer on screen, two bad values keep it and flag both.
        for (name, value) in [("v0", "2,5"), ("u_max", "0")] {
            type_into_box(&page, name, value).await;
        }
        page.wait_for(
            "a message for u_max",
            "!document.querySelector('[data-error-for=\"u_max\"]').hidden \
             && document.querySelector('#u_max-number').value === '0'",
        )
        .await;
        let fields = start_fields(&page).await;
        assert_flagged(&fields, "v0", "2,5", "2,5");
        assert_flagged(&fields, "u_max", "0", "0");
        assert_eq!(fields["x0"]["shown"], json!(false), "x0 is fine: {fields}");
        assert_eq!(
            fields["stale"],
            json!(true),
            "the kept answer is marked stale: {fields}"
        );
        let status = fields["status"].as_str().unwrap_or_default();
        assert!(
            status.contains("fix") && status.contains("last valid"),
            "{fields}"
        );
        assert_eq!(
            result(&page, "t_final").await,
            expected_result(&solution, "t_final")
        );
        assert_eq!(
            chart_hashes(&page).await,
            charts,
            "the charts keep the last answer"
        );

        assert_no_console_errors(&page).await;
    });
}

/// The start boxes are text fields; the arrow keys still step them by the slider's step,
/// and the stepped value is solved and shown.
#[test]
fn the_arrow_keys_step_a_start_box_and_the_results_follow() {
    with_page(|page| async move {
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        crate::page::shows_solve(&page, "8", "2", "3").await;
        let field = find(&page, "#x0-number").await;
        // ArrowUp twice and ArrowDown once: 8 → 8.1 → 8.2 → 8.1 (step 0.1).
        field
            .send_keys("\u{E013}\u{E013}\u{E015}")
            .await
            .expect("arrow keys");
        crate::page::shows_solve(&page, "8.1", "2", "3").await;
        let values = page
            .eval(
                "return ['x0-number', 'x0-range'].map((id) => document.getElementById(id).value);",
            )
            .await;
        assert_eq!(values, json!(["8.1", "8.1"]));
        wait_for_address(&page, &[("x0", "8.1")]).await;
    });
}
