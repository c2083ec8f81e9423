//! The page's swing-free crane (`?model=crane`): its times and the plain move's sway read from
//! /crane/solve for a permalink, a slider that updates the answer and the address, the toggle that
//! plays the plain bang-bang move (its sway chart then swings on after the move), the page's own
//! words for a distance of 0 (nothing to do, not the API's refusal), no console errors, no
//! request off the origin, and screenshots.

use crate::harness::{Page, with_page};
use crate::page::{
    assert_own_how_to, click, emulate_media, fixed3, ink_fraction, open_model, retype, text_of,
    wait_for_address,
};
use serde_json::{Value, json};

/// Loads `path` and waits for the crane's first answer on screen.
pub async fn open_crane(page: &Page, path: &str) {
    open_model(page, "crane", path).await;
}

fn seconds(value: &Value) -> String {
    format!("{} s", fixed3(value.as_f64().expect("a number")))
}

/// Waits until every number the page shows is the one of `answer` (a /crane/solve body).
async fn wait_for_answer(page: &Page, answer: &Value) {
    let expected = json!([
        ["t_final", seconds(&answer["t_final"])],
        ["switches", answer["switches"].to_string()],
        [
            "bang_bang_t_final",
            seconds(&answer["bang_bang"]["t_final"])
        ],
        [
            "residual_sway",
            format!(
                "{} m",
                fixed3(answer["bang_bang"]["residual_sway"].as_f64().unwrap())
            )
        ],
        ["zv_t_final", seconds(&answer["zv_shaped"]["t_final"])],
        ["summary", answer["summary"]],
    ]);
    page.wait_for(
        &format!("the answer {expected}"),
        &format!(
            "{expected}.every(([key, text]) => \
               document.querySelector(`#crane [data-result=\"${{key}}\"]`).textContent === text)"
        ),
    )
    .await;
}

/// A fingerprint of the sway chart's pixels.
async fn sway_hash(page: &Page) -> String {
    page.eval("const url = document.querySelector('canvas[data-chart=\"sway\"]').toDataURL(); \
         let hash = 0x811c9dc5; \
         for (let i = 0; i < url.length; i += 1) { hash ^= url.charCodeAt(i); hash = Math.imul(hash, 0x01000193) >>> 0; } \
         return `${url.length}:${hash.toString(16)}`;").await
    .as_str()
    .unwrap_or_default()
    .to_owned()
}

/// Waits until the page shows /crane/solve's answer to `query` ([`wait_for_answer`]); returns it.
async fn shows_answer(page: &Page, query: &str) -> Value {
    let answer = page.api_json(&format!("/crane/solve?{query}")).await;
    wait_for_answer(page, &answer).await;
    answer
}

/// Opens the crane's page at `query` and waits until it shows /crane/solve's answer to it;
/// returns that answer.
async fn open_answered(page: &Page, query: &str) -> Value {
    open_crane(page, &format!("/?model=crane&{query}")).await;
    shows_answer(page, query).await
}

#[test]
fn a_crane_permalink_shows_the_apis_times_and_the_plain_moves_sway_with_no_console_error() {
    with_page(|page| async move {
        open_answered(&page, "x_target=10&a_max=1&length=5").await;
        let values = page.eval("return ['x_target', 'a_max', 'length'].map((n) => document.querySelector(`input.number[name=\"${n}\"]`).value);").await;
        assert_eq!(values, json!(["10", "1", "5"]));
        for chart in ["drawing", "sway", "position", "control"] {
            let ink = ink_fraction(&page, chart).await;
            assert!(ink > 0.005, "{chart}: {ink}");
        }
        // "How to use this page" is this model's, not the double integrator's sliders.
        assert_own_how_to(&page, "plain bang-bang move instead").await;
        crate::page::assert_clean(&page).await;
    });
}

#[test]
fn the_crane_toggle_plays_the_plain_bang_bang_move_and_its_sway_stays_in_the_permalink() {
    with_page(|page| async move {
        let answer = open_answered(&page, "x_target=10&a_max=1&length=5").await;
        let swing_free = crate::page::result(&page, "residual_sway").await;
        let rendered = crate::page::render_count(&page).await;
        // Paused, so that the sway chart's cursor holds still and only the move changes it.
        page.eval("const b = document.querySelector('#crane-play'); if (b.getAttribute('aria-pressed') === 'true') b.click();").await;
        let before = sway_hash(&page).await;
        click(&page, "#crane-bang-bang").await;
        let sway = answer["bang_bang"]["residual_sway"].as_f64().unwrap();
        page.wait_for(
            "the plain move on screen",
            &format!(
                "document.documentElement.dataset.craneMove === 'bang_bang' \
                 && Number(document.documentElement.dataset.renderCount) > {rendered} \
                 && document.querySelector('#crane-move-title').textContent.includes({}) \
                 && new URLSearchParams(location.search).get('move') === 'bang_bang'",
                json!(format!(
                    "{} s",
                    fixed3(answer["bang_bang"]["t_final"].as_f64().unwrap())
                ))
            ),
        )
        .await;
        assert_ne!(
            sway_hash(&page).await,
            before,
            "the sway chart follows the plain move"
        );
        // The sway the plain move leaves is the API's, shown as a result and in the title.
        assert_eq!(
            crate::page::result(&page, "residual_sway").await,
            format!("{} m", fixed3(sway))
        );
        assert_eq!(swing_free, format!("{} m", fixed3(sway)));
        let title = text_of(&page, "#crane-move-title").await;
        assert!(title.contains(&format!("±{} m", fixed3(sway))), "{title}");
        // Reloaded, the permalink plays the plain move again.
        let url = page.client.current_url().await.expect("the address");
        open_crane(&page, &format!("/?{}", url.query().unwrap_or_default())).await;
        page.wait_for(
            "the plain move restored",
            "document.documentElement.dataset.craneMove === 'bang_bang' \
             && document.querySelector('#crane-bang-bang').checked",
        )
        .await;
    });
}

#[test]
fn moving_a_crane_slider_updates_the_answer_and_the_permalink() {
    with_page(|page| async move {
        open_crane(&page, "/?model=crane&x_target=10&a_max=1&length=5").await;
        page.eval("const s = document.querySelector('input[type=\"range\"][name=\"length\"]'); s.value = '12'; \
             s.dispatchEvent(new Event('input', { bubbles: true }));").await;
        shows_answer(&page, "x_target=10&a_max=1&length=12").await;
        page.wait_for(
            "the address to carry length",
            "new URLSearchParams(location.search).get('length') === '12' \
             && document.querySelector('input.number[name=\"length\"]').value === '12'",
        )
        .await;
        crate::page::press_on_slider(&page, "x_target", fantoccini::key::Key::Left).await;
        shows_answer(&page, "x_target=9.5&a_max=1&length=12").await;
        wait_for_address(&page, &[("x_target", "9.5")]).await;
    });
}

#[test]
fn a_crane_distance_of_0_says_there_is_nothing_to_do_rather_than_the_apis_refusal() {
    with_page(|page| async move {
        open_crane(&page, "/?model=crane").await;
        // x_target 0 is in the table's range, but no move: only the API refuses it (422).
        let problem = page
            .api_json("/crane/solve?x_target=0&a_max=1&length=5")
            .await;
        assert_eq!(problem["parameter"], json!("x_target"), "{problem}");
        let field = retype(&page, "input.number[name=\"x_target\"]", "0").await;
        page.wait_for(
            "nothing to do",
            "document.querySelector('#crane .status').textContent.includes('nothing to do') \
             && document.querySelector('[data-error-for=\"x_target\"]').hidden \
             && new URLSearchParams(location.search).get('x_target') === '0'",
        )
        .await;
        let shown = page.eval("return { t_final: document.querySelector('#crane [data-result=\"t_final\"]').textContent, \
                      page: document.querySelector('#crane').textContent, \
                      invalid: document.querySelector('input.number[name=\"x_target\"]').getAttribute('aria-invalid') };").await;
        assert_eq!(shown["t_final"], json!("—"), "{shown}");
        assert_eq!(shown["invalid"], Value::Null, "{shown}");
        let detail = problem["detail"].as_str().unwrap_or_default();
        assert!(
            !shown["page"].as_str().unwrap_or_default().contains(detail),
            "the API's words are not the page's: {shown}"
        );
        // A distance again is a move again.
        field.clear().await.expect("clear");
        field.send_keys("10").await.expect("type 10");
        shows_answer(&page, "x_target=10&a_max=1&length=5").await;
    });
}

#[test]
fn with_reduced_motion_the_crane_waits_for_play() {
    with_page(|page| async move {
        emulate_media(&page, "prefers-reduced-motion", "reduce").await;
        open_crane(&page, "/?model=crane").await;
        tokio::time::sleep(std::time::Duration::from_millis(600)).await;
        let still = page
            .eval(
                "return [document.querySelector('#crane-play').getAttribute('aria-pressed'), \
                     document.querySelector('#crane-clock').textContent];",
            )
            .await;
        assert_eq!(still[0], json!("false"), "{still}");
        assert!(
            still[1]
                .as_str()
                .unwrap_or_default()
                .starts_with("t = 0.000 s"),
            "{still}"
        );
        page.eval("document.querySelector('#crane-play').click();")
            .await;
        page.wait_for(
            "the move to play",
            "document.querySelector('#crane-play').getAttribute('aria-pressed') === 'true' \
             && !document.querySelector('#crane-clock').textContent.startsWith('t = 0.000 s')",
        )
        .await;
    });
}

#[test]
fn every_crane_box_shows_its_whole_value_at_laptop_and_phone_width() {
    with_page(|page| async move {
        for (width, height, mobile) in [(1366, 768, false), (390, 844, true)] {
            crate::axe::set_viewport(&page, width, height, mobile).await;
            open_crane(
                &page,
                "/?model=crane&x_target=-4.125&a_max=0.35&length=9.80665",
            )
            .await;
            // A box whose text is wider than the box scrolls it: its scrollWidth grows.
            let clipped = page
                .execute(
                    "return [...document.querySelectorAll('#crane input.number')] \
                   .filter((box) => box.scrollWidth > box.clientWidth) \
                   .map((box) => [box.name, box.value, box.scrollWidth, box.clientWidth]);",
                    vec![],
                )
                .await;
            assert_eq!(clipped, json!([]), "{width}×{height}");
            // The measure sees a value too long for its box.
            let long = page
                .execute(
                    "const box = document.querySelector('#crane input.number[name=\"length\"]'); \
                 const kept = box.value; box.value = '9.806650000000001'; \
                 const wide = box.scrollWidth > box.clientWidth; box.value = kept; return wide;",
                    vec![],
                )
                .await;
            assert_eq!(long, json!(true), "{width}×{height}");
            crate::page::save_screenshot(&page, &format!("crane-boxes-{width}x{height}.png")).await;
        }
    });
}

/// Records where the drawing writes the names of its marks ("start …", "target …"): each call
/// of fillText with such a text, as [text, left, baseline, width], installed before the page runs.
const RECORD_MARKS: &str = "window.__marks = []; \
     for (const proto of [CanvasRenderingContext2D.prototype, globalThis.OffscreenCanvasRenderingContext2D?.prototype].filter(Boolean)) { \
       const fill = proto.fillText; \
       proto.fillText = function (text, x, y, ...rest) { \
         if (/^(start|target) /.test(text)) { \
           const width = this.measureText(text).width; \
           const left = this.textAlign === 'right' || this.textAlign === 'end' ? x - width : this.textAlign === 'center' ? x - width / 2 : x; \
           window.__marks.push([text, left, y, width]); \
         } \
         return fill.call(this, text, x, y, ...rest); \
       }; \
     }";

#[test]
fn the_drawings_start_and_target_names_never_cover_each_other() {
    with_page(|page| async move {
        crate::page::before_page_scripts(&page, RECORD_MARKS).await;
        for (width, height, mobile) in [(1366, 768, false), (390, 844, true)] {
            crate::axe::set_viewport(&page, width, height, mobile).await;
            for query in [
                "x_target=4&a_max=1&length=9.80665",
                "x_target=4&a_max=1&length=9.80665&move=bang_bang",
                "x_target=1&a_max=1&length=30",
                "x_target=-0.5&a_max=5&length=30",
                "x_target=30&a_max=0.1&length=0.5",
                "x_target=-4.125&a_max=0.35&length=9.80665",
            ] {
                open_crane(&page, &format!("/?model=crane&{query}")).await;
                tokio::time::sleep(std::time::Duration::from_millis(300)).await;
                let marks = page.execute(
                    "const last = (p) => [...window.__marks].reverse().find(([text]) => text.startsWith(p)); \
                     return [last('start '), last('target ')];",
                    vec![],
                )
                .await;
                let at = format!("{width}×{height} {query}: {marks}");
                let (Some(start), Some(target)) = (marks[0].as_array(), marks[1].as_array()) else {
                    panic!("{at}: both names drawn");
                };
                let f = |mark: &Vec<Value>, i: usize| mark[i].as_f64().unwrap_or(f64::NAN);
                let same_line = (f(start, 2) - f(target, 2)).abs() < 12.0;
                let apart = f(start, 1) + f(start, 3) <= f(target, 1)
                    || f(target, 1) + f(target, 3) <= f(start, 1);
                assert!(!same_line || apart, "{at}: the names cover each other");
            }
        }
    });
}
