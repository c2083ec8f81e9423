//! `/embed` in a teaching site's frame: everything in view at 800×600, and the postMessage
//! protocol, spoken with a parent page of another origin (a second tiny server of the test's
//! own, serving tests/browser/fixtures/embed-parent.*), both directly and through embed.js.

use crate::harness::{Page, with_page};
use crate::page::{
    assert_no_console_errors, emulate_media, expected_result, open, save_screenshot, wait_for_text,
};
use crate::support::{TestApp, spawn_server};
use serde_json::{Value, json};

/// Serves the parent page (fixtures/embed-parent.*) on another port (so another origin)
/// until the returned server is dropped, at the end of the test.
pub(crate) async fn spawn_parent_site() -> TestApp {
    use axum::http::header;
    use axum::routing::get;
    let routes = axum::Router::new()
        .route(
            "/parent.html",
            get(|| async {
                (
                    [(header::CONTENT_TYPE, "text/html; charset=utf-8")],
                    include_str!("fixtures/embed-parent.html"),
                )
            }),
        )
        .route(
            "/embed-parent.js",
            get(|| async {
                (
                    [(header::CONTENT_TYPE, "text/javascript")],
                    include_str!("fixtures/embed-parent.js"),
                )
            }),
        );
    spawn_server(routes, Default::default()).await
}

/// A JSON value with every number as a float: WebDriver hands back 3 for JSON's 3.0.
fn floats(value: &Value) -> Value {
    match value {
        Value::Number(number) => json!(number.as_f64()),
        Value::Array(items) => Value::Array(items.iter().map(floats).collect()),
        Value::Object(map) => {
            Value::Object(map.iter().map(|(k, v)| (k.clone(), floats(v))).collect())
        }
        other => other.clone(),
    }
}

#[test]
fn in_an_800_by_600_frame_the_slider_the_results_and_the_phase_plane_are_all_in_view() {
    with_page(|page| async move {
        let solution = page.api_json("/solve?x0=-6&v0=3&u_max=2").await;
        for scheme in ["light", "dark"] {
            emulate_media(&page, "prefers-color-scheme", scheme).await;
            crate::axe::set_viewport(&page, 800, 600, false).await;
            open(&page, "/embed?x0=-6&v0=3&u_max=2").await;
            let t_final = expected_result(&solution, "t_final");
            wait_for_text(&page, "[data-result=\"t_final\"]", &t_final).await;
            let boxes = page.eval("const box = (e) => { const r = e.getBoundingClientRect(); \
                   return { left: r.left, top: r.top, right: r.right, bottom: r.bottom }; }; \
                 return { \
                   slider: box(document.querySelector('input[type=\"range\"][name=\"u_max\"]')), \
                   results: [...document.querySelectorAll('[data-result]')].map(box), \
                   phase: box(document.querySelector('canvas[data-chart=\"phase\"]')), \
                   link: box(document.querySelector('[data-full-page]')), \
                   scroll: [document.documentElement.scrollWidth, document.documentElement.scrollHeight], \
                   view: [window.innerWidth, window.innerHeight] };").await;
            assert_eq!(boxes["view"], json!([800, 600]), "{boxes}");
            let inside = |b: &Value| {
                b["left"].as_f64() >= Some(0.0)
                    && b["top"].as_f64() >= Some(0.0)
                    && b["right"].as_f64() <= Some(800.0)
                    && b["bottom"].as_f64() <= Some(600.0)
                    && b["right"].as_f64() > b["left"].as_f64()
                    && b["bottom"].as_f64() > b["top"].as_f64()
            };
            assert!(inside(&boxes["slider"]), "{scheme}: slider {boxes}");
            assert!(inside(&boxes["phase"]), "{scheme}: phase plane {boxes}");
            assert!(inside(&boxes["link"]), "{scheme}: link {boxes}");
            let results = boxes["results"].as_array().expect("results");
            assert!(results.len() >= 5);
            assert!(results.iter().all(inside), "{scheme}: results {boxes}");
            // Nothing to scroll to.
            assert!(
                boxes["scroll"]
                    .as_array()
                    .is_some_and(|s| s[0].as_f64() <= Some(800.0) && s[1].as_f64() <= Some(600.0)),
                "{scheme}: {boxes}"
            );
            // The phase plane is big enough to read.
            let phase = &boxes["phase"];
            let width =
                phase["right"].as_f64().unwrap_or(0.0) - phase["left"].as_f64().unwrap_or(0.0);
            let height =
                phase["bottom"].as_f64().unwrap_or(0.0) - phase["top"].as_f64().unwrap_or(0.0);
            assert!(width >= 400.0 && height >= 250.0, "{boxes}");
            save_screenshot(&page, &format!("embed-800x600-{scheme}.png")).await;
        }
        // The link opens the full page with the same parameters.
        let href = page
            .eval("return document.querySelector('[data-full-page]').href;")
            .await;
        let href = href.as_str().unwrap_or_default().to_owned();
        assert!(href.starts_with(&format!("{}/?", page.base)), "{href}");
        let query = href.split_once('?').map_or("", |(_, q)| q);
        let mut pairs: Vec<(String, String)> = form_urlencoded::parse(query.as_bytes())
            .map(|(k, v)| (k.into_owned(), v.into_owned()))
            .collect();
        pairs.sort();
        assert_eq!(
            pairs,
            [("u_max", "2"), ("v0", "3"), ("x0", "-6")].map(|(k, v)| (k.to_owned(), v.to_owned()))
        );
        assert_no_console_errors(&page).await;
        // No inline script: the CSP forbids it, and the page needs none.
        let inline = page
            .eval("return [...document.scripts].filter((s) => !s.src).length;")
            .await;
        assert_eq!(inline, json!(0));
    });
}

/// The boxes of the embed's charts, its legend and its sliders (in document order, with their
/// labels' text), in the viewport.
const EMBED_LAYOUT: &str = "const box = (e) => { const r = e.getBoundingClientRect(); \
       return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, height: r.height }; }; \
     return { charts: Object.fromEntries(['phase', 'state', 'control'].map((name) => \
                [name, box(document.querySelector(`canvas[data-chart=\"${name}\"]`))])), \
              legend: box(document.querySelector('.embed-legend')), \
              sliders: [...document.querySelectorAll('.embed-sliders input[type=\"range\"]')].map((input) => \
                ({ name: input.name, label: input.closest('label').textContent, typeset: input.closest('label').querySelector('var, sub') !== null, box: box(input) })), \
              view: [innerWidth, innerHeight] };";

#[test]
fn in_an_800_by_600_frame_each_chart_is_150_px_tall_with_its_legend_and_the_pages_sliders() {
    with_page(|page| async move {
        crate::axe::set_viewport(&page, 800, 600, false).await;
        open(&page, "/embed?x0=8&v0=2&u_max=3").await;
        let layout = page.eval(EMBED_LAYOUT).await;
        for name in ["phase", "state", "control"] {
            let height = layout["charts"][name]["height"].as_f64().unwrap_or(0.0);
            assert!(
                height >= 150.0,
                "the {name} chart is {height} px tall: {layout}"
            );
        }
        // The x/v legend sits on its chart's box: across the same column, just above it.
        let (legend, state) = (&layout["legend"], &layout["charts"]["state"]);
        let f = |b: &Value, key: &str| b[key].as_f64().unwrap_or(f64::NAN);
        assert!(
            f(legend, "left") >= f(state, "left") - 1.0
                && f(legend, "right") <= f(state, "right") + 1.0,
            "the legend is not over its chart: {layout}"
        );
        let gap = f(state, "top") - f(legend, "bottom");
        assert!(
            (0.0..=12.0).contains(&gap),
            "the legend is {gap} px from its chart: {layout}"
        );
        // The sliders in the page's order, with the page's typeset names.
        let sliders = layout["sliders"].as_array().expect("the sliders");
        let names: Vec<&str> = sliders.iter().filter_map(|s| s["name"].as_str()).collect();
        assert_eq!(names, ["x0", "v0", "u_max"], "{layout}");
        for slider in sliders {
            assert_eq!(slider["typeset"], json!(true), "a raw label: {slider}");
            let label = slider["label"].as_str().unwrap_or_default();
            assert!(!label.contains('_'), "a raw name in the label {label:?}");
        }
    });
}

#[test]
fn in_a_phones_500_px_frame_the_phase_plane_stays_in_view_beside_each_slider() {
    with_page(|page| async move {
        crate::axe::set_viewport(&page, 360, 500, true).await;
        open(&page, "/embed?x0=8&v0=2&u_max=3").await;
        for name in ["x0", "v0", "u_max"] {
            page.execute(
                "document.querySelector(`.embed-sliders input[name=\"${arguments[0]}\"]`).scrollIntoView({ block: 'end' });",
                vec![json!(name)],
            )
            .await;
            let layout = page.eval(EMBED_LAYOUT).await;
            let slider = layout["sliders"]
                .as_array()
                .and_then(|all| all.iter().find(|s| s["name"] == json!(name)))
                .cloned()
                .unwrap_or_default();
            let phase = &layout["charts"]["phase"];
            let f = |b: &Value, key: &str| b[key].as_f64().unwrap_or(f64::NAN);
            assert!(
                f(phase, "top") >= -1.0 && f(phase, "height") >= 150.0,
                "{name}: the phase plane is out of view: {layout}"
            );
            assert!(
                f(&slider["box"], "top") >= f(phase, "bottom")
                    && f(&slider["box"], "bottom") <= 500.0,
                "{name}: the slider is hidden or under the phase plane: {layout}"
            );
            if name == "u_max" {
                save_screenshot(&page, "embed-phone-360x500.png").await;
            }
        }
    });
}

/// Loads a page of another origin (the parent site).
async fn goto(page: &Page, url: &str) {
    page.client
        .goto(url)
        .await
        .unwrap_or_else(|error| panic!("cannot load {url}: {error}"));
}

/// The messages the parent has received from the frame, of one type.
async fn received(page: &Page, kind: &str) -> Vec<Value> {
    let all = page
        .execute(
            "return window.received.filter((m) => m.data && m.data.type === arguments[0]);",
            vec![json!(kind)],
        )
        .await;
    all.as_array().cloned().unwrap_or_default()
}

async fn wait_for_count(page: &Page, kind: &str, count: usize) -> Vec<Value> {
    page.wait_for(
        &format!("{count} {kind} messages"),
        &format!(
            "window.received.filter((m) => m.data && m.data.type === {}).length >= {count}",
            json!(kind)
        ),
    )
    .await;
    received(page, kind).await
}

async fn send(page: &Page, message: Value) {
    page.execute("window.sendToFrame(arguments[0]);", vec![message])
        .await;
}

#[test]
fn a_parent_of_another_origin_gets_ready_and_state_and_sets_gets_and_is_told_of_errors() {
    with_page(|page| async move {
        let parent_site = spawn_parent_site().await;
        let parent = format!("http://{}", parent_site.address);
        let frame = format!("{}/embed?x0=8&v0=2&u_max=3", page.base);
        let query = form_urlencoded::Serializer::new(String::new())
            .append_pair("frame", &frame)
            .finish();
        goto(&page, &format!("{parent}/parent.html?{query}")).await;

        let ready = wait_for_count(&page, "bangbang:ready", 1).await;
        assert_eq!(
            ready[0]["origin"],
            json!(page.base),
            "from the embed's origin"
        );
        let states = wait_for_count(&page, "bangbang:state", 1).await;
        let first = &states[0]["data"];
        assert_eq!(
            floats(&first["params"]),
            floats(&json!({"x0": 8, "v0": 2, "u_max": 3}))
        );
        assert_eq!(
            floats(&first["solution"]),
            floats(&page.api_json("/solve?x0=8&v0=2&u_max=3").await)
        );
        let resize = wait_for_count(&page, "lti.frameResize", 1).await;
        assert!(
            resize[0]["data"]["height"].as_f64() > Some(0.0),
            "{resize:?}"
        );

        // A set changes the state as if the student had; the answer is /solve's.
        send(
            &page,
            json!({"type": "bangbang:set", "params": {"u_max": 5, "v_max": 4}}),
        )
        .await;
        let states = wait_for_count(&page, "bangbang:state", 2).await;
        let second = &states[1]["data"];
        assert_eq!(
            floats(&second["params"]),
            floats(&json!({"x0": 8, "v0": 2, "u_max": 5, "v_max": 4}))
        );
        assert_eq!(
            floats(&second["solution"]),
            floats(&page.api_json("/solve?x0=8&v0=2&u_max=5&v_max=4").await)
        );

        // Bad parameters are refused, each naming the parameter, and change nothing.
        let bad = [
            (json!({"speed": 1}), "speed"),
            (json!({"u_max": "5"}), "u_max"),
            (json!({"u_max": 0}), "u_max"),
            (json!({"x0": 1e13}), "x0"),
            // Only the API knows this rule: v_min needs v_max.
            (json!({"v_max": null, "v_min": -1}), "v_min"),
        ];
        for (count, (params, parameter)) in bad.iter().enumerate() {
            send(&page, json!({"type": "bangbang:set", "params": params})).await;
            let errors = wait_for_count(&page, "bangbang:error", count + 1).await;
            let error = &errors[count]["data"];
            assert_eq!(error["parameter"], json!(parameter), "{params}: {error}");
            assert!(
                error["detail"]
                    .as_str()
                    .is_some_and(|d| d.contains(parameter)),
                "{error}"
            );
        }
        // Unknown types and non-objects are ignored; a get answers the latest state.
        send(&page, json!({"type": "bangbang:dance"})).await;
        send(&page, json!("bangbang:get")).await;
        send(
            &page,
            json!({"type": "bangbang:set", "params": {"v_min": null, "v_max": null, "x0": -1}}),
        )
        .await;
        let states = wait_for_count(&page, "bangbang:state", 3).await;
        assert_eq!(
            floats(&states[2]["data"]["params"]),
            floats(&json!({"x0": -1, "v0": 2, "u_max": 5}))
        );
        send(&page, json!({"type": "bangbang:get"})).await;
        let states = wait_for_count(&page, "bangbang:state", 4).await;
        assert_eq!(states[3]["data"], states[2]["data"]);
        assert_eq!(
            floats(&states[3]["data"]["solution"]),
            floats(&page.api_json("/solve?x0=-1&v0=2&u_max=5").await)
        );
        assert_eq!(received(&page, "bangbang:error").await.len(), bad.len());
    });
}

#[test]
fn embed_js_mounts_the_frame_and_reports_state_and_errors() {
    with_page(|page| async move {
        let parent_site = spawn_parent_site().await;
        let parent = format!("http://{}", parent_site.address);
        let query = form_urlencoded::Serializer::new(String::new())
            .append_pair("mount", &page.base)
            .finish();
        goto(&page, &format!("{parent}/parent.html?{query}")).await;
        let events = |name: &'static str| {
            let page = page.clone();
            async move {
                page.execute(
                    "return window.events.filter((e) => e.name === arguments[0]).map((e) => e.detail);",
                    vec![json!(name)],
                )
                .await
                .as_array()
                .cloned()
                .unwrap_or_default()
            }
        };
        page.wait_for("a state", "window.events.some((e) => e.name === 'state')")
            .await;
        let state = &events("state").await[0];
        assert_eq!(
            floats(&state["params"]),
            floats(&json!({"x0": -3, "v0": 1, "u_max": 2}))
        );
        assert_eq!(
            floats(&state["solution"]),
            floats(&page.api_json("/solve?x0=-3&v0=1&u_max=2").await)
        );
        assert_eq!(events("ready").await.len(), 1);

        page.eval("window.simulator.set({ v0: -2 });").await;
        page.wait_for(
            "a second state",
            "window.events.filter((e) => e.name === 'state').length >= 2",
        )
        .await;
        let state = &events("state").await[1];
        assert_eq!(
            floats(&state["solution"]),
            floats(&page.api_json("/solve?x0=-3&v0=-2&u_max=2").await)
        );

        page.eval("window.simulator.set({ u_max: -1 });").await;
        page.wait_for("an error", "window.events.some((e) => e.name === 'error')")
            .await;
        assert_eq!(events("error").await[0]["parameter"], json!("u_max"));
        let frame = page
            .eval("return document.querySelector('iframe').src;")
            .await;
        assert_eq!(
            frame,
            json!(format!("{}/embed?x0=-3&v0=1&u_max=2", page.base))
        );
    });
}

#[test]
fn the_embed_page_has_no_serious_axe_findings_at_desktop_or_phone_width() {
    let Some(axe) = crate::axe::axe_source() else {
        return;
    };
    with_page(|page| async move {
        let mut all = Vec::new();
        // The frame sizes a teacher uses, and the two devices of the other pages.
        let sizes = [("frame", 800, 600, false)]
            .into_iter()
            .chain(crate::axe::VIEWPORTS);
        for (device, width, height, mobile) in sizes {
            crate::axe::set_viewport(&page, width, height, mobile).await;
            let ready = "Number(document.documentElement.dataset.renderCount || 0) > 0 \
                 && document.querySelector('[data-result=\"t_final\"]').textContent.endsWith(' s')";
            let findings =
                crate::axe::axe_findings(&page, &axe, "/embed?x0=-6&v0=3&u_max=2", ready).await;
            all.extend(
                findings
                    .into_iter()
                    .map(|f| json!({ "device": device, "finding": f })),
            );
        }
        assert_eq!(
            all,
            Vec::<Value>::new(),
            "serious or critical axe findings on /embed"
        );
    });
}
