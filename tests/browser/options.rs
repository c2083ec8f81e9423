//! The general problem on the page: the Options disclosure, its presets and its
//! permalink. What the page shows is checked against /solve; what each preset is meant to show
//! (a trapezoid, weaker braking, a moving target, a start too fast) is checked on the answer.

use crate::axe::set_viewport;
use crate::harness::{Page, with_page};
use crate::page::{
    assert_no_sideways_scroll, emulate_media, expected_result, find, open, result,
    wait_for_results_of,
};
use serde_json::{Value, json};

const OPTIONS: [&str; 5] = ["x_target", "v_target", "u_min", "v_max", "v_min"];

/// Every preset: its name and its parameters, as its data attributes give them.
async fn presets(page: &Page) -> Vec<(String, Vec<(String, String)>)> {
    let value = page
        .eval(
            "return [...document.querySelectorAll('[data-preset]')].map((b) => [b.dataset.preset, \
           ['x0', 'v0', 'u_max', 'x_target', 'v_target', 'u_min', 'v_max', 'v_min'] \
             .filter((n) => b.dataset[n] !== undefined).map((n) => [n, b.dataset[n]])]);",
        )
        .await;
    serde_json::from_value(value).expect("the presets")
}

fn query(params: &[(String, String)]) -> String {
    params
        .iter()
        .map(|(name, value)| format!("{name}={value}"))
        .collect::<Vec<_>>()
        .join("&")
}

async fn shown_options(page: &Page) -> Value {
    page.execute(
        "return Object.fromEntries(arguments[0].map((n) => [n, document.querySelector(`input[name=\"${n}\"]`).value]));",
        vec![json!(OPTIONS)],
    )
    .await
}

#[test]
fn the_options_are_closed_by_default_and_each_preset_of_the_general_problem_shows_its_case() {
    with_page(|page| async move {
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        let closed = page
            .eval("return !document.querySelector('#options').open;")
            .await;
        assert_eq!(closed, json!(true), "the Options disclosure starts closed");
        // Each empty box shows what empty means, short enough to fit: a value where there is
        // one, "none" for no velocity limit.
        let placeholders = page
            .eval(
                "return ['x_target', 'v_target', 'u_min', 'v_max', 'v_min'] \
               .map((n) => document.getElementById(`${n}-number`).placeholder);",
            )
            .await;
        assert_eq!(placeholders, json!(["0", "0", "−u_max", "none", "−v_max"]));

        let general: Vec<_> = presets(&page)
            .await
            .into_iter()
            .filter(|(_, params)| params.iter().any(|(n, _)| OPTIONS.contains(&n.as_str())))
            .collect();
        let names: Vec<&str> = general.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["elevator", "thruster", "moving-target", "too-fast"]);
        for (name, params) in &general {
            page.execute(
                "const b = document.querySelector(`[data-preset=\"${arguments[0]}\"]`); b.scrollIntoView({ block: 'center' }); b.click();",
                vec![json!(name)],
            )
            .await;
            let solution = page.api_json(&format!("/solve?{}", query(params))).await;
            wait_for_results_of(&page, &solution).await;
            let value = |key: &str| solution[key].as_f64().unwrap_or(f64::NAN);
            let profile = solution["profile"].as_str().unwrap_or_default();
            match name.as_str() {
                "elevator" => assert_eq!(profile, "bang_coast_bang", "a trapezoid"),
                "thruster" => assert_eq!(value("u_min"), -value("u_max") / 3.0),
                "moving-target" => assert!(value("v_target") != 0.0),
                _ => {
                    assert!(value("v0") > value("v_max"), "{solution}");
                    assert!(profile.starts_with("brake_then_"), "{solution}");
                }
            }
            // Every switch instant, and the options the preset sets, in their boxes.
            let times: Vec<String> = solution["switch_times"]
                .as_array()
                .map(|a| {
                    a.iter()
                        .filter_map(Value::as_f64)
                        .map(|t| format!("{} s", crate::page::fixed3(t)))
                        .collect()
                })
                .unwrap_or_default();
            assert_eq!(
                result(&page, "switch_times").await,
                times.join(", "),
                "{name}"
            );
            let shown = shown_options(&page).await;
            for option in OPTIONS {
                let set = params
                    .iter()
                    .find(|(n, _)| n == option)
                    .map(|(_, v)| v.as_str())
                    .unwrap_or("");
                assert_eq!(shown[option], json!(set), "{name}: {option}");
            }
            let pressed = page.execute(
                "return document.querySelector(`[data-preset=\"${arguments[0]}\"]`).getAttribute('aria-pressed');",
                vec![json!(name)],
            )
            .await;
            assert_eq!(pressed, json!("true"), "{name}");
            // The address carries the options that are set, and no other.
            let mut expected: Vec<&str> = params.iter().map(|(n, _)| n.as_str()).collect();
            expected.sort_unstable();
            let expected = json!(json!(expected).to_string());
            page.wait_for(
                "the address",
                &format!(
                    "JSON.stringify([...new URLSearchParams(location.search).keys()].sort()) === {}",
                    expected
                ),
            )
            .await;
        }
    });
}

#[test]
fn an_option_typed_in_updates_the_case_live_and_its_permalink_restores_it() {
    with_page(|page| async move {
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        page.eval("document.querySelector('#options').open = true;")
            .await;
        let field = find(&page, "input[name=\"v_max\"]").await;
        field.send_keys("3").await.expect("type 3");
        let solution = page.api_json("/solve?x0=8&v0=2&u_max=3&v_max=3").await;
        // Live: no Enter, no button.
        wait_for_results_of(&page, &solution).await;
        assert_eq!(
            result(&page, "t_final").await,
            expected_result(&solution, "t_final")
        );
        page.wait_for(
            "the address to carry v_max",
            "new URLSearchParams(location.search).get('v_max') === '3' \
             && !new URLSearchParams(location.search).has('u_min')",
        )
        .await;
        let url = page.client.current_url().await.expect("the address");
        open(&page, &format!("/?{}", url.query().unwrap_or_default())).await;
        wait_for_results_of(&page, &solution).await;
        let restored = page.eval("return [document.querySelector('#options').open, document.querySelector('input[name=\"v_max\"]').value];").await;
        assert_eq!(
            restored,
            json!([true, "3"]),
            "the permalink opens the options it sets"
        );
    });
}

#[test]
fn a_bad_option_gets_its_message_beside_it_from_the_page_or_from_the_api() {
    with_page(|page| async move {
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        let t_final = result(&page, "t_final").await;
        page.eval("document.querySelector('#options').open = true;")
            .await;
        let error_of = |name: &'static str| {
            let page = page.clone();
            async move {
                page.execute(
                    "const e = document.querySelector(`[data-error-for=\"${arguments[0]}\"]`); \
                     return e.hidden ? null : [e.textContent, document.querySelector(`input[name=\"${arguments[0]}\"]`).getAttribute('aria-invalid')];",
                    vec![json!(name)],
                )
                .await
            }
        };
        // A positive u_min: the page knows the rule from the API's table.
        let u_min = find(&page, "input[name=\"u_min\"]").await;
        u_min.send_keys("1").await.expect("type 1");
        page.wait_for(
            "the u_min message",
            "!document.querySelector('[data-error-for=\"u_min\"]').hidden",
        )
        .await;
        let shown = error_of("u_min").await;
        assert!(
            shown[0]
                .as_str()
                .unwrap_or_default()
                .contains("less than 0"),
            "{shown}"
        );
        assert_eq!(shown[1], json!("true"));
        assert_eq!(
            result(&page, "t_final").await,
            t_final,
            "the last valid case stays"
        );
        u_min.clear().await.expect("clear");
        page.eval(
            "document.querySelector('input[name=\"u_min\"]').dispatchEvent(new Event('input'));",
        )
        .await;

        // v_min without v_max: a rule between fields, judged by the API, which names v_min.
        let rejected = page.api_json("/solve?x0=8&v0=2&u_max=3&v_min=-1").await;
        assert_eq!(rejected["parameter"], json!("v_min"));
        let v_min = find(&page, "input[name=\"v_min\"]").await;
        v_min.send_keys("-1").await.expect("type -1");
        // Typed key by key, "-" alone is briefly a field of its own error: wait for the API's.
        let detail = rejected["detail"]
            .as_str()
            .unwrap_or_default()
            .replace('\\', "\\\\")
            .replace('\'', "\\'");
        page.wait_for(
            "the v_min message",
            &format!("!document.querySelector('[data-error-for=\"v_min\"]').hidden && document.querySelector('[data-error-for=\"v_min\"]').textContent === '{detail}'"),
        )
        .await;
        let shown = error_of("v_min").await;
        assert_eq!(shown[0], rejected["detail"], "the API's own message");
        assert!(
            error_of("u_min").await.is_null(),
            "the fixed field is clear"
        );
    });
}

#[test]
fn screenshots_of_the_general_presets_at_desktop_and_phone_width_in_light_and_dark_are_saved() {
    with_page(|page| async move {
        for scheme in ["light", "dark"] {
            emulate_media(&page, "prefers-color-scheme", scheme).await;
            for (device, width, height) in [("desktop", 1280, 800), ("phone", 390, 844)] {
                set_viewport(&page, width, height, device == "phone").await;
                open(&page, "/").await;
                for (name, params) in presets(&page).await.into_iter().skip(4) {
                    crate::page::open_answered(&page, &query(&params)).await;
                    crate::page::pause(&page).await;
                    assert_no_sideways_scroll(&page, &format!("{name} {device}")).await;
                    crate::page::save_region(
                        &page,
                        ".results",
                        ".charts",
                        &format!("general-{name}-{device}-{scheme}.png"),
                    )
                    .await;
                }
            }
        }
    });
}

/// With a velocity limit the phase plane is padded beyond the limits (a coast is not drawn on
/// its frame), and the bands beyond them are shaded as the solver acts there: above v_max the
/// lower bound (braked back, whichever side of the curve), below v_min the upper one.
#[test]
fn beyond_a_velocity_limit_the_plane_is_shaded_by_the_brake() {
    with_page(|page| async move {
        crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3&u_min=-1&x_target=-3&v_max=2").await;
        // Pixels of the phase plane at fractions of its view across and at velocities up, clear of
        // the grid, the labels and the paths; and the view.
        let probe = page.execute_async(
            "const done = arguments[0]; \
             import('/app.js').then(({ charts }) => { \
               const chart = charts.phaseCharts[0]; \
               const [x0, x1] = chart.sx.domain, [v0, v1] = chart.sy.domain; \
               const ctx = chart.canvas.getContext('2d'); \
               const k = chart.canvas.width / chart.width; \
               const at = (fx, v) => Array.from(ctx.getImageData( \
                 Math.round(chart.sx(x0 + (x1 - x0) * fx) * k), Math.round(chart.sy(v) * k), 1, 1).data).join(); \
               done({ view: [v0, v1], \
                 aboveLeft: at(0.05, 2 + 0.8 * (v1 - 2)), minus: at(0.62, 1.27), \
                 belowRight: at(0.97, -2 - 0.8 * (-2 - v0)), plus: at(0.04, -1.27) }); });",
            vec![],
        )
        .await;
        let view = &probe["view"];
        assert!(
            view[1].as_f64() > Some(2.05) && view[0].as_f64() < Some(-2.05),
            "the view is padded beyond the limits: {probe}"
        );
        assert_ne!(probe["minus"], probe["plus"], "{probe}");
        assert_eq!(probe["aboveLeft"], probe["minus"], "above v_max: {probe}");
        assert_eq!(probe["belowRight"], probe["plus"], "below v_min: {probe}");
    });
}
