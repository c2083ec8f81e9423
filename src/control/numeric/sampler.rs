//! The sampler every model's trajectory shares: evenly spaced instants with every arc
//! boundary included exactly.

/// Emits `n` instants evenly spaced over [0, t_final] and their states, plus every
/// `boundary` (the instant where one arc ends and the next begins, with the state there
/// and the next arc's control) exactly, when it is not already one of them: an interior
/// grid instant within rounding of a boundary (4 ε·t_final) is replaced by it; the first
/// and last never are. So at least `n` points are emitted, strictly ascending. A
/// boundary that is not inside (0, t_final), or that rounds to the one before it (its
/// arc lasts less than a rounding unit), adds no point. `n` below 2 is taken as 2.
/// Without arcs (`moving` false: already at the target) the trajectory is the single
/// point t = 0.
///
/// `boundaries` are the starts of the arcs after the first, ascending; `state_at` gives
/// the state at any other instant.
pub(crate) fn sample<S: Copy>(
    n: usize,
    t_final: f64,
    moving: bool,
    boundaries: impl Iterator<Item = (f64, S)>,
    state_at: impl Fn(f64) -> S,
    mut push: impl FnMut(f64, S),
) {
    if !moving {
        push(0.0, state_at(0.0));
        return;
    }
    let n = n.max(2);
    let last = (n - 1) as f64;
    let snap = 4.0 * f64::EPSILON * t_final;
    let mut boundaries = boundaries
        .filter(|&(t, _)| 0.0 < t && t < t_final)
        .peekable();
    let mut previous = f64::NEG_INFINITY;
    for i in 0..n {
        let mut t = t_final * (i as f64 / last);
        let interior = 0 < i && i < n - 1;
        let mut state = None;
        while let Some(&(t_boundary, boundary)) = boundaries.peek() {
            if t_boundary <= previous {
                boundaries.next();
            } else if interior && (t - t_boundary).abs() <= snap {
                t = t_boundary;
                state = Some(boundary);
                boundaries.next();
                break;
            } else if t > t_boundary {
                push(t_boundary, boundary);
                previous = t_boundary;
                boundaries.next();
            } else {
                break;
            }
        }
        push(t, state.unwrap_or_else(|| state_at(t)));
        previous = t;
    }
}
