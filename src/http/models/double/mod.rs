//! The double integrator's own parts that live with the registry (its endpoints are in
//! `http/endpoints/solve.rs`, its figures in `figure/double.rs`).

pub mod exercise;
