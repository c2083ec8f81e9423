//! The many-axes answers as JSON and CSV: the solution (per axis its least time, blocked
//! spans, switch times and arcs, shaped as the one-axis models' arcs), and the
//! trajectory's columns `t`, `x_k`, `v_k`, `a_k` for each axis k from 1.

use crate::control::axes::{AxisSolution, Order, Solution, Trajectory};
use crate::control::jerk::Arc;
use crate::http::contract::columns;
use axum::response::Response;
use serde::ser::{Serialize, SerializeMap, Serializer};
use utoipa::ToSchema;

/// A second-order arc: constant acceleration `u` from `t_start` to `t_end`.
#[derive(Debug, serde::Serialize, ToSchema)]
pub struct SecondArcBody {
    /// The acceleration on this arc (m/s²): a_max, a_min, or between them while the
    /// axis waits for the others, or 0 on a cruise.
    u: f64,
    t_start: f64,
    t_end: f64,
    x_start: f64,
    v_start: f64,
    x_end: f64,
    v_end: f64,
}

/// A third-order arc: constant jerk `j` from `t_start` to `t_end`.
#[derive(Debug, serde::Serialize, ToSchema)]
pub struct ThirdArcBody {
    /// The jerk on this arc (m/s³): ±j_max on the fastest axis, less on one slowed down,
    /// 0 while a limit holds.
    j: f64,
    t_start: f64,
    t_end: f64,
    x_start: f64,
    v_start: f64,
    a_start: f64,
    x_end: f64,
    v_end: f64,
    a_end: f64,
}

/// An arc, shaped by the order.
#[derive(Debug, serde::Serialize, ToSchema)]
#[serde(untagged)]
pub enum AxisArcBody {
    Second(SecondArcBody),
    Third(ThirdArcBody),
}

fn arc_body(order: Order, arc: &Arc) -> AxisArcBody {
    match order {
        Order::Second => AxisArcBody::Second(SecondArcBody {
            u: arc.start.a,
            t_start: arc.t_start,
            t_end: arc.t_end,
            x_start: arc.start.x,
            v_start: arc.start.v,
            x_end: arc.end.x,
            v_end: arc.end.v,
        }),
        Order::Third => AxisArcBody::Third(ThirdArcBody {
            j: arc.u,
            t_start: arc.t_start,
            t_end: arc.t_end,
            x_start: arc.start.x,
            v_start: arc.start.v,
            a_start: arc.start.a,
            x_end: arc.end.x,
            v_end: arc.end.v,
            a_end: arc.end.a,
        }),
    }
}

/// One axis of the answer.
#[derive(Debug, serde::Serialize, ToSchema)]
pub struct AxisBody {
    /// The axis's own least time, alone (s).
    t_min: f64,
    /// The spans of time (s) longer than t_min in which this axis cannot arrive, each
    /// `[from, to]`: a synchronized move ends at neither inside one. Empty for most axes.
    blocked: Vec<[f64; 2]>,
    /// The instants its control changes (s), ascending.
    switch_times: Vec<f64>,
    /// Its arcs, contiguous from 0 to its arrival: `{u, …, x, v}` in second order,
    /// `{j, …, x, v, a}` in third. Their states are exact; `t_start` and `t_end` are
    /// absolute times, so an arc much shorter than the move has its duration only to a
    /// rounding unit of them: integrate an arc from its own start state.
    arcs: Vec<AxisArcBody>,
}

impl AxisBody {
    fn new(order: Order, axis: &AxisSolution) -> AxisBody {
        AxisBody {
            t_min: axis.t_min,
            blocked: axis.blocked.iter().map(|&(lo, hi)| [lo, hi]).collect(),
            switch_times: axis.switch_times(),
            arcs: axis.arcs.iter().map(|arc| arc_body(order, arc)).collect(),
        }
    }
}

/// The many-axes answer.
#[derive(Debug, serde::Serialize, ToSchema)]
#[schema(as = AxesSolution)]
pub struct AxesSolutionBody {
    /// 2 (no j_max: every axis a double integrator) or 3 (j_max on every axis).
    #[schema(minimum = 2, maximum = 3)]
    order: u8,
    /// The synchronization used: the one asked for, or time when phase was asked and
    /// the start or target does not allow a straight line.
    #[schema(value_type = String, example = "time")]
    synchronization: &'static str,
    /// Why phase synchronization fell back to time; null otherwise.
    #[schema(required = true)]
    reason: Option<String>,
    /// When the last axis arrives (s): with time or phase every axis arrives then.
    t_final: f64,
    /// The axis (from 1) whose least time, blocked span or limit sets t_final.
    #[schema(minimum = 1, maximum = 16)]
    limiting_axis: usize,
    /// One entry per axis, in the request's order.
    axes: Vec<AxisBody>,
}

impl From<&Solution> for AxesSolutionBody {
    fn from(solution: &Solution) -> AxesSolutionBody {
        AxesSolutionBody {
            order: if solution.order == Order::Second {
                2
            } else {
                3
            },
            synchronization: solution.synchronization.name(),
            reason: solution.reason.clone(),
            t_final: solution.t_final,
            limiting_axis: solution.limiting_axis + 1,
            axes: solution
                .axes
                .iter()
                .map(|axis| AxisBody::new(solution.order, axis))
                .collect(),
        }
    }
}

/// The column names: `t`, then `x_k`, `v_k`, `a_k` for each axis k from 1.
fn column_names(axes: usize) -> Vec<String> {
    std::iter::once("t".to_owned())
        .chain((1..=axes).flat_map(|k| ["x", "v", "a"].map(|name| format!("{name}_{k}"))))
        .collect()
}

fn columns(trajectory: &Trajectory) -> Vec<&[f64]> {
    std::iter::once(trajectory.t.as_slice())
        .chain(
            trajectory
                .axes
                .iter()
                .flat_map(|axis| [axis.x.as_slice(), axis.v.as_slice(), axis.a.as_slice()]),
        )
        .collect()
}

/// A sampled many-axes move: the solution, then the columns.
pub struct AxesTrajectoryBody<'a> {
    pub solution: AxesSolutionBody,
    pub trajectory: &'a Trajectory,
}

impl Serialize for AxesTrajectoryBody<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let names = column_names(self.trajectory.axes.len());
        let mut map = serializer.serialize_map(Some(1 + names.len()))?;
        map.serialize_entry("solution", &self.solution)?;
        for (name, column) in names.iter().zip(columns(self.trajectory)) {
            map.serialize_entry(name, column)?;
        }
        map.end()
    }
}

impl utoipa::PartialSchema for AxesTrajectoryBody<'_> {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::schema::{
            AdditionalProperties, ArrayBuilder, ObjectBuilder, Schema, SchemaType, Type,
        };
        let numbers = || {
            ArrayBuilder::new()
                .items(ObjectBuilder::new().schema_type(SchemaType::new(Type::Number)))
        };
        ObjectBuilder::new()
            .description(Some(
                "A sampled many-axes move: the solution, `t` (s, from 0 to t_final, every arc boundary of every axis included) and, for each axis k from 1, its columns `x_k` (m), `v_k` (m/s) and `a_k` (m/s²). An axis that arrives before t_final continues at its target velocity.",
            ))
            .property("solution", utoipa::openapi::Ref::from_schema_name("AxesSolution"))
            .required("solution")
            .property("t", numbers())
            .required("t")
            .property("x_1", numbers())
            .property("v_1", numbers())
            .property("a_1", numbers())
            .additional_properties(Some(AdditionalProperties::RefOr(Schema::Array(numbers().build()).into())))
            .build()
            .into()
    }
}

impl ToSchema for AxesTrajectoryBody<'_> {
    fn name() -> std::borrow::Cow<'static, str> {
        std::borrow::Cow::Borrowed("AxesTrajectory")
    }
}

/// The trajectory as CSV, with the same column names.
pub fn csv(trajectory: &Trajectory) -> Response {
    let header = column_names(trajectory.axes.len()).join(",");
    columns::csv_response(
        columns::csv_bytes(&header, &columns(trajectory)),
        "bangbang-axes-trajectory.csv",
    )
}
