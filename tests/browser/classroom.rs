//! The page as a whole classroom uses it: what a slider move asks of the server,
//! an idle page asking for no animation frames, a phone showing the answer beside the slider,
//! and what a screen reader hears.

use crate::harness::with_page;
use crate::page::{count_frames, emulate_media, frames_over, goto, open, text_of, wait_for_text};
use serde_json::{Value, json};
use std::time::Duration;

const PLAYING: &str = "document.querySelector('#play').getAttribute('aria-pressed') === 'true'";

#[test]
fn after_the_motion_has_played_an_untouched_page_asks_for_no_animation_frames() {
    with_page(|page| async move {
        count_frames(&page).await;
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        page.wait_for("the motion to start", PLAYING).await;
        // A bounded number of runs, then it rests: the wait times out at 20 s.
        page.wait_for("the motion to end", &format!("!({PLAYING})"))
            .await;
        let clock = text_of(&page, "#clock").await;
        assert_eq!(
            clock,
            json!("t = 4.066 s of 4.066 s"),
            "it rests at the target"
        );
        let idle = frames_over(&page, Duration::from_secs(2)).await;
        assert_eq!(idle, 0, "animation frames asked for in 2 s of an idle page");

        // The pointer over the charts plays it again.
        page.eval(
            "document.querySelector('.charts').dispatchEvent(new PointerEvent('pointerenter'));",
        )
        .await;
        page.wait_for("the motion to play again", PLAYING).await;
        assert!(frames_over(&page, Duration::from_millis(500)).await > 5);

        // Off screen it asks for none, and goes on once back in view.
        page.eval("document.querySelector('.site-footer').scrollIntoView();")
            .await;
        page.wait_for(
            "the charts to leave the screen",
            "document.querySelector('.charts').getBoundingClientRect().bottom < 0",
        )
        .await;
        let _settle = frames_over(&page, Duration::from_millis(200)).await;
        let off_screen = frames_over(&page, Duration::from_secs(1)).await;
        assert_eq!(
            off_screen, 0,
            "animation frames asked for in 1 s off screen"
        );
        page.eval("document.querySelector('.charts').scrollIntoView();")
            .await;
        let _settle = frames_over(&page, Duration::from_millis(200)).await;
        assert!(
            frames_over(&page, Duration::from_millis(500)).await > 5,
            "back on screen it plays on"
        );
    });
}

#[test]
fn with_reduced_motion_a_change_does_not_start_the_motion() {
    with_page(|page| async move {
        emulate_media(&page, "prefers-reduced-motion", "reduce").await;
        count_frames(&page).await;
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        crate::page::slide(&page, "v0", -1.0).await;
        let solution: Value = page.api_json("/solve?x0=8&v0=-1&u_max=3").await;
        crate::page::wait_for_results_of(&page, &solution).await;
        page.eval(
            "document.querySelector('.charts').dispatchEvent(new PointerEvent('pointerenter'));",
        )
        .await;
        let _settle = frames_over(&page, Duration::from_millis(200)).await;
        assert_eq!(frames_over(&page, Duration::from_secs(1)).await, 0);
        assert_eq!(page.eval(&format!("return {PLAYING};")).await, json!(false));
    });
}

/// The JavaScript function `visible(element)`: the fraction of the element's box inside the
/// viewport and not covered (0 for no element).
macro_rules! visible {
    () => {
        "const visible = (element) => { \
           if (!element) return 0; \
           const r = element.getBoundingClientRect(); \
           const top = Math.max(r.top, 0), bottom = Math.min(r.bottom, innerHeight); \
           const left = Math.max(r.left, 0), right = Math.min(r.right, innerWidth); \
           if (bottom <= top || right <= left) return 0; \
           const x = (left + right) / 2, y = (top + bottom) / 2; \
           const hit = document.elementFromPoint(x, y); \
           if (!(hit === element || element.contains(hit))) return 0; \
           return ((bottom - top) * (right - left)) / (r.height * r.width); }; "
    };
}

/// The parts of the viewport the page shows: the u_max slider, the headline numbers and the
/// phase plane, each as the fraction of its box inside the viewport and not covered.
const IN_VIEW: &str = concat!(
    visible!(),
    "const phase = [...document.querySelectorAll('canvas[data-chart=\"phase\"], canvas[data-chart=\"glance\"]')]; \
     const times = [...document.querySelectorAll('[data-result=\"t_final\"], [data-result=\"glance\"]')]; \
     return { slider: visible(document.querySelector('input[type=\"range\"][name=\"u_max\"]')), \
              phase: Math.max(...phase.map(visible)), \
              t_final: Math.max(...times.filter((e) => e.textContent.includes(arguments[0])).map(visible), 0) };"
);

/// Asserts what [`IN_VIEW`] or [`MODEL_IN_VIEW`] saw with the slider scrolled to `at`: all of
/// the slider, all of the answer (`answer`) and at least `least` of the chart (`chart`).
fn assert_in_view(seen: &Value, at: &str, [answer, chart]: [&str; 2], least: f64) {
    assert!(
        seen["slider"].as_f64() > Some(0.95),
        "{at}: the slider is not in view: {seen}"
    );
    assert_eq!(
        seen[answer],
        json!(1),
        "{at}: {answer} is not in view: {seen}"
    );
    assert!(
        seen[chart].as_f64() >= Some(least),
        "{at}: under {least} of the {chart} in view: {seen}"
    );
}

#[test]
fn on_a_phone_the_answer_stays_in_view_while_the_u_max_slider_moves() {
    with_page(|page| async move {
        crate::axe::set_viewport(&page, 390, 844, true).await;
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        let solution: Value = page.api_json("/solve?x0=8&v0=2&u_max=3").await;
        let t_final = crate::page::expected_result(&solution, "t_final");
        for block in ["start", "center", "end", "nearest"] {
            page.execute(
                "document.querySelector('input[type=\"range\"][name=\"u_max\"]').scrollIntoView({ block: arguments[0] });",
                vec![json!(block)],
            )
            .await;
            let seen = page.execute(IN_VIEW, vec![json!(t_final)]).await;
            assert_in_view(&seen, block, ["t_final", "phase"], 0.5);
            if block == "center" {
                crate::page::save_screenshot(&page, "phone-u_max-slider.png").await;
            }
        }
        // The pinned copy follows the slider: its headline changes with the answer.
        crate::page::slide(&page, "u_max", 12.0).await;
        let solution: Value = page.api_json("/solve?x0=8&v0=2&u_max=12").await;
        let t_final = crate::page::expected_result(&solution, "t_final");
        crate::page::wait_for_results_of(&page, &solution).await;
        let seen = page.execute(IN_VIEW, vec![json!(t_final)]).await;
        assert_eq!(seen["t_final"], json!(1), "{seen}");
    });
}

/// For a model's page: the fraction of the slider `arguments[0]` in view and uncovered, of the
/// glance's chart, and whether a glance line or a result showing `arguments[1]` is in view.
const MODEL_IN_VIEW: &str = concat!(
    visible!(),
    "const answers = [...document.querySelectorAll('[data-glance-line], [data-result=\"t_final\"]')]; \
     return { slider: visible(document.querySelector(arguments[0])), \
              chart: visible(document.querySelector('[data-glance] canvas')), \
              answer: Math.max(...answers.filter((e) => e.textContent.includes(arguments[1])).map(visible), 0) };"
);

#[test]
fn on_a_phone_every_models_answer_stays_in_view_while_its_last_slider_moves() {
    with_page(|page| async move {
        crate::axe::set_viewport(&page, 390, 844, true).await;
        // [page, the slider furthest down the controls, a new value, the API for the start and
        // for the new value]
        for (path, slider, value, api, moved) in [
            (
                "/?model=jerk&x0=8&v0=0&j_max=3",
                "#jerk-j_max-range",
                "5",
                "/jerk/solve?x0=8&v0=0&j_max=3",
                "/jerk/solve?x0=8&v0=0&j_max=5",
            ),
            (
                "/?model=oscillator&x0=5&v0=1&omega=1&u_max=1",
                "#oscillator-u_max-range",
                "2",
                "/oscillator/solve?x0=5&v0=1&omega=1&u_max=1",
                "/oscillator/solve?x0=5&v0=1&omega=1&u_max=2",
            ),
            (
                "/?model=crane&x_target=10&a_max=1&length=5",
                "#crane-length-range",
                "8",
                "/crane/solve?x_target=10&a_max=1&length=5",
                "/crane/solve?x_target=10&a_max=1&length=8",
            ),
        ] {
            goto(&page, path).await;
            let solution: Value = page.api_json(api).await;
            let t_final = crate::page::expected_result(&solution, "t_final");
            page.wait_for(
                "the glance's answer",
                &format!(
                    "document.querySelector('[data-glance-line]')?.textContent.includes({})",
                    json!(t_final)
                ),
            )
            .await;
            for block in ["start", "center", "end"] {
                page.execute(
                    "document.querySelector(arguments[0]).scrollIntoView({ block: arguments[1] });",
                    vec![json!(slider), json!(block)],
                )
                .await;
                let seen = page
                    .execute(MODEL_IN_VIEW, vec![json!(slider), json!(t_final)])
                    .await;
                assert_in_view(&seen, &format!("{path} {block}"), ["answer", "chart"], 0.9);
                if block == "center" {
                    let name = path.split(['=', '&']).nth(1).unwrap_or("model");
                    crate::page::save_screenshot(&page, &format!("phone-{name}-glance.png")).await;
                }
            }
            // The glance follows the slider: its line is the new answer's, and stays in view.
            page.execute(
                "const slider = document.querySelector(arguments[0]); slider.value = arguments[1]; \
                 slider.dispatchEvent(new Event('input', { bubbles: true }));",
                vec![json!(slider), json!(value)],
            )
            .await;
            let solution: Value = page.api_json(moved).await;
            let t_final = crate::page::expected_result(&solution, "t_final");
            page.wait_for(
                "the glance to follow the slider",
                &format!(
                    "document.querySelector('[data-glance-line]').textContent.includes({})",
                    json!(t_final)
                ),
            )
            .await;
            let seen = page
                .execute(MODEL_IN_VIEW, vec![json!(slider), json!(t_final)])
                .await;
            assert_eq!(seen["answer"], json!(1), "{path} after the move: {seen}");
        }
    });
}

#[test]
fn the_live_region_announces_a_short_summary_once_the_answer_settles() {
    with_page(|page| async move {
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        for value in [2.5, 2.0, 1.5, -1.0] {
            crate::page::slide(&page, "v0", value).await;
        }
        let solution: Value = page.api_json("/solve?x0=8&v0=-1&u_max=3").await;
        let expected = format!(
            "Minimum time {}, one switch at {}",
            crate::page::expected_result(&solution, "t_final"),
            crate::page::expected_result(&solution, "t_switch")
        );
        wait_for_text(&page, "#results-summary", &expected).await;
        let live = page.eval("return [...document.querySelectorAll('[aria-live]')].filter((e) => !e.closest('[hidden]')) \
               .map((e) => [e.id, e.textContent.trim().length]);").await;
        assert_eq!(
            live,
            json!([["results-summary", expected.chars().count()]]),
            "what is announced"
        );
    });
}

#[test]
fn the_page_has_no_serious_axe_findings_at_desktop_or_phone_width() {
    let Some(axe) = crate::axe::axe_source() else {
        return;
    };
    with_page(|page| async move {
        let mut all = Vec::new();
        for (device, width, height, mobile) in crate::axe::VIEWPORTS {
            crate::axe::set_viewport(&page, width, height, mobile).await;
            let ready = "Number(document.documentElement.dataset.renderCount || 0) > 0 \
                 && [...document.querySelectorAll('[data-example-value]')].every((e) => e.textContent !== '…')";
            let findings = crate::axe::axe_findings(&page, &axe, "/", ready).await;
            all.extend(
                findings
                    .into_iter()
                    .map(|f| json!({ "device": device, "state": "default", "finding": f })),
            );
            // The general problem shown, its options open and the Real world panel on.
            page.eval(
                "document.querySelector('[data-preset=\"too-fast\"]').click(); \
                 document.querySelector('#real-world-toggle').click();",
            )
            .await;
            page.wait_for(
                "the options and the simulation",
                "document.querySelector('#options').open && !document.querySelector('#sim-results').hidden \
                 && document.querySelector('[data-result=\"profile\"]').textContent.startsWith('brake')",
            )
            .await;
            let findings = crate::axe::axe_findings_here(&page, &axe).await;
            all.extend(
                findings
                    .into_iter()
                    .map(|f| json!({ "device": device, "state": "options", "finding": f })),
            );
        }
        assert_eq!(
            all,
            Vec::<Value>::new(),
            "serious or critical axe findings on /"
        );
    });
}

#[test]
fn a_slider_move_asks_one_small_solve_and_the_marker_runs_exactly_on_its_arcs() {
    with_page(|page| async move {
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        page.eval(
            "performance.setResourceTimingBufferSize(10000); performance.clearResourceTimings();",
        )
        .await;
        crate::page::slide(&page, "u_max", 6.0).await;
        let solution: Value = page.api_json("/solve?x0=8&v0=2&u_max=6").await;
        crate::page::wait_for_results_of(&page, &solution).await;
        let asked = page
            .eval(
                "return performance.getEntriesByType('resource').map((e) => new URL(e.name)) \
               .filter((u) => u.pathname !== '/favicon.svg').map((u) => u.pathname + u.search);",
            )
            .await;
        assert_eq!(
            asked,
            json!(["/solve?x0=8&v0=2&u_max=6&curve=true"]),
            "one request for the move"
        );

        // The marker's state, from the page's own module, in the middle of each arc, against
        // the motion under constant control from the API's start and switch states.
        let number = |key: &str| solution[key].as_f64().unwrap_or(f64::NAN);
        let (t_switch, t_final) = (number("t_switch"), number("t_final"));
        let times = [t_switch / 2.0, (t_switch + t_final) / 2.0];
        let at = page
            .execute(
                "return import('/js/arcs.js').then(({ pathOfArcs, stateAt }) => { \
               const s = arguments[0]; const path = pathOfArcs(s.arcs, [s.x0, s.v0]); \
               return arguments[1].map((t) => stateAt(path, t)); });",
                vec![solution.clone(), json!(times)],
            )
            .await;
        let starts = [
            (number("x0"), number("v0"), number("first_control"), 0.0),
            (
                number("x_switch"),
                number("v_switch"),
                number("second_control"),
                t_switch,
            ),
        ];
        for ((x, v, u, from), (time, shown)) in starts
            .iter()
            .zip(times.iter().zip(at.as_array().into_iter().flatten()))
        {
            let tau = time - from;
            let expected = (x + v * tau + u * tau * tau / 2.0, v + u * tau);
            let got = (
                shown["x"].as_f64().unwrap_or(f64::NAN),
                shown["v"].as_f64().unwrap_or(f64::NAN),
            );
            assert!(
                (got.0 - expected.0).abs() <= 1e-12 * 10.0
                    && (got.1 - expected.1).abs() <= 1e-12 * 10.0,
                "at t = {time}: {got:?} vs {expected:?}"
            );
            assert_eq!(
                shown["u"].as_f64(),
                Some(*u),
                "the control in force at t = {time}"
            );
        }
    });
}
