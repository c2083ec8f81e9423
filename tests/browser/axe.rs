//! Accessibility: axe-core's serious and critical findings, at desktop and phone width.
//!
//! axe-core comes from npm (`.ci/run` installs it into `.ci/node_modules`; the
//! `AXE_CORE_JS` environment variable may point at another `axe.min.js`) and is
//! injected through WebDriver, so the page itself carries nothing for the test.
//! [`axe_findings`] is meant for every page: the API reference `/docs/` and its explorer
//! here, `/` and `/embed` in their own files.

use crate::harness::{Page, with_page};
use crate::page::{
    assert_no_console_errors, assert_no_sideways_scroll, emulate_media, goto, open_model,
    save_region, save_screenshot,
};
use serde_json::{Value, json};
use std::path::PathBuf;

/// The widths axe is run at: a desktop window, and a phone held upright.
pub const VIEWPORTS: [(&str, u32, u32, bool); 2] =
    [("desktop", 1280, 800, false), ("phone", 390, 844, true)];

/// axe-core's source, or `None` (with a notice) where it is not installed, which
/// under `CI` is a failure.
pub fn axe_source() -> Option<String> {
    let path = std::env::var_os("AXE_CORE_JS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".ci/node_modules/axe-core/axe.min.js")
        });
    match std::fs::read_to_string(&path) {
        Ok(source) => Some(source),
        Err(err) => {
            let message = format!(
                "axe-core is not at {} ({err}): npm install --prefix .ci axe-core",
                path.display()
            );
            crate::support::missing_tool(&message);
            None
        }
    }
}

/// Emulates a viewport of `width` x `height` CSS pixels (`mobile` also emulates a
/// phone's handling of the viewport meta tag, at two device pixels to the CSS pixel, as the
/// page's other phone checks: a third would draw more than twice the pixels, and the
/// browser tests are bound by the CPU).
pub async fn set_viewport(page: &Page, width: u32, height: u32, mobile: bool) {
    page.cdp(
        "Emulation.setDeviceMetricsOverride",
        json!({ "width": width, "height": height, "deviceScaleFactor": if mobile { 2 } else { 1 }, "mobile": mobile }),
    )
    .await;
}

/// The serious and critical axe findings on the page now shown, each as
/// `{id, impact, help, nodes}` (the first few offending elements' selectors).
pub async fn axe_findings_here(page: &Page, axe: &str) -> Vec<Value> {
    page.eval(&format!("{axe}\n;return typeof axe;")).await;
    let findings = page
        .execute_async(
            "const done = arguments[arguments.length - 1];
         axe.run(document, { resultTypes: ['violations'] })
           .then((result) => done(result.violations
             .filter((v) => v.impact === 'serious' || v.impact === 'critical')
             .map((v) => ({ id: v.id, impact: v.impact, help: v.help,
                            nodes: v.nodes.slice(0, 5).map((n) => n.target.join(' ')) }))))
           .catch((error) => done([{ id: 'axe failed', help: String(error) }]));",
            vec![],
        )
        .await;
    findings.as_array().cloned().unwrap_or_default()
}

/// Loads `url` (a path of the application), waits until `ready` (a JavaScript
/// expression) holds, and returns its serious and critical axe findings.
pub async fn axe_findings(page: &Page, axe: &str, url: &str, ready: &str) -> Vec<Value> {
    goto(page, url).await;
    page.wait_for(&format!("{url} to be ready"), ready).await;
    axe_findings_here(page, axe).await
}

/// The findings of `url` at each of [`VIEWPORTS`], once `ready` holds, each as
/// `{at: device, finding}`, with a screenshot `{shot}-{device}.png` when `shot` is given.
async fn findings_at_each_width(
    page: &Page,
    axe: &str,
    url: &str,
    ready: &str,
    shot: Option<&str>,
) -> Vec<Value> {
    let mut all = Vec::new();
    for (device, width, height, mobile) in VIEWPORTS {
        set_viewport(page, width, height, mobile).await;
        let findings = axe_findings(page, axe, url, ready).await;
        if let Some(shot) = shot {
            save_screenshot(page, &format!("{shot}-{device}.png")).await;
        }
        all.extend(
            findings
                .into_iter()
                .map(|finding| json!({ "at": device, "finding": finding })),
        );
    }
    all
}

/// A model's page at `path` in light and dark, at desktop and phone width: no sideways scroll,
/// no serious axe finding (when axe-core is there), and a screenshot of the header down to
/// `#{model}`, named `{model}-{device}-{scheme}.png`, and on the phone, where the page is
/// tall, each of `phone_pieces` (from, to, name) as `{model}-phone-{scheme}-{name}.png`.
async fn audit_model_page(
    page: &Page,
    model: &str,
    path: &str,
    phone_pieces: &[(&str, &str, &str)],
) {
    let axe = axe_source();
    let mut all = Vec::new();
    for scheme in ["light", "dark"] {
        emulate_media(page, "prefers-color-scheme", scheme).await;
        for (device, width, height, mobile) in VIEWPORTS {
            set_viewport(page, width, height, mobile).await;
            open_model(page, model, path).await;
            assert_no_sideways_scroll(page, device).await;
            if let Some(axe) = &axe {
                let findings = axe_findings_here(page, axe).await;
                all.extend(
                    findings
                        .into_iter()
                        .map(|f| json!({ "device": device, "scheme": scheme, "finding": f })),
                );
            }
            save_region(
                page,
                ".site-header",
                &format!("#{model}"),
                &format!("{model}-{device}-{scheme}.png"),
            )
            .await;
            if mobile {
                for (from, to, name) in phone_pieces {
                    save_region(
                        page,
                        from,
                        to,
                        &format!("{model}-{device}-{scheme}-{name}.png"),
                    )
                    .await;
                }
            }
        }
    }
    assert_eq!(all, Vec::<Value>::new(), "{all:#?}");
}

#[test]
fn each_model_page_has_no_serious_axe_findings_and_is_photographed_at_desktop_and_phone_width() {
    with_page(|page| async move {
        // The jerk model's tall phone page in pieces a reader can look at.
        let jerk_pieces = [
            (".jerk-results", ".jerk-chart:nth-child(2)", "results"),
            (".jerk-chart:nth-child(5)", ".jerk-legend", "phase"),
        ];
        for (model, path, phone_pieces) in [
            ("jerk", "/?model=jerk", &jerk_pieces[..]),
            (
                "oscillator",
                "/?model=oscillator&x0=8&v0=2&omega=1&u_max=1",
                &[],
            ),
            ("crane", "/?model=crane&move=bang_bang", &[]),
            ("axes", "/?model=axes", &[]),
        ] {
            audit_model_page(&page, model, path, phone_pieces).await;
        }
    });
}

#[test]
fn the_api_reference_has_no_serious_axe_findings_at_desktop_or_phone_width() {
    let Some(axe) = axe_source() else {
        return;
    };
    with_page(|page| async move {
        let all = findings_at_each_width(
            &page,
            &axe,
            "/docs/",
            "document.readyState === 'complete' && document.querySelector('h1') !== null",
            Some("docs-reference"),
        )
        .await;
        assert_eq!(all, Vec::<Value>::new(), "{all:#?}");
        assert_no_console_errors(&page).await;
    });
}

#[test]
fn the_api_explorer_has_no_serious_axe_findings_at_desktop_or_phone_width() {
    let Some(axe) = axe_source() else {
        return;
    };
    with_page(|page| async move {
        // As it opens, at each width.
        let mut all = findings_at_each_width(
            &page,
            &axe,
            "/docs/explorer/",
            "document.querySelectorAll('.swagger-ui .opblock').length > 0",
            None,
        )
        .await;
        // And with every operation open (parameters, answers, forms), then each schema
        // of the list (open by default) one level deep, audited at each width without
        // opening it all again: a width is a layout of the same document. Opening every
        // nested accordion at once renders the spec recursively and stalls Chromium's
        // renderer for minutes; opening these takes about a minute and a half on two
        // cores, so it is done once.
        page.eval(
            "document.querySelectorAll('.opblock-summary-control').forEach((b) => b.click());",
        )
        .await;
        page.wait_for(
            "every operation to open",
            "document.querySelectorAll('.opblock.is-open .opblock-section').length > 0 \
             && document.querySelectorAll('.opblock.is-open').length \
                === document.querySelectorAll('.opblock').length",
        )
        .await;
        // A schema's toggle is the first button of its container, in Swagger UI's
        // OpenAPI 3.0 rendering (the explorer's document, src/http/endpoints/explorer.rs).
        let toggles = "[...document.querySelectorAll('.models.is-open .model-container')]\
                       .map((schema) => schema.querySelector('.model-box-control'))";
        let closed: u64 = page.eval(&format!(
                "const closed = {toggles}.filter((b) => b.getAttribute('aria-expanded') === 'false');\
                 closed.forEach((b) => b.click()); return closed.length;"
            ))
        .await
        .as_u64()
        .expect("a count of the schemas");
        assert!(closed > 10, "the schemas list shows {closed} schemas");
        page.wait_for(
            "the schemas to open",
            &format!(
                "{toggles}.filter((b) => b.getAttribute('aria-expanded') === 'true').length >= {closed}"
            ),
        )
        .await;
        for (device, width, height, mobile) in VIEWPORTS {
            set_viewport(&page, width, height, mobile).await;
            let narrow = page
                .eval("return window.matchMedia('(max-width: 600px)').matches;")
                .await;
            assert_eq!(
                narrow,
                json!(mobile),
                "{device}: the width {width} is in effect"
            );
            let findings = axe_findings_here(&page, &axe).await;
            save_screenshot(&page, &format!("docs-explorer-{device}.png")).await;
            all.extend(
                findings.into_iter().map(
                    |finding| json!({ "at": format!("{device}, all open"), "finding": finding }),
                ),
            );
        }
        assert_eq!(all, Vec::<Value>::new(), "{all:#?}");
        // Nothing blocked by the page's policy, nothing failed to load.
        assert_no_console_errors(&page).await;
    });
}

/// The mean brightness (0 to 1) of a screenshot of the viewport.
async fn brightness(page: &Page) -> f64 {
    let bytes = page.client.screenshot().await.expect("a screenshot");
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .expect("a PNG header");
    let mut pixels = vec![0; reader.output_buffer_size().expect("a size")];
    let info = reader.next_frame(&mut pixels).expect("a PNG frame");
    let channels = match info.color_type {
        png::ColorType::Rgba => 4,
        png::ColorType::Rgb => 3,
        other => panic!("an RGB or RGBA screenshot, not {other:?}"),
    };
    let rgb: Vec<f64> = pixels[..info.buffer_size()]
        .chunks(channels)
        .map(|p| (f64::from(p[0]) + f64::from(p[1]) + f64::from(p[2])) / (3.0 * 255.0))
        .collect();
    rgb.iter().sum::<f64>() / rgb.len() as f64
}

#[test]
fn the_reference_and_the_explorer_follow_the_systems_dark_mode_as_the_page_does() {
    with_page(|page| async move {
        set_viewport(&page, 1280, 800, false).await;
        for (path, ready) in [
            (
                "/docs/",
                "document.readyState === 'complete' && document.querySelector('h1') !== null",
            ),
            (
                "/docs/explorer/",
                "document.querySelectorAll('.swagger-ui .opblock').length > 0",
            ),
            ("/", "document.documentElement.dataset.renderCount > 0"),
        ] {
            let mut seen = Vec::new();
            for scheme in ["light", "dark"] {
                emulate_media(&page, "prefers-color-scheme", scheme).await;
                goto(&page, path).await;
                page.wait_for("the page to be drawn", ready).await;
                let name = path.trim_matches('/').replace('/', "-");
                let name = if name.is_empty() {
                    "page".to_owned()
                } else {
                    name
                };
                save_screenshot(&page, &format!("dark-mode-{name}-{scheme}.png")).await;
                seen.push(brightness(&page).await);
            }
            let (light, dark) = (seen[0], seen[1]);
            assert!(light > 0.75, "{path}: light mode is dark ({light:.2})");
            assert!(dark < 0.3, "{path}: dark mode is bright ({dark:.2})");
        }
    });
}
