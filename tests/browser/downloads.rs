//! Each chart's download menu and the share snippets (js/page/downloads.js): the links are the
//! server's figure and CSV addresses for the case on screen, follow a slider or a typed box, and
//! answer with the right kind of file; the menus work from the keyboard, are big enough to tap on a
//! phone, and opening one moves nothing on the page.

use crate::harness::{Page, with_page};
use crate::page::{find, goto, open, save_screenshot, slide};
use serde_json::{Value, json};

/// Every menu on the page: its slot, and each link's format, path, query, `download` and name.
async fn menus(page: &Page) -> Value {
    page.eval("return [...document.querySelectorAll('[data-downloads]')].map((slot) => ({ \
           slot: slot.dataset.downloads, \
           summary: slot.querySelector('details > summary')?.textContent ?? null, \
           links: [...slot.querySelectorAll('details a[data-format]')].map((a) => { \
             const url = new URL(a.href); \
             return { format: a.dataset.format, origin: url.origin === location.origin, path: url.pathname, \
                      query: Object.fromEntries(url.searchParams), download: a.download, \
                      name: a.getAttribute('aria-label'), href: a.href }; }) }));").await
}

async fn snippets(page: &Page) -> Value {
    page.eval(
        "return Object.fromEntries([...document.querySelectorAll('[data-snippet]')] \
           .map((input) => [input.dataset.snippet, input.value]));",
    )
    .await
}

/// A model's download menus: its API's base path, the name its saved files carry (as in
/// `bangbang-crane-sway.svg`), and each chart's slot with the stem of its figure file.
struct Menus<'a> {
    base: &'a str,
    model: &'a str,
    charts: &'a [(&'a str, &'a str)],
}

const DOUBLE: Menus = Menus {
    base: "",
    model: "double-integrator",
    charts: &[
        ("phase", "phase"),
        ("state", "motion"),
        ("control", "control"),
    ],
};

const JERK: Menus = Menus {
    base: "/jerk",
    model: "jerk",
    charts: &[
        ("acceleration", "acceleration"),
        ("jerk", "control"),
        ("position", "motion"),
        ("velocity", "motion"),
        ("phase", "phase"),
        ("compare", "compare"),
    ],
};

/// The case `query` (a query string) as the links carry it: each name with its text.
fn parameters(query: &str) -> Value {
    query
        .split('&')
        .map(|pair| {
            let (name, value) = pair.split_once('=').expect("name=value");
            (name.to_owned(), json!(value))
        })
        .collect::<serde_json::Map<_, _>>()
        .into()
}

/// Checks every menu of `expected` against the case `query` (see [`parameters`]).
fn assert_menus(menus: &Value, expected: &Menus<'_>, query: &Value) {
    let Menus {
        base,
        model,
        charts: expected,
    } = expected;
    let menus = menus.as_array().expect("a list of menus");
    assert_eq!(
        menus.len(),
        expected.len(),
        "one menu for each chart with a figure: {menus:#?}"
    );
    for (slot, chart) in expected.iter() {
        let menu = menus
            .iter()
            .find(|menu| menu["slot"] == json!(slot))
            .unwrap_or_else(|| panic!("no download menu for {slot}: {menus:#?}"));
        assert!(
            menu["summary"]
                .as_str()
                .is_some_and(|text| text.starts_with("Download")),
            "{slot}: no Download button: {menu}"
        );
        let links = menu["links"].as_array().expect("links");
        let formats: Vec<&str> = links.iter().filter_map(|l| l["format"].as_str()).collect();
        assert_eq!(formats, ["svg", "png", "csv"], "{slot}: {menu}");
        for link in links {
            let format = link["format"].as_str().unwrap_or_default();
            let (path, mut want) = if format == "csv" {
                (format!("{base}/trajectory"), query.clone())
            } else {
                (format!("{base}/figure/{chart}.{format}"), query.clone())
            };
            if format == "csv" {
                want["format"] = json!("csv");
            }
            assert_eq!(link["origin"], json!(true), "{slot} {format}: {link}");
            assert_eq!(link["path"], json!(path), "{slot} {format}: {link}");
            assert_eq!(link["query"], want, "{slot} {format}: {link}");
            let saved = if format == "csv" {
                format!("bangbang-{model}-trajectory.csv")
            } else {
                format!("bangbang-{model}-{chart}.{format}")
            };
            assert_eq!(
                link["download"],
                json!(saved),
                "{slot} {format}: the download attribute"
            );
            let name = link["name"].as_str().unwrap_or_default();
            assert!(
                name.starts_with(&format.to_uppercase()),
                "{slot} {format}: the accessible name {name:?} should start with the visible text"
            );
        }
    }
}

/// Fetches each link from the page, one after the other as a reader clicks them (PNGs asked all
/// at once may meet the renderer's bound and a 503), and checks the status, the content type and the first bytes.
async fn assert_links_answer(page: &Page, menus: &Value) {
    let mut hrefs: Vec<(String, String, String)> = Vec::new();
    for menu in menus.as_array().into_iter().flatten() {
        for link in menu["links"].as_array().into_iter().flatten() {
            let pair = (
                link["format"].as_str().unwrap_or_default().to_owned(),
                link["href"].as_str().unwrap_or_default().to_owned(),
                link["download"].as_str().unwrap_or_default().to_owned(),
            );
            if !hrefs.contains(&pair) {
                hrefs.push(pair);
            }
        }
    }
    let answers = page.execute_async(
        "const done = arguments[arguments.length - 1]; \
         (async () => { const answers = []; \
           for (const [format, href, download] of arguments[0]) { \
             const answer = await fetch(href); \
             const bytes = new Uint8Array(await answer.arrayBuffer()).slice(0, 64); \
             answers.push({ format, href, download, status: answer.status, type: answer.headers.get('content-type'), \
                            disposition: answer.headers.get('content-disposition'), \
                            head: String.fromCharCode(...bytes) }); } \
           return answers; })().then(done, (error) => done([{ error: String(error) }]));",
        vec![json!(hrefs)],
    )
    .await;
    let answers = answers.as_array().expect("the answers");
    assert_eq!(answers.len(), hrefs.len(), "{answers:#?}");
    for answer in answers {
        let format = answer["format"].as_str().unwrap_or_default();
        let kind = answer["type"].as_str().unwrap_or_default();
        let head = answer["head"].as_str().unwrap_or_default();
        assert_eq!(answer["status"], json!(200), "{answer}");
        // The server's name for the file is the page's: a browser saves it under the former.
        let download = answer["download"].as_str().unwrap_or_default();
        assert_eq!(
            answer["disposition"],
            json!(format!("inline; filename=\"{download}\"")),
            "{answer}"
        );
        match format {
            "svg" => {
                assert!(kind.starts_with("image/svg+xml"), "{answer}");
                assert!(
                    head.contains("<svg") || head.starts_with("<?xml"),
                    "{answer}"
                );
            }
            "png" => {
                assert!(kind.starts_with("image/png"), "{answer}");
                assert!(head.starts_with("\u{89}PNG"), "{answer}");
            }
            "csv" => {
                assert!(kind.starts_with("text/csv"), "{answer}");
                assert!(head.starts_with('t'), "a header row first: {answer}");
            }
            other => panic!("unexpected format {other}: {answer}"),
        }
    }
}

/// The snippets embed the phase figure's SVG address for `query`.
async fn assert_snippets(page: &Page, base: &str, query: &str) {
    let url = page.url(&format!("{base}/figure/phase.svg?{query}"));
    let snippets = snippets(page).await;
    let markdown = snippets["markdown"].as_str().unwrap_or_default();
    assert!(
        markdown.starts_with("![") && markdown.ends_with(&format!("]({url})")),
        "Markdown {markdown:?} should embed {url}"
    );
    let html = snippets["html"].as_str().unwrap_or_default();
    let escaped = url.replace('&', "&amp;");
    assert!(
        html.starts_with("<img ")
            && html.contains(&format!("src=\"{escaped}\""))
            && html.contains("alt=\""),
        "HTML {html:?} should embed {escaped}"
    );
    let jupyter = snippets["jupyter"].as_str().unwrap_or_default();
    assert_eq!(jupyter, format!("IPython.display.SVG(url=\"{url}\")"));
}

/// Waits until the first chart's SVG link is `expected`'s and carries every parameter of
/// `query` (the page has drawn the case, or followed a change to it).
async fn wait_for_links(page: &Page, expected: &Menus<'_>, query: &str) {
    let (slot, stem) = expected.charts[0];
    let path = format!("{}/figure/{stem}.svg", expected.base);
    page.wait_for(
        &format!("the links to carry {query}"),
        &format!(
            "((link) => !!link?.href && ((url) => url.pathname === '{path}' \
               && [...new URLSearchParams('{query}')].every(([name, value]) => url.searchParams.get(name) === value)) \
               (new URL(link.href)))(document.querySelector('[data-downloads=\"{slot}\"] a[data-format=\"svg\"]'))"
        ),
    )
    .await;
}

/// Once the links carry the case `query` ([`wait_for_links`]), every menu offers `expected` for
/// it and the share snippets embed it; returns the menus found.
async fn assert_links_follow(page: &Page, expected: &Menus<'_>, query: &str) -> Value {
    wait_for_links(page, expected, query).await;
    let found = menus(page).await;
    assert_menus(&found, expected, &parameters(query));
    assert_snippets(page, expected.base, query).await;
    found
}

#[test]
fn every_chart_offers_its_figure_and_the_trajectory_for_the_case_on_screen() {
    with_page(|page| async move {
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        let first = assert_links_follow(&page, &DOUBLE, "x0=8&v0=2&u_max=3").await;
        assert_links_answer(&page, &first).await;

        // A slider moves the links along.
        slide(&page, "v0", -1.0).await;
        assert_links_follow(&page, &DOUBLE, "x0=8&v0=-1&u_max=3").await;

        // So does a typed box.
        let field = find(&page, "#u_max-number").await;
        field.clear().await.expect("clear");
        field
            .send_keys("2.5\u{E007}")
            .await
            .expect("type and Enter");
        let last = assert_links_follow(&page, &DOUBLE, "x0=8&v0=-1&u_max=2.5").await;
        assert_links_answer(&page, &last).await;
    });
}

#[test]
fn the_jerk_models_charts_offer_their_figures_for_the_move_on_screen() {
    with_page(|page| async move {
        goto(&page, "/?model=jerk&x0=8&v0=0&j_max=3").await;
        assert_links_follow(&page, &JERK, "x0=8&v0=0&j_max=3").await;

        page.eval(
            "const box = document.getElementById('jerk-x0'); box.value = '6'; \
             box.dispatchEvent(new Event('input', { bubbles: true }));",
        )
        .await;
        let last = assert_links_follow(&page, &JERK, "x0=6&v0=0&j_max=3").await;
        assert_links_answer(&page, &last).await;
    });
}

#[test]
fn the_oscillators_and_the_cranes_charts_offer_their_figures_for_the_case_on_screen() {
    with_page(|page| async move {
        for (model, query, charts) in [
            (
                "oscillator",
                "x0=5&v0=1&omega=1&u_max=1",
                ["phase", "motion", "control"],
            ),
            (
                "crane",
                "x_target=10&a_max=1&length=5",
                ["sway", "position", "control"],
            ),
        ] {
            goto(&page, &format!("/?model={model}&{query}")).await;
            let base = format!("/{model}");
            let charts: Vec<(&str, &str)> = charts.iter().map(|chart| (*chart, *chart)).collect();
            let expected = Menus {
                base: &base,
                model,
                charts: &charts,
            };
            wait_for_links(&page, &expected, query).await;
            let found = menus(&page).await;
            assert_menus(&found, &expected, &parameters(query));
            assert_links_answer(&page, &found).await;
        }
    });
}

/// The phase plane's top (in the document, since focusing the button may scroll it into view)
/// and the menu's state, read in the page.
async fn phase_menu_state(page: &Page) -> Value {
    page.eval("const details = document.querySelector('[data-downloads=\"phase\"] details'); \
         const link = details.querySelector('a'); \
         const box = (e) => { const r = e.getBoundingClientRect(); return { top: r.top + window.scrollY, width: r.width, height: r.height }; }; \
         return { open: details.open, plane: box(document.querySelector('canvas[data-chart=\"phase\"]')), \
                  legend: box(document.querySelector('.legend-phase')), summary: box(details.querySelector('summary')), \
                  link: details.open ? box(link) : null, focused: document.activeElement === details.querySelector('summary') };").await
}

#[test]
fn a_menu_opens_from_the_keyboard_moves_nothing_and_is_big_enough_to_tap_on_a_phone() {
    with_page(|page| async move {
        for (device, width, height, mobile) in
            [("laptop", 1366, 768, false), ("phone", 390, 844, true)]
        {
            crate::axe::set_viewport(&page, width, height, mobile).await;
            crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3").await;
            save_screenshot(&page, &format!("downloads-{device}-light.png")).await;
            let closed = phase_menu_state(&page).await;
            let summary = find(&page, "[data-downloads=\"phase\"] summary").await;
            page.execute("arguments[0].focus();", vec![json!(summary)])
                .await;
            summary.send_keys("\u{E007}").await.expect("Enter");
            page.wait_for(
                "the menu to open",
                "document.querySelector('[data-downloads=\"phase\"] details').open",
            )
            .await;
            let opened = phase_menu_state(&page).await;
            assert_eq!(
                opened["plane"], closed["plane"],
                "{device}: the phase plane moved"
            );
            assert_eq!(
                opened["legend"], closed["legend"],
                "{device}: the legend moved"
            );
            if device == "phone" {
                for part in ["summary", "link"] {
                    for side in ["width", "height"] {
                        let size = opened[part][side].as_f64().unwrap_or(0.0);
                        assert!(size >= 44.0, "{device}: the {part}'s {side} is {size} px");
                    }
                }
            }
            page.eval("document.querySelector('[data-downloads=\"phase\"]').scrollIntoView({ block: 'center' });").await;
            save_screenshot(&page, &format!("downloads-{device}-menu-open-light.png")).await;
            summary.send_keys("\u{E00C}").await.expect("Escape");
            let shut = phase_menu_state(&page).await;
            assert_eq!(
                shut["open"],
                json!(false),
                "{device}: Escape leaves it open"
            );
            assert_eq!(
                shut["focused"],
                json!(true),
                "{device}: the focus left the button"
            );
        }
    });
}

#[test]
fn a_menu_near_the_bottom_of_the_window_opens_upward_with_every_link_in_view() {
    with_page(|page| async move {
        crate::axe::set_viewport(&page, 1366, 768, false).await;
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        // The phase plane's button at the bottom edge, as a laptop's first screen shows it.
        page.eval("document.querySelector('[data-downloads=\"phase\"] summary').scrollIntoView({ block: 'end' });").await;
        let summary = find(&page, "[data-downloads=\"phase\"] summary").await;
        summary.click().await.expect("a click");
        // Open, and placed: the menu's side is chosen on the details' toggle event, which
        // comes after `open` is set.
        page.wait_for(
            "the menu to open upward",
            "document.querySelector('[data-downloads=\"phase\"] details').open \
             && document.querySelector('[data-downloads=\"phase\"] details').classList.contains('opens-up')",
        )
        .await;
        let links = page.eval("return [...document.querySelectorAll('[data-downloads=\"phase\"] a')].map((a) => { \
               const r = a.getBoundingClientRect(); return [r.top, r.bottom, innerHeight]; });").await;
        for link in links.as_array().expect("links") {
            let (top, bottom, height) = (
                link[0].as_f64().unwrap_or(f64::NAN),
                link[1].as_f64().unwrap_or(f64::NAN),
                link[2].as_f64().unwrap_or(f64::NAN),
            );
            assert!(
                top >= 0.0 && bottom <= height,
                "a link out of view: {links}"
            );
        }
        save_screenshot(&page, "downloads-laptop-menu-upward-light.png").await;
    });
}
