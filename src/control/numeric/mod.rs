//! Numerics the models share: double-double arithmetic ([`dd`]) and power-of-two units
//! in which a problem is moderate ([`units`]).

pub(crate) mod dd;
pub(crate) mod units;
