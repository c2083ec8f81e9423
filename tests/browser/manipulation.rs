//! Direct manipulation of the phase plane: a click moves the start there, and the start
//! and target markers drag live with a mouse and with a finger. Real input is sent through
//! WebDriver actions (mouse and touch pointers); what the page shows is checked against /solve
//! for the values the boxes, the sliders and the address hold.

use crate::harness::{Page, with_page};
use crate::page::{wait_for_address, wait_for_results_of};
use fantoccini::actions::{
    InputSource, MOUSE_BUTTON_LEFT, MouseActions, PointerAction, TouchActions,
};
use serde_json::{Value, json};
use std::time::Duration;

/// The viewport position of the phase-plane point (x, v), from the chart's own scales, and the
/// size of one pixel in x and v there.
pub async fn pixel_of(page: &Page, x: f64, v: f64) -> (f64, f64, f64, f64) {
    let at = page.execute_async(
        "const [x, v, done] = arguments; \
         import('/app.js').then(({ charts }) => { \
           const chart = charts.phaseCharts[0]; \
           const box = chart.canvas.getBoundingClientRect(); \
           const k = box.width / chart.width; \
           done([box.left + chart.sx(x) * k, box.top + chart.sy(v) * k, \
                 Math.abs(chart.sx.domain[1] - chart.sx.domain[0]) / (chart.sx.range[1] - chart.sx.range[0]) / k, \
                 Math.abs(chart.sy.domain[1] - chart.sy.domain[0]) / Math.abs(chart.sy.range[1] - chart.sy.range[0]) / k]); });",
        vec![json!(x), json!(v)],
    )
    .await;
    let n = |i: usize| at[i].as_f64().expect("a number");
    (n(0), n(1), n(2), n(3))
}

/// The phase plane's view, as the point at fractions (fx, fy) of its x and v ranges.
async fn in_view(page: &Page, fx: f64, fv: f64) -> (f64, f64) {
    let domains = page
        .execute_async(
            "const done = arguments[0]; \
         import('/app.js').then(({ charts }) => { \
           const chart = charts.phaseCharts[0]; done([chart.sx.domain, chart.sy.domain]); });",
            vec![],
        )
        .await;
    let at = |axis: usize, f: f64| {
        let lo = domains[axis][0].as_f64().expect("a number");
        let hi = domains[axis][1].as_f64().expect("a number");
        // Round numbers, as a reader would aim at them.
        (((lo + (hi - lo) * f) * 2.0).round() / 2.0).clamp(lo, hi)
    };
    (at(0, fx), at(1, fv))
}

pub fn move_to(x: f64, y: f64) -> PointerAction {
    PointerAction::MoveTo {
        duration: Some(Duration::from_millis(16)),
        x: x.round(),
        y: y.round(),
    }
}

/// The values of the boxes and sliders of `names`, and the address's.
async fn shown(page: &Page, names: &[&str]) -> Value {
    page.execute(
        "const search = new URLSearchParams(location.search); \
         return Object.fromEntries(arguments[0].map((n) => [n, { \
           box: document.querySelector(`#${n}-number`).value, \
           slider: document.querySelector(`input[type=\"range\"][name=\"${n}\"]`)?.value ?? null, \
           address: search.get(n) }]));",
        vec![json!(names)],
    )
    .await
}

fn number(value: &Value) -> f64 {
    value
        .as_str()
        .and_then(|text| text.parse().ok())
        .unwrap_or(f64::NAN)
}

/// Waits until the box of `name` holds a value within `tolerance` of `expected`.
async fn wait_for_box(page: &Page, name: &str, expected: f64, tolerance: f64) {
    page.wait_for(
        &format!("{name} near {expected}"),
        &format!(
            "Math.abs(Number(document.querySelector('#{name}-number').value || 0) - {expected}) <= {tolerance}"
        ),
    )
    .await;
}

/// Once a gesture has moved the point of the boxes `names` near `(value, pixel)` each (within
/// two pixels): the results are /solve's for what the boxes hold (with the other parameters
/// of `base`) and the address holds it. Returns what the boxes and sliders show.
async fn assert_followed(
    page: &Page,
    names: [&str; 2],
    near: [(f64, f64); 2],
    base: &str,
) -> Value {
    for (name, (value, pixel)) in names.iter().zip(near) {
        wait_for_box(page, name, value, 2.0 * pixel).await;
    }
    let values = shown(page, &names).await;
    let [a, b] = names.map(|name| values[name]["box"].as_str().unwrap_or_default().to_owned());
    let [first, second] = names;
    let solution = page
        .api_json(&format!("/solve?{base}&{first}={a}&{second}={b}"))
        .await;
    wait_for_results_of(page, &solution).await;
    wait_for_address(page, &[(first, &a), (second, &b)]).await;
    values
}

/// Each live /solve request of the page (the worked examples ask without the curve):
/// [start, end] in ms, in order.
async fn solve_requests(page: &Page) -> Vec<(f64, f64)> {
    let value = page.eval("return performance.getEntriesByType('resource') \
           .filter((e) => new URL(e.name).pathname === '/solve' && new URL(e.name).searchParams.has('curve')) \
           .map((e) => [e.startTime, e.responseEnd]);").await;
    serde_json::from_value(value).expect("the request times")
}

#[test]
fn a_click_on_the_phase_plane_moves_the_start_there_and_the_boxes_sliders_and_address_follow() {
    with_page(|page| async move {
        crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3").await;
        page.eval("document.querySelector('canvas[data-chart=\"phase\"]').scrollIntoView({ block: 'center' });").await;
        let (x, v) = in_view(&page, 0.2, 0.75).await;
        let (px, py, per_x, per_v) = pixel_of(&page, x, v).await;
        let mouse = MouseActions::new("mouse".into())
            .then(move_to(px, py))
            .then(PointerAction::Down {
                button: MOUSE_BUTTON_LEFT,
            })
            .then(PointerAction::Up {
                button: MOUSE_BUTTON_LEFT,
            });
        page.client.perform_actions(mouse).await.expect("a click");
        // Within a pixel (and its rounding) of where the click was.
        let values =
            assert_followed(&page, ["x0", "v0"], [(x, per_x), (v, per_v)], "u_max=3").await;
        for name in ["x0", "v0"] {
            assert_eq!(
                number(&values[name]["slider"]),
                number(&values[name]["box"]),
                "{values}"
            );
        }
    });
}

#[test]
fn dragging_the_start_with_a_mouse_moves_it_live_with_one_request_in_flight_at_most() {
    with_page(|page| async move {
        crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3").await;
        page.eval("document.querySelector('canvas[data-chart=\"phase\"]').scrollIntoView({ block: 'center' }); \
             performance.setResourceTimingBufferSize(10000); performance.clearResourceTimings();").await;
        let (sx, sy, _, _) = pixel_of(&page, 8.0, 2.0).await;
        let (a_x, a_v) = in_view(&page, 0.6, 0.3).await;
        let (b_x, b_v) = in_view(&page, 0.2, 0.8).await;
        let (ax, ay, per_x, per_v) = pixel_of(&page, a_x, a_v).await;
        // Press on the start marker and move in 20 steps to A, still holding.
        let mut held = MouseActions::new("mouse".into())
            .then(move_to(sx, sy))
            .then(PointerAction::Down {
                button: MOUSE_BUTTON_LEFT,
            });
        for k in 1..=20 {
            let f = f64::from(k) / 20.0;
            held = held.then(move_to(sx + (ax - sx) * f, sy + (ay - sy) * f));
        }
        page.client.perform_actions(held).await.expect("a drag");
        // Live: the answer for the held position shows before the button is let go.
        wait_for_box(&page, "x0", a_x, 2.0 * per_x).await;
        wait_for_box(&page, "v0", a_v, 2.0 * per_v).await;
        let values = shown(&page, &["x0", "v0"]).await;
        let query = format!(
            "/solve?x0={}&v0={}&u_max=3",
            values["x0"]["box"].as_str().unwrap_or_default(),
            values["v0"]["box"].as_str().unwrap_or_default()
        );
        let solution = page.api_json(&query).await;
        wait_for_results_of(&page, &solution).await;
        let held_down = page.eval("return document.querySelector('canvas[data-chart=\"phase\"]').classList.contains('is-dragging');").await;
        assert_eq!(held_down, json!(true), "the marker is still held");

        // The view holds still while the marker is held, so B is where it was.
        let (bx, by, per_x, per_v) = pixel_of(&page, b_x, b_v).await;
        let mut rest = MouseActions::new("mouse".into());
        let (from_x, from_y) = (ax, ay);
        for k in 1..=10 {
            let f = f64::from(k) / 10.0;
            rest = rest.then(move_to(
                from_x + (bx - from_x) * f,
                from_y + (by - from_y) * f,
            ));
        }
        rest = rest.then(PointerAction::Up {
            button: MOUSE_BUTTON_LEFT,
        });
        page.client
            .perform_actions(rest)
            .await
            .expect("the drag's end");
        assert_followed(&page, ["x0", "v0"], [(b_x, per_x), (b_v, per_v)], "u_max=3").await;

        // 30 moves: no flood. Each request starts after the one before has been answered.
        let requests = solve_requests(&page).await;
        eprintln!(
            "a drag of 30 moves asked {} /solve requests",
            requests.len()
        );
        assert!(
            requests.len() >= 2 && requests.len() <= 31,
            "{} /solve requests for 30 moves",
            requests.len()
        );
        for pair in requests.windows(2) {
            assert!(
                pair[1].0 >= pair[0].1,
                "two /solve requests in flight at once: {requests:?}"
            );
        }
    });
}

#[test]
fn dragging_the_target_with_a_finger_moves_it_and_does_not_scroll_the_page() {
    with_page(|page| async move {
        crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3").await;
        page.eval("document.querySelector('canvas[data-chart=\"phase\"]').scrollIntoView({ block: 'center' });").await;
        let scrolled = page.eval("return window.scrollY;").await;
        let (tx, ty, _, _) = pixel_of(&page, 0.0, 0.0).await;
        let (bx, by, per_x, per_v) = pixel_of(&page, 2.5, 1.0).await;
        let mut finger = TouchActions::new("finger".into())
            .then(move_to(tx, ty))
            .then(PointerAction::Down { button: 0 });
        for k in 1..=12 {
            let f = f64::from(k) / 12.0;
            finger = finger.then(move_to(tx + (bx - tx) * f, ty + (by - ty) * f));
        }
        finger = finger.then(PointerAction::Up { button: 0 });
        page.client
            .perform_actions(finger)
            .await
            .expect("a touch drag");
        let base = "x0=8&v0=2&u_max=3";
        assert_followed(
            &page,
            ["x_target", "v_target"],
            [(2.5, per_x), (1.0, per_v)],
            base,
        )
        .await;
        assert_eq!(
            page.eval("return window.scrollY;").await,
            scrolled,
            "the page scrolled under the finger"
        );
        let open_options = page
            .eval("return document.querySelector('#options').open;")
            .await;
        assert_eq!(
            open_options,
            json!(true),
            "the options the drag set are shown"
        );
    });
}

#[test]
fn fifty_moves_in_one_frame_ask_one_request_now_and_one_for_the_latest() {
    with_page(|page| async move {
        crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3").await;
        let (to_x, to_v) = in_view(&page, 0.3, 0.6).await;
        let (_, _, per_x, per_v) = pixel_of(&page, to_x, to_v).await;
        // Pointer events as a fast hand makes them, all in one task: press on the start, fifty
        // moves to (to_x, to_v), let go.
        page.execute_async(
            "const [x, v, done] = arguments; \
             import('/app.js').then(({ charts }) => { \
               performance.setResourceTimingBufferSize(10000); performance.clearResourceTimings(); \
               const chart = charts.phaseCharts[0]; const canvas = chart.canvas; \
               const box = canvas.getBoundingClientRect(); const k = box.width / chart.width; \
               const at = (px, py) => ({ clientX: box.left + px * k, clientY: box.top + py * k }); \
               const [sx, sy] = [chart.sx(chart.ideal.start[0]), chart.sy(chart.ideal.start[1])]; \
               const [ex, ey] = [chart.sx(x), chart.sy(v)]; \
               const event = (type, point, buttons) => canvas.dispatchEvent(new PointerEvent(type, \
                 { ...point, pointerId: 7, pointerType: 'mouse', isPrimary: true, button: 0, buttons, bubbles: true })); \
               event('pointerdown', at(sx, sy), 1); \
               for (let i = 1; i <= 50; i += 1) event('pointermove', at(sx + (ex - sx) * i / 50, sy + (ey - sy) * i / 50), 1); \
               event('pointerup', at(ex, ey), 0); \
               done(true); });",
            vec![json!(to_x), json!(to_v)],
        )
        .await;
        wait_for_box(&page, "x0", to_x, 2.0 * per_x).await;
        wait_for_box(&page, "v0", to_v, 2.0 * per_v).await;
        let values = shown(&page, &["x0", "v0"]).await;
        let solution = page
            .api_json(&format!(
                "/solve?x0={}&v0={}&u_max=3",
                values["x0"]["box"].as_str().unwrap_or_default(),
                values["v0"]["box"].as_str().unwrap_or_default()
            ))
            .await;
        wait_for_results_of(&page, &solution).await;
        let requests = solve_requests(&page).await;
        assert_eq!(
            requests.len(),
            2,
            "the first move at once and the latest after it, nothing in between: {requests:?}"
        );
    });
}

/// The phase plane's view as the canvas states it, "xmin xmax vmin vmax", and as numbers.
async fn phase_view(page: &Page) -> (String, Vec<f64>) {
    let text = page
        .eval("return document.querySelector('canvas[data-chart=\"phase\"]').dataset.view ?? '';")
        .await;
    let text = text.as_str().unwrap_or_default().to_owned();
    let numbers = text
        .split(' ')
        .filter_map(|part| part.parse().ok())
        .collect();
    (text, numbers)
}

#[test]
fn the_phase_plane_keeps_its_view_while_a_slider_is_dragged_and_fits_the_case_once_let_go() {
    with_page(|page| async move {
        crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3").await;
        let (stated, before) = phase_view(&page).await;
        assert_eq!(before.len(), 4, "the canvas states its view: {stated:?}");
        // Where the x0 slider's thumb sits for a value (the thumb is about 16 px wide).
        let track = page
            .eval(
                "const s = document.querySelector('input[type=\"range\"][name=\"x0\"]'); \
             s.scrollIntoView({ block: 'center' }); const r = s.getBoundingClientRect(); \
             return [r.left, r.right, (r.top + r.bottom) / 2, Number(s.min), Number(s.max)];",
            )
            .await;
        let n = |i: usize| track[i].as_f64().expect("a number");
        let (left, right, y, min, max) = (n(0), n(1), n(2), n(3), n(4));
        let at = |value: f64| left + 8.0 + (value - min) / (max - min) * (right - left - 16.0);
        let mut held = MouseActions::new("mouse".into())
            .then(move_to(at(8.0), y))
            .then(PointerAction::Down {
                button: MOUSE_BUTTON_LEFT,
            });
        for k in 1..=10 {
            held = held.then(move_to(at(8.0 - 0.25 * f64::from(k)), y));
        }
        page.client.perform_actions(held).await.expect("a drag");
        page.wait_for(
            "x0 to follow the slider",
            "Number(document.querySelector('#x0-number').value) < 6.5",
        )
        .await;
        let x0 = shown(&page, &["x0"]).await["x0"]["box"]
            .as_str()
            .unwrap_or_default()
            .to_owned();
        let solution = page.api_json(&format!("/solve?x0={x0}&v0=2&u_max=3")).await;
        wait_for_results_of(&page, &solution).await;
        // The answer for the held slider is drawn in the view the drag began with: the start
        // moves across a still plane.
        let (during, _) = phase_view(&page).await;
        assert_eq!(
            during, stated,
            "the view changed during the drag (x0 = {x0})"
        );

        // Let go: the view fits the smaller case, so it narrows.
        page.client
            .perform_actions(MouseActions::new("mouse".into()).then(PointerAction::Up {
                button: MOUSE_BUTTON_LEFT,
            }))
            .await
            .expect("the drag's end");
        page.wait_for(
            "the view to fit the case again",
            &format!(
                "document.querySelector('canvas[data-chart=\"phase\"]').dataset.view !== {}",
                json!(stated)
            ),
        )
        .await;
        let (_, after) = phase_view(&page).await;
        assert!(
            after[1] < before[1],
            "the x range should narrow to the new start: {before:?} -> {after:?}"
        );
    });
}
