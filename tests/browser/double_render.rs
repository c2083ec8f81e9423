//! The double integrator's page in motion and in pictures: reduced motion, the time from an
//! input to its repaint, and screenshots in both schemes at desktop and phone width.

use crate::axe::set_viewport;
use crate::harness::with_page;
use crate::page::{
    RESULT_KEYS, assert_no_console_errors, click, emulate_media, open, result, save_screenshot,
};
use serde_json::{Value, json};

#[test]
fn with_reduced_motion_the_animation_waits_for_play() {
    with_page(|page| async move {
        emulate_media(&page, "prefers-reduced-motion", "reduce").await;
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        // Two frames after the first answer an autoplaying page would be running.
        page.execute_async(
            "const done = arguments[arguments.length - 1]; \
             requestAnimationFrame(() => requestAnimationFrame(() => done(true)));",
            vec![],
        )
        .await;
        let pressed = "document.querySelector('#play').getAttribute('aria-pressed')";
        assert_eq!(
            page.eval(&format!("return {pressed};")).await,
            json!("false")
        );
        click(&page, "#play").await;
        page.wait_for("the animation to play", &format!("{pressed} === 'true'"))
            .await;
    });
}

#[test]
fn input_to_repaint_time_and_the_longest_task_of_a_drag_are_measured() {
    with_page(|page| async move {
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        page.client
            .update_timeouts(fantoccini::wd::TimeoutConfiguration::new(
                Some(std::time::Duration::from_secs(60)),
                None,
                None,
            ))
            .await
            .expect("script timeout");
        let measured = page.execute_async(MEASURE, vec![]).await;
        let stat = |key: &str| -> (f64, f64, usize) {
            let mut values: Vec<f64> = measured[key]
                .as_array()
                .map(|a| a.iter().filter_map(Value::as_f64).collect())
                .unwrap_or_default();
            values.sort_by(f64::total_cmp);
            let at = |q: f64| {
                let rank = (q * values.len() as f64).ceil() as usize;
                values
                    .get(rank.saturating_sub(1))
                    .copied()
                    .unwrap_or(f64::NAN)
            };
            (at(0.5), at(0.9), values.len())
        };
        let (drawn_median, drawn_p90, moves) = stat("drawn");
        let (painted_median, painted_p90, _) = stat("frame");
        let (any_median, any_p90, _) = stat("anyPhase");
        let (any_drawn_median, any_drawn_p90, _) = stat("anyPhaseDrawn");
        let (fetch_median, fetch_p90, _) = stat("fetch");
        let (bytes_median, _, _) = stat("bytes");
        println!(
            "input -> charts drawn: median {drawn_median:.1} ms, p90 {drawn_p90:.1} ms; \
             input -> results painted (next frame): median {painted_median:.1} ms, p90 {painted_p90:.1} ms; \
             of which the request: median {fetch_median:.1} ms, p90 {fetch_p90:.1} ms, \
             {bytes_median} bytes on the wire ({moves} moves, requests {})",
            measured["paths"]
        );
        println!(
            "input at a random moment of the frame -> charts drawn: median {any_drawn_median:.1} ms, p90 {any_drawn_p90:.1} ms; \
             -> results painted (the first frame after): median {any_median:.1} ms, p90 {any_p90:.1} ms"
        );
        println!(
            "3 s drag: {} frames, {} requests, {} repaints, longest task {} ms (long tasks: {}), longest frame gap {:.1} ms",
            measured["frames"],
            measured["requests"],
            measured["repaints"],
            measured["longestTask"],
            measured["longTasks"],
            measured["longestFrameGap"].as_f64().unwrap_or(f64::NAN),
        );
        // Structure, not speed: coalesced to at most one request per frame, never two in flight.
        assert_eq!(measured["overlapping"], json!(0), "{measured}");
        assert!(
            measured["requests"].as_u64() <= measured["frames"].as_u64().map(|f| f + 1),
            "{measured}"
        );
        assert!(measured["repaints"].as_u64() > Some(0), "{measured}");
    });
}

/// Runs in the page. Part 1: 60 single slider moves, each timed from the input event to the
/// chart repaint (MutationObserver on data-render-count) and to the next animation frame; the
/// input comes right after a frame starts, so the results can show one frame later at the
/// earliest. Part 1b: 60 more, each at a random moment of its frame, as input from a hand is.
/// Part 2: a 3-second drag with one input event per frame, watching long tasks, frame gaps and
/// the requests for the ideal case (from Resource Timing) it caused.
const MEASURE: &str = r#"
const done = arguments[arguments.length - 1];
(async () => {
  const root = document.documentElement;
  const slider = document.querySelector('input[type="range"][name="x0"]');
  const MOVES = 60;
  // The ideal case's answers: whatever the page asks for them, never /simulate.
  const isAnswer = (e) => /\/(solve|trajectory)\?/.test(e.name);
  const frame = () => new Promise((resolve) => requestAnimationFrame(resolve));
  const count = () => Number(root.dataset.renderCount || 0);
  const repainted = (before) => new Promise((resolve) => {
    const observer = new MutationObserver(() => {
      if (count() !== before) { observer.disconnect(); resolve(performance.now()); }
    });
    observer.observe(root, { attributes: true, attributeFilter: ['data-render-count'] });
  });
  performance.setResourceTimingBufferSize(10000);
  performance.clearResourceTimings();
  // One slider move to `value`, its input right after a frame starts (or `wait` ms into it):
  // [ms to the chart's repaint, ms to the next frame].
  const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
  const timeMove = async (value, wait) => {
    await frame();
    if (wait !== null) await sleep(wait);
    const painted = repainted(count());
    const start = performance.now();
    slider.value = String(value);
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    const paint = (await painted) - start;
    await frame();
    return [paint, performance.now() - start];
  };
  const drawn = [];
  const nextFrame = [];
  for (let k = 0; k < MOVES; k += 1) {
    const [paint, next] = await timeMove((k % 2 ? 6 : -6) + k * 0.1, null);
    drawn.push(paint);
    nextFrame.push(next);
  }
  // The same moves with the input at a random moment of the frame, as a hand's input arrives:
  // the results show in the first frame that starts after they are drawn.
  const anyPhase = [];
  const anyPhaseDrawn = [];
  let seed = 12345;
  const random = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
  for (let k = 0; k < MOVES; k += 1) {
    const [paint, next] = await timeMove((k % 2 ? 5 : -5) + k * 0.1, random() * 14);
    anyPhaseDrawn.push(paint);
    anyPhase.push(next);
  }

  const answers = performance.getEntriesByType('resource').filter(isAnswer);
  const fetchTimes = answers.map((e) => e.responseEnd - e.startTime);
  const bytes = answers.map((e) => e.transferSize);
  const paths = [...new Set(answers.map((e) => new URL(e.name).pathname))];
  performance.clearResourceTimings();
  const longTasks = [];
  const observer = new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) longTasks.push(entry.duration);
  });
  observer.observe({ type: 'longtask' });
  const repaintsBefore = count();
  const start = performance.now();
  let last = start;
  let frames = 0;
  let longestFrameGap = 0;
  let value = '';
  while (performance.now() - start < 3000) {
    const now = await frame();
    frames += 1;
    longestFrameGap = Math.max(longestFrameGap, now - last);
    last = now;
    value = (-10 + 20 * Math.abs(Math.sin(((now - start) / 3000) * Math.PI * 3))).toFixed(1);
    slider.value = value;
    slider.dispatchEvent(new Event('input', { bubbles: true }));
  }
  const settledValue = String(Number(slider.value));
  while (new URLSearchParams(location.search).get('x0') !== settledValue) await frame();
  for (const entry of observer.takeRecords()) longTasks.push(entry.duration);
  observer.disconnect();
  const fetches = performance.getEntriesByType('resource')
    .filter(isAnswer)
    .sort((a, b) => a.startTime - b.startTime);
  let overlapping = 0;
  for (let i = 1; i < fetches.length; i += 1) {
    if (fetches[i].startTime < fetches[i - 1].responseEnd - 0.5) overlapping += 1;
  }
  done({
    drawn, frame: nextFrame, anyPhase, anyPhaseDrawn, fetch: fetchTimes, bytes, paths: paths.join(' '), frames, requests: fetches.length, overlapping,
    repaints: count() - repaintsBefore,
    longTasks: longTasks.length,
    longestTask: longTasks.length ? Math.max(...longTasks) : '< 50 (none reported)',
    longestFrameGap,
  });
})().catch((error) => done({ error: String(error) }));
"#;

#[test]
fn screenshots_at_desktop_and_phone_width_in_light_and_dark_are_saved() {
    with_page(|page| async move {
        for scheme in ["light", "dark"] {
            emulate_media(&page, "prefers-color-scheme", scheme).await;
            for (device, width, height, ratio) in
                [("desktop", 1280, 900, 1), ("phone", 390, 844, 2)]
            {
                set_viewport(&page, width, height, device == "phone").await;
                crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3").await;
                let layout = page.eval("const c = document.querySelector('canvas[data-chart=\"phase\"]'); \
                     const [r, g, b] = c.getContext('2d').getImageData(2, 2, 1, 1).data; \
                     return { overflow: document.documentElement.scrollWidth - window.innerWidth, \
                              dpr: window.devicePixelRatio, inner: [window.innerWidth, window.innerHeight], size: [c.width, c.height], \
                              ratio: c.width / c.getBoundingClientRect().width, \
                              background: (r + g + b) / 3 };").await;
                assert!(
                    layout["overflow"].as_f64() <= Some(0.0),
                    "{device} {scheme}: sideways scroll {layout}"
                );
                let crisp = layout["ratio"].as_f64().unwrap_or(0.0);
                assert!(
                    (crisp - f64::from(ratio)).abs() < 0.05,
                    "{device}: canvas not at device pixels {layout}"
                );
                let background = layout["background"].as_f64().unwrap_or(f64::NAN);
                if scheme == "dark" {
                    assert!(background < 80.0, "dark charts: {layout}");
                } else {
                    assert!(background > 200.0, "light charts: {layout}");
                }
                save_screenshot(&page, &format!("{device}-{scheme}.png")).await;
                page.eval("document.querySelector('.charts').scrollIntoView();")
                    .await;
                page.wait_for("the scroll", "window.scrollY > 100").await;
                save_screenshot(&page, &format!("{device}-{scheme}-charts.png")).await;
            }
        }
        assert_no_console_errors(&page).await;
        // Every result key is on the page.
        for key in RESULT_KEYS {
            assert!(!result(&page, key).await.is_empty(), "{key}");
        }
    });
}
