//! The jerk-limited solver on any floats (NaN, infinities, subnormals, the extremes): a
//! `Problem` is refused or solved or its answer reported unrepresentable or unsupported;
//! a solution's arcs are contiguous and finite, its samples finite; nothing panics.
#![no_main]

use bangbang::control::Arcs;
use bangbang::control::jerk::{Problem, solve};
use libfuzzer_sys::fuzz_target;

fn float(bytes: &[u8]) -> f64 {
    let mut word = [0u8; 8];
    word[..bytes.len().min(8)].copy_from_slice(&bytes[..bytes.len().min(8)]);
    f64::from_le_bytes(word)
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 41 {
        return;
    }
    let value = |i: usize| float(&data[8 * i..8 * i + 8]);
    let flags = data[40];
    let limit = |i: usize, bit: u8| {
        (flags & bit != 0)
            .then(|| data.get(41 + 8 * i..49 + 8 * i).map(float))
            .flatten()
    };
    let (a_max, v_max) = (limit(0, 1), limit(1, 2));
    let Ok(problem) = Problem::general(
        value(0),
        value(1),
        value(2),
        value(3),
        value(4),
        a_max,
        v_max,
    ) else {
        return;
    };
    let Ok(solution) = solve(&problem) else {
        return;
    };
    let t_final = solution.t_final();
    assert!(t_final.is_finite() && t_final >= 0.0, "{problem:?}");
    let mut t = 0.0;
    for arc in solution.arcs() {
        assert_eq!(arc.t_start, t, "{problem:?}: contiguous");
        assert!(arc.t_end >= arc.t_start, "{problem:?}");
        for value in [arc.end.x, arc.end.v, arc.end.a] {
            assert!(value.is_finite(), "{problem:?}: {arc:?}");
        }
        t = arc.t_end;
    }
    let samples = solution.sample(64);
    for column in [
        &samples.t,
        &samples.state.x,
        &samples.state.v,
        &samples.state.a,
        &samples.u,
    ] {
        assert!(column.iter().all(|value| value.is_finite()), "{problem:?}");
    }
});
