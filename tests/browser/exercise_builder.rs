//! The teacher's builder `/exercise/new`: its defaults from the parameter table, a refusal of the
//! server beside the field it names, "Create" with the link, the iframe and the package, and the
//! link's exercise as defined; axe on both exercise pages, before and after a check.

use crate::axe::{VIEWPORTS, axe_findings_here, axe_source, set_viewport};
use crate::exercise::{PLAY, check, create, double_definition, open_play, type_answers};
use crate::harness::{Page, with_page};
use crate::page::{
    assert_no_console_errors, click, emulate_media, goto, retype, save_screenshot, text_of,
};
use serde_json::{Value, json};

const NEW: &str = "/exercise/new";

/// A step the server refuses: its problem shows beside the step, and goes when it is corrected.
async fn assert_a_refused_step_is_shown_beside_it(page: &Page) {
    retype(page, "#builder-step", "0").await;
    page.wait_for(
            "the server's refusal of the step, beside it",
            "performance.getEntriesByType('resource').some((e) => new URL(e.name).pathname === '/exercise' && e.responseStatus === 422) \
             && !document.querySelector('#error-step').hidden \
             && !document.querySelector('#error-step').textContent.startsWith('Write a number')",
        )
        .await;
    let invalid = page
        .eval("return document.querySelector('#builder-step').getAttribute('aria-invalid');")
        .await;
    assert_eq!(invalid, json!("true"));
    retype(page, "#builder-step", "0.5").await;
    page.wait_for(
        "the step accepted",
        "document.querySelector('#error-step').hidden",
    )
    .await;
    // The refusals are the only errors the browser logged (their 422s, as failed loads).
    let refused: Vec<Value> = page
        .browser_log()
        .await
        .into_iter()
        .filter(|entry| entry["level"] == json!("SEVERE"))
        .collect();
    assert!(
        refused.iter().all(|entry| entry["message"]
            .as_str()
            .is_some_and(|m| m.contains("/exercise - ") && m.contains("422"))),
        "{refused:#?}"
    );
}

#[test]
fn the_builder_makes_an_exercise_shows_a_refusal_beside_its_field_and_gives_the_link_the_iframe_and_the_package()
 {
    with_page(|page| async move {
        goto(&page, NEW).await;
        page.wait_for(
            "the models and a preview",
            "document.querySelectorAll('#builder-model option').length >= 4 \
             && document.querySelectorAll('[data-preview-params] [data-param]').length > 0",
        )
        .await;
        // Its defaults come from the parameter table.
        let spec = page
            .execute_async(
                "import('/js/spec.js').then((m) => arguments[0](m.OPERATIONS.solve.x0.slider));",
                vec![],
            )
            .await;
        let range = page
            .eval("return ['min-x0', 'max-x0'].map((n) => Number(document.querySelector(`input[name=\"${n}\"]`).value));")
            .await;
        assert_eq!(range, json!([spec["min"], spec["max"]]));
        let preview_requests = page
            .eval("return performance.getEntriesByType('resource').filter((e) => new URL(e.name).pathname === '/exercise/problem').length;")
            .await;
        assert!(preview_requests.as_u64() >= Some(1));

        assert_a_refused_step_is_shown_beside_it(&page).await;

        // Three parts, x0 fixed, a title.
        click(&page, "input[name=\"ask\"][value=\"switches\"]").await;
        click(&page, "input[name=\"ask\"][value=\"switch_point\"]").await;
        page.execute(
            "const mode = document.querySelector('select[name=\"mode-x0\"]'); mode.value = 'fixed'; \
             mode.dispatchEvent(new Event('change', { bubbles: true }));",
            vec![],
        )
        .await;
        retype(&page, "input[name=\"value-x0\"]", "4").await;
        retype(&page, "#builder-title", "Brake the cart").await;
        click(&page, "[data-create]").await;
        page.wait_for(
            "the created exercise",
            "!document.querySelector('[data-created]').hidden",
        )
        .await;
        let created = page
            .eval(
                "return { link: document.querySelector('[data-link]').href, embed: document.querySelector('[data-embed]').value, \
                          scorm: document.querySelector('[data-scorm]').href };",
            )
            .await;
        let link = created["link"].as_str().expect("the link").to_owned();
        assert!(link.contains(&format!("{PLAY}?e=")), "{created}");
        assert!(
            created["embed"]
                .as_str()
                .is_some_and(|e| e.starts_with("<iframe") && e.contains(PLAY)),
            "{created}"
        );
        assert!(
            created["scorm"]
                .as_str()
                .is_some_and(|s| s.contains("/exercise/scorm.zip?e=")),
            "{created}"
        );
        save_screenshot(&page, "exercise-builder-created.png").await;
        assert_no_console_errors(&page).await;

        // The link is the exercise: its title, its parts, x0 fixed.
        page.client
            .goto(&format!("{link}&seed=5"))
            .await
            .expect("the link");
        page.wait_for(
            "the form",
            "document.querySelector('form[data-exercise]')?.hidden === false",
        )
        .await;
        assert_eq!(text_of(&page, "#exercise-title").await, "Brake the cart");
        let asked = page.eval("return [...document.querySelectorAll('.exercise-part')].map((p) => p.dataset.part);").await;
        assert_eq!(asked, json!(["first_control", "t_switch", "t_final"]));
        assert!(
            text_of(&page, "[data-param=\"x0\"]")
                .await
                .contains("4.000 m")
        );
    });
}

#[test]
fn the_exercise_pages_have_no_serious_axe_findings_before_and_after_the_check() {
    let Some(axe) = axe_source() else {
        return;
    };
    with_page(|page| async move {
        let code = create(&page, &double_definition()).await;
        let mut all = Vec::new();
        for scheme in ["light", "dark"] {
            emulate_media(&page, "prefers-color-scheme", scheme).await;
            for (device, width, height, mobile) in VIEWPORTS {
                set_viewport(&page, width, height, mobile).await;
                open_play(&page, &format!("{PLAY}?e={code}&seed=3")).await;
                let mut found = axe_findings_here(&page, &axe).await;
                type_answers(&page, &json!({ "first_control": "+", "t_switch": 1, "switch_point": { "x": 1, "v": -1 } })).await;
                check(&page).await;
                found.extend(axe_findings_here(&page, &axe).await);
                goto(&page, NEW).await;
                page.wait_for(
                    "the preview",
                    "document.querySelectorAll('[data-preview-params] [data-param]').length > 0",
                )
                .await;
                found.extend(axe_findings_here(&page, &axe).await);
                if mobile {
                    save_screenshot(&page, &format!("exercise-builder-phone-{scheme}.png")).await;
                }
                all.extend(
                    found
                        .into_iter()
                        .map(|f| json!({ "device": device, "scheme": scheme, "finding": f })),
                );
            }
        }
        assert_eq!(all, Vec::<Value>::new(), "{all:#?}");
    });
}
