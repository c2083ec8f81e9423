//! The page with issue 9's panels open (the time-to-go field on the phase plane, the Other
//! criteria panel) at desktop and phone width: no serious or critical axe finding, no sideways
//! scroll, and screenshots in light and dark to look at (target/browser-artifacts/).

use crate::harness::{Page, with_page};
use crate::page::{execute, open, pause, save_region, save_screenshot, wait_for};
use serde_json::{Value, json};

/// Turns the field and the compare panel on and waits until both have drawn.
async fn open_panels(page: &Page) {
    execute(
        page,
        "for (const id of ['field-toggle', 'compare-toggle']) { \
           const toggle = document.getElementById(id); if (!toggle.checked) toggle.click(); }",
        vec![],
    )
    .await;
    wait_for(
        page,
        "the field and the comparison",
        "document.querySelector('[data-field-top]').textContent.endsWith(' s') \
         && document.querySelectorAll('#compare-table tbody tr').length === 3 \
         && document.querySelector('[data-welcome-text]').textContent !== '…'",
    )
    .await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn with_the_field_and_the_compare_panel_open_the_page_has_no_serious_axe_findings_and_fits() {
    let axe = crate::axe::axe_source();
    with_page(|page| async move {
        let mut all = Vec::new();
        for scheme in ["light", "dark"] {
            page.cdp(
                "Emulation.setEmulatedMedia",
                json!({ "features": [{ "name": "prefers-color-scheme", "value": scheme }] }),
            )
            .await;
            for (device, width, height, mobile) in crate::axe::VIEWPORTS {
                crate::axe::set_viewport(&page, width, height, mobile).await;
                open(&page, "/?x0=8&v0=2&u_max=3").await;
                open_panels(&page).await;
                pause(&page).await;
                let overflow = execute(
                    &page,
                    "return document.documentElement.scrollWidth - window.innerWidth;",
                    vec![],
                )
                .await;
                assert!(
                    overflow.as_f64() <= Some(0.0),
                    "{device}: sideways scroll {overflow}"
                );
                save_region(
                    &page,
                    ".hero",
                    ".hero",
                    &format!("issue9-welcome-{device}-{scheme}.png"),
                )
                .await;
                save_region(
                    &page,
                    ".charts",
                    ".charts",
                    &format!("issue9-field-{device}-{scheme}.png"),
                )
                .await;
                save_region(
                    &page,
                    "#compare",
                    "#compare",
                    &format!("issue9-compare-{device}-{scheme}.png"),
                )
                .await;
                if device == "phone" {
                    save_screenshot(&page, &format!("issue9-phone-top-{scheme}.png")).await;
                }
                if let Some(axe) = &axe {
                    let findings = crate::axe::axe_findings_here(&page, axe).await;
                    all.extend(
                        findings
                            .into_iter()
                            .map(|f| json!({ "device": device, "scheme": scheme, "finding": f })),
                    );
                }
            }
        }
        assert_eq!(
            all,
            Vec::<Value>::new(),
            "serious or critical axe findings with the panels open"
        );
    })
    .await;
}
