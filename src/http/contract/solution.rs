//! The double integrator's solution on the wire (`Solution` in the OpenAPI document),
//! as `/solve`, `/trajectory` and `/solve/batch` answer it, and its direct JSON writer.

use crate::control::Arcs;
use crate::control::double::{Arc, Case, Solution};
use crate::http::contract::certificate::CertificateFields;
use crate::http::contract::response::bodies;
use serde::Serialize;
use utoipa::ToSchema;

/// Declares the wire body of an arc in the (x, v) plane (the double integrator's, the
/// oscillator's): `u`, the times and the state at both ends, in the order the API
/// answers them, and its conversion from the model's core arc.
macro_rules! phase_arc_body {
    ($(#[$doc:meta])* $name:ident from $arc:ty, $(#[$u_doc:meta])*) => {
        $(#[$doc])*
        #[derive(Debug, serde::Serialize, utoipa::ToSchema)]
        pub struct $name {
            $(#[$u_doc])*
            u: f64,
            t_start: f64,
            t_end: f64,
            x_start: f64,
            v_start: f64,
            x_end: f64,
            v_end: f64,
        }

        impl From<&$arc> for $name {
            fn from(arc: &$arc) -> $name {
                $name {
                    u: arc.u,
                    t_start: arc.t_start,
                    t_end: arc.t_end,
                    x_start: arc.start.x,
                    v_start: arc.start.v,
                    x_end: arc.end.x,
                    v_end: arc.end.v,
                }
            }
        }
    };
}
pub(crate) use phase_arc_body;

phase_arc_body! {
    /// One constant-control piece: x(t) = x_start + v_start·τ + u·τ²/2,
    /// v(t) = v_start + u·τ, τ = t − t_start.
    ArcBody from Arc,
    /// The control on this arc (m/s²): u_max, u_min, or 0 while coasting at a limit.
}

/// Where the start lies relative to the switching curve through the target (after
/// braking into the limits): `origin` (already at the target), `on_curve`,
/// `above_curve` (brake first) or `below_curve` (push first).
#[derive(Debug, Clone, Copy, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum CaseBody {
    Origin,
    OnCurve,
    AboveCurve,
    BelowCurve,
}

/// The time-optimal solution: the inputs echoed, the arcs, and what is read off them.
#[derive(Debug, Serialize, ToSchema)]
#[schema(as = Solution)]
pub struct SolutionBody {
    x0: f64,
    v0: f64,
    u_max: f64,
    u_min: f64,
    x_target: f64,
    v_target: f64,
    /// Null when there is no velocity limit.
    #[schema(required = true)]
    v_max: Option<f64>,
    /// Null when there is no velocity limit.
    #[schema(required = true)]
    v_min: Option<f64>,
    case: CaseBody,
    /// The pieces' names: rest, bang, bang_bang, bang_coast, coast_bang,
    /// bang_coast_bang, or brake_then_ and one of those (the start was outside the
    /// velocity limits), or brake_then_rest.
    profile: &'static str,
    /// Minimum time to reach the target (s).
    t_final: f64,
    /// When the control first changes (s); null when it never does.
    #[schema(required = true)]
    t_switch: Option<f64>,
    /// Number of control changes: 0, 1 or 2.
    #[schema(minimum = 0, maximum = 2)]
    switches: u8,
    /// Every instant the control changes (s), ascending.
    switch_times: Vec<f64>,
    /// The control from t = 0 (m/s²); null at the target.
    #[schema(required = true)]
    first_control: Option<f64>,
    /// The control after the first switch (m/s²); null when there is no switch.
    #[schema(required = true)]
    second_control: Option<f64>,
    /// Position at the first switch (m); null when there is no switch.
    #[schema(required = true)]
    x_switch: Option<f64>,
    /// Velocity at the first switch (m/s); null when there is no switch.
    #[schema(required = true)]
    v_switch: Option<f64>,
    /// Constant-control pieces (at most 4), contiguous from 0 to t_final; empty at the target.
    arcs: Vec<ArcBody>,
    /// With curve=true only: the switching curve through the target as arcs, each
    /// running into the target side from t = 0: the half-parabolas under u_max and
    /// u_min that end at the target, and coast lines (u = 0) at the velocity limits.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    switching_curve: Option<Vec<ArcBody>>,
    #[serde(flatten)]
    certified: CertificateFields,
}

impl SolutionBody {
    pub fn new(solution: &Solution, curve: bool) -> SolutionBody {
        let problem = solution.problem();
        let target = problem.target();
        let limits = problem.limits();
        let switch = solution.switch();
        SolutionBody {
            x0: problem.x0(),
            v0: problem.v0(),
            u_max: problem.u_max(),
            u_min: problem.u_min(),
            x_target: target.x(),
            v_target: target.v(),
            v_max: limits.map(|l| l.v_max()),
            v_min: limits.map(|l| l.v_min()),
            case: match solution.case() {
                Case::Origin => CaseBody::Origin,
                Case::OnCurve => CaseBody::OnCurve,
                Case::AboveCurve => CaseBody::AboveCurve,
                Case::BelowCurve => CaseBody::BelowCurve,
            },
            profile: solution.profile(),
            t_final: solution.t_final(),
            t_switch: switch.map(|s| s.t),
            // At most 2 (the body's type says so in the schema).
            switches: solution.switches() as u8,
            switch_times: solution.switches_iter().map(|s| s.t).collect(),
            first_control: solution.first_control(),
            second_control: solution.second_control(),
            x_switch: switch.map(|s| s.x),
            v_switch: switch.map(|s| s.v),
            arcs: bodies(solution.arcs()),
            switching_curve: curve.then(|| bodies(&solution.switching_curve_arcs())),
            certified: CertificateFields::default(),
        }
    }

    /// The body with `certificate=true`'s fields when `asked`.
    pub fn certified(self, solution: &Solution, asked: bool) -> SolutionBody {
        SolutionBody {
            certified: CertificateFields::of(asked, || solution.certificate()),
            ..self
        }
    }
}

impl SolutionBody {
    /// The body's JSON, in one buffer sized for it, by serde's derive (a hand-written
    /// writer is not worth it on `bench/load.sh`: bench/README.md, "2026-12-18: the
    /// standard layers").
    pub fn json(&self) -> serde_json::Result<Vec<u8>> {
        // A number takes at most 24 bytes with its key; a solution has at most 16 arcs'
        // worth of them with the switching curve.
        let mut bytes = Vec::with_capacity(
            if self.switching_curve.is_some() || self.certified.is_asked() {
                2048
            } else {
                1024
            },
        );
        serde_json::to_writer(&mut bytes, self).map(|()| bytes)
    }
}

impl From<&Solution> for SolutionBody {
    fn from(solution: &Solution) -> SolutionBody {
        SolutionBody::new(solution, false)
    }
}
