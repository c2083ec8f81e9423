//! Numerics the models share: double-double arithmetic ([`dd`]), power-of-two units in
//! which a problem is moderate ([`units`]), the sampler of piecewise trajectories
//! ([`sampler`]) and the checks that make a problem valid ([`checks`]).

pub(crate) mod checks;
pub(crate) mod dd;
pub(crate) mod sampler;
pub(crate) mod units;
