//! The solver on any floats (NaN, infinities, subnormals, the extremes): the classic
//! problem from the first three, and with 41 more bytes the general one (target,
//! u_min, velocity limits). A `Problem` is refused or solved; a solution is finite,
//! its arcs are contiguous, and its samples, states and switching curve are finite;
//! the other criteria at a chosen duration (`compare`) and the isochrone through the
//! start (`field`) are answered or refused; nothing panics.
#![no_main]

use bangbang::control::{Arcs, ControlBounds, PhaseState, Problem, VelocityLimits, solve};
use libfuzzer_sys::fuzz_target;

fn float(bytes: &[u8]) -> f64 {
    let mut word = [0u8; 8];
    word[..bytes.len().min(8)].copy_from_slice(&bytes[..bytes.len().min(8)]);
    f64::from_le_bytes(word)
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 24 {
        return;
    }
    let (x0, v0, u_max) = (
        float(&data[0..8]),
        float(&data[8..16]),
        float(&data[16..24]),
    );
    let n = data.get(24).map_or(2, |&n| usize::from(n) * 8);
    let fraction = data.get(25).map_or(0.5, |&f| f64::from(f) / 255.0);
    let problem = match data.get(26..).filter(|rest| rest.len() >= 41) {
        None => Problem::new(x0, v0, u_max),
        Some(rest) => {
            let (x_target, v_target, u_min, v_max, v_min) = (
                float(&rest[0..8]),
                float(&rest[8..16]),
                float(&rest[16..24]),
                float(&rest[24..32]),
                float(&rest[32..40]),
            );
            let limits = (rest[40] & 1 == 1).then(|| VelocityLimits::new(v_min, v_max));
            (|| {
                Problem::general(
                    PhaseState::start(x0, v0)?,
                    PhaseState::target(x_target, v_target)?,
                    ControlBounds::new(u_min, u_max)?,
                    limits.transpose()?,
                )
            })()
        }
    };
    let Ok(problem) = problem else {
        return;
    };
    let Ok(solution) = solve(&problem) else {
        return;
    };
    let (x_extent, v_extent) = solution.extent();
    assert!(
        x_extent.is_finite() && v_extent.is_finite(),
        "{problem:?}: solved, but the path leaves the f64 range: extent ({x_extent}, {v_extent})"
    );
    let t_final = solution.t_final();
    let mut clock = 0.0;
    let (mut x, mut v) = (problem.x0(), problem.v0());
    for arc in solution.arcs() {
        assert!(
            arc.t_start == clock
                && arc.start.x == x
                && arc.start.v == v
                && arc.t_end >= arc.t_start,
            "{problem:?}: arcs not contiguous at {arc:?}"
        );
        for value in [arc.t_end, arc.end.x, arc.end.v, arc.u] {
            assert!(value.is_finite(), "{problem:?}: {arc:?}");
        }
        (clock, x, v) = (arc.t_end, arc.end.x, arc.end.v);
    }
    let _ = solution.profile();
    for arc in solution.switching_curve_arcs() {
        for value in [arc.t_end, arc.start.x, arc.start.v, arc.end.x, arc.end.v] {
            assert!(value.is_finite(), "{problem:?}: curve {arc:?}");
        }
    }
    assert!(
        t_final.is_finite() && t_final >= 0.0,
        "{problem:?}: t_final {t_final}"
    );
    if let Some(switch) = solution.switch() {
        assert!(
            0.0 <= switch.t && switch.t <= t_final,
            "{problem:?}: {switch:?}"
        );
    }
    let samples = solution.sample(n);
    for column in [&samples.t, &samples.state.x, &samples.state.v, &samples.u] {
        assert!(column.iter().all(|value| value.is_finite()), "{problem:?}");
    }
    assert!(
        samples.t.windows(2).all(|pair| pair[0] <= pair[1]),
        "{problem:?}: times ascend"
    );
    let state = solution.state_at(t_final * fraction);
    assert!(
        state.state.x.is_finite() && state.state.v.is_finite(),
        "{problem:?}: {state:?}"
    );
    let curve = solution.switching_curve(n);
    assert!(
        curve
            .x
            .iter()
            .chain(&curve.v)
            .all(|value| value.is_finite()),
        "{problem:?}"
    );
    // The other criteria at a duration from t_min to 4·t_min: answered or refused, and
    // the answer sampled, without a panic.
    let duration = t_final * (1.0 + 3.0 * fraction);
    if let Ok(comparison) = bangbang::control::double::compare::compare(&problem, duration) {
        for schedule in comparison.schedules() {
            let _ = schedule.sample(n);
        }
    }
    // The isochrone through the start (the /field curves): answered or refused, never a
    // panic, and finite when answered.
    if let Ok(curve) = bangbang::control::double::field::isochrone(&problem, t_final) {
        assert!(
            curve
                .x
                .iter()
                .chain(&curve.v)
                .all(|value| value.is_finite()),
            "{problem:?}"
        );
    }
});
