//! The double integrator's page: what it loads and asks, its permalinks and worked examples,
//! its sliders, charts, presets and legends.

use crate::harness::{Page, with_page};
use crate::page::{
    CHARTS, assert_no_console_errors, chart_hashes, click, expected_result, find, ink_fraction,
    open, render_count, result, slide, solve, wait_for_address,
};
use serde_json::{Value, json};

/// Loads the page and waits until its worked examples show their numbers.
async fn open_with_examples(page: &Page) {
    open(page, "/").await;
    page.wait_for(
        "the worked examples",
        "[...document.querySelectorAll('[data-example-value]')].every((e) => e.textContent !== '…')",
    )
    .await;
}

#[test]
fn the_page_loads_with_no_console_errors_and_no_request_leaves_the_origin() {
    with_page(|page| async move {
        open_with_examples(&page).await;
        // Let the animation run through a few frames too.
        let rendered = render_count(&page).await;
        slide(&page, "v0", -1.0).await;
        page.wait_for(
            "a repaint",
            &format!("Number(document.documentElement.dataset.renderCount) > {rendered}"),
        )
        .await;

        crate::page::assert_clean(&page).await;

        // What lets `default-src 'self'` hold: no inline script, style or handler in the page.
        let inline = page.eval("return { \
               styles: document.querySelectorAll('[style], style').length, \
               scripts: [...document.scripts].filter((s) => !s.src).length, \
               handlers: [...document.querySelectorAll('*')].flatMap((e) => [...e.attributes]) \
                 .filter((a) => a.name.startsWith('on')).length, \
               csp: document.querySelector('meta[http-equiv=\"Content-Security-Policy\"]')?.content ?? '' };").await;
        assert_eq!(inline["styles"], json!(0), "{inline}");
        assert_eq!(inline["scripts"], json!(0), "{inline}");
        assert_eq!(inline["handlers"], json!(0), "{inline}");
        assert!(
            inline["csp"]
                .as_str()
                .unwrap_or_default()
                .contains("default-src 'self'"),
            "the page declares its CSP: {inline}"
        );
    });
}

#[test]
fn a_permalink_shows_its_case_and_the_results_match_solve() {
    with_page(|page| async move {
        let cases = [
            ("8", "2", "3", "Above the switching curve"),
            ("-5", "-1", "10", "Below the switching curve"),
        ];
        for (x0, v0, u_max, case) in cases {
            open(&page, &format!("/?x0={x0}&v0={v0}&u_max={u_max}")).await;
            crate::page::shows_solve(&page, x0, v0, u_max).await;
            assert!(
                result(&page, "case").await.starts_with(case),
                "{x0}, {v0}, {u_max}: {}",
                result(&page, "case").await
            );
            let fields = page.eval("return ['x0', 'v0', 'u_max'].map((n) => document.querySelector(`#${n}-number`).value);").await;
            assert_eq!(fields, json!([x0, v0, u_max]));
        }
    });
}

#[test]
fn the_worked_example_shows_t_final_4_066_for_8_2_3() {
    with_page(|page| async move {
        open_with_examples(&page).await;
        let read = |example: &'static str, key: &'static str| {
            let page = page.clone();
            async move {
                page.execute(
                    "return document.querySelector(`[data-example=\"${arguments[0]}\"] [data-example-value=\"${arguments[1]}\"]`).textContent;",
                    vec![json!(example), json!(key)],
                )
                .await
                .as_str()
                .unwrap_or_default()
                .to_owned()
            }
        };
        let a = solve(&page, "8", "2", "3").await;
        assert_eq!(read("a", "t_final").await, "4.066 s");
        let b = solve(&page, "-5", "-1", "10").await;
        for (example, solution) in [("a", &a), ("b", &b)] {
            for key in [
                "t_final",
                "t_switch",
                "first_control",
                "second_control",
                "x_switch",
                "v_switch",
            ] {
                assert_eq!(
                    read(example, key).await,
                    expected_result(solution, key),
                    "example {example}, {key}"
                );
            }
        }
    });
}

#[test]
fn moving_a_slider_changes_the_results_and_the_charts() {
    with_page(|page| async move {
        crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3").await;
        let before = chart_hashes(&page).await;
        assert_eq!(
            before,
            chart_hashes(&page).await,
            "paused charts hold still"
        );
        let t_final = result(&page, "t_final").await;

        slide(&page, "x0", -3.0).await;
        crate::page::shows_solve(&page, "-3", "2", "3").await;
        assert_ne!(result(&page, "t_final").await, t_final);
        let after = chart_hashes(&page).await;
        for ((name, old), new) in CHARTS.iter().zip(&before).zip(&after) {
            assert_ne!(old, new, "the {name} chart did not change");
        }
    });
}

#[test]
fn the_charts_have_drawn() {
    with_page(|page| async move {
        crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3").await;
        for chart in CHARTS {
            let ink = ink_fraction(&page, chart).await;
            assert!(ink > 0.02, "the {chart} chart is nearly empty ({ink})");
        }
        let size = page
            .eval(
                "const c = document.querySelector('canvas[data-chart=\"phase\"]'); \
             return [c.width, c.height, c.getBoundingClientRect().width];",
            )
            .await;
        assert!(size[0].as_f64() > Some(300.0), "phase canvas size {size}");
    });
}

#[test]
fn an_overlay_trajectory_draws_on_all_three_charts() {
    with_page(|page| async move {
        crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3").await;
        let before = chart_hashes(&page).await;
        // What the closed-loop panel will do: hand the chart set another trajectory.
        page.execute_async(
            "const done = arguments[arguments.length - 1]; \
             import('/app.js').then(({ charts }) => { \
               charts.setOverlays([{ label: 'test', t: [0, 1, 2, 3, 4], x: [8, 8.5, 6, 2, 0], \
                                     v: [2, -1, -4, -3, 0], u: [-3, -3, 3, 3, 0] }]); \
               done(true); });",
            vec![],
        )
        .await;
        let after = chart_hashes(&page).await;
        for ((name, old), new) in CHARTS.iter().zip(&before).zip(&after) {
            assert_ne!(old, new, "the overlay did not show on the {name} chart");
        }
        assert_no_console_errors(&page).await;
    });
}

#[test]
fn the_presets_load_their_cases() {
    with_page(|page| async move {
        open(&page, "/?x0=1&v0=1&u_max=1").await;
        let presets = page.eval("return [...document.querySelectorAll('[data-preset]')].map((b) => [b.dataset.preset, b.dataset.x0, b.dataset.v0, b.dataset.u_max]);").await;
        let presets: Vec<[String; 4]> = serde_json::from_value(presets).expect("presets");
        let names: Vec<&str> = presets.iter().map(|p| p[0].as_str()).collect();
        // The presets of the general problem (options set) have their own test, in options.rs.
        assert_eq!(
            &names[..4],
            ["example-a", "example-b", "on-curve", "origin"]
        );
        for [name, x0, v0, u_max] in &presets[..4] {
            click(&page, &format!("[data-preset=\"{name}\"]")).await;
            let solution = crate::page::shows_solve(&page, x0, v0, u_max).await;
            let expected_case = match name.as_str() {
                "example-a" => "above_curve",
                "example-b" => "below_curve",
                "on-curve" => "on_curve",
                _ => "origin",
            };
            assert_eq!(solution["case"], json!(expected_case), "{name}");
            let pressed = page.execute(
                "return document.querySelector(`[data-preset=\"${arguments[0]}\"]`).getAttribute('aria-pressed');",
                vec![json!(name)],
            )
            .await;
            assert_eq!(pressed, json!("true"), "{name}");
        }
        assert_eq!(result(&page, "t_final").await, "0.000 s");
        assert_eq!(result(&page, "switches").await, "0");
    });
}

#[test]
fn moving_a_slider_updates_the_url_in_place() {
    with_page(|page| async move {
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        let history = page.eval("return history.length;").await;

        // From the keyboard: focus the v0 slider and step it down once.
        let slider = find(&page, r#"input[type="range"][name="v0"]"#).await;
        slider.send_keys("\u{E012}").await.expect("ArrowLeft");
        wait_for_address(&page, &[("v0", "1.9")]).await;

        slide(&page, "u_max", 7.5).await;
        wait_for_address(&page, &[("u_max", "7.5")]).await;
        assert_eq!(page.eval("return history.length;").await, history);

        // The address is a permalink: loading it shows the same case.
        let url = page.client.current_url().await.expect("current URL");
        open(&page, &format!("/?{}", url.query().unwrap_or_default())).await;
        crate::page::shows_solve(&page, "8", "1.9", "7.5").await;
    });
}

/// The visible entries of each legend, by its label.
async fn legends(page: &Page) -> Value {
    page.eval("return Object.fromEntries([...document.querySelectorAll('ul.legend')].map((ul) => [ul.getAttribute('aria-label'), \
           [...ul.children].filter((li) => !li.hidden && getComputedStyle(li).display !== 'none') \
             .map((li) => li.textContent.replace(/\\s+/g, ' ').trim())]));").await
}

/// The player at the origin: nothing to play, so not pressed, no Pause, no clock of 0 s.
async fn there_is_nothing_to_play(page: &Page) {
    let player = page
        .eval(
            "return { label: document.querySelector('#play').textContent.trim(), \
                  pressed: document.querySelector('#play').getAttribute('aria-pressed'), \
                  clock: document.querySelector('#clock').textContent };",
        )
        .await;
    assert_eq!(player["pressed"], json!("false"), "{player}");
    assert_ne!(player["label"], json!("Pause"), "{player}");
    assert!(
        !player["clock"]
            .as_str()
            .unwrap_or_default()
            .contains("of 0.000 s"),
        "{player}"
    );
}

#[test]
fn the_legends_list_only_what_the_charts_draw() {
    with_page(|page| async move {
        let has = |list: &Value, text: &str| {
            list.as_array()
                .is_some_and(|entries| entries.iter().any(|e| e.as_str() == Some(text)))
        };
        let phase = "Phase plane legend";
        let state = "Position and velocity legend";
        let control = "Control legend";

        // Two arcs, a switch: everything is drawn.
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        let shown = legends(&page).await;
        for text in ["start", "switch", "origin"] {
            assert!(has(&shown[phase], text), "{text}: {shown}");
        }
        assert!(has(&shown[state], "switch instant"), "{shown}");
        assert!(has(&shown[control], "switch instant"), "{shown}");
        assert!(
            has(&shown[control], "u = −umax") && has(&shown[control], "u = +umax"),
            "{shown}"
        );

        // A general problem: too fast, so braked at u_min; a coast at the limit; a push into
        // a target away from the origin. The legend names each control the path takes, and
        // the lower bound and the target by their names.
        let query = "x0=8&v0=2&u_max=3&u_min=-1&x_target=-1&v_max=1";
        let solution = crate::page::open_answered(&page, query).await;
        let shown = legends(&page).await;
        let controls: Vec<f64> = solution["arcs"]
            .as_array()
            .map(|arcs| arcs.iter().filter_map(|arc| arc["u"].as_f64()).collect())
            .unwrap_or_default();
        for (u, text) in [
            (3.0, "path, pushing: u = +3.000 m/s²"),
            (-1.0, "path, braking: u = −1.000 m/s²"),
            (0.0, "path, coasting at a speed limit: u = 0"),
        ] {
            assert!(
                controls.contains(&u),
                "the API's arcs take u = {u}: {solution}"
            );
            assert!(has(&shown[phase], text), "{text}: {shown}");
        }
        assert!(
            has(&shown[phase], "target") && !has(&shown[phase], "origin"),
            "{shown}"
        );
        assert!(
            has(&shown[control], "u = umin") && has(&shown[control], "u = +umax"),
            "{shown}"
        );

        // On the curve: one braking arc with u = −1, no switch.
        open(&page, "/?x0=-2&v0=2&u_max=1").await;
        crate::page::shows_solve(&page, "-2", "2", "1").await;
        let shown = legends(&page).await;
        assert!(has(&shown[phase], "start"), "{shown}");
        assert!(
            !has(&shown[phase], "switch"),
            "no switch marker is drawn: {shown}"
        );
        assert!(
            !has(&shown[state], "switch instant"),
            "no switch line is drawn: {shown}"
        );
        assert!(
            !has(&shown[control], "switch instant"),
            "no switch line is drawn: {shown}"
        );
        assert!(has(&shown[control], "u = −umax"), "{shown}");
        assert!(
            !has(&shown[control], "u = +umax"),
            "u is never +u_max: {shown}"
        );

        // At the origin: no start marker apart from the origin, no switch, u = 0 throughout.
        open(&page, "/?x0=0&v0=0&u_max=1").await;
        crate::page::shows_solve(&page, "0", "0", "1").await;
        let shown = legends(&page).await;
        assert!(has(&shown[phase], "origin"), "{shown}");
        for text in ["start", "switch"] {
            assert!(
                !has(&shown[phase], text),
                "{text} is not drawn at the origin: {shown}"
            );
        }
        assert!(!has(&shown[state], "switch instant"), "{shown}");
        for text in ["switch instant", "u = −umax", "u = +umax"] {
            assert!(
                !has(&shown[control], text),
                "{text} is not drawn at the origin: {shown}"
            );
        }

        there_is_nothing_to_play(&page).await;
    });
}
