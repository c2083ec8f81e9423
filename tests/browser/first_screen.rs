//! The simulator on a laptop's first screen: at 1366×768, 1280×800 and 1440×900 (device pixel
//! ratio 1), with the page at the top, the sliders, the headline numbers and the model's main
//! chart are in the viewport together, for the default start and for a permalink, in both
//! models. A mouse drag of a slider (WebDriver actions, the browser's own input) keeps the phase
//! plane in view and redraws it for each answer, one /solve per step; with the time-to-go field
//! on, each answer of a drag stays under 20 KB on the wire (Resource Timing's transferSize, with
//! the browser's own Accept-Encoding), and letting go asks the full grid.

use crate::harness::{Page, with_page};
use crate::page::{assert_no_sideways_scroll, open, open_model, text_of};
use fantoccini::actions::{InputSource, MOUSE_BUTTON_LEFT, MouseActions, PointerAction};
use serde_json::{Value, json};
use std::time::Duration;

/// The laptop screens the first screen is checked at.
pub(crate) const LAPTOPS: [(u32, u32); 3] = [(1366, 768), (1280, 800), (1440, 900)];

/// For each CSS selector, the fraction of its element's box inside the viewport (0 where the
/// element at the middle of that part is another one, which covers it), and its box.
const IN_VIEW: &str = "return Object.fromEntries(arguments[0].map((selector) => { \
       const element = document.querySelector(selector); \
       if (!element) return [selector, { fraction: 0, box: null }]; \
       const r = element.getBoundingClientRect(); \
       const box = [r.left, r.top, r.width, r.height]; \
       const top = Math.max(r.top, 0), bottom = Math.min(r.bottom, innerHeight); \
       const left = Math.max(r.left, 0), right = Math.min(r.right, innerWidth); \
       if (bottom <= top || right <= left || r.width * r.height === 0) return [selector, { fraction: 0, box }]; \
       const hit = document.elementFromPoint((left + right) / 2, (top + bottom) / 2); \
       const fraction = hit === element || element.contains(hit) ? ((bottom - top) * (right - left)) / (r.height * r.width) : 0; \
       return [selector, { fraction, box }]; }));";

async fn set_laptop(page: &Page, width: u32, height: u32) {
    crate::axe::set_viewport(page, width, height, false).await;
}

pub(crate) async fn in_view(page: &Page, selectors: &[&str]) -> Value {
    page.execute(IN_VIEW, vec![json!(selectors)]).await
}

fn fraction(seen: &Value, selector: &str) -> f64 {
    seen[selector]["fraction"].as_f64().unwrap_or(0.0)
}

/// Asserts each of `whole` fully in view and each of `mostly` at least 90 % in view.
pub(crate) fn assert_in_view(seen: &Value, whole: &[&str], mostly: &[&str], at: &str) {
    for selector in whole {
        assert!(
            fraction(seen, selector) > 0.999,
            "{at}: {selector} is not wholly in view: {}",
            seen[*selector]
        );
    }
    for selector in mostly {
        assert!(
            fraction(seen, selector) >= 0.9,
            "{at}: under 90 % of {selector} in view: {}",
            seen[*selector]
        );
    }
}

const DOUBLE_WHOLE: [&str; 5] = [
    "input[type=\"range\"][name=\"x0\"]",
    "input[type=\"range\"][name=\"v0\"]",
    "input[type=\"range\"][name=\"u_max\"]",
    "[data-result=\"t_final\"]",
    "[data-result=\"t_switch\"]",
];
const PHASE: &str = "canvas[data-chart=\"phase\"]";

#[test]
fn on_a_laptop_the_sliders_the_times_and_the_phase_plane_open_the_page_together() {
    with_page(|page| async move {
        for (width, height) in LAPTOPS {
            set_laptop(&page, width, height).await;
            for path in ["/", "/?x0=-5&v0=-1&u_max=10"] {
                open(&page, path).await;
                page.eval("window.scrollTo(0, 0);").await;
                let seen = in_view(&page, &[&DOUBLE_WHOLE[..], &[PHASE]].concat()).await;
                assert_in_view(
                    &seen,
                    &DOUBLE_WHOLE,
                    &[PHASE],
                    &format!("{width}×{height} {path}"),
                );
                if path == "/" {
                    crate::page::save_screenshot(
                        &page,
                        &format!("first-screen-{width}x{height}.png"),
                    )
                    .await;
                }
            }
        }
        // What moved down stays on the page, after the simulator.
        let order = page.eval("const after = (a, b) => Boolean(document.querySelector(a).compareDocumentPosition(document.querySelector(b)) & Node.DOCUMENT_POSITION_FOLLOWING); \
             return ['.lede[data-for=\"\"]', '#welcome', 'canvas[data-chart=\"state\"]', '#options', '[data-preset]', '#real-world', '#compare', '#theory'] \
               .map((s) => [s, Boolean(document.querySelector(s)) && after('#x0-range', s)]);").await;
        for pair in order.as_array().into_iter().flatten() {
            assert_eq!(
                pair[1],
                json!(true),
                "{pair} is not on the page after the sliders"
            );
        }
    });
}

const JERK_SLIDERS: [&str; 4] = ["x0", "v0", "a0", "j_max"];

/// Waits for the jerk model's answer to `query` to be on screen, and returns it.
async fn open_jerk(page: &Page, query: &str) -> Value {
    open_model(page, "jerk", &format!("/?model=jerk{query}")).await;
    page.wait_for(
        "the start in the address",
        "new URLSearchParams(location.search).has('x0')",
    )
    .await;
    let search = page.eval("return location.search;").await;
    let search = search
        .as_str()
        .unwrap_or_default()
        .replace("model=jerk&", "");
    page.api_json(&format!("/jerk/solve{search}")).await
}

#[test]
fn the_jerk_model_opens_on_its_sliders_its_time_its_switches_and_its_acceleration() {
    with_page(|page| async move {
        for (width, height) in LAPTOPS {
            set_laptop(&page, width, height).await;
            for query in ["", "&x0=-4&v0=1&a0=0.5&j_max=2"] {
                let solution = open_jerk(&page, query).await;
                page.eval("window.scrollTo(0, 0);").await;
                let mut whole: Vec<String> = Vec::new();
                for name in JERK_SLIDERS {
                    whole.push(format!("#jerk-{name}-range"));
                    whole.push(format!("#jerk input.number[name=\"{name}\"]"));
                }
                whole.push("#jerk [data-result=\"t_final\"]".into());
                whole.push("#jerk [data-result=\"switches\"]".into());
                let whole: Vec<&str> = whole.iter().map(String::as_str).collect();
                let acceleration = "canvas[data-chart=\"acceleration\"]";
                let seen = in_view(&page, &[&whole[..], &[acceleration]].concat()).await;
                let at = format!("{width}×{height} ?model=jerk{query}");
                assert_in_view(&seen, &whole, &[acceleration], &at);
                // Each number box is beside its slider: on the same line, to its right.
                for name in JERK_SLIDERS {
                    let slider = &seen[format!("#jerk-{name}-range")]["box"];
                    let number = &seen[format!("#jerk input.number[name=\"{name}\"]")]["box"];
                    let (sx, sy, sw, sh) = (
                        slider[0].as_f64(),
                        slider[1].as_f64(),
                        slider[2].as_f64(),
                        slider[3].as_f64(),
                    );
                    let (nx, ny, nh) = (number[0].as_f64(), number[1].as_f64(), number[3].as_f64());
                    let (Some(sx), Some(sy), Some(sw), Some(sh), Some(nx), Some(ny), Some(nh)) =
                        (sx, sy, sw, sh, nx, ny, nh)
                    else {
                        panic!("{at}: no boxes for {name}: {slider} {number}");
                    };
                    assert!(
                        nx >= sx + sw - 1.0,
                        "{at}: the {name} box is not right of its slider"
                    );
                    assert!(
                        (sy + sh / 2.0 - (ny + nh / 2.0)).abs() < sh.max(nh) / 2.0,
                        "{at}: the {name} box is not beside its slider"
                    );
                }
                let switches = text_of(&page, "#jerk [data-result=\"switches\"]").await;
                assert_eq!(switches, json!(solution["switches"].to_string()), "{at}");
                if query.is_empty() {
                    crate::page::save_screenshot(
                        &page,
                        &format!("first-screen-jerk-{width}x{height}.png"),
                    )
                    .await;
                }
            }
        }
        // A slider writes its box, and the answer follows: j_max 6 is /jerk/solve's j_max 6.
        page.eval(
            "const slider = document.querySelector('#jerk-j_max-range'); slider.value = '6'; \
             slider.dispatchEvent(new Event('input', { bubbles: true }));",
        )
        .await;
        let solution = page.api_json("/jerk/solve?x0=-4&v0=1&a0=0.5&j_max=6").await;
        let expected = crate::page::expected_result(&solution, "t_final");
        page.wait_for(
            "the answer for j_max 6",
            &format!(
                "document.querySelector('#jerk input.number[name=\"j_max\"]').value === '6' \
                 && document.querySelector('#jerk [data-result=\"t_final\"]').textContent === {}",
                json!(expected)
            ),
        )
        .await;
    });
}

/// The slider's thumb for `value`, in viewport pixels (the thumb's travel is the track less
/// its own width, about 16 px in Chromium).
async fn thumb_at(page: &Page, name: &str, value: f64) -> (f64, f64) {
    let at = page.execute(
        "const slider = document.querySelector(`input[type=\"range\"][name=\"${arguments[0]}\"]`); \
         const r = slider.getBoundingClientRect(); \
         const f = (arguments[1] - Number(slider.min)) / (Number(slider.max) - Number(slider.min)); \
         return [r.left + 8 + f * (r.width - 16), r.top + r.height / 2];",
        vec![json!(name), json!(value)],
    )
    .await;
    (at[0].as_f64().unwrap_or(0.0), at[1].as_f64().unwrap_or(0.0))
}

fn move_to(x: f64, y: f64) -> PointerAction {
    PointerAction::MoveTo {
        duration: Some(Duration::from_millis(30)),
        x: x.round(),
        y: y.round(),
    }
}

/// The page's live /solve requests (the ones that ask for the curve) so far.
async fn live_solves(page: &Page) -> usize {
    let count = page.eval("return performance.getEntriesByType('resource') \
           .filter((e) => new URL(e.name).pathname === '/solve' && new URL(e.name).searchParams.has('curve')).length;").await;
    count.as_u64().unwrap_or(0) as usize
}

/// The /field answers so far: [query, transferSize in bytes].
async fn field_answers(page: &Page) -> Vec<(String, f64)> {
    let value = page.eval("return performance.getEntriesByType('resource').filter((e) => new URL(e.name).pathname === '/field') \
           .map((e) => [new URL(e.name).search, e.transferSize]);").await;
    serde_json::from_value(value).expect("the /field answers")
}

/// What the page records while a slider is dragged: for each repaint, the headline time shown,
/// the fraction of the phase plane in view and a fingerprint of its pixels; and the slider's
/// input events.
const RECORD: &str = "const name = arguments[0]; \
     const canvas = document.querySelector('canvas[data-chart=\"phase\"]'); \
     const slider = document.querySelector(`input[type=\"range\"][name=\"${name}\"]`); \
     window.dragRecord = { repaints: [], inputs: [] }; \
     const inView = () => { const r = canvas.getBoundingClientRect(); \
       const h = Math.max(0, Math.min(r.bottom, innerHeight) - Math.max(r.top, 0)); \
       const w = Math.max(0, Math.min(r.right, innerWidth) - Math.max(r.left, 0)); \
       return (h * w) / (r.width * r.height); }; \
     const hash = () => { const url = canvas.toDataURL(); let k = 0x811c9dc5; \
       for (let i = 0; i < url.length; i += 7) { k ^= url.charCodeAt(i); k = Math.imul(k, 0x01000193) >>> 0; } return k; }; \
     slider.addEventListener('input', () => window.dragRecord.inputs.push(slider.value)); \
     window.dragObserver?.disconnect(); \
     window.dragObserver = new MutationObserver(() => window.dragRecord.repaints.push({ \
       t_final: document.querySelector('[data-result=\"t_final\"]').textContent, phase: inView(), hash: hash() })); \
     window.dragObserver.observe(document.documentElement, { attributes: true, attributeFilter: ['data-render-count'] });";

/// Drags the slider `name` with the mouse, in one gesture, from the thumb at `from` through each
/// of `to` (a pause at each), and lets go. Checks that the phase plane stayed at least 90 % in
/// view at every repaint, that each new answer was drawn on it, and that the drag cost one
/// small /solve per slider move at most. Returns the values the slider went through.
async fn drag_slider(page: &Page, name: &str, from: f64, to: &[f64]) -> Vec<String> {
    page.execute(RECORD, vec![json!(name)]).await;
    let solves_before = live_solves(page).await;
    let (x, y) = thumb_at(page, name, from).await;
    let mut gesture =
        MouseActions::new("mouse".into())
            .then(move_to(x, y))
            .then(PointerAction::Down {
                button: MOUSE_BUTTON_LEFT,
            });
    for &value in to {
        let (x, _) = thumb_at(page, name, value).await;
        gesture = gesture.then(move_to(x, y)).then(PointerAction::Pause {
            duration: Duration::from_millis(400),
        });
    }
    gesture = gesture.then(PointerAction::Up {
        button: MOUSE_BUTTON_LEFT,
    });
    page.client
        .perform_actions(gesture)
        .await
        .expect("a mouse drag of the slider");
    page.client
        .release_actions()
        .await
        .expect("the mouse let go");
    // The last answer is in.
    let last = slider_value(page, name).await;
    page.wait_for(
        "the drag's last answer",
        &format!(
            "window.dragRecord.repaints.length > 0 && performance.getEntriesByType('resource').some((e) => \
               new URL(e.name).pathname === '/solve' && new URL(e.name).searchParams.get('{name}') === {})",
            json!(last)
        ),
    )
    .await;
    tokio::time::sleep(Duration::from_millis(300)).await;
    let record = page
        .eval("window.dragObserver.disconnect(); return window.dragRecord;")
        .await;
    let repaints = record["repaints"].as_array().cloned().unwrap_or_default();
    let inputs: Vec<String> = serde_json::from_value(record["inputs"].clone()).unwrap_or_default();
    for repaint in &repaints {
        assert!(
            repaint["phase"].as_f64() >= Some(0.9),
            "dragging {name}: under 90 % of the phase plane in view at a repaint: {repaint}"
        );
    }
    // Each answer (a new headline time) comes with a phase plane unlike the last answer's.
    let mut answers: Vec<(String, Vec<u64>)> = Vec::new();
    for repaint in &repaints {
        let t_final = repaint["t_final"].as_str().unwrap_or_default().to_owned();
        let hash = repaint["hash"].as_u64().unwrap_or(0);
        match answers.last_mut() {
            Some((shown, hashes)) if *shown == t_final => hashes.push(hash),
            _ => answers.push((t_final, vec![hash])),
        }
    }
    for pair in answers.windows(2) {
        let (before, after) = (&pair[0], &pair[1]);
        assert!(
            after.1.iter().any(|hash| !before.1.contains(hash)),
            "dragging {name}: the answer {} was not drawn on the phase plane",
            after.0
        );
    }
    let solves = live_solves(page).await - solves_before;
    let moves = inputs
        .iter()
        .collect::<std::collections::BTreeSet<_>>()
        .len();
    assert!(
        solves >= 2 && solves <= moves,
        "dragging {name}: {solves} /solve for {moves} slider values ({inputs:?})"
    );
    let sizes = page.execute(
        "return performance.getEntriesByType('resource').filter((e) => new URL(e.name).pathname === '/solve' \
           && new URL(e.name).searchParams.has('curve')).slice(-arguments[0]).map((e) => e.transferSize);",
        vec![json!(solves)],
    )
    .await;
    for size in sizes.as_array().into_iter().flatten() {
        assert!(
            size.as_f64() < Some(8_000.0),
            "dragging {name}: a /solve of {size} bytes"
        );
    }
    assert!(
        answers.len() >= 3,
        "dragging {name}: the answers drawn were {:?}",
        answers.iter().map(|a| &a.0).collect::<Vec<_>>()
    );
    inputs
}

/// The value of the slider `name` as the page sends it.
async fn slider_value(page: &Page, name: &str) -> String {
    let value = page.execute(
        "return document.querySelector(`input[type=\"range\"][name=\"${arguments[0]}\"]`).value;",
        vec![json!(name)],
    )
    .await;
    value.as_str().unwrap_or_default().to_owned()
}

#[test]
fn a_mouse_drag_of_each_slider_keeps_the_phase_plane_in_view_and_redraws_it_for_each_answer() {
    with_page(|page| async move {
        set_laptop(&page, 1366, 768).await;
        crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3").await;
        for (name, from, to) in [
            ("x0", 8.0, [6.5, 5.0, 3.5, 2.0]),
            ("v0", 2.0, [1.0, 0.0, -1.0, -2.0]),
            ("u_max", 3.0, [8.0, 14.0, 20.0, 26.0]),
        ] {
            drag_slider(&page, name, from, &to).await;
        }
    });
}

#[test]
fn with_the_field_on_each_answer_of_a_drag_stays_under_20_kb_and_letting_go_asks_the_full_grid() {
    with_page(|page| async move {
        set_laptop(&page, 1366, 768).await;
        crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3&field=1").await;
        page.wait_for(
            "the field",
            "document.querySelector('[data-field-top]').textContent.endsWith(' s')",
        )
        .await;
        let released = field_answers(&page).await;
        assert_eq!(released.len(), 1, "{released:?}");
        assert!(
            released[0].0.contains("nx=101") && released[0].0.contains("nv=101"),
            "{released:?}"
        );

        drag_slider(&page, "u_max", 3.0, &[6.0, 9.0, 12.0, 15.0]).await;
        let last = slider_value(&page, "u_max").await;
        page.wait_for(
            "the full grid of the last u_max",
            &format!(
                "performance.getEntriesByType('resource').some((e) => e.name.includes('/field') \
                   && new URL(e.name).searchParams.get('u_max') === {} && e.name.includes('nx=101'))",
                json!(last)
            ),
        )
        .await;
        let answers = field_answers(&page).await;
        let during: Vec<&(String, f64)> = answers[1..]
            .iter()
            .filter(|(query, _)| !query.contains("nx=101"))
            .collect();
        assert!(
            during.len() >= 2,
            "coarse fields while dragging: {answers:?}"
        );
        for (query, bytes) in &during {
            assert!(
                *bytes > 0.0 && *bytes <= 20_000.0,
                "{bytes} bytes on the wire for {query}"
            );
        }
        // What a full grid costs, measured the same way, so the bound above is not vacuous.
        let full = answers
            .iter()
            .rev()
            .find(|(query, _)| query.contains("nx=101"))
            .expect("a full grid");
        assert!(
            full.1 > 20_000.0,
            "the full grid is {} bytes: {full:?}",
            full.1
        );
        eprintln!(
            "field on the wire: while dragging {:?} bytes; released {} bytes",
            during.iter().map(|(_, b)| *b).collect::<Vec<_>>(),
            full.1
        );
    });
}

/// A model, its sliders, the addresses to open (after `?model=…`) and its main pictures.
type ModelCase = (
    &'static str,
    &'static [&'static str],
    &'static [&'static str],
    &'static [&'static str],
);

/// The oscillator and the crane on a laptop: each slider and its box, the time, and the main
/// picture (and for the oscillator its two time charts) in view together, with no sideways
/// scroll on a phone.
#[test]
fn the_oscillator_and_the_crane_open_on_their_sliders_their_time_and_their_main_picture() {
    let cases: [ModelCase; 2] = [
        (
            "oscillator",
            &["x0", "v0", "omega", "u_max"],
            &["", "&x0=-12&v0=3&omega=2&u_max=4"],
            &[
                "canvas[data-chart=\"phase\"]",
                "canvas[data-chart=\"motion\"]",
                "canvas[data-chart=\"control\"]",
            ],
        ),
        (
            "crane",
            &["x_target", "a_max", "length"],
            &["", "&x_target=-20&a_max=2&length=20&move=bang_bang"],
            &[
                "canvas[data-chart=\"drawing\"]",
                "canvas[data-chart=\"sway\"]",
            ],
        ),
    ];
    with_page(move |page| async move {
        for (model, sliders, queries, pictures) in cases {
            for (width, height) in LAPTOPS {
                set_laptop(&page, width, height).await;
                for query in queries {
                    open_model(&page, model, &format!("/?model={model}{query}")).await;
                    page.eval("window.scrollTo(0, 0);").await;
                    let mut whole: Vec<String> = Vec::new();
                    for name in sliders {
                        whole.push(format!("input[type=\"range\"][name=\"{name}\"]"));
                        whole.push(format!("input.number[name=\"{name}\"]"));
                    }
                    whole.push(format!("#{model} [data-result=\"t_final\"]"));
                    let whole: Vec<&str> = whole.iter().map(String::as_str).collect();
                    let seen = in_view(&page, &[&whole[..], pictures].concat()).await;
                    let at = format!("{width}×{height} ?model={model}{query}");
                    assert_in_view(&seen, &whole, pictures, &at);
                    if query.is_empty() {
                        crate::page::save_screenshot(
                            &page,
                            &format!("first-screen-{model}-{width}x{height}.png"),
                        )
                        .await;
                    }
                }
            }
            crate::axe::set_viewport(&page, 390, 844, true).await;
            open_model(&page, model, &format!("/?model={model}")).await;
            assert_no_sideways_scroll(&page, &format!("{model} on a phone")).await;
            crate::page::save_screenshot(&page, &format!("first-screen-{model}-phone.png")).await;
        }
    });
}
