//! The layers every response passes through; [`crate::http::app`] stacks them.

pub mod answers;
pub mod cache;
pub mod compression;
pub(crate) mod panic;
pub(crate) mod problems;
pub mod ratelimit;
pub mod security;
