//! What the API promises, in one place: the parameter table ([`spec`]: every
//! parameter's name, range, default and description, stated once), strict parsing
//! behind typed extractors ([`params`]), the double integrator's problem as the
//! operations read it ([`problem`]), the one error type ([`error`], RFC 9457), the JSON
//! writer ([`response`]) and the OpenAPI document's frame ([`openapi`], [`yaml`]).

pub mod error;
pub mod openapi;
pub mod params;
pub mod problem;
pub mod response;
pub mod spec;
pub mod yaml;
