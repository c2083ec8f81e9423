//! The welcome's chart: t_final against u_max for the current start, asked in one
//! batch once the user lets go, with a sentence showing that doubling u_max does not halve the
//! time. The numbers are checked against /solve at the bound and at twice it, and from rest
//! against the closed form t_final = 2√(|x0|/u_max).

use crate::harness::{Page, with_page};
use crate::page::{fixed3, goto, open, requests_to, slide, wait_for_text};
use serde_json::{Value, json};

async fn welcome_text(page: &Page) -> String {
    page.eval("return document.querySelector('[data-welcome-text]').textContent;")
        .await
        .as_str()
        .unwrap_or_default()
        .to_owned()
}

async fn t_final(page: &Page, query: &str) -> f64 {
    let solution: Value = page.api_json(&format!("/solve?{query}")).await;
    solution["t_final"].as_f64().expect("a t_final")
}

/// Opens the page at `query` and waits until the welcome's sentence is `doubling` and then
/// the two times, /solve's at `query` and at `doubled`, and their ratio.
async fn wait_for_welcome(page: &Page, query: &str, doubled: &str, doubling: &str) {
    open(page, &format!("/?{query}")).await;
    let (before, after) = (t_final(page, query).await, t_final(page, doubled).await);
    let expected = format!(
        "{doubling} takes tfinal from {} s to {} s: ×{:.2}, not ×0.5.",
        fixed3(before),
        fixed3(after),
        after / before
    );
    wait_for_text(page, "[data-welcome-text]", &expected).await;
}

#[test]
fn the_welcome_chart_shows_that_doubling_u_max_does_not_halve_the_time() {
    with_page(|page| async move {
        wait_for_welcome(
            &page,
            "x0=8&v0=2&u_max=3",
            "x0=8&v0=2&u_max=6",
            "Doubling umax from 3 to 6 m/s²",
        )
        .await;
        assert_eq!(
            requests_to(&page, "/solve/batch").await,
            1,
            "one batch for the curve"
        );
        let ink = crate::page::ink_fraction(&page, "welcome").await;
        assert!(ink > 0.02, "the welcome chart is nearly empty ({ink})");

        // A drag's steps do not ask for it again; letting go does, for the new start.
        slide(&page, "x0", 4.0).await;
        slide(&page, "v0", 0.0).await;
        let solution: Value = page.api_json("/solve?x0=4&v0=0&u_max=3").await;
        crate::page::wait_for_results_of(&page, &solution).await;
        assert_eq!(
            requests_to(&page, "/solve/batch").await,
            1,
            "no batch while dragging"
        );
        page.eval("document.querySelector('input[type=\"range\"][name=\"v0\"]').dispatchEvent(new Event('change', { bubbles: true }));").await;
        // From rest the time scales as 1/√u_max exactly: 2√(4/3) and 2√(4/6), a ratio of 1/√2.
        let (t3, t6) = (2.0 * (4.0f64 / 3.0).sqrt(), 2.0 * (4.0f64 / 6.0).sqrt());
        let expected = format!(
            "Doubling umax from 3 to 6 m/s² takes tfinal from {} s to {} s: ×0.71, not ×0.5.",
            fixed3(t3),
            fixed3(t6)
        );
        wait_for_text(&page, "[data-welcome-text]", &expected).await;
        assert_eq!(
            requests_to(&page, "/solve/batch").await,
            2,
            "{}",
            welcome_text(&page).await
        );
    });
}

/// In the jerk model the double integrator's simulator is gone, and with it the start the
/// welcome's chart is about: the chart is not shown (not a "waiting" placeholder forever), and
/// its batch is not asked.
#[test]
fn in_the_jerk_model_the_welcome_chart_is_not_shown() {
    with_page(|page| async move {
        goto(&page, "/?model=jerk").await;
        page.wait_for(
            "the jerk model's first answer",
            "document.documentElement.dataset.model === 'jerk' \
             && Number(document.documentElement.dataset.renderCount || 0) > 0",
        )
        .await;
        let shown = page
            .eval("return document.querySelector('#welcome').getClientRects().length;")
            .await;
        assert_eq!(
            shown,
            json!(0),
            "the welcome chart is on screen in the jerk model"
        );
        assert_eq!(requests_to(&page, "/solve/batch").await, 0);
    });
}

/// With u_min set the curve scales both bounds, and the sentence says so with both bounds'
/// numbers (the simulator's u_max slider moves u_max alone, so "doubling u_max" would be
/// another problem): the times are /solve's at (u_max, u_min) and twice both.
#[test]
fn with_u_min_set_the_welcome_says_both_bounds_are_doubled() {
    with_page(|page| async move {
        wait_for_welcome(
            &page,
            "x0=8&v0=2&u_max=3&u_min=-1",
            "x0=8&v0=2&u_max=6&u_min=-2",
            "Doubling both bounds (umax from 3 to 6 m/s², umin from −1 to −2 m/s²)",
        )
        .await;
    });
}
