//! The page as a whole classroom uses it (issue 12): what a slider move asks of the server,
//! an idle page asking for no animation frames, a phone showing the answer beside the slider,
//! and what a screen reader hears.

use crate::harness::{Page, with_page};
use crate::page::{execute, open, wait_for};
use serde_json::{Value, json};
use std::time::Duration;

/// Counts the page's calls of requestAnimationFrame; installed before any page script runs
/// (the page's CSP does not apply to DevTools).
const COUNT_FRAMES: &str = "window.__frames = 0; \
     const request = window.requestAnimationFrame.bind(window); \
     window.requestAnimationFrame = (callback) => { window.__frames += 1; return request(callback); };";

async fn frames(page: &Page) -> u64 {
    execute(page, "return window.__frames;", vec![])
        .await
        .as_u64()
        .expect("the frame counter is installed")
}

async fn frames_over(page: &Page, window: Duration) -> u64 {
    let before = frames(page).await;
    // A measuring window, not a wait for a condition.
    tokio::time::sleep(window).await;
    frames(page).await - before
}

const PLAYING: &str = "document.querySelector('#play').getAttribute('aria-pressed') === 'true'";

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn after_the_motion_has_played_an_untouched_page_asks_for_no_animation_frames() {
    with_page(|page| async move {
        page.cdp(
            "Page.addScriptToEvaluateOnNewDocument",
            json!({ "source": COUNT_FRAMES }),
        )
        .await;
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        wait_for(&page, "the motion to start", PLAYING).await;
        // A bounded number of runs, then it rests: the wait times out at 20 s.
        wait_for(&page, "the motion to end", &format!("!({PLAYING})")).await;
        let clock = execute(
            &page,
            "return document.querySelector('#clock').textContent;",
            vec![],
        )
        .await;
        assert_eq!(
            clock,
            json!("t = 4.066 s of 4.066 s"),
            "it rests at the target"
        );
        let idle = frames_over(&page, Duration::from_secs(2)).await;
        assert_eq!(idle, 0, "animation frames asked for in 2 s of an idle page");

        // The pointer over the charts plays it again.
        execute(
            &page,
            "document.querySelector('.charts').dispatchEvent(new PointerEvent('pointerenter'));",
            vec![],
        )
        .await;
        wait_for(&page, "the motion to play again", PLAYING).await;
        assert!(frames_over(&page, Duration::from_millis(500)).await > 5);

        // Off screen it asks for none, and goes on once back in view.
        execute(
            &page,
            "document.querySelector('.site-footer').scrollIntoView();",
            vec![],
        )
        .await;
        wait_for(
            &page,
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
        execute(
            &page,
            "document.querySelector('.charts').scrollIntoView();",
            vec![],
        )
        .await;
        let _settle = frames_over(&page, Duration::from_millis(200)).await;
        assert!(
            frames_over(&page, Duration::from_millis(500)).await > 5,
            "back on screen it plays on"
        );
    })
    .await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn with_reduced_motion_a_change_does_not_start_the_motion() {
    with_page(|page| async move {
        page.cdp(
            "Emulation.setEmulatedMedia",
            json!({ "features": [{ "name": "prefers-reduced-motion", "value": "reduce" }] }),
        )
        .await;
        page.cdp(
            "Page.addScriptToEvaluateOnNewDocument",
            json!({ "source": COUNT_FRAMES }),
        )
        .await;
        open(&page, "/?x0=8&v0=2&u_max=3").await;
        crate::page::slide(&page, "v0", -1.0).await;
        let solution: Value = page.api_json("/solve?x0=8&v0=-1&u_max=3").await;
        crate::page::wait_for_results_of(&page, &solution).await;
        execute(
            &page,
            "document.querySelector('.charts').dispatchEvent(new PointerEvent('pointerenter'));",
            vec![],
        )
        .await;
        let _settle = frames_over(&page, Duration::from_millis(200)).await;
        assert_eq!(frames_over(&page, Duration::from_secs(1)).await, 0);
        assert_eq!(
            execute(&page, &format!("return {PLAYING};"), vec![]).await,
            json!(false)
        );
    })
    .await;
}
