//! The many-axes problem's parameters. Each per-axis parameter is stated once, as a
//! number ([`AXIS`], an item of a POST body's `axes`), and listed from it for the query
//! string (one value per axis, comma-separated; one value for every axis).

use crate::control::axes::MAX_AXES;
use crate::http::contract::spec::{BOUND_MIN, DefaultValue, Kind, Operation, STATE_LIMIT, Spec};
use crate::http::contract::spec::{FIGURE_HEIGHT, FIGURE_WIDTH, FORMAT, SAMPLES, THEME};

const fn state(name: &'static str, unit: &'static str, description: &'static str) -> Spec {
    Spec::number(name, -STATE_LIMIT, STATE_LIMIT)
        .default(DefaultValue::Number(0.0))
        .unit(unit)
        .describe(description)
}

const fn bound(name: &'static str, unit: &'static str, description: &'static str) -> Spec {
    Spec::number(name, BOUND_MIN, STATE_LIMIT)
        .unit(unit)
        .describe(description)
}

const fn lower(name: &'static str, unit: &'static str, description: &'static str) -> Spec {
    Spec::number(name, -STATE_LIMIT, -BOUND_MIN)
        .unit(unit)
        .describe(description)
}

pub static X0: Spec = Spec::number("x0", -STATE_LIMIT, STATE_LIMIT)
    .required()
    .unit("m")
    .describe("The axis's start position (m).")
    .example(0.0)
    .slider(-10.0, 10.0, 0.1);
pub static V0: Spec = state(
    "v0",
    "m/s",
    "The axis's start velocity (m/s), within its velocity limits. Third order moves from rest to rest in this version: 0.",
);
pub static A0: Spec = state(
    "a0",
    "m/s²",
    "The axis's start acceleration (m/s²): third order only, and 0 in this version.",
);
pub static X_TARGET: Spec = Spec::number("x_target", -STATE_LIMIT, STATE_LIMIT)
    .required()
    .unit("m")
    .describe("The axis's target position (m).")
    .example(3.0)
    .slider(-10.0, 10.0, 0.1);
pub static V_TARGET: Spec = state(
    "v_target",
    "m/s",
    "The axis's velocity at the target (m/s), within its velocity limits: second order; 0 in third order in this version.",
);
pub static A_TARGET: Spec = state(
    "a_target",
    "m/s²",
    "The axis's acceleration at the target (m/s²): third order only, and 0 in this version.",
);
pub static V_MAX: Spec = bound("v_max", "m/s", "Velocity limit v_max (m/s), > 0.")
    .absent("no velocity limit")
    .example(1.0)
    .slider(0.1, 5.0, 0.1);
pub static V_MIN: Spec =
    lower("v_min", "m/s", "Lower velocity limit v_min (m/s), < 0.").absent("−v_max");
pub static A_MAX: Spec = bound("a_max", "m/s²", "Acceleration limit a_max (m/s²), > 0: the control's bound in second order (required there), a limit in third.")
    .absent("no acceleration limit (third order only)")
    .example(2.0)
    .slider(0.1, 10.0, 0.1);
pub static A_MIN: Spec = lower(
    "a_min",
    "m/s²",
    "Lower acceleration limit a_min (m/s²), < 0.",
)
.absent("−a_max");
pub static J_MAX: Spec = bound(
    "j_max",
    "m/s³",
    "Jerk bound j_max (m/s³), > 0: on every axis for third order, on none for second order.",
)
.absent("second order (the acceleration is the control)")
.example(5.0)
.slider(0.5, 50.0, 0.5);

/// One axis's parameters, in the order the API documents them.
const AXIS_PARAMS: [&Spec; 11] = [
    &X0, &V0, &A0, &X_TARGET, &V_TARGET, &A_TARGET, &V_MAX, &V_MIN, &A_MAX, &A_MIN, &J_MAX,
];

/// One item of a POST body's `axes`.
pub static AXIS: Operation = Operation {
    name: "axes/axis",
    params: &AXIS_PARAMS,
};

pub static AXES: Spec = Spec::of(
    "axes",
    Kind::Objects {
        item: &AXIS,
        max_len: MAX_AXES,
    },
)
.required()
.describe("The axes, from 1 to 16, each its start, target and limits.");

pub static SYNCHRONIZATION: Spec = Spec::of("synchronization", Kind::Choice(&["time", "phase", "none"]))
    .default(DefaultValue::Choice("time"))
    .describe("time: every axis arrives at the least common time. phase: every axis follows one profile scaled, a straight path, when the start's and target's velocities lie along the line (rest to rest always does); otherwise time, with the reason. none: every axis in its own least time.");
pub static DURATION: Spec = bound("duration", "s", "A duration for the move (s), at least its least one and outside every axis's blocked spans: every axis then arrives exactly then (time or phase).")
    .absent("the least time");
pub static AXES_SAMPLES: Spec = Spec {
    description: "Number of evenly spaced samples over [0, t_final]; every arc boundary of every axis is added exactly when it is not one of them.",
    ..SAMPLES
};
pub static AXES_FORMAT: Spec = Spec {
    description: "json, or csv (header t,x_1,v_1,a_1,x_2,…, one row per sample).",
    ..FORMAT
};

macro_rules! listed {
    ($($name:ident = $spec:ident),+ $(,)?) => {
        $(static $name: Spec = $spec.listed(MAX_AXES);)+
    };
}
listed!(
    X0_LIST = X0,
    V0_LIST = V0,
    A0_LIST = A0,
    X_TARGET_LIST = X_TARGET,
    V_TARGET_LIST = V_TARGET,
    A_TARGET_LIST = A_TARGET,
    V_MAX_LIST = V_MAX,
    V_MIN_LIST = V_MIN,
    A_MAX_LIST = A_MAX,
    A_MIN_LIST = A_MIN,
    J_MAX_LIST = J_MAX,
);

/// The per-axis parameters as the query string lists them.
pub(super) const LISTS: [&Spec; 11] = [
    &X0_LIST,
    &V0_LIST,
    &A0_LIST,
    &X_TARGET_LIST,
    &V_TARGET_LIST,
    &A_TARGET_LIST,
    &V_MAX_LIST,
    &V_MIN_LIST,
    &A_MAX_LIST,
    &A_MIN_LIST,
    &J_MAX_LIST,
];

macro_rules! operations {
    ($($query:ident, $body:ident = $name:literal [$($extra:expr),*]);+ $(;)?) => {
        $(
            /// The query-string form: one list per per-axis parameter.
            pub static $query: Operation = Operation {
                name: $name,
                params: &[
                    LISTS[0], LISTS[1], LISTS[2], LISTS[3], LISTS[4], LISTS[5], LISTS[6],
                    LISTS[7], LISTS[8], LISTS[9], LISTS[10], &SYNCHRONIZATION, &DURATION
                    $(, $extra)*
                ],
            };
            /// The JSON-body form: the axes as objects.
            pub static $body: Operation = Operation {
                name: $name,
                params: &[&AXES, &SYNCHRONIZATION, &DURATION $(, $extra)*],
            };
        )+
    };
}
operations!(
    AXES_SOLVE, AXES_SOLVE_BODY = "axes/solve" [];
    AXES_TRAJECTORY, AXES_TRAJECTORY_BODY = "axes/trajectory" [&AXES_SAMPLES, &AXES_FORMAT];
);

/// The figures take the query-string form.
pub static AXES_FIGURE: Operation = Operation {
    name: "axes/figure",
    params: &[
        LISTS[0],
        LISTS[1],
        LISTS[2],
        LISTS[3],
        LISTS[4],
        LISTS[5],
        LISTS[6],
        LISTS[7],
        LISTS[8],
        LISTS[9],
        LISTS[10],
        &SYNCHRONIZATION,
        &DURATION,
        &FIGURE_WIDTH,
        &FIGURE_HEIGHT,
        &THEME,
    ],
};
