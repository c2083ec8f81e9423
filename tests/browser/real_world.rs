//! The "Real world" panel: off by default; each preset draws its simulation over the ideal case
//! and shows the metrics that /simulate gives for the same parameters; the permalink restores
//! it; an out-of-range value is reported beside its field; a drag keeps one simulation in flight.
//!
//! The page exposes nothing for these tests: they read `[data-sim-result]`, the form fields and
//! the canvases' pixels (the overlay colour is the page's own `--c-overlay`).

use crate::axe::set_viewport;
use crate::harness::{Page, with_page};
use crate::page::{
    CHARTS, assert_no_console_errors, assert_no_sideways_scroll, chart_hashes, emulate_media, find,
    fixed3, open, pause, save_region, text_of,
};
use serde_json::{Value, json};
use std::time::{Duration, Instant};

const START: &str = "x0=8&v0=2&u_max=3";
/// What the page asks for; the test asks /simulate for the same.
const SAMPLES: u32 = 1500;
const WAIT: Duration = Duration::from_secs(30);
pub const SIM_METRICS: [&str; 8] = [
    "switches",
    "settle_time",
    "ideal_t_final",
    "time_penalty",
    "final_x",
    "final_v",
    "overshoot",
    "effort",
];

/// What the page should show in `[data-sim-result=key]` for a /simulate answer's metrics.
fn expected_metric(metrics: &Value, key: &str) -> String {
    let with_unit = |unit: &str| {
        metrics[key]
            .as_f64()
            .map(|value| format!("{} {unit}", fixed3(value)))
    };
    match key {
        "switches" => metrics["switches"].to_string(),
        "settle_time" => with_unit("s").unwrap_or_else(|| "never settles".to_owned()),
        "time_penalty" => with_unit("s").unwrap_or_else(|| "—".to_owned()),
        "ideal_t_final" => with_unit("s").unwrap_or_default(),
        "final_x" | "overshoot" => with_unit("m").unwrap_or_default(),
        _ => with_unit("m/s").unwrap_or_default(),
    }
}

/// GET /simulate from outside the browser: the start, `settings` and the page's sample count.
async fn simulate(page: &Page, settings: &[(String, String)]) -> Value {
    let query = settings.iter().fold(
        format!("/simulate?{START}&samples={SAMPLES}"),
        |query, (name, value)| format!("{query}&{name}={value}"),
    );
    let answer = page.api_json(&query).await;
    assert!(answer["metrics"].is_object(), "{query}: {answer}");
    answer
}

async fn shown_metrics(page: &Page) -> Value {
    page.eval(
        "return Object.fromEntries([...document.querySelectorAll('[data-sim-result]')] \
           .map((e) => [e.dataset.simResult, e.textContent]));",
    )
    .await
}

/// Waits until every `[data-sim-result]` reads as `metrics` says, for an answer that is current.
async fn wait_for_metrics_of(page: &Page, metrics: &Value) {
    let expected: Value = SIM_METRICS
        .iter()
        .map(|key| (key.to_string(), json!(expected_metric(metrics, key))))
        .collect::<serde_json::Map<_, _>>()
        .into();
    let script = "const shown = Object.fromEntries([...document.querySelectorAll('[data-sim-result]')] \
                    .map((e) => [e.dataset.simResult, e.textContent])); \
                  return !document.querySelector('#sim-results').hidden \
                    && !document.querySelector('#sim-live').classList.contains('is-stale') \
                    && Object.entries(arguments[0]).every(([key, text]) => shown[key] === text);";
    let started = Instant::now();
    while page.execute(script, vec![expected.clone()]).await != json!(true) {
        assert!(
            started.elapsed() < WAIT,
            "the metrics never matched /simulate:\nshown    {}\nexpected {expected}",
            shown_metrics(page).await
        );
        tokio::time::sleep(Duration::from_millis(40)).await;
    }
}

/// The presets as the page defines them: name and the API parameters they set.
async fn presets(page: &Page) -> Vec<(String, Vec<(String, String)>)> {
    let value = page.eval("return [...document.querySelectorAll('[data-sim-preset]')].map((b) => [b.dataset.simPreset, \
           Object.entries(b.dataset).filter(([k]) => k !== 'simPreset')]);").await;
    serde_json::from_value(value).expect("the presets")
}

async fn click(page: &Page, selector: &str) {
    // As a user would: bring it to the middle of the screen first, clear of the phone's pinned
    // glance at the top (WebDriver's own scrolling would leave it underneath).
    page.execute(
        "document.querySelector(arguments[0])?.scrollIntoView({ block: 'center' });",
        vec![json!(selector)],
    )
    .await;
    crate::page::click(page, selector).await;
}

/// Turns the panel on from the keyboard-reachable switch, as a user would.
async fn switch_on(page: &Page) {
    click(page, "#real-world-toggle").await;
    page.wait_for(
        "the panel to open",
        "document.querySelector('#real-world-toggle').checked \
         && !document.querySelector('#real-world-body').hidden",
    )
    .await;
}

/// Per chart, the number of pixels in the overlay colour (the page's `--c-overlay`).
async fn overlay_pixels(page: &Page) -> Vec<u64> {
    let value = page.execute(
        "const hex = getComputedStyle(document.documentElement).getPropertyValue('--c-overlay').trim(); \
         const [R, G, B] = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)); \
         return arguments[0].map((name) => { \
           const canvas = document.querySelector(`canvas[data-chart=\"${name}\"]`); \
           const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height); \
           let count = 0; \
           for (let i = 0; i < data.length; i += 4) { \
             if (Math.abs(data[i] - R) + Math.abs(data[i + 1] - G) + Math.abs(data[i + 2] - B) <= 40) count += 1; } \
           return count; });",
        vec![json!(CHARTS)],
    )
    .await;
    serde_json::from_value(value).expect("pixel counts")
}

/// A fingerprint of each chart's pixels without its bottom row, which a fractional CSS height
/// leaves partly covered, so a layout shift of a fraction of a pixel does not count as a change.
async fn pixel_hashes(page: &Page) -> Vec<String> {
    let value = page.execute(
        "return arguments[0].map((name) => { \
           const canvas = document.querySelector(`canvas[data-chart=\"${name}\"]`); \
           const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height - 1); \
           let hash = 0x811c9dc5; \
           for (let i = 0; i < data.length; i += 1) { hash ^= data[i]; hash = Math.imul(hash, 0x01000193) >>> 0; } \
           return `${canvas.width}x${canvas.height}:${hash.toString(16)}`; });",
        vec![json!(CHARTS)],
    )
    .await;
    serde_json::from_value(value).expect("a list of hashes")
}

/// Moves the paused animation to t = 0, so two views can be compared pixel for pixel.
async fn rewind(page: &Page) {
    page.eval(
        "const scrub = document.querySelector('#scrub'); scrub.value = '0'; \
         scrub.dispatchEvent(new Event('input', { bubbles: true }));",
    )
    .await;
}

#[test]
fn the_real_world_panel_is_off_by_default_and_asks_for_no_simulation() {
    with_page(|page| async move {
        open(&page, &format!("/?{START}")).await;
        let state = page.eval("return { checked: document.querySelector('#real-world-toggle').checked, \
                      body: document.querySelector('#real-world-body').hidden, \
                      results: document.querySelector('#sim-results').hidden, \
                      legends: [...document.querySelectorAll('[data-sim-legend]')].every((e) => e.hidden), \
                      simulations: performance.getEntriesByType('resource').filter((e) => e.name.includes('/simulate')).length };").await;
        assert_eq!(
            state,
            json!({ "checked": false, "body": true, "results": true, "legends": true, "simulations": 0 })
        );
        assert_eq!(
            page.client.current_url().await.expect("URL").query(),
            Some(START)
        );
    });
}

#[test]
fn each_preset_draws_its_simulation_over_the_ideal_case_with_the_metrics_of_simulate() {
    with_page(|page| async move {
        crate::page::open_paused(&page, &format!("/?{START}")).await;
        rewind(&page).await;
        let ideal_only = chart_hashes(&page).await;
        let ideal_pixels_hash = pixel_hashes(&page).await;
        let ideal_pixels = overlay_pixels(&page).await;

        switch_on(&page).await;
        let defaults = simulate(&page, &[]).await;
        wait_for_metrics_of(&page, &defaults["metrics"]).await;

        let presets = presets(&page).await;
        let names: Vec<&str> = presets.iter().map(|(name, _)| name.as_str()).collect();
        assert_eq!(
            names,
            [
                "model-error",
                "chattering",
                "boundary-layer",
                "hybrid",
                "fhan"
            ]
        );
        let mut switches = std::collections::HashMap::new();
        for (name, settings) in &presets {
            click(&page, &format!("[data-sim-preset=\"{name}\"]")).await;
            let simulation = simulate(&page, settings).await;
            wait_for_metrics_of(&page, &simulation["metrics"]).await;
            pause(&page).await;

            let pressed = page.eval("return [...document.querySelectorAll('[data-sim-preset]')] \
                   .filter((b) => b.getAttribute('aria-pressed') === 'true').map((b) => b.dataset.simPreset);").await;
            assert_eq!(pressed, json!([name]), "{name}");
            let controller = page
                .eval("return document.querySelector('#controller').value;")
                .await;
            assert_eq!(controller, simulation["controller"], "{name}");

            // The simulated path is drawn over the ideal one, on all three charts.
            let hashes = chart_hashes(&page).await;
            let pixels = overlay_pixels(&page).await;
            for (k, chart) in CHARTS.iter().enumerate() {
                assert_ne!(
                    hashes[k], ideal_only[k],
                    "{name}: the {chart} chart did not change"
                );
                assert!(
                    pixels[k] > 200 && pixels[k] > 20 * ideal_pixels[k],
                    "{name}: no overlay on the {chart} chart ({} overlay-coloured pixels, {} without the panel)",
                    pixels[k],
                    ideal_pixels[k]
                );
            }
            // Legend entries for both: the ideal's are always there, the simulation's name its law.
            let legends = page.execute(
                "const entries = [...document.querySelectorAll('[data-sim-legend]')];                  return { shown: entries.every((e) => !e.hidden), \
                          named: entries.filter((e) => e.textContent.includes(arguments[0])).length };",
                vec![json!(simulation["controller"].as_str().unwrap_or_default().replace('_', " "))],
            )
            .await;
            assert_eq!(
                legends,
                json!({ "shown": true, "named": 3 }),
                "{name}: the legends"
            );
            let explanation = text_of(&page, "#sim-explain").await;
            let settle = expected_metric(&simulation["metrics"], "settle_time");
            assert!(
                explanation.contains(&settle),
                "{name}: the explanation quotes the run ({settle}): {explanation}"
            );
            switches.insert(
                name.clone(),
                simulation["metrics"]["switches"].as_u64().unwrap_or(0),
            );
            println!("{name}: {}", shown_metrics(&page).await);
        }
        let (chattering, fhan) = (switches["chattering"], switches["fhan"]);
        assert!(
            chattering >= 20 && chattering >= 10 * fhan.max(1),
            "chattering shows {chattering} switches, fhan {fhan}"
        );

        // Off again: the ideal case exactly as before.
        click(&page, "#real-world-toggle").await;
        page.wait_for(
            "the panel to close",
            "document.querySelector('#sim-results').hidden",
        )
        .await;
        rewind(&page).await;
        assert_eq!(
            pixel_hashes(&page).await,
            ideal_pixels_hash,
            "the ideal-only view came back"
        );
        assert_no_console_errors(&page).await;
    });
}

#[test]
fn with_a_speed_limit_the_run_of_a_plant_without_one_is_not_drawn_over_the_ideal_case() {
    with_page(|page| async move {
        // Issue 29: the panel said the run ignored the limit, and drew it through the limit line.
        crate::page::open_paused(&page, &format!("/?{START}&v_max=2")).await;
        rewind(&page).await;
        let ideal_pixels = overlay_pixels(&page).await;
        switch_on(&page).await;
        let run = simulate(&page, &[]).await;
        wait_for_metrics_of(&page, &run["metrics"]).await;
        let state = page.eval("return { note: document.querySelector('#real-world-ignores').textContent, \
                      hidden: document.querySelector('#real-world-ignores').hidden, \
                      legends: [...document.querySelectorAll('[data-sim-legend]')].every((e) => e.hidden) };").await;
        assert_eq!(state["hidden"], json!(false), "{state}");
        assert!(
            state["note"]
                .as_str()
                .is_some_and(|note| note.contains("not drawn")),
            "{state}"
        );
        assert_eq!(
            state["legends"],
            json!(true),
            "the legends name a run not drawn: {state}"
        );
        rewind(&page).await;
        assert_eq!(overlay_pixels(&page).await, ideal_pixels, "a run is drawn");

        // Without the limit the same run is the ideal case's plant: it is drawn.
        page.eval(
            "const box = document.querySelector('#v_max-number'); box.value = ''; \
             box.dispatchEvent(new Event('input', { bubbles: true }));",
        )
        .await;
        page.wait_for(
            "the run to be drawn",
            "[...document.querySelectorAll('[data-sim-legend]')].every((e) => !e.hidden)",
        )
        .await;
        rewind(&page).await;
        let drawn = overlay_pixels(&page).await;
        assert!(
            drawn
                .iter()
                .zip(&ideal_pixels)
                .any(|(now, before)| now > before),
            "no run drawn without the limit: {drawn:?} vs {ideal_pixels:?}"
        );
    });
}

#[test]
fn the_permalink_holds_the_non_default_settings_and_restores_the_panel() {
    with_page(|page| async move {
        open(&page, &format!("/?{START}")).await;
        let history = page.eval("return history.length;").await;
        switch_on(&page).await;
        click(&page, "[data-sim-preset=\"boundary-layer\"]").await;
        // From the keyboard: the gain slider one step down, then a seed and a noise level typed.
        find(&page, r#"input[type="range"][name="gain"]"#)
            .await
            .send_keys("\u{E012}")
            .await
            .expect("ArrowLeft");
        for (field, value) in [("noise_std", "0.01"), ("seed", "7")] {
            let input = find(
                &page,
                &format!("input[type=\"number\"][data-sim-param=\"{field}\"]"),
            )
            .await;
            input.clear().await.expect("clear");
            input
                .send_keys(&format!("{value}\u{E007}"))
                .await
                .expect("type and Enter");
        }
        let expected = "real_world=1&controller=boundary_layer&sample_period=0.02&gain=0.99&noise_std=0.01&seed=7&width=0.1";
        page.wait_for(
            "the address to hold the settings",
            &format!("location.search === '?{START}&{expected}'"),
        )
        .await;
        assert_eq!(page.eval("return history.length;").await, history);

        // A fresh load of that address shows the same panel and the same simulation.
        let url = page.client.current_url().await.expect("current URL");
        open(&page, &format!("/?{}", url.query().unwrap_or_default())).await;
        let settings: Vec<(String, String)> = expected
            .split('&')
            .skip(1)
            .map(|pair| {
                let (name, value) = pair.split_once('=').unwrap_or_default();
                (name.to_owned(), value.to_owned())
            })
            .collect();
        let simulation = simulate(&page, &settings).await;
        wait_for_metrics_of(&page, &simulation["metrics"]).await;
        let restored = page.eval("const value = (name) => document.querySelector(`input[type=\"number\"][data-sim-param=\"${name}\"]`).value; \
             return { on: document.querySelector('#real-world-toggle').checked, \
                      controller: document.querySelector('#controller').value, \
                      sample_period: value('sample_period'), gain: value('gain'), noise_std: value('noise_std'), \
                      seed: value('seed'), width: value('width'), \
                      width_shown: !document.querySelector('[data-sim-field=\"width\"]').hidden, \
                      handover_shown: !document.querySelector('[data-sim-field=\"handover_radius\"]').hidden, \
                      gain_slider: document.querySelector('input[type=\"range\"][name=\"gain\"]').value };").await;
        assert_eq!(
            restored,
            json!({ "on": true, "controller": "boundary_layer", "sample_period": "0.02", "gain": "0.99",
                    "noise_std": "0.01", "seed": "7", "width": "0.1", "width_shown": true,
                    "handover_shown": false, "gain_slider": "0.99" })
        );

        // Switched off, the address is the ideal case's again.
        click(&page, "#real-world-toggle").await;
        page.wait_for(
            "the address to drop the panel",
            &format!("location.search === '?{START}'"),
        )
        .await;
    });
}

#[test]
fn an_out_of_range_sample_period_shows_the_api_error_next_to_its_field() {
    with_page(|page| async move {
        open(&page, &format!("/?{START}&real_world=1&sample_period=0.02")).await;
        let simulation = simulate(&page, &[("sample_period".into(), "0.02".into())]).await;
        wait_for_metrics_of(&page, &simulation["metrics"]).await;
        pause(&page).await;
        let charts = chart_hashes(&page).await;
        let rejected = page
            .api_json(&format!("/simulate?{START}&sample_period=5"))
            .await;
        assert_eq!(rejected["parameter"], json!("sample_period"), "{rejected}");

        let field = find(
            &page,
            r#"input[type="number"][data-sim-param="sample_period"]"#,
        )
        .await;
        // Select all and type over it, so no empty value is sent on the way.
        field
            .send_keys("\u{E009}a\u{E000}5\u{E007}")
            .await
            .expect("type 5 and Enter");
        page.wait_for(
            "the sample_period error",
            &format!(
                "!document.querySelector('#real-world [data-error-for=\"sample_period\"]').hidden \
                 && document.querySelector('#real-world [data-error-for=\"sample_period\"]').textContent === {}",
                rejected["detail"]
            ),
        )
        .await;
        let error = page.eval("const error = document.querySelector('#real-world [data-error-for=\"sample_period\"]'); \
             const field = document.querySelector('input[type=\"number\"][data-sim-param=\"sample_period\"]'); \
             return { beside: error.closest('.field') === field.closest('.field'), \
                      invalid: field.getAttribute('aria-invalid'), \
                      described: field.getAttribute('aria-describedby').split(' ').includes(error.id), \
                      others: [...document.querySelectorAll('[data-error-for]')].filter((e) => !e.hidden).length };").await;
        assert_eq!(
            error,
            json!({ "beside": true, "invalid": "true", "described": true, "others": 1 })
        );
        assert_eq!(
            chart_hashes(&page).await,
            charts,
            "the charts keep the last simulation"
        );
        assert_eq!(
            shown_metrics(&page).await["switches"],
            json!(expected_metric(&simulation["metrics"], "switches"))
        );

        field
            .send_keys("\u{E009}a\u{E000}0.02\u{E007}")
            .await
            .expect("type 0.02 and Enter");
        page.wait_for(
            "the error to go",
            "document.querySelector('#real-world [data-error-for=\"sample_period\"]').hidden \
             && !document.querySelector('#sim-live').classList.contains('is-stale')",
        )
        .await;
    });
}

#[test]
fn a_drag_keeps_one_simulation_in_flight_and_ends_on_the_latest_settings() {
    with_page(|page| async move {
        open(&page, &format!("/?{START}&real_world=1&sample_period=0.01")).await;
        page.wait_for(
            "the first simulation",
            "document.querySelector('[data-sim-result=\"switches\"]').textContent !== '…'",
        )
        .await;
        page.client
            .update_timeouts(fantoccini::wd::TimeoutConfiguration::new(
                Some(Duration::from_secs(60)),
                None,
                None,
            ))
            .await
            .expect("script timeout");
        // Two seconds of one input event per frame on the gain slider.
        let drag = page
            .execute_async(
                "const done = arguments[arguments.length - 1]; \
             (async () => { \
               const slider = document.querySelector('input[type=\"range\"][name=\"gain\"]'); \
               const frame = () => new Promise((resolve) => requestAnimationFrame(resolve)); \
               performance.setResourceTimingBufferSize(10000); \
               performance.clearResourceTimings(); \
               const start = performance.now(); \
               let frames = 0; \
               while (performance.now() - start < 2000) { \
                 const now = await frame(); frames += 1; \
                 slider.value = (0.8 + 0.4 * Math.abs(Math.sin((now - start) / 400))).toFixed(2); \
                 slider.dispatchEvent(new Event('input', { bubbles: true })); } \
               done({ frames, last: slider.value }); \
             })().catch((error) => done({ error: String(error) }));",
                vec![],
            )
            .await;
        // The page ends on the last value, never on an older answer.
        let last = drag["last"].as_str().unwrap_or_default().to_owned();
        let mut settings = vec![("sample_period".to_owned(), "0.01".to_owned())];
        if last != "1" {
            settings.push(("gain".to_owned(), last.clone()));
        }
        let simulation = simulate(&page, &settings).await;
        wait_for_metrics_of(&page, &simulation["metrics"]).await;

        let runs = page.eval("const runs = performance.getEntriesByType('resource').filter((e) => e.name.includes('/simulate')) \
               .sort((a, b) => a.startTime - b.startTime); \
             let overlapping = 0; \
             for (let i = 1; i < runs.length; i += 1) if (runs[i].startTime < runs[i - 1].responseEnd - 0.5) overlapping += 1; \
             return { requests: runs.length, overlapping, \
                      longest: Math.max(...runs.map((e) => e.responseEnd - e.startTime)), \
                      last: runs.length ? new URL(runs[runs.length - 1].name).searchParams.get('gain') : null };").await;
        println!(
            "2 s drag of the gain slider, {} frames: /simulate {runs}",
            drag["frames"]
        );
        assert_eq!(runs["overlapping"], json!(0), "{runs}");
        assert!(runs["requests"].as_u64() > Some(1), "{runs}");
        assert!(
            runs["requests"].as_u64() <= drag["frames"].as_u64().map(|f| f + 1),
            "{runs} for {drag}"
        );
        let expected_last = if last == "1" {
            Value::Null
        } else {
            json!(last)
        };
        assert_eq!(
            runs["last"], expected_last,
            "the last request sent the last value"
        );
    });
}

#[test]
fn screenshots_of_each_preset_at_desktop_and_phone_width_in_light_and_dark_are_saved() {
    with_page(|page| async move {
        for scheme in ["light", "dark"] {
            emulate_media(&page, "prefers-color-scheme", scheme).await;
            for (device, width, height) in [("desktop", 1280, 900), ("phone", 360, 800)] {
                set_viewport(&page, width, height, device == "phone").await;
                open(&page, &format!("/?{START}&real_world=1")).await;
                let presets = presets(&page).await;
                for (name, settings) in &presets {
                    click(&page, &format!("[data-sim-preset=\"{name}\"]")).await;
                    let simulation = simulate(&page, settings).await;
                    wait_for_metrics_of(&page, &simulation["metrics"]).await;
                    pause(&page).await;
                    // The markers part-way, where the runs differ most.
                    page.eval(
                        "const scrub = document.querySelector('#scrub'); scrub.value = '480'; \
                         scrub.dispatchEvent(new Event('input', { bubbles: true }));",
                    )
                    .await;
                    assert_no_sideways_scroll(&page, &format!("{device} {scheme} {name}")).await;
                    save_region(
                        &page,
                        "#sim-results",
                        ".charts .chart:last-of-type",
                        &format!("real-world-{name}-{device}-{scheme}.png"),
                    )
                    .await;
                }
                save_region(
                    &page,
                    "#real-world",
                    "#real-world",
                    &format!("real-world-panel-{device}-{scheme}.png"),
                )
                .await;
            }
        }
        assert_no_console_errors(&page).await;
    });
}
