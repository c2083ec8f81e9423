//! Sampling a jerk-limited solution: the state at any time, and evenly spaced samples
//! with every switch instant included exactly.

use super::solve::{Arc, Solution, advance};

/// The state and the jerk applied from that instant on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    pub x: f64,
    pub v: f64,
    pub a: f64,
    /// The jerk applied from this instant (0 once at rest at the target).
    pub j: f64,
}

/// Columnar samples of a trajectory: `t[i]`, `x[i]`, `v[i]`, `a[i]`, and `j[i]`, the
/// jerk applied from `t[i]`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Samples {
    pub t: Vec<f64>,
    pub x: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
    pub j: Vec<f64>,
}

impl Samples {
    fn with_capacity(n: usize) -> Samples {
        Samples {
            t: Vec::with_capacity(n),
            x: Vec::with_capacity(n),
            v: Vec::with_capacity(n),
            a: Vec::with_capacity(n),
            j: Vec::with_capacity(n),
        }
    }

    fn push(&mut self, t: f64, state: State) {
        self.t.push(t);
        self.x.push(state.x);
        self.v.push(state.v);
        self.a.push(state.a);
        self.j.push(state.j);
    }

    pub fn len(&self) -> usize {
        self.t.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
}

impl Arc {
    /// (x, v, a) at time `t` within this arc, integrated exactly under constant jerk:
    /// forward from the start in the arc's first half, backward from its end in the
    /// second, so both ends are met exactly.
    #[inline]
    pub fn state_at(&self, t: f64) -> (f64, f64, f64) {
        let midpoint = self.t_start + 0.5 * (self.t_end - self.t_start);
        if t <= midpoint {
            advance(
                (self.x_start, self.v_start, self.a_start),
                self.j,
                t - self.t_start,
            )
        } else {
            advance((self.x_end, self.v_end, self.a_end), self.j, t - self.t_end)
        }
    }
}

impl Solution {
    /// The state at time `t`, clamped to [0, t_final] (NaN is taken as 0).
    pub fn state_at(&self, t: f64) -> State {
        let t = if t.is_nan() {
            0.0
        } else {
            t.clamp(0.0, self.t_final())
        };
        let arcs = self.arcs();
        let Some(arc) = arcs.iter().find(|arc| t < arc.t_end).or(arcs.last()) else {
            let problem = self.problem();
            return State {
                x: problem.x0(),
                v: problem.v0(),
                a: problem.a0(),
                j: 0.0,
            };
        };
        let (x, v, a) = arc.state_at(t);
        let j = if t >= self.t_final() { 0.0 } else { arc.j };
        State { x, v, a, j }
    }

    /// `n` samples evenly spaced over [0, t_final], plus every instant where one arc
    /// ends and the next begins, exactly (an interior grid time within rounding of one
    /// is replaced by it), strictly ascending. At the target the trajectory is the
    /// single point t = 0. `n` below 2 is taken as 2.
    pub fn sample(&self, n: usize) -> Samples {
        let t_final = self.t_final();
        let arcs = self.arcs();
        if arcs.is_empty() {
            let mut samples = Samples::with_capacity(1);
            samples.push(0.0, self.state_at(0.0));
            return samples;
        }
        let n = n.max(2);
        let last = (n - 1) as f64;
        let snap = 4.0 * f64::EPSILON * t_final;
        let mut boundaries = arcs[1..]
            .iter()
            .map(|arc| {
                (
                    arc.t_start,
                    State {
                        x: arc.x_start,
                        v: arc.v_start,
                        a: arc.a_start,
                        j: arc.j,
                    },
                )
            })
            .filter(|&(t, _)| 0.0 < t && t < t_final)
            .peekable();
        let mut samples = Samples::with_capacity(n + arcs.len());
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
                    samples.push(t_boundary, boundary);
                    previous = t_boundary;
                    boundaries.next();
                } else {
                    break;
                }
            }
            samples.push(t, state.unwrap_or_else(|| self.state_at(t)));
            previous = t;
        }
        samples
    }
}
