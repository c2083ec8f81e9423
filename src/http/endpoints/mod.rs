//! The operations, one module per family. Each handler is thin: it extracts its
//! request through the [`contract`](super::contract), calls the control core and writes
//! the answer; each module exports its own `router()` with its OpenAPI paths.

pub mod assets;
pub mod batch;
pub mod compare;
pub mod docs;
pub mod embed;
pub mod explorer;
pub mod field;
pub mod figure;
pub mod model;
pub mod operation;
pub mod reference;
pub mod service;
pub mod simulate;
pub mod solve;
