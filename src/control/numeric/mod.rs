//! Numerics the models share: double-double arithmetic ([`dd`]), power-of-two units
//! in which a problem is moderate ([`units`]) and the sampling instants of a piecewise
//! solution ([`sampler`]).

pub(crate) mod dd;
pub(crate) mod sampler;
pub(crate) mod units;
