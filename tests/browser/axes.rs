//! The page's many axes (`?model=axes`), an xy plotter: its first screen at three laptop sizes,
//! light and dark, and on a phone; the three paths (none, time, phase) drawn from the API's
//! answers, with the API's times and the sentence that compares them; and the target dragged in
//! the plane with a real mouse, which moves both axes' targets in the address and the answer.

use crate::first_screen::{LAPTOPS, assert_in_view, in_view};
use crate::harness::{Page, with_page};
use crate::manipulation::move_to;
use crate::page::{
    assert_no_sideways_scroll, assert_own_how_to, colour_fraction, emulate_media, fixed3,
    open_model, save_screenshot, text_of,
};
use fantoccini::actions::{InputSource, MOUSE_BUTTON_LEFT, MouseActions, PointerAction};
use serde_json::{Value, json};

const PATH: &str = "canvas[data-chart=\"path\"]";
/// The case the page opens on, as the API's lists: the address it writes.
const START: &str = "x0=0%2C1&x_target=3%2C-1&v_max=1%2C2&a_max=2%2C1&j_max=5%2C5";
const SYNCS: [&str; 3] = ["none", "time", "phase"];

fn seconds(value: &Value) -> String {
    format!("{} s", fixed3(value.as_f64().expect("a number")))
}

/// The sliders and boxes of the plotter's two axes.
fn fields() -> Vec<String> {
    let mut fields = Vec::new();
    for base in ["x0", "x_target", "v_max", "a_max", "j_max"] {
        for k in [1, 2] {
            fields.push(format!("input[type=\"range\"][name=\"{base}_{k}\"]"));
            fields.push(format!("input.number[name=\"{base}_{k}\"]"));
        }
    }
    fields.push("#axes [data-result=\"t_final\"]".to_owned());
    fields
}

#[test]
fn the_plotter_opens_on_its_sliders_its_time_and_its_path_at_each_laptop_size_and_on_a_phone() {
    with_page(|page| async move {
        let whole = fields();
        let whole: Vec<&str> = whole.iter().map(String::as_str).collect();
        for scheme in ["light", "dark"] {
            emulate_media(&page, "prefers-color-scheme", scheme).await;
            for (width, height) in LAPTOPS {
                crate::axe::set_viewport(&page, width, height, false).await;
                open_model(&page, "axes", "/?model=axes").await;
                page.eval("window.scrollTo(0, 0);").await;
                let seen = in_view(&page, &[&whole[..], &[PATH]].concat()).await;
                assert_in_view(
                    &seen,
                    &whole,
                    &[PATH],
                    &format!("{width}×{height} {scheme}"),
                );
                save_screenshot(
                    &page,
                    &format!("first-screen-axes-{width}x{height}-{scheme}.png"),
                )
                .await;
            }
            crate::axe::set_viewport(&page, 390, 844, true).await;
            open_model(&page, "axes", "/?model=axes").await;
            page.eval("window.scrollTo(0, 0);").await;
            assert_no_sideways_scroll(&page, &format!("axes on a phone, {scheme}")).await;
            // On a phone the picture comes first, above the rows of sliders.
            let seen = in_view(&page, &[PATH]).await;
            assert_in_view(&seen, &[], &[PATH], &format!("390×844 {scheme}"));
            save_screenshot(&page, &format!("first-screen-axes-phone-{scheme}.png")).await;
        }
        emulate_media(&page, "prefers-color-scheme", "light").await;
    });
}

/// The API's three trajectories of `query` (samples=2: the ends and every arc boundary).
async fn trajectories(page: &Page, query: &str) -> Vec<Value> {
    let mut answers = Vec::new();
    for sync in SYNCS {
        let path = format!("/axes/trajectory?{query}&synchronization={sync}&samples=2");
        answers.push(page.api_json(&path).await);
    }
    answers
}

/// Waits until the results on screen are those of the API's answers to `query`.
async fn wait_for_answers(page: &Page, query: &str) -> Vec<Value> {
    let answers = trajectories(page, query).await;
    let time = &answers[1]["solution"];
    let mut expected = vec![
        json!(["t_final", seconds(&time["t_final"])]),
        json!(["limiting_axis", format!("axis {}", time["limiting_axis"])]),
    ];
    for (sync, answer) in SYNCS.iter().zip(&answers) {
        expected.push(json!([
            format!("t_final_{sync}"),
            seconds(&answer["solution"]["t_final"])
        ]));
    }
    let expected = Value::Array(expected);
    page.wait_for(
        &format!("the answers {expected}"),
        &format!(
            "{expected}.every(([key, text]) => \
               document.querySelector(`#axes [data-result=\"${{key}}\"]`)?.textContent === text)"
        ),
    )
    .await;
    answers
}

#[test]
fn the_three_paths_are_drawn_through_the_apis_samples_with_its_times_and_why() {
    with_page(|page| async move {
        open_model(&page, "axes", &format!("/?model=axes&{START}")).await;
        let answers = wait_for_answers(&page, START).await;
        // One exact cubic between each two of the API's samples, for each synchronization.
        let pieces = page
            .eval(&format!(
                "const c = document.querySelector('{}').dataset; \
                 return [c.piecesNone, c.piecesTime, c.piecesPhase].map(Number);",
                PATH.replace('\'', "\\'")
            ))
            .await;
        let samples: Vec<usize> = answers
            .iter()
            .map(|a| a["t"].as_array().map_or(0, Vec::len) - 1)
            .collect();
        assert_eq!(pieces, json!(samples));
        // The three paths differ here: the straight one is slower than arriving together.
        let (time, phase) = (&answers[1]["solution"], &answers[2]["solution"]);
        assert!(
            phase["t_final"].as_f64() > time["t_final"].as_f64(),
            "{phase}"
        );
        // Each in its colour on the canvas (the dotted one inks least: a 2.5 px line of dots
        // across a 3 m move is still over a thousandth of the plot).
        for colour in ["c-curve", "c-plus", "c-overlay"] {
            let share = colour_fraction(&page, "path", colour).await;
            assert!(share > 0.001, "{colour}: {share} of the path chart");
        }
        let why = text_of(&page, "#axes [data-result=\"summary\"]").await;
        for time_text in [
            seconds(&time["t_final"]),
            seconds(&phase["t_final"]),
            seconds(&time["axes"][1]["t_min"]),
        ] {
            assert!(why.contains(&time_text), "{time_text} not in {why}");
        }
        for chart in ["v_1", "a_1", "v_2", "a_2"] {
            let share = colour_fraction(&page, chart, "c-plus").await;
            assert!(share > 0.002, "{chart}: {share}");
        }
        assert_own_how_to(&page, "Drag the target").await;
        crate::page::assert_clean(&page).await;
    });
}

#[test]
fn second_order_is_the_address_without_j_max_and_its_toggle() {
    with_page(|page| async move {
        let query = "x0=0%2C0&x_target=2%2C2&v_max=2%2C2&a_max=1%2C3";
        open_model(&page, "axes", &format!("/?model=axes&{query}")).await;
        wait_for_answers(&page, query).await;
        let state = page
            .eval(
                "return [document.querySelector('#axes-second-order').checked, \
                    document.querySelector('[data-param-field=\"j_max\"]').hidden];",
            )
            .await;
        assert_eq!(state, json!([true, true]));
        crate::page::click(&page, "#axes-second-order").await;
        let third = format!("{query}&j_max=5%2C5");
        wait_for_answers(&page, &third).await;
        crate::page::wait_for_address(&page, &[("j_max", "5,5")]).await;
    });
}

/// The viewport position of the plane's point (x, y), from the path chart's own scales, and
/// the size of one pixel there in x and y.
async fn pixel_of(page: &Page, x: f64, y: f64) -> (f64, f64, f64, f64) {
    let at = page
        .execute_async(
            "const [x, y, done] = arguments; \
         import('/js/axes-page.js').then(({ mounted }) => { \
           const chart = mounted.page.path; \
           const box = chart.canvas.getBoundingClientRect(); \
           const k = box.width / chart.width; \
           const per = (s) => Math.abs(s.domain[1] - s.domain[0]) / Math.abs(s.range[1] - s.range[0]) / k; \
           done([box.left + chart.sx(x) * k, box.top + chart.sy(y) * k, per(chart.sx), per(chart.sy)]); });",
            vec![json!(x), json!(y)],
        )
        .await;
    let n = |i: usize| at[i].as_f64().expect("a number");
    (n(0), n(1), n(2), n(3))
}

/// The values of the boxes of axis 1 and 2's targets.
async fn targets(page: &Page) -> (f64, f64) {
    let values = page
        .eval("return [1, 2].map((k) => Number(document.querySelector(`input.number[name=\"x_target_${k}\"]`).value));")
        .await;
    (
        values[0].as_f64().unwrap_or(f64::NAN),
        values[1].as_f64().unwrap_or(f64::NAN),
    )
}

#[test]
fn dragging_the_target_moves_both_axes_targets_in_the_address_and_the_answer() {
    with_page(|page| async move {
        open_model(&page, "axes", &format!("/?model=axes&{START}")).await;
        wait_for_answers(&page, START).await;
        page.eval(&format!(
            "document.querySelector('{}').scrollIntoView({{ block: 'center' }});",
            PATH.replace('\'', "\\'")
        ))
        .await;
        let (sx, sy, _, _) = pixel_of(&page, 3.0, -1.0).await;
        let (ex, ey, per_x, per_y) = pixel_of(&page, 2.0, 0.5).await;
        let mut drag = MouseActions::new("mouse".into())
            .then(move_to(sx, sy))
            .then(PointerAction::Down {
                button: MOUSE_BUTTON_LEFT,
            });
        for k in 1..=15 {
            let f = f64::from(k) / 15.0;
            drag = drag.then(move_to(sx + (ex - sx) * f, sy + (ey - sy) * f));
        }
        drag = drag.then(PointerAction::Up {
            button: MOUSE_BUTTON_LEFT,
        });
        page.client.perform_actions(drag).await.expect("a drag");
        page.wait_for(
            "the boxes to follow the drag",
            &format!(
                "((v) => Math.abs(v[0] - 2) <= {} && Math.abs(v[1] - 0.5) <= {})\
                 ([1, 2].map((k) => Number(document.querySelector(`input.number[name=\"x_target_${{k}}\"]`).value)))",
                3.0 * per_x,
                3.0 * per_y
            ),
        )
        .await;
        let (x1, x2) = targets(&page).await;
        let listed = format!("{x1},{x2}");
        crate::page::wait_for_address(
            &page,
            &[
                ("x_target", listed.as_str()),
                ("x0", "0,1"),
                ("j_max", "5,5"),
            ],
        )
        .await;
        let query = format!("x0=0%2C1&x_target={x1}%2C{x2}&v_max=1%2C2&a_max=2%2C1&j_max=5%2C5");
        let answers = wait_for_answers(&page, &query).await;
        // The answer changed with the target: the old one took longer on axis 1 (3 m, not 2 m).
        let before = trajectories(&page, START).await;
        assert_ne!(
            answers[1]["solution"]["t_final"], before[1]["solution"]["t_final"],
            "the target moved and the time did not"
        );
        crate::page::assert_clean(&page).await;
    });
}

#[test]
fn each_worked_example_shows_the_apis_times_and_loads_its_case_into_the_plotter() {
    with_page(|page| async move {
        open_model(&page, "axes", "/?model=axes").await;
        page.wait_for(
            "the examples' numbers",
            "document.documentElement.dataset.examples === 'filled'",
        )
        .await;
        let examples: Vec<String> = serde_json::from_value(
            page.eval("return [...document.querySelectorAll('#axes-examples [data-model-example]')].map((a) => a.dataset.params);")
                .await,
        )
        .expect("the examples' parameters");
        assert!(examples.len() >= 3, "{examples:?}");
        for (k, params) in examples.iter().enumerate() {
            let answer = page.api_json(&format!("/axes/solve?{params}")).await;
            let article = format!(
                "#axes-examples .example-grid > article:nth-child({})",
                k + 1
            );
            let shown = text_of(&page, &format!("{article} [data-answer=\"t_final\"]")).await;
            assert_eq!(shown, seconds(&answer["t_final"]), "example {params}");
            let alone = text_of(&page, &format!("{article} [data-answer=\"axes.1.t_min\"]")).await;
            assert_eq!(
                alone,
                seconds(&answer["axes"][1]["t_min"]),
                "example {params}"
            );
            crate::page::click(&page, &format!("{article} [data-load-model-example]")).await;
            let wanted: Vec<(&str, &str)> = params
                .split('&')
                .filter_map(|pair| pair.split_once('='))
                .collect();
            crate::page::wait_for_address(&page, &wanted).await;
            let query = params.replace(',', "%2C");
            wait_for_answers(&page, &query).await;
            let second = page
                .eval("return document.querySelector('#axes-second-order').checked;")
                .await;
            assert_eq!(second, json!(!params.contains("j_max")), "example {params}");
        }
    });
}
