//! What every model's solution is made of: constant-control [`Arc`]s over the model's
//! state, the [`Arcs`] interface that derives the rest from them (the final time, the
//! switches, the state at any instant, evenly spaced [`Samples`]), and the columns a
//! model's state is sampled into ([`ModelState`]).

use crate::control::numeric::sampler;

/// A piece of a trajectory under the constant control `u` (the acceleration of the
/// double integrator, the oscillator and the crane's trolley; the jerk of the jerk
/// model), from `t_start` to `t_end`, with the model's state at both ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arc<S> {
    pub u: f64,
    pub t_start: f64,
    pub t_end: f64,
    pub start: S,
    pub end: S,
}

/// A model's answer as its arcs, contiguous from 0 to t_final, with the problem they
/// solve: everything else is derived from them. Each model names its own
/// (`type Solution = Solved<Problem, ItsState>`) and adds what it reads off the arcs.
#[derive(Debug, Clone, PartialEq)]
pub struct Solved<P, S> {
    pub(crate) problem: P,
    pub(crate) arcs: Vec<Arc<S>>,
}

impl<P, S> Solved<P, S> {
    pub fn problem(&self) -> &P {
        &self.problem
    }
}

/// A model's state, and the columns its samples are kept in (one `Vec` a component).
pub trait ModelState: Copy {
    /// One column per component of the state.
    type Columns: std::fmt::Debug + Clone + Default + PartialEq;
    /// Empty columns with room for `capacity` samples.
    fn columns(capacity: usize) -> Self::Columns;
    /// Appends this state's components to `columns`.
    fn push_to(self, columns: &mut Self::Columns);
}

/// The state at an instant, and the control applied from that instant on (0 once the
/// target is reached).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample<S> {
    pub state: S,
    pub u: f64,
}

/// Columnar samples of a trajectory, ready to be charted: `t[i]`, the state's columns,
/// and `u[i]`, the control applied from `t[i]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Samples<S: ModelState> {
    pub t: Vec<f64>,
    pub state: S::Columns,
    pub u: Vec<f64>,
}

impl<S: ModelState> Default for Samples<S> {
    fn default() -> Samples<S> {
        Samples::with_capacity(0)
    }
}

impl<S: ModelState> Samples<S> {
    /// Empty samples with room for `capacity` of them.
    pub fn with_capacity(capacity: usize) -> Samples<S> {
        Samples {
            t: Vec::with_capacity(capacity),
            state: S::columns(capacity),
            u: Vec::with_capacity(capacity),
        }
    }

    /// Appends the sample at `t`.
    pub fn push(&mut self, t: f64, sample: Sample<S>) {
        self.t.push(t);
        sample.state.push_to(&mut self.state);
        self.u.push(sample.u);
    }

    pub fn len(&self) -> usize {
        self.t.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
}

/// A solution as its list of arcs, contiguous from 0 to t_final: the final time, the
/// switches, the state at any instant and the samples are derived from them. A model
/// says how a state moves along one of its arcs ([`Arcs::state_on`]) and where its
/// path starts.
pub trait Arcs {
    /// The model's state.
    type State: ModelState;

    /// The constant-control pieces, contiguous from 0 to t_final; empty at the target.
    fn arcs(&self) -> &[Arc<Self::State>];

    /// The state at `t` inside `arc` (t_start ≤ t ≤ t_end), integrated exactly.
    fn state_on(&self, arc: &Arc<Self::State>, t: f64) -> Self::State;

    /// The state when there are no arcs (the start, already at the target).
    fn at_rest(&self) -> Self::State;

    /// The least time to reach the target.
    fn t_final(&self) -> f64 {
        self.arcs().last().map_or(0.0, |arc| arc.t_end)
    }

    /// The instants at which the control changes, ascending. A boundary between two
    /// arcs of the same control (the double integrator's braking arc and a first arc
    /// that brakes on) is not a switch.
    fn switch_times(&self) -> impl Iterator<Item = f64> + '_ {
        self.arcs()
            .windows(2)
            .filter(|pair| pair[0].u != pair[1].u)
            .map(|pair| pair[0].t_end)
    }

    /// The number of switches.
    fn switches(&self) -> usize {
        self.switch_times().count()
    }

    /// The control applied from t = 0 (`None` at the target).
    fn first_control(&self) -> Option<f64> {
        self.arcs().first().map(|arc| arc.u)
    }

    /// The state and control at time `t`, clamped to [0, t_final] (NaN is taken as 0).
    /// Each arc is integrated exactly from the nearer of its ends, so both ends of every
    /// arc are met exactly.
    fn state_at(&self, t: f64) -> Sample<Self::State> {
        let t_final = self.t_final();
        let t = if t.is_nan() {
            0.0
        } else {
            t.clamp(0.0, t_final)
        };
        let arcs = self.arcs();
        let Some(arc) = arcs.iter().find(|arc| t < arc.t_end).or(arcs.last()) else {
            return Sample {
                state: self.at_rest(),
                u: 0.0,
            };
        };
        Sample {
            state: self.state_on(arc, t),
            u: if t >= t_final { 0.0 } else { arc.u },
        }
    }

    /// `n` samples evenly spaced over [0, t_final], plus every instant where one arc
    /// ends and the next begins, exactly, when it is not already one of them (an
    /// interior grid time within rounding of it is replaced by it; the first and last
    /// never are). So the result has at least `n` points, strictly ascending. A boundary
    /// that rounds to t = 0, to t_final or to the boundary before it (its arc lasts less
    /// than a rounding unit) adds no point. At the target (t_final = 0) the trajectory
    /// is the single point t = 0. `n` below 2 is taken as 2.
    fn sample(&self, n: usize) -> Samples<Self::State> {
        sample_arcs(self.arcs(), self.t_final(), n, |t| self.state_at(t))
    }
}

/// The shared sampler's rule over `arcs` until `t_final`: at a boundary, the next arc's
/// start state with its control; elsewhere `state_at`.
pub(crate) fn sample_arcs<S: ModelState>(
    arcs: &[Arc<S>],
    t_final: f64,
    n: usize,
    state_at: impl Fn(f64) -> Sample<S>,
) -> Samples<S> {
    let mut samples = Samples::with_capacity(n.max(2) + arcs.len());
    let boundaries = arcs.iter().skip(1).map(|arc| {
        let sample = Sample {
            state: arc.start,
            u: arc.u,
        };
        (arc.t_start, sample)
    });
    sampler::sample(
        n,
        t_final,
        !arcs.is_empty(),
        boundaries,
        state_at,
        |t, sample| samples.push(t, sample),
    );
    samples
}

/// Declares a model's state of plain `f64` components, the columns its samples are kept
/// in (one `Vec` a component, then any `extra` columns that the model fills in after
/// sampling) and their [`ModelState`] impl, so each model names its components once.
macro_rules! model_state {
    (
        $(#[$state_doc:meta])* $state:ident,
        $(#[$columns_doc:meta])* $columns:ident,
        { $($field:ident),+ $(,)? }
        $(extra { $($(#[$extra_doc:meta])* $extra:ident),+ $(,)? })?
    ) => {
        $(#[$state_doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Default)]
        pub struct $state {
            $(pub $field: f64,)+
        }

        $(#[$columns_doc])*
        #[derive(Debug, Clone, Default, PartialEq)]
        pub struct $columns {
            $(pub $field: Vec<f64>,)+
            $($($(#[$extra_doc])* pub $extra: Vec<f64>,)+)?
        }

        impl $crate::control::arc::ModelState for $state {
            type Columns = $columns;

            fn columns(capacity: usize) -> $columns {
                $columns {
                    $($field: Vec::with_capacity(capacity),)+
                    $($($extra: Vec::new(),)+)?
                }
            }

            fn push_to(self, columns: &mut $columns) {
                $(columns.$field.push(self.$field);)+
            }
        }
    };
}
pub(crate) use model_state;
