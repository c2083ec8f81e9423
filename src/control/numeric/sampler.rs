//! The instants at which a piecewise solution is sampled: `n` evenly spaced over
//! [0, t_final], plus every boundary between two arcs, exactly.
//!
//! The models share this rule so that a chart drawn from any of them has a point at
//! every switch. A grid time within 4 rounding units of t_final of a boundary is
//! replaced by the boundary (so two nearly equal times never appear); a boundary that
//! rounds to 0, to t_final or to the boundary before it adds nothing. The result is
//! strictly ascending, from 0 to t_final, with at least `n` instants (`n` below 2 is
//! taken as 2); with t_final = 0 it is the single instant 0.

/// One sampling instant: its time and, when it is the boundary where arc `index + 1`
/// begins, that index, so the caller can take the arc's start state rather than
/// integrate to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Instant {
    pub t: f64,
    pub boundary: Option<usize>,
}

/// The sampling instants for `boundaries` (the start times of the second and later
/// arcs, ascending) over [0, t_final].
pub(crate) fn instants(
    t_final: f64,
    n: usize,
    boundaries: impl Iterator<Item = f64>,
) -> Vec<Instant> {
    if t_final.is_nan() || t_final <= 0.0 {
        return vec![Instant {
            t: 0.0,
            boundary: None,
        }];
    }
    let n = n.max(2);
    let last = (n - 1) as f64;
    let snap = 4.0 * f64::EPSILON * t_final;
    let mut boundaries = boundaries
        .enumerate()
        .filter(|&(_, t)| 0.0 < t && t < t_final)
        .peekable();
    let mut out = Vec::with_capacity(n + 8);
    let mut previous = f64::NEG_INFINITY;
    for i in 0..n {
        let mut t = t_final * (i as f64 / last);
        let interior = 0 < i && i < n - 1;
        let mut boundary = None;
        while let Some(&(index, t_boundary)) = boundaries.peek() {
            if t_boundary <= previous {
                boundaries.next();
            } else if interior && (t - t_boundary).abs() <= snap {
                t = t_boundary;
                boundary = Some(index);
                boundaries.next();
                break;
            } else if t > t_boundary {
                out.push(Instant {
                    t: t_boundary,
                    boundary: Some(index),
                });
                previous = t_boundary;
                boundaries.next();
            } else {
                break;
            }
        }
        out.push(Instant { t, boundary });
        previous = t;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_boundary_is_an_instant_and_the_times_ascend() {
        let got = instants(3.0, 4, [0.5, 1.0, 2.5].into_iter());
        let times: Vec<f64> = got.iter().map(|i| i.t).collect();
        assert_eq!(times, vec![0.0, 0.5, 1.0, 2.0, 2.5, 3.0]);
        assert_eq!(got[1].boundary, Some(0));
        assert_eq!(got[2].boundary, Some(1));
        assert_eq!(got[3].boundary, None);
        assert_eq!(got[4].boundary, Some(2));
    }

    #[test]
    fn a_boundary_at_an_end_or_repeated_adds_nothing() {
        let got = instants(2.0, 3, [0.0, 1.0, 1.0, 2.0].into_iter());
        let times: Vec<f64> = got.iter().map(|i| i.t).collect();
        assert_eq!(times, vec![0.0, 1.0, 2.0]);
        assert_eq!(instants(0.0, 10, [].into_iter()).len(), 1);
    }
}
