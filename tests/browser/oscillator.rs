//! The page's harmonic oscillator (`?model=oscillator`): its time and switch count read from
//! /oscillator/solve for a permalink, the "N switches" sentence, a slider that updates the answer
//! and the address, the API's own refusal shown beside its field, no console errors, no request
//! off the origin, and screenshots at desktop and phone width.

use crate::harness::{Page, with_page};
use crate::page::{
    assert_own_how_to, fixed3, ink_fraction, open_model, open_model_answer, retype,
    wait_for_address,
};
use serde_json::{Value, json};

/// Loads `path` and waits for the oscillator's first answer on screen.
pub async fn open_oscillator(page: &Page, path: &str) {
    open_model(page, "oscillator", path).await;
}

/// Waits until the page shows `answer` (an /oscillator/solve body): its time, its count and the
/// sentence with its count.
async fn wait_for_answer(page: &Page, answer: &Value) {
    let t_final = format!("{} s", fixed3(answer["t_final"].as_f64().expect("t_final")));
    let switches = answer["switches"].as_u64().expect("switches");
    let text = format!(
        "from this start, {switches} switch{}",
        if switches == 1 { "" } else { "es" }
    );
    page.wait_for(
        &format!("t_final {t_final}, {text}"),
        &format!(
            "document.querySelector('#oscillator [data-result=\"t_final\"]').textContent === {} \
             && document.querySelector('#oscillator [data-result=\"switches\"]').textContent === '{switches}' \
             && document.querySelector('[data-result=\"switches_text\"]').textContent === {}",
            json!(t_final),
            json!(text)
        ),
    )
    .await;
}

#[test]
fn an_oscillator_permalink_shows_the_apis_time_and_switches_with_no_console_error_or_foreign_request()
 {
    with_page(|page| async move {
        let query = "x0=20&v0=0&omega=1&u_max=1";
        let answer = open_model_answer(&page, "oscillator", query).await;
        assert!(answer["switches"].as_u64() > Some(1), "{answer}");
        wait_for_answer(&page, &answer).await;
        // Each input is named as its API parameter and holds the permalink's value.
        let values = page
            .eval(
                "return ['x0', 'v0', 'omega', 'u_max'].map((n) => \
               [document.querySelector(`input.number[name=\"${n}\"]`).value, \
                document.querySelector(`input[type=\"range\"][name=\"${n}\"]`).value]);",
            )
            .await;
        assert_eq!(
            values,
            json!([["20", "20"], ["0", "0"], ["1", "1"], ["1", "1"]])
        );
        for chart in ["phase", "motion", "control"] {
            let ink = ink_fraction(&page, chart).await;
            assert!(ink > 0.01, "{chart}: {ink}");
        }
        // The model switch names this model and leads to the others.
        let switch = page
            .eval(
                "const nav = document.querySelector('#model-switch'); \
             return [nav.querySelector('[aria-current]').textContent, \
               [...nav.querySelectorAll('a')].map((a) => a.getAttribute('href'))];",
            )
            .await;
        assert_eq!(
            switch,
            json!([
                "harmonic oscillator",
                ["/", "/?model=jerk", "/?model=crane", "/?model=axes"]
            ])
        );
        // "How to use this page" is this model's, not the double integrator's sliders.
        assert_own_how_to(&page, "switching curve").await;
        crate::page::assert_clean(&page).await;
    });
}

#[test]
fn moving_an_oscillator_slider_updates_the_answer_and_the_permalink_which_restores_it() {
    with_page(|page| async move {
        open_oscillator(&page, "/?model=oscillator&x0=5&v0=0&omega=1&u_max=1").await;
        // The keyboard's arrow steps the slider, as a student would.
        crate::page::press_on_slider(&page, "omega", fantoccini::key::Key::Right).await;
        let step = page
            .eval("return document.querySelector('input[type=\"range\"][name=\"omega\"]').value;")
            .await;
        let omega = step.as_str().unwrap_or_default().to_owned();
        assert_ne!(omega, "1", "the arrow moved the slider");
        let answer = page
            .api_json(&format!(
                "/oscillator/solve?x0=5&v0=0&omega={omega}&u_max=1"
            ))
            .await;
        wait_for_answer(&page, &answer).await;
        page.wait_for(
            "the address to carry omega",
            &format!(
                "new URLSearchParams(location.search).get('omega') === {} \
                 && new URLSearchParams(location.search).get('model') === 'oscillator'",
                json!(omega)
            ),
        )
        .await;
        // Setting a value and firing input, as a drag does.
        page.eval("const s = document.querySelector('input[type=\"range\"][name=\"x0\"]'); s.value = '12'; \
             s.dispatchEvent(new Event('input', { bubbles: true }));").await;
        let answer = page
            .api_json(&format!(
                "/oscillator/solve?x0=12&v0=0&omega={omega}&u_max=1"
            ))
            .await;
        wait_for_answer(&page, &answer).await;
        wait_for_address(&page, &[("x0", "12")]).await;
        let url = page.client.current_url().await.expect("the address");
        open_oscillator(&page, &format!("/?{}", url.query().unwrap_or_default())).await;
        wait_for_answer(&page, &answer).await;
    });
}

#[test]
fn the_apis_refusal_of_an_oscillator_start_is_shown_beside_its_field() {
    with_page(|page| async move {
        open_oscillator(&page, "/?model=oscillator&x0=5&v0=0&omega=5&u_max=0.1").await;
        let t_final = crate::page::result(&page, "t_final").await;
        // In range for every field, but too many switches: only the API can say so (422, x0).
        let refused = "/oscillator/solve?x0=100000&v0=0&omega=5&u_max=0.1";
        let problem = page.api_json(refused).await;
        assert_eq!(problem["parameter"], json!("x0"), "{problem}");
        // Pasted at once, so that no shorter start on the way is answered first.
        page.eval("const box = document.querySelector('input.number[name=\"x0\"]'); box.value = '100000'; \
             box.dispatchEvent(new Event('input', { bubbles: true }));").await;
        page.wait_for(
            "the API's message beside x0",
            &format!(
                "document.querySelector('[data-error-for=\"x0\"]').textContent === {} \
                 && !document.querySelector('[data-error-for=\"x0\"]').hidden \
                 && document.querySelector('input.number[name=\"x0\"]').getAttribute('aria-invalid') === 'true'",
                json!(problem["detail"])
            ),
        )
        .await;
        assert_eq!(
            crate::page::result(&page, "t_final").await,
            t_final,
            "the last valid case stays"
        );
        // A value the table refuses is caught beside its field before any request.
        retype(&page, "input.number[name=\"omega\"]", "0").await;
        page.wait_for(
            "the omega message",
            "document.querySelector('[data-error-for=\"omega\"]').textContent.includes('greater than 0')",
        )
        .await;
    });
}
