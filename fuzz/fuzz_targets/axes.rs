//! The many-axes solver on any floats (NaN, infinities, subnormals, the extremes), in
//! both orders and every synchronization, with or without a duration: a `Problem` is
//! refused or solved, or the solve refused; a solution's arcs are contiguous and finite,
//! every axis of a synchronized move ends at t_final; nothing panics or hangs.
#![no_main]

use bangbang::control::axes::{AxisInput, Problem, Synchronization, solve};
use libfuzzer_sys::fuzz_target;

fn float(bytes: &[u8]) -> f64 {
    let mut word = [0u8; 8];
    word[..bytes.len().min(8)].copy_from_slice(&bytes[..bytes.len().min(8)]);
    f64::from_le_bytes(word)
}

/// One axis from 9 floats and a byte of flags (which limits are given).
fn axis(bytes: &[u8], flags: u8, third: bool) -> AxisInput {
    let value = |i: usize| float(&bytes[8 * i..8 * i + 8]);
    let given = |bit: u8, i: usize| (flags & bit != 0).then(|| value(i));
    AxisInput {
        x0: value(0),
        v0: value(1),
        x_target: value(2),
        v_target: value(3),
        v_max: given(1, 4),
        v_min: given(2, 5),
        a_max: given(4, 6).or((!third).then(|| value(6))),
        a_min: given(8, 7),
        j_max: third.then(|| value(8)),
        ..AxisInput::default()
    }
}

fuzz_target!(|data: &[u8]| {
    const AXIS: usize = 73;
    if data.len() < 2 + AXIS {
        return;
    }
    let (head, rest) = data.split_at(2);
    let third = head[0] & 1 != 0;
    let sync = [
        Synchronization::Time,
        Synchronization::Phase,
        Synchronization::None,
    ][usize::from(head[0] >> 1) % 3];
    let duration = (head[0] & 0x80 != 0).then(|| f64::from(head[1]) / 16.0);
    let inputs: Vec<AxisInput> = rest
        .chunks_exact(AXIS)
        .take(4)
        .map(|chunk| axis(&chunk[..72], chunk[72], third))
        .collect();
    let Ok(problem) = Problem::new(&inputs, sync, duration) else {
        return;
    };
    let Ok(solution) = solve(&problem) else {
        return;
    };
    assert!(
        solution.t_final.is_finite() && solution.t_final >= 0.0,
        "{problem:?}"
    );
    for axis in &solution.axes {
        let mut t = 0.0;
        for arc in &axis.arcs {
            assert_eq!(arc.t_start, t, "{problem:?}: contiguous");
            assert!(arc.t_end >= arc.t_start, "{problem:?}");
            for value in [arc.end.x, arc.end.v, arc.end.a, arc.u] {
                assert!(value.is_finite(), "{problem:?}: {arc:?}");
            }
            t = arc.t_end;
        }
        if sync != Synchronization::None && !axis.arcs.is_empty() {
            assert_eq!(t, solution.t_final, "{problem:?}");
        }
    }
    let trajectory = solution.sample(16);
    assert!(trajectory.t.iter().all(|t| t.is_finite()), "{problem:?}");
});
