//! The registry of models: the one list of them. Each entry says what the shared code
//! needs of a model: its page's `?model=` key, its OpenAPI tag, its routes (solve,
//! trajectory and figure, from [`model_endpoints!`](crate::http::endpoints::model)), its
//! operations in the parameter table (for `/js/spec.js`), and its page's link preview.
//! The router, the OpenAPI tags, `/js/spec.js` and the previews iterate [`MODELS`].

use crate::control;
use crate::control::certificate::Costate;
use crate::figure::Chart;
use crate::http::contract::params::Params;
use crate::http::contract::spec::{self, Operation};
use crate::http::endpoints::solve;
use crate::http::exercise::Exercise;
use utoipa_axum::router::OpenApiRouter;

pub mod axes;
mod columns;
pub mod crane;
pub mod double;
pub mod jerk;
pub mod oscillator;

/// One model, as the shared code sees it.
pub struct Model {
    /// Its name in words, "double integrator".
    pub name: &'static str,
    /// The entries of its state, which its certificate's costate follows.
    pub costate: &'static [&'static str],
    /// The page's `?model=` value ("" for the double integrator, the page's default).
    pub page_key: &'static str,
    /// The OpenAPI tag of its operations, and what the tag says.
    pub tag: &'static str,
    pub tag_description: &'static str,
    /// Its solve, trajectory and figure routes.
    pub router: fn() -> OpenApiRouter,
    /// Its operations in the parameter table: solve, trajectory, figure.
    pub operations: [&'static Operation; 3],
    /// Its page's link preview.
    pub preview: LinkPreview,
    /// What an exercise may ask of it, and the exact answers (`None` for a model that
    /// takes no exercises yet).
    pub exercise: Option<&'static Exercise>,
}

/// What a page's link preview draws.
pub struct LinkPreview {
    /// The figure's path, `/crane/figure/sway.png`.
    pub path: &'static str,
    /// The figure's operation, whose parameters the preview's address carries.
    pub operation: &'static Operation,
    /// The parameters the page's form shows that the table does not require (the page
    /// starts from their examples too).
    pub page_fields: &'static [&'static str],
    /// The chart, for the figure's parameters.
    pub chart: fn(&mut Params) -> Option<Chart>,
}

/// Every model, the page's default first.
pub static MODELS: [Model; 5] = [
    Model {
        name: "double integrator",
        costate: &<control::double::DoubleCostate as Costate<2>>::STATE,
        page_key: "",
        tag: "solver",
        tag_description: "The double integrator ẍ = u: the exact time-optimal solution, its \
                          trajectory, the time-to-go field and the other criteria",
        router: solve::router,
        operations: [&spec::SOLVE, &spec::TRAJECTORY, &spec::FIGURE],
        preview: LinkPreview {
            path: "/figure/phase.png",
            operation: &spec::FIGURE,
            page_fields: &[],
            chart: solve::preview_chart,
        },
        exercise: Some(&double::exercise::EXERCISE),
    },
    Model {
        name: "jerk",
        costate: &<control::jerk::JerkCostate as Costate<3>>::STATE,
        page_key: "jerk",
        tag: "jerk",
        tag_description: "Jerk-limited time-optimal motion (the triple integrator)",
        router: jerk::router,
        operations: [
            &jerk::parameters::JERK_SOLVE,
            &jerk::parameters::JERK_TRAJECTORY,
            &jerk::parameters::JERK_FIGURE,
        ],
        preview: LinkPreview {
            path: "/jerk/figure/phase.png",
            operation: &jerk::parameters::JERK_FIGURE,
            page_fields: &[],
            chart: jerk::preview_chart,
        },
        exercise: Some(&jerk::exercise::EXERCISE),
    },
    Model {
        name: "oscillator",
        costate: &<control::oscillator::OscillatorCostate<'static> as Costate<2>>::STATE,
        page_key: "oscillator",
        tag: "oscillator",
        tag_description: "The harmonic oscillator x'' + ω²x = u: more switches the farther \
                          from rest",
        router: oscillator::router,
        operations: [
            &oscillator::parameters::OSC_SOLVE,
            &oscillator::parameters::OSC_TRAJECTORY,
            &oscillator::parameters::OSC_FIGURE,
        ],
        preview: LinkPreview {
            path: "/oscillator/figure/phase.png",
            operation: &oscillator::parameters::OSC_FIGURE,
            page_fields: &[],
            chart: oscillator::preview_chart,
        },
        exercise: Some(&oscillator::exercise::EXERCISE),
    },
    Model {
        name: "crane",
        costate: &<control::crane::CraneCostate as Costate<4>>::STATE,
        page_key: "crane",
        tag: "crane",
        tag_description: "The swing-free crane: a trolley with a pendulum load, moved from \
                          rest to rest with no sway",
        router: crane::router,
        operations: [
            &crane::parameters::CRANE_SOLVE,
            &crane::parameters::CRANE_TRAJECTORY,
            &crane::parameters::CRANE_FIGURE,
        ],
        preview: LinkPreview {
            path: "/crane/figure/sway.png",
            operation: &crane::parameters::CRANE_FIGURE,
            page_fields: &["length"],
            chart: crane::preview_chart,
        },
        exercise: Some(&crane::exercise::EXERCISE),
    },
    Model {
        name: "many axes",
        costate: &[],
        page_key: "axes",
        tag: "axes",
        tag_description: "Many axes at once: time-optimal motion of 1 to 16 axes, each a double \
                          integrator or jerk-limited, timed together (time or phase \
                          synchronization) or each alone",
        router: axes::router,
        operations: [
            &axes::parameters::AXES_SOLVE,
            &axes::parameters::AXES_TRAJECTORY,
            &axes::parameters::AXES_FIGURE,
        ],
        preview: LinkPreview {
            path: "/axes/figure/path.png",
            operation: &axes::parameters::AXES_FIGURE,
            page_fields: &[],
            chart: axes::chart::preview_chart,
        },
        exercise: None,
    },
];

/// The models that take exercises, each with its exercise.
pub fn exercised() -> impl Iterator<Item = (&'static Model, &'static Exercise)> {
    MODELS
        .iter()
        .filter_map(|model| model.exercise.map(|exercise| (model, exercise)))
}

/// The model whose page `?model=` names, or the page's default.
pub fn for_page(key: &str) -> &'static Model {
    MODELS
        .iter()
        .find(|model| model.page_key == key)
        .unwrap_or(&MODELS[0])
}

/// Every operation the page may call: each model's, then the double integrator's
/// other tools and the simulator.
pub fn operations() -> impl Iterator<Item = &'static Operation> {
    MODELS.iter().flat_map(|model| model.operations).chain([
        &spec::SIMULATE,
        &spec::FIELD,
        &spec::COMPARE,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::http::contract::spec::{DefaultValue, Kind};

    #[test]
    fn every_operation_names_each_parameter_once() {
        for operation in operations() {
            let names: Vec<_> = operation.names().collect();
            for (index, name) in names.iter().enumerate() {
                assert!(!names[..index].contains(name), "{}: {name}", operation.name);
            }
        }
    }

    /// The router and the OpenAPI document are built from the registry: every model's
    /// solve and trajectory are documented under its own tag, GET and POST, and its
    /// figure under `figures`; the document's tags start with the models', in order.
    #[test]
    fn every_model_is_routed_and_tagged_from_the_registry() {
        let doc = crate::http::openapi();
        for model in &MODELS {
            let [solve, trajectory, figure] = model.operations;
            for operation in [solve, trajectory] {
                let path = format!("/{}", operation.name);
                let item = doc
                    .paths
                    .paths
                    .get(&path)
                    .unwrap_or_else(|| panic!("{path}"));
                for method in [&item.get, &item.post] {
                    let tags = method.as_ref().and_then(|m| m.tags.clone());
                    assert_eq!(tags, Some(vec![model.tag.to_owned()]), "{path}");
                }
            }
            let path = format!("/{}/{{file}}", figure.name);
            assert!(doc.paths.paths.contains_key(&path), "{path}");
        }
        let tags: Vec<String> = doc
            .tags
            .unwrap_or_default()
            .into_iter()
            .map(|tag| tag.name)
            .collect();
        let models: Vec<&str> = MODELS.iter().map(|model| model.tag).collect();
        assert_eq!(&tags[..MODELS.len()], &models[..]);
    }

    #[test]
    fn every_model_has_its_own_key_tag_and_operations() {
        for (index, model) in MODELS.iter().enumerate() {
            for other in &MODELS[..index] {
                assert_ne!(model.page_key, other.page_key);
                assert_ne!(model.tag, other.tag);
                for op in other.operations {
                    assert!(model.operations.iter().all(|mine| !std::ptr::eq(*mine, op)));
                }
            }
            assert!(
                model
                    .operations
                    .iter()
                    .any(|op| std::ptr::eq(*op, model.preview.operation))
            );
        }
    }

    #[test]
    fn sliders_and_defaults_lie_within_the_allowed_range() {
        for operation in operations() {
            for spec in operation.params {
                if let Kind::Number { min, max } = spec.kind {
                    assert!(min < max, "{}", spec.name);
                    if let Some(slider) = spec.slider {
                        assert!(min <= slider.min && slider.max <= max, "{}", spec.name);
                    }
                    if let Some(DefaultValue::Number(default)) = spec.default {
                        assert!((min..=max).contains(&default), "{}", spec.name);
                    }
                    if let Some(example) = spec.example {
                        assert!((min..=max).contains(&example), "{}", spec.name);
                    }
                }
                assert!(!(spec.required && spec.default.is_some()), "{}", spec.name);
                // An optional parameter either has a default or says what absence means.
                assert!(
                    spec.required || spec.default.is_some() || spec.absent.is_some(),
                    "{}",
                    spec.name
                );
                // A default sits in its own kind.
                match (spec.kind, spec.default) {
                    (Kind::Number { .. }, Some(DefaultValue::Number(_)))
                    | (Kind::Count { .. }, Some(DefaultValue::Count(_)))
                    | (Kind::Choice(_), Some(DefaultValue::Choice(_)))
                    | (Kind::Flag, Some(DefaultValue::Flag(_)))
                    | (_, None) => {}
                    _ => panic!("{}: default of another kind", spec.name),
                }
            }
        }
    }
}
