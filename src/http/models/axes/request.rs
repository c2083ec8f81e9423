//! Reading a many-axes request: the axes from the query string's lists (one value per
//! axis, or one for every axis) or from a JSON body's `axes` objects, then the
//! synchronization and the duration. The core's refusals name the parameter as the
//! request gave it: `v_max` in a query (the detail says which axis), `axes[1].v_max` in
//! a body.

use super::parameters::{self as p, LISTS};
use crate::control::axes::{AxesError, AxisInput, Problem, Synchronization};
use crate::control::problem::ProblemParameter;
use crate::http::contract::error::{ApiError, ProblemKind};
use crate::http::contract::params::Params;

/// How the request named its per-axis parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Naming {
    /// `v_max`, one list for every axis.
    Lists,
    /// `axes[k].v_max`.
    Objects,
}

impl Naming {
    /// The core's refusal as a 422 that names the parameter this way.
    pub fn refused(self, error: &AxesError) -> ApiError {
        let name = error.field().name();
        match (self, error.axis) {
            (Naming::Objects, Some(axis)) => {
                let parameter = format!("axes[{axis}].{name}");
                let detail = format!("{parameter}: {}", error.error);
                ApiError::parameter(ProblemKind::OutOfRange, &parameter, detail)
            }
            _ => ApiError::parameter(ProblemKind::OutOfRange, name, error.to_string()),
        }
    }
}

/// The fields of an axis, in [`LISTS`]' order.
fn set(input: &mut AxisInput, index: usize, value: f64) {
    let optional = Some(value);
    match index {
        0 => input.x0 = value,
        1 => input.v0 = value,
        2 => input.a0 = value,
        3 => input.x_target = value,
        4 => input.v_target = value,
        5 => input.a_target = value,
        6 => input.v_max = optional,
        7 => input.v_min = optional,
        8 => input.a_max = optional,
        9 => input.a_min = optional,
        _ => input.j_max = optional,
    }
}

/// The axes from the query string's lists: a list of one value applies to every axis;
/// the others must all be as long.
pub fn from_lists(params: &mut Params) -> Result<Problem, ApiError> {
    let mut lists = Vec::with_capacity(LISTS.len());
    for spec in LISTS {
        let list = params
            .optional_numbers(spec)?
            .filter(|list| !list.is_empty());
        if list.is_none() && spec.required {
            return Err(ApiError::parameter(
                ProblemKind::MissingParameter,
                spec.name,
                format!(
                    "{} is required: one value per axis, comma-separated (or one for every axis)",
                    spec.name
                ),
            ));
        }
        lists.push(list);
    }
    let count = lists.iter().flatten().map(Vec::len).max().unwrap_or(1);
    if let Some((spec, list)) = LISTS.iter().zip(&lists).find_map(|(spec, list)| {
        list.as_ref()
            .filter(|list| list.len() != 1 && list.len() != count)
            .map(|list| (spec, list))
    }) {
        return Err(ApiError::parameter(
            ProblemKind::OutOfRange,
            spec.name,
            format!(
                "{} lists {} values but another parameter lists {count}: give one value per axis, or one for every axis",
                spec.name,
                list.len()
            ),
        ));
    }
    let mut inputs = vec![AxisInput::default(); count];
    for (index, list) in lists.iter().enumerate() {
        for (k, input) in inputs.iter_mut().enumerate() {
            if let Some(list) = list {
                set(
                    input,
                    index,
                    if list.len() == 1 { list[0] } else { list[k] },
                );
            }
        }
    }
    problem(params, &inputs, Naming::Lists)
}

/// The axes from a JSON body's objects.
pub fn from_objects(params: &mut Params) -> Result<Problem, ApiError> {
    let Some(items) = params.optional_objects(&p::AXES)? else {
        return Err(ApiError::parameter(
            ProblemKind::MissingParameter,
            p::AXES.name,
            "axes is required: an array of 1 to 16 objects, each an axis's x0, x_target and limits",
        ));
    };
    let mut inputs = Vec::with_capacity(items.len());
    for (k, mut item) in items.into_iter().enumerate() {
        let mut input = AxisInput::default();
        for (index, spec) in p::AXIS.params.iter().enumerate() {
            let value = if spec.required {
                Some(item.number(spec))
            } else {
                item.optional_number(spec).transpose()
            };
            if let Some(value) = value {
                set(
                    &mut input,
                    index,
                    value.map_err(|error| error.inside(p::AXES.name, k))?,
                );
            }
        }
        inputs.push(input);
    }
    problem(params, &inputs, Naming::Objects)
}

fn problem(params: &mut Params, inputs: &[AxisInput], naming: Naming) -> Result<Problem, ApiError> {
    let sync = match params.optional_choice(&p::SYNCHRONIZATION)? {
        Some("phase") => Synchronization::Phase,
        Some("none") => Synchronization::None,
        Some(_) | None => Synchronization::Time,
    };
    let duration = params.optional_number(&p::DURATION)?;
    Problem::new(inputs, sync, duration).map_err(|error| naming.refused(&error))
}

/// `samples` and whether `format` asks for CSV.
pub fn sampling(params: &mut Params) -> Result<(usize, bool), ApiError> {
    crate::http::endpoints::model::sampling(params, &p::AXES_SAMPLES, &p::AXES_FORMAT)
}
