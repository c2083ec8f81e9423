//! Reading and driving the bangbang page: waiting for conditions (never fixed sleeps), reading
//! the results, fingerprinting the charts, and the page's formatting rule for numbers.

use crate::harness::Page;
use serde_json::{Value, json};
use std::time::{Duration, Instant};

const WAIT_TIMEOUT: Duration = Duration::from_secs(20);
pub const RESULT_KEYS: [&str; 8] = [
    "t_final",
    "t_switch",
    "first_control",
    "second_control",
    "v_switch",
    "x_switch",
    "u_max",
    "switches",
];
pub const CHARTS: [&str; 3] = ["phase", "state", "control"];

/// The page's rule: three decimals, U+2212 for minus, no sign on a value that rounds to zero.
pub fn fixed3(value: f64) -> String {
    let text = format!("{value:.3}");
    let text = if text == "-0.000" {
        "0.000".to_owned()
    } else {
        text
    };
    text.replace('-', "\u{2212}")
}

/// What the page should show in `[data-result=key]` for a /solve answer.
pub fn expected_result(solution: &Value, key: &str) -> String {
    let number = |name: &str| solution[name].as_f64();
    let unit = match key {
        "t_final" | "t_switch" => "s",
        "first_control" | "second_control" | "u_max" => "m/s²",
        "v_switch" => "m/s",
        "x_switch" => "m",
        _ => "",
    };
    // Controls carry an explicit sign, as in the legends: "+3.000 m/s²".
    let signed = |v: f64| {
        let plus = if v > 0.0 { "+" } else { "" };
        format!("{plus}{} {unit}", fixed3(v))
    };
    match key {
        "switches" => solution["switches"].to_string(),
        "first_control" => number(key).map_or_else(|| "none".to_owned(), signed),
        "second_control" => number(key).map_or_else(|| "no switch".to_owned(), signed),
        _ => number(key).map_or_else(
            || "no switch".to_owned(),
            |v| format!("{} {unit}", fixed3(v)),
        ),
    }
}

/// The double integrator's answer from `/solve`, asked outside the browser.
pub async fn solve(page: &Page, x0: &str, v0: &str, u_max: &str) -> Value {
    page.api_json(&format!("/solve?x0={x0}&v0={v0}&u_max={u_max}"))
        .await
}

/// Waits until the page shows `/solve`'s answer for (x0, v0, u_max) ([`wait_for_results_of`]);
/// returns that answer.
pub async fn shows_solve(page: &Page, x0: &str, v0: &str, u_max: &str) -> Value {
    let solution = solve(page, x0, v0, u_max).await;
    wait_for_results_of(page, &solution).await;
    solution
}

/// Asserts that the console has logged no error since its log was last read: chromedriver's
/// SEVERE entries, which include script errors, CSP violations and failed loads.
pub async fn assert_no_console_errors(page: &Page) {
    let log = page.browser_log().await;
    let errors: Vec<&Value> = log
        .iter()
        .filter(|entry| entry["level"] == json!("SEVERE"))
        .collect();
    if !errors.is_empty() {
        let at = page.client.current_url().await.map(String::from);
        panic!("console errors (the window at {at:?}): {errors:#?}");
    }
}

/// Asserts that every request the page has made, its own load included, went to its origin.
pub async fn assert_same_origin(page: &Page) {
    let origins = page.eval("return performance.getEntriesByType('resource').concat(performance.getEntriesByType('navigation')) \
           .map((entry) => new URL(entry.name).origin);").await;
    let origins: Vec<String> = serde_json::from_value(origins).expect("origins");
    assert!(!origins.is_empty(), "the page timed no request");
    for origin in &origins {
        assert_eq!(origin, &page.base, "a request left the page's origin");
    }
}

/// Asserts that a page has stayed clean: no console error ([`assert_no_console_errors`]) and
/// no request beyond its origin ([`assert_same_origin`]).
pub async fn assert_clean(page: &Page) {
    assert_no_console_errors(page).await;
    assert_same_origin(page).await;
}

impl Page {
    /// Runs `script` in the page with `args` (`arguments[0]`, …) and returns what it returns.
    pub async fn execute(&self, script: &str, args: Vec<Value>) -> Value {
        self.client
            .execute(script, args)
            .await
            .unwrap_or_else(|error| panic!("script failed: {error}\n{script}"))
    }

    /// [`Page::execute`] with no arguments.
    pub async fn eval(&self, script: &str) -> Value {
        self.execute(script, vec![]).await
    }

    /// Runs `script` in the page until it calls its last argument, and returns what it passed.
    pub async fn execute_async(&self, script: &str, args: Vec<Value>) -> Value {
        self.client
            .execute_async(script, args)
            .await
            .unwrap_or_else(|error| panic!("async script failed: {error}\n{script}"))
    }

    /// Polls the JavaScript expression `condition` until it is truthy; `what` names it in the
    /// message of a timeout.
    pub async fn wait_for(&self, what: &str, condition: &str) {
        let script = format!("return Boolean({condition});");
        let started = Instant::now();
        loop {
            if self.eval(&script).await == json!(true) {
                return;
            }
            assert!(
                started.elapsed() < WAIT_TIMEOUT,
                "timed out waiting for {what} ({condition})"
            );
            tokio::time::sleep(Duration::from_millis(40)).await;
        }
    }
}

pub async fn render_count(page: &Page) -> u64 {
    page.eval("return Number(document.documentElement.dataset.renderCount || 0);")
        .await
        .as_u64()
        .unwrap_or(0)
}

/// Loads `path` (of the application) and does not wait for anything on it.
pub async fn goto(page: &Page, path: &str) {
    page.client
        .goto(&page.url(path))
        .await
        .unwrap_or_else(|error| panic!("cannot load {path}: {error}"));
}

/// Loads `path`, a page of `model` (`?model=…`, other than the double integrator), and waits
/// until its first answer is drawn and its time shown.
pub async fn open_model(page: &Page, model: &str, path: &str) {
    goto(page, path).await;
    page.wait_for(
        &format!("the {model}'s first answer"),
        &format!(
            "document.documentElement.dataset.model === '{model}' \
             && Number(document.documentElement.dataset.renderCount || 0) > 0 \
             && document.querySelector('#{model} [data-result=\"t_final\"]')?.textContent.endsWith(' s')"
        ),
    )
    .await;
}

/// Opens the model's page at `query` ([`open_model`]) and returns the API's answer to the same
/// query (`/{model}/solve`), what the page is read against.
pub async fn open_model_answer(page: &Page, model: &str, query: &str) -> Value {
    open_model(page, model, &format!("/?model={model}&{query}")).await;
    page.api_json(&format!("/{model}/solve?{query}")).await
}

/// The text of the element that `selector` (CSS) finds; the script fails when it finds none.
pub async fn text_of(page: &Page, selector: &str) -> String {
    page.execute(
        "return document.querySelector(arguments[0]).textContent;",
        vec![json!(selector)],
    )
    .await
    .as_str()
    .unwrap_or_default()
    .to_owned()
}

/// Asserts that the page's "How to use this page" is its model's own: it says `says`, and not
/// the double integrator's "Drag x0".
pub async fn assert_own_how_to(page: &Page, says: &str) {
    let how_to = text_of(page, "#how-to .steps").await;
    assert!(
        how_to.contains(says) && !how_to.contains("Drag x0"),
        "{how_to}"
    );
}

/// Waits until the element that `selector` (CSS) finds reads `text`, exactly.
pub async fn wait_for_text(page: &Page, selector: &str, text: &str) {
    page.wait_for(
        &format!("{selector} to read {text:?}"),
        &format!(
            "document.querySelector({})?.textContent === {}",
            json!(selector),
            json!(text)
        ),
    )
    .await;
}

/// How many requests the page has made (in its resource timing) to `path`, any query.
pub async fn requests_to(page: &Page, path: &str) -> usize {
    page.execute(
        "return performance.getEntriesByType('resource').filter((e) => new URL(e.name).pathname === arguments[0]).length;",
        vec![json!(path)],
    )
    .await
    .as_u64()
    .unwrap_or(0) as usize
}

/// Waits until the page's address holds each `(name, value)` of `params` in its query.
pub async fn wait_for_address(page: &Page, params: &[(&str, &str)]) {
    let expected = json!(params);
    page.wait_for(
        &format!("the address to hold {expected}"),
        &format!(
            "{expected}.every(([name, value]) => new URLSearchParams(location.search).get(name) === value)"
        ),
    )
    .await;
}

/// The element that `selector` (CSS) finds.
pub async fn find(page: &Page, selector: &str) -> fantoccini::elements::Element {
    page.client
        .find(fantoccini::Locator::Css(selector))
        .await
        .unwrap_or_else(|error| panic!("no {selector}: {error}"))
}

/// Clears the box that `selector` finds and types `text` into it, key by key as a user does;
/// returns the box.
pub async fn retype(page: &Page, selector: &str, text: &str) -> fantoccini::elements::Element {
    let field = find(page, selector).await;
    field.clear().await.expect("clear the box");
    field
        .send_keys(text)
        .await
        .unwrap_or_else(|error| panic!("type {text:?} into {selector}: {error}"));
    field
}

/// Clicks the element that `selector` (CSS) finds.
pub async fn click(page: &Page, selector: &str) {
    find(page, selector)
        .await
        .click()
        .await
        .unwrap_or_else(|error| panic!("cannot click {selector}: {error}"));
}

/// Emulates the CSS media feature `name` (such as `prefers-color-scheme`) as `value`.
pub async fn emulate_media(page: &Page, name: &str, value: &str) {
    page.cdp(
        "Emulation.setEmulatedMedia",
        json!({ "features": [{ "name": name, "value": value }] }),
    )
    .await;
}

/// Asserts that the page does not scroll sideways; `at` says where, for the message.
pub async fn assert_no_sideways_scroll(page: &Page, at: &str) {
    let overflow = page
        .eval("return document.documentElement.scrollWidth - window.innerWidth;")
        .await;
    assert!(
        overflow.as_f64() <= Some(0.0),
        "{at}: sideways scroll {overflow}"
    );
}

/// Loads `path` and waits until the charts have drawn an answer.
pub async fn open(page: &Page, path: &str) {
    goto(page, path).await;
    page.wait_for(
        "the first answer",
        "Number(document.documentElement.dataset.renderCount || 0) > 0 \
         && document.querySelector('[data-result=\"t_final\"]').textContent.endsWith(' s')",
    )
    .await;
    // On the main page, what it asks once idle (the welcome's batch, the worked examples) has been
    // answered, so that a test counting requests from here counts only its own.
    page.wait_for(
        "the welcome and the examples",
        "!document.querySelector('#welcome') \
         || (document.documentElement.dataset.examples && document.querySelector('#welcome').dataset.state)",
    )
    .await;
}

/// Opens the double integrator's page at `query` ([`open`]) and waits until every result reads
/// as the API's answer to it says ([`wait_for_results_of`]); returns that answer.
pub async fn open_answered(page: &Page, query: &str) -> Value {
    open(page, &format!("/?{query}")).await;
    let solution = page.api_json(&format!("/solve?{query}")).await;
    wait_for_results_of(page, &solution).await;
    solution
}

/// The text of the result `key` (its `data-result`).
pub async fn result(page: &Page, key: &str) -> String {
    text_of(page, &format!("[data-result=\"{key}\"]")).await
}

/// Waits until every result on the page reads as `solution` says it should.
pub async fn wait_for_results_of(page: &Page, solution: &Value) {
    let expected: Vec<Value> = RESULT_KEYS
        .iter()
        .map(|key| json!([key, expected_result(solution, key)]))
        .collect();
    let script = "return arguments[0].every(([key, text]) => \
        document.querySelector(`[data-result=\"${key}\"]`).textContent === text);";
    let started = Instant::now();
    while page.execute(script, vec![json!(expected)]).await != json!(true) {
        if started.elapsed() > WAIT_TIMEOUT {
            let mut shown = Vec::new();
            for key in RESULT_KEYS {
                shown.push(format!(
                    "{key}: shown {:?}, expected {:?}",
                    result(page, key).await,
                    expected_result(solution, key)
                ));
            }
            panic!("the results never matched /solve:\n{}", shown.join("\n"));
        }
        tokio::time::sleep(Duration::from_millis(40)).await;
    }
}

/// Stops the animation so the canvases hold still.
pub async fn pause(page: &Page) {
    page.eval(
        "const play = document.querySelector('#play'); \
         if (play.getAttribute('aria-pressed') === 'true') play.click();",
    )
    .await;
    page.wait_for(
        "the animation to pause",
        "document.querySelector('#play').getAttribute('aria-pressed') === 'false'",
    )
    .await;
}

/// Presses `key` (an arrow, as a student steps a slider from the keyboard) on the slider `name`.
pub async fn press_on_slider(page: &Page, name: &str, key: fantoccini::key::Key) {
    find(page, &format!("input[type=\"range\"][name=\"{name}\"]"))
        .await
        .send_keys(&key.to_string())
        .await
        .expect("an arrow key");
}

/// Opens the page at `path` ([`open`]) and pauses its motion ([`pause`]), so that the charts
/// hold still for what the test reads of them.
pub async fn open_paused(page: &Page, path: &str) {
    open(page, path).await;
    pause(page).await;
}

/// A fingerprint of each chart's pixels (FNV-1a of its PNG data URL).
pub async fn chart_hashes(page: &Page) -> Vec<String> {
    let value = page.execute(
        "return arguments[0].map((name) => { \
           const url = document.querySelector(`canvas[data-chart=\"${name}\"]`).toDataURL(); \
           let hash = 0x811c9dc5; \
           for (let i = 0; i < url.length; i += 1) { hash ^= url.charCodeAt(i); hash = Math.imul(hash, 0x01000193) >>> 0; } \
           return `${url.length}:${hash.toString(16)}`; });",
        vec![json!(CHARTS)],
    )
    .await;
    serde_json::from_value(value).expect("a list of hashes")
}

/// The fraction of a chart's pixels that differ from its background (top-left pixel).
pub async fn ink_fraction(page: &Page, chart: &str) -> f64 {
    page.execute(
        "const canvas = document.querySelector(`canvas[data-chart=\"${arguments[0]}\"]`); \
         const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height); \
         let ink = 0; \
         for (let i = 0; i < data.length; i += 4) { \
           const d = Math.abs(data[i] - data[0]) + Math.abs(data[i + 1] - data[1]) + Math.abs(data[i + 2] - data[2]); \
           if (d > 24) ink += 1; } \
         return ink / (data.length / 4);",
        vec![json!(chart)],
    )
    .await
    .as_f64()
    .unwrap_or(0.0)
}

/// The fraction of `chart`'s pixels painted in the palette colour `variable` (a `:root`
/// custom property of styles.css, such as "c-minus"), within a little of anti-aliasing.
pub async fn colour_fraction(page: &Page, chart: &str, variable: &str) -> f64 {
    page.execute(
        "const canvas = document.querySelector(`canvas[data-chart=\"${arguments[0]}\"]`); \
         const probe = document.createElement('span'); \
         probe.style.color = `var(--${arguments[1]})`; document.body.append(probe); \
         const [r, g, b] = getComputedStyle(probe).color.match(/[\\d.]+/g).map(Number); probe.remove(); \
         const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height); \
         let hits = 0; \
         for (let i = 0; i < data.length; i += 4) { \
           if (Math.abs(data[i] - r) + Math.abs(data[i + 1] - g) + Math.abs(data[i + 2] - b) < 30) hits += 1; } \
         return hits / (data.length / 4);",
        vec![json!(chart), json!(variable)],
    )
    .await
    .as_f64()
    .unwrap_or(0.0)
}

/// Moves the range slider `name` to `value` the way a drag does: set it, fire `input`.
pub async fn slide(page: &Page, name: &str, value: f64) {
    page.execute(
        "const slider = document.querySelector(`input[type=\"range\"][name=\"${arguments[0]}\"]`); \
         slider.value = String(arguments[1]); \
         slider.dispatchEvent(new Event('input', { bubbles: true }));",
        vec![json!(name), json!(value)],
    )
    .await;
}

pub async fn save_screenshot(page: &Page, name: &str) {
    let png = page
        .client
        .screenshot()
        .await
        .expect("a screenshot of the viewport");
    let path = crate::harness::artifacts_dir().join(name);
    std::fs::write(&path, png).expect("write the screenshot");
    eprintln!("screenshot: {}", path.display());
}

/// Saves the part of the page from the top of `from` to the bottom of `to` (CSS selectors), also
/// beyond the viewport, at the device's pixel ratio.
pub async fn save_region(page: &Page, from: &str, to: &str, name: &str) {
    let region = page.execute(
        "const a = document.querySelector(arguments[0]).getBoundingClientRect(); \
         const b = document.querySelector(arguments[1]).getBoundingClientRect(); \
         return { x: 0, y: a.top + window.scrollY - 8, width: document.documentElement.clientWidth, \
                  height: b.bottom - a.top + 16 };",
        vec![json!(from), json!(to)],
    )
    .await;
    let mut clip = region.clone();
    clip["scale"] = json!(1);
    let shot = page
        .cdp(
            "Page.captureScreenshot",
            json!({ "format": "png", "captureBeyondViewport": true, "clip": clip }),
        )
        .await;
    let png = decode_base64(shot["data"].as_str().expect("the screenshot data"));
    let path = crate::harness::artifacts_dir().join(name);
    std::fs::write(&path, png).expect("write the screenshot");
    eprintln!("screenshot: {}", path.display());
}

/// Standard base64 (RFC 4648), as CDP sends binary data; the crate has no decoder dependency.
fn decode_base64(text: &str) -> Vec<u8> {
    let value = |c: u8| match c {
        b'A'..=b'Z' => Some(c - b'A'),
        b'a'..=b'z' => Some(c - b'a' + 26),
        b'0'..=b'9' => Some(c - b'0' + 52),
        b'+' => Some(62),
        b'/' => Some(63),
        _ => None,
    };
    let mut out = Vec::with_capacity(text.len() / 4 * 3);
    let (mut buffer, mut bits) = (0u32, 0u32);
    for sextet in text.bytes().filter_map(value) {
        buffer = (buffer << 6) | u32::from(sextet);
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push(u8::try_from((buffer >> bits) & 0xFF).unwrap_or_default());
        }
    }
    out
}

/// Counts the page's calls of requestAnimationFrame in `window.__frames`; installed before any
/// page script runs (the page's CSP does not apply to DevTools).
const COUNT_FRAMES: &str = "window.__frames = 0; \
     const request = window.requestAnimationFrame.bind(window); \
     window.requestAnimationFrame = (callback) => { window.__frames += 1; return request(callback); };";

/// Runs `source` in every document the page opens from now on, before the page's own scripts.
pub async fn before_page_scripts(page: &Page, source: &str) {
    page.cdp(
        "Page.addScriptToEvaluateOnNewDocument",
        json!({ "source": source }),
    )
    .await;
}

/// From now on, counts the animation frames each document of the page asks for ([`frames`]).
pub async fn count_frames(page: &Page) {
    before_page_scripts(page, COUNT_FRAMES).await;
}

/// The animation frames the document has asked for since it opened (after [`count_frames`]).
pub async fn frames(page: &Page) -> u64 {
    page.eval("return window.__frames;")
        .await
        .as_u64()
        .expect("the frame counter is installed")
}

/// The animation frames the document asks for over `window` from now.
pub async fn frames_over(page: &Page, window: Duration) -> u64 {
    let before = frames(page).await;
    // A measuring window, not a wait for a condition.
    tokio::time::sleep(window).await;
    frames(page).await - before
}
