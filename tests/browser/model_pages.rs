//! Each model a page of its own (`?model=jerk`, `oscillator`, `crane`; the header links also
//! `axes`, whose examples tests/browser/axes.rs reads, its fields being per axis): its worked examples'
//! numbers are the model's API answers, every "Show in the simulator" button loads that model's
//! case into its own fields, keeps `model=` in the address and shows the API's answer for it;
//! the header's Theory, Examples and FAQ links land on the model's own sections, and no other
//! model's explanation is shown. And the double integrator's headline follows its target.

use crate::harness::{Page, with_page};
use crate::page::{assert_no_console_errors, fixed3};
use serde_json::{Value, json};

/// A model page: its `?model=` key, its API operation, and the results that the page shows
/// in `#<key> [data-result=…]`, each with where it is in the API's answer and its unit.
struct Model {
    key: &'static str,
    solve: &'static str,
    results: &'static [(&'static str, &'static str, &'static str)],
}

const MODELS: [Model; 3] = [
    Model {
        key: "jerk",
        solve: "/jerk/solve",
        results: &[("t_final", "/t_final", "s"), ("switches", "/switches", "")],
    },
    Model {
        key: "oscillator",
        solve: "/oscillator/solve",
        results: &[("t_final", "/t_final", "s"), ("switches", "/switches", "")],
    },
    Model {
        key: "crane",
        solve: "/crane/solve",
        results: &[
            ("t_final", "/t_final", "s"),
            ("switches", "/switches", ""),
            ("bang_bang_t_final", "/bang_bang/t_final", "s"),
            ("residual_sway", "/bang_bang/residual_sway", "m"),
            ("zv_t_final", "/zv_shaped/t_final", "s"),
        ],
    },
];

/// How the page writes a number of the answer: a count as it is, a quantity to three decimals.
fn shown(value: &Value, unit: &str) -> String {
    if unit.is_empty() {
        value.to_string()
    } else {
        format!("{} {unit}", fixed3(value.as_f64().expect("a number")))
    }
}

/// Loads the model's page and waits for its first answer and its examples' numbers.
async fn open_model(page: &Page, key: &str) {
    crate::page::open_model(page, key, &format!("/?model={key}")).await;
    page.wait_for(
        &format!("the {key} page's examples"),
        "document.documentElement.dataset.examples === 'filled'",
    )
    .await;
}

/// The query string of each of the model's worked examples, in order.
async fn examples_of(page: &Page, key: &str) -> Vec<String> {
    let params = page.execute(
        "return [...document.querySelectorAll(`#${arguments[0]}-examples [data-model-example]`)].map((a) => a.dataset.params);",
        vec![json!(key)],
    )
    .await;
    serde_json::from_value(params).expect("the examples' parameters")
}

#[test]
fn every_show_in_the_simulator_button_of_a_model_loads_its_case_keeps_model_and_shows_its_api_answer()
 {
    with_page(|page| async move {
        for model in &MODELS {
            let key = model.key;
            open_model(&page, key).await;
            let examples = examples_of(&page, key).await;
            assert!(examples.len() >= 2, "{key}: {examples:?}");
            // The double integrator's examples are not this page's: nothing asks for them.
            let asked = page.eval("return performance.getEntriesByType('resource').map((e) => e.name) \
                   .filter((name) => name.includes('/solve?x0=-5&v0=-1&u_max=10') || name.includes('/solve?x0=8&v0=2&u_max=3'));").await;
            assert_eq!(asked, json!([]), "{key}");
            for (k, params) in examples.iter().enumerate() {
                let answer = page.api_json(&format!("{}?{params}", model.solve)).await;
                assert!(answer["t_final"].is_f64(), "{key} {params}: {answer}");
                // The example's own numbers are the API's.
                let t_final = shown(&answer["t_final"], "s");
                let in_example = page.execute(
                    "return [...document.querySelectorAll(`#${arguments[0]}-examples [data-model-example]`)][arguments[1]] \
                       .querySelector('[data-answer=\"t_final\"]').textContent;",
                    vec![json!(key), json!(k)],
                )
                .await;
                assert_eq!(in_example, json!(t_final), "{key} example {params}");

                page.client
                    .find(fantoccini::Locator::Css(&format!(
                        "#{key}-examples .example-grid > article:nth-child({}) [data-load-model-example]",
                        k + 1
                    )))
                    .await
                    .expect("the example's button")
                    .click()
                    .await
                    .expect("click Show in the simulator");
                let expected: Vec<(&str, String)> = model
                    .results
                    .iter()
                    .map(|(name, pointer, unit)| {
                        let value = answer.pointer(pointer).unwrap_or(&Value::Null);
                        (*name, shown(value, unit))
                    })
                    .collect();
                // The examples' queries are plain name=value pairs.
                let wanted: Vec<(&str, &str)> = params
                    .split('&')
                    .filter_map(|pair| pair.split_once('='))
                    .collect();
                page.wait_for(
                    &format!("{key} {params}: the results {expected:?} and the address"),
                    &format!(
                        "(() => {{ const search = new URLSearchParams(location.search); \
                         return {} .every(([name, text]) => document.querySelector(`#{key} [data-result=\"${{name}}\"]`).textContent === text) \
                           && search.get('model') === '{key}' \
                           && {} .every(([name, value]) => search.get(name) === value \
                                && document.querySelector(`#{key} input.number[name=\"${{name}}\"]`).value === value); }})()",
                        json!(expected),
                        json!(wanted)
                    ),
                )
                .await;
            }
        }
        assert_no_console_errors(&page).await;
    });
}

/// What a header link leads to: its href, the hash after a click, and the model the target is
/// for (its `data-for`), whether it is displayed and where its top is in the window.
async fn follow(page: &Page, text: &str) -> Value {
    let link = page
        .client
        .find(fantoccini::Locator::XPath(&format!(
            "//nav//ul[contains(@class, 'nav-list')]//a[normalize-space() = '{text}']"
        )))
        .await
        .unwrap_or_else(|error| panic!("the header's {text} link: {error}"));
    let href = link.attr("href").await.expect("href").unwrap_or_default();
    link.click().await.expect("click the link");
    page.wait_for(
        &format!("the hash {href}"),
        &format!("location.hash === {}", json!(href)),
    )
    .await;
    page.execute(
        "const target = document.querySelector(location.hash); \
         return { href: arguments[0], model: target ? target.dataset.for : null, \
                  displayed: target ? target.getClientRects().length > 0 : false, \
                  top: target ? target.getBoundingClientRect().top : null, height: innerHeight };",
        vec![json!(href)],
    )
    .await
}

#[test]
fn each_models_theory_examples_and_faq_links_land_on_its_own_content() {
    with_page(|page| async move {
        for key in ["", "jerk", "oscillator", "crane", "axes"] {
            if key.is_empty() {
                crate::page::open(&page, "/").await;
            } else {
                open_model(&page, key).await;
            }
            for (text, part) in [
                ("Theory", "theory"),
                ("Examples", "examples"),
                ("FAQ", "faq"),
            ] {
                let landed = follow(&page, text).await;
                let id = if key.is_empty() {
                    format!("#{part}")
                } else {
                    format!("#{key}-{part}")
                };
                assert_eq!(landed["href"], json!(id), "{key} {text}: {landed}");
                assert_eq!(landed["model"], json!(key), "{key} {text}: {landed}");
                assert_eq!(landed["displayed"], json!(true), "{key} {text}: {landed}");
                let top = landed["top"].as_f64().unwrap_or(f64::NAN);
                assert!(
                    (-2.0..200.0).contains(&top),
                    "{key} {text}: the section is not scrolled to: {landed}"
                );
            }
            // Of the explanation, only this model's parts are displayed.
            let others = page
                .execute(
                    "return [...document.querySelectorAll('[data-for]')] \
                   .filter((e) => e.getClientRects().length > 0 && e.dataset.for !== arguments[0]) \
                   .map((e) => e.id || e.dataset.for);",
                    vec![json!(key)],
                )
                .await;
            assert_eq!(
                others,
                json!([]),
                "{key}: another model's explanation is shown"
            );
        }
    });
}

#[test]
fn the_double_integrators_headline_names_the_target_the_options_set() {
    with_page(|page| async move {
        // [the case, what its headline says, what it does not say]
        for (query, says, lacks) in [
            ("x0=8&v0=2&u_max=3", &["origin"][..], &[][..]),
            (
                "x0=0&v0=0&u_max=2&x_target=5&v_target=1.5",
                &["x = 5 m", "1.5 m/s"],
                &["origin"],
            ),
            (
                "x0=8&v0=2&u_max=3&x_target=-2",
                &["rest", "x = \u{2212}2 m"],
                &[],
            ),
        ] {
            crate::page::open_answered(&page, query).await;
            let headline = crate::page::text_of(&page, "#page-title").await;
            for part in says {
                assert!(headline.contains(part), "{query}: {headline}");
            }
            for part in lacks {
                assert!(!headline.contains(part), "{query}: {headline}");
            }
        }
    });
}
