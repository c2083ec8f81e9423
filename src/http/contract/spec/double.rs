//! The double integrator's parameters: the problem (`/solve`, `/trajectory`), the
//! time-to-go field (`/field`) and the comparison of criteria (`/compare`).

use super::figure::FRAME;
use super::parameter::{
    BOUND_MIN, DefaultValue, Kind, Operation, STATE_LIMIT, Slider, Spec, params,
};

// The problem (/solve, /trajectory).

/// The page's ranges of x0 and v0 (also the default grid of /field).
const X0_SLIDER: Slider = Slider {
    min: -10.0,
    max: 10.0,
    step: 0.1,
};
const V0_SLIDER: Slider = Slider {
    min: -5.0,
    max: 5.0,
    step: 0.1,
};

pub static X0: Spec = Spec::number("x0", -STATE_LIMIT, STATE_LIMIT)
    .required()
    .unit("m")
    .describe("Initial position x0 (m).")
    .example(8.0)
    .slider(X0_SLIDER.min, X0_SLIDER.max, X0_SLIDER.step);
pub static V0: Spec = Spec::number("v0", -STATE_LIMIT, STATE_LIMIT)
    .required()
    .unit("m/s")
    .describe("Initial velocity v0 (m/s).")
    .example(2.0)
    .slider(V0_SLIDER.min, V0_SLIDER.max, V0_SLIDER.step);
pub static U_MAX: Spec = Spec::number("u_max", BOUND_MIN, STATE_LIMIT)
    .required()
    .unit("m/s²")
    .describe("Upper control bound u_max (m/s²): the largest push, > 0.")
    .example(3.0)
    .slider(1.0, 50.0, 0.5);
pub static U_MIN: Spec = Spec::number("u_min", -STATE_LIMIT, -BOUND_MIN)
    .absent("−u_max (symmetric bounds)")
    .unit("m/s²")
    .describe("Lower control bound u_min (m/s²), < 0: the strongest push the other way.")
    .slider(-50.0, -0.5, 0.5);
pub static X_TARGET: Spec = Spec::number("x_target", -STATE_LIMIT, STATE_LIMIT)
    .default(DefaultValue::Number(0.0))
    .unit("m")
    .describe("Target position (m).")
    .slider(-10.0, 10.0, 0.1);
pub static V_TARGET: Spec = Spec::number("v_target", -STATE_LIMIT, STATE_LIMIT)
    .default(DefaultValue::Number(0.0))
    .unit("m/s")
    .describe("Target velocity (m/s): the velocity on arrival; within [v_min, v_max] when limits are given.")
    .slider(-5.0, 5.0, 0.1);
pub static V_MAX: Spec = Spec::number("v_max", BOUND_MIN, STATE_LIMIT)
    .absent("no velocity limit")
    .unit("m/s")
    .describe("Upper velocity limit v_max (m/s), > 0. A start faster than the limits is braked at full effort back to the limit first.")
    .slider(0.5, 10.0, 0.1);
pub static V_MIN: Spec = Spec::number("v_min", -STATE_LIMIT, -BOUND_MIN)
    .absent("−v_max; allowed only with v_max")
    .unit("m/s")
    .describe("Lower velocity limit v_min (m/s), < 0; only together with v_max.")
    .slider(-10.0, -0.5, 0.1);
pub static CURVE: Spec = Spec::of("curve", Kind::Flag)
.default(DefaultValue::Flag(false))
.describe(
    "Also answer the switching curve through the target as arcs (switching_curve), for drawing it.",
);
pub static CERTIFICATE: Spec = Spec::of("certificate", Kind::Flag)
    .default(DefaultValue::Flag(false))
    .describe("Also answer the maximum principle's certificate: the costate λ(0) that proves the answer optimal (certificate), or null and why (certificate_reason). On a trajectory, the costate and the switching function σ join the columns (lambda_<state entry>…, sigma), in JSON and after the others in CSV.");
pub static SAMPLES: Spec = Spec::of("samples", Kind::Count {
        min: 2,
        max: 10_000,
    })
.default(DefaultValue::Count(200))
.describe("Number of evenly spaced samples over [0, t_final]; every arc boundary (the switch instants) is added when it is not one of them.");
/// The samples of a model's trajectory, whose switches are instants rather than arc
/// boundaries at a velocity limit.
pub static SWITCH_SAMPLES: Spec = SAMPLES.describe("Number of evenly spaced samples over [0, t_final]; every switch instant is added exactly when it is not one of them.");
pub static FORMAT: Spec = Spec::of("format", Kind::Choice(&["json", "csv"]))
    .default(DefaultValue::Choice("json"))
    .describe("json, or csv (header t,x,v,u, one row per sample).");

/// The problem's parameters, shared by /solve, /trajectory and /simulate's start.
pub(super) const PROBLEM: [&Spec; 8] = [
    &X0, &V0, &U_MAX, &U_MIN, &X_TARGET, &V_TARGET, &V_MAX, &V_MIN,
];

pub static SOLVE: Operation = Operation {
    name: "solve",
    params: params![PROBLEM, [&CURVE, &CERTIFICATE]],
};

pub static TRAJECTORY: Operation = Operation {
    name: "trajectory",
    params: params![PROBLEM, [&SAMPLES, &FORMAT, &CERTIFICATE]],
};

// /field: the time-to-go over a grid, and its isochrones.

/// The most nodes a field may have: nx·nv beyond it is refused.
pub const FIELD_MAX_CELLS: u64 = 250_000;

pub static FIELD_X0: Spec = Spec {
    required: false,
    absent: Some("no start; x0 and v0 go together"),
    description: "A start to mark (m): with v0, the answer adds its time-to-go (start) and the default levels add its level.",
    ..X0
};
pub static FIELD_V0: Spec = Spec {
    required: false,
    absent: Some("no start; x0 and v0 go together"),
    description: "The start's velocity (m/s), with x0.",
    ..V0
};
/// An end of the grid along a state's axis: a state's range, `default` when absent.
const fn grid_end(name: &'static str, default: f64, unit: &'static str) -> Spec {
    Spec::number(name, -STATE_LIMIT, STATE_LIMIT)
        .default(DefaultValue::Number(default))
        .unit(unit)
}

pub static X_FROM: Spec = grid_end("x_from", X0_SLIDER.min, "m")
    .describe("The grid's first position (m); the default is the page's range of x0.");
pub static X_TO: Spec = grid_end("x_to", X0_SLIDER.max, "m")
    .describe("The grid's last position (m), greater than x_from.");
pub static V_FROM: Spec = grid_end("v_from", V0_SLIDER.min, "m/s")
    .describe("The grid's first velocity (m/s); the default is the page's range of v0.");
pub static V_TO: Spec = grid_end("v_to", V0_SLIDER.max, "m/s")
    .describe("The grid's last velocity (m/s), greater than v_from.");
pub static NX: Spec = Spec::of("nx", Kind::Count { min: 2, max: 1001 })
    .default(DefaultValue::Count(101))
    .describe("Grid points along x, both ends included; nx·nv is at most 250000.");
pub static NV: Spec = Spec::of("nv", Kind::Count { min: 2, max: 1001 })
    .default(DefaultValue::Count(101))
    .describe("Grid points along v, both ends included; nx·nv is at most 250000.");
pub static ISOCHRONES: Spec = Spec::of(
    "isochrones",
    Kind::Numbers {
        min: BOUND_MIN,
        max: STATE_LIMIT,
        max_len: 32,
    },
)
.absent("up to 8 round levels up to the largest time-to-go at the grid's corners, and the start's level when x0 and v0 are given")
.unit("s")
.describe("The levels of time-to-go to draw (s): comma-separated in a query (isochrones=1,2.5,4; empty for none), an array in JSON.");

pub static FIELD: Operation = Operation {
    name: "field",
    params: &[
        &FIELD_X0,
        &FIELD_V0,
        PROBLEM[2],
        PROBLEM[3],
        PROBLEM[4],
        PROBLEM[5],
        PROBLEM[6],
        PROBLEM[7],
        &X_FROM,
        &X_TO,
        &V_FROM,
        &V_TO,
        &NX,
        &NV,
        &ISOCHRONES,
    ],
};

// /compare: the other criteria at a chosen duration. The problem's parameters are those
// above; v_target and the velocity limits are stated again for what /compare does with
// them.

pub static COMPARE_V_TARGET: Spec = Spec {
    description: "Target velocity (m/s): the criteria are compared for a target at rest, so any value but 0 is refused (422 naming v_target).",
    ..V_TARGET
};
pub static COMPARE_V_MAX: Spec = Spec {
    absent: Some("no velocity limit, the only case /compare answers"),
    description: "Not supported by /compare: the criteria are compared without velocity limits, and any value is refused (422 naming v_max).",
    ..V_MAX
};
pub static COMPARE_V_MIN: Spec = Spec {
    absent: Some("no velocity limit, the only case /compare answers"),
    description: "Not supported by /compare: the criteria are compared without velocity limits, and any value is refused (422 naming v_min).",
    ..V_MIN
};
/// The duration of the comparison (not the simulation's [`DURATION`]).
pub static COMPARE_DURATION: Spec = Spec::number("duration", BOUND_MIN, STATE_LIMIT)
    .required()
    .unit("s")
    .describe("The duration T (s): every schedule ends at the target at rest at T. At least the minimum time t_min; a shorter one is refused (422 naming duration, with t_min in the detail).")
    .example(6.0);
pub static COMPARE_SAMPLES: Spec = Spec {
    description: "Number of evenly spaced samples of each schedule over [0, duration]; every arc boundary (each switch instant) is added when it is not one of them.",
    ..SAMPLES
};

pub static COMPARE: Operation = Operation {
    name: "compare",
    params: &[
        &X0,
        &V0,
        &U_MAX,
        &U_MIN,
        &X_TARGET,
        &COMPARE_V_TARGET,
        &COMPARE_V_MAX,
        &COMPARE_V_MIN,
        &COMPARE_DURATION,
        &COMPARE_SAMPLES,
    ],
};

pub static FIGURE: Operation = Operation {
    name: "figure",
    params: params![PROBLEM, FRAME],
};
