//! Strict request parameters, shared by `GET` query strings and `POST` JSON bodies.
//!
//! Both sources become one [`Params`]: a set of named raw values, read once each with
//! the same rules whichever way they came. Reading is strict: a duplicate or unknown
//! name, a missing required value, a wrong type, a non-finite or out-of-range number
//! are all client errors that name the parameter and say what is allowed.

mod extract;
mod json;
mod parse;

pub use extract::{
    BODY_LIMIT_BYTES, FromJson, FromParams, FromQuery, body_bytes, json_body_params, refuse_query,
};
pub use json::JsonItem;
pub(crate) use json::other_json_values;
pub use parse::{Params, Range, has_content_type};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::http::contract::error::ProblemKind;
    use crate::http::contract::spec::{self, Kind, Operation, Spec};
    use axum::http::{HeaderMap, header};

    static SMALL_X: Spec = Spec {
        kind: Kind::Number {
            min: -10.0,
            max: 10.0,
        },
        ..spec::X0
    };
    static FEW_SAMPLES: Spec = Spec {
        kind: Kind::Count { min: 2, max: 10 },
        ..spec::SAMPLES
    };
    static ALLOWED: Operation = Operation {
        name: "test",
        params: &[&SMALL_X, &FEW_SAMPLES, &spec::FORMAT],
    };

    fn json_headers() -> HeaderMap {
        let mut headers = HeaderMap::new();
        headers.insert(header::CONTENT_TYPE, "application/json".parse().unwrap());
        headers
    }

    #[test]
    fn a_duplicate_json_key_is_rejected() {
        let err =
            Params::from_json_body(&json_headers(), br#"{"x0":1,"x0":2}"#, &ALLOWED).unwrap_err();
        assert_eq!(err.kind, ProblemKind::DuplicateParameter);
        assert_eq!(err.parameter.as_deref(), Some("x0"));
    }

    #[test]
    fn query_text_and_json_numbers_follow_the_same_rules() {
        for query in ["x0=NaN", "x0=inf", "x0=-infinity", "x0=11"] {
            let mut params = Params::from_query(Some(query), &ALLOWED).unwrap();
            let err = params.number(&SMALL_X).unwrap_err();
            assert_eq!(err.kind, ProblemKind::OutOfRange, "{query}");
        }
        let mut params = Params::from_query(Some("x0=abc"), &ALLOWED).unwrap();
        assert_eq!(
            params.number(&SMALL_X).unwrap_err().kind,
            ProblemKind::InvalidType
        );
        let mut params =
            Params::from_json_body(&json_headers(), br#"{"x0":"1"}"#, &ALLOWED).unwrap();
        assert_eq!(
            params.number(&SMALL_X).unwrap_err().kind,
            ProblemKind::InvalidType
        );
        let mut params =
            Params::from_json_body(&json_headers(), br#"{"x0":-2.5}"#, &ALLOWED).unwrap();
        assert_eq!(params.number(&SMALL_X), Ok(-2.5));
    }

    #[test]
    fn a_whole_valued_json_float_is_a_count() {
        let mut params =
            Params::from_json_body(&json_headers(), br#"{"samples":8.0}"#, &ALLOWED).unwrap();
        assert_eq!(params.optional_count(&FEW_SAMPLES), Ok(Some(8)));
        let mut params =
            Params::from_json_body(&json_headers(), br#"{"samples":8.5}"#, &ALLOWED).unwrap();
        let err = params.optional_count(&FEW_SAMPLES).unwrap_err();
        assert_eq!(err.kind, ProblemKind::OutOfRange);
    }

    static LEVELS: Spec = Spec {
        kind: Kind::Numbers {
            min: 1.0,
            max: 10.0,
            max_len: 3,
        },
        ..spec::ISOCHRONES
    };
    static WITH_LEVELS: Operation = Operation {
        name: "test",
        params: &[&LEVELS],
    };

    #[test]
    fn a_list_of_numbers_is_comma_separated_in_a_query_and_an_array_in_json() {
        let mut params = Params::from_query(Some("isochrones=1,2.5,%204"), &WITH_LEVELS).unwrap();
        assert_eq!(
            params.optional_numbers(&LEVELS),
            Ok(Some(vec![1.0, 2.5, 4.0]))
        );
        let mut params = Params::from_query(Some("isochrones="), &WITH_LEVELS).unwrap();
        assert_eq!(params.optional_numbers(&LEVELS), Ok(Some(vec![])));
        let mut params =
            Params::from_json_body(&json_headers(), br#"{"isochrones":[1,2.5]}"#, &WITH_LEVELS)
                .unwrap();
        assert_eq!(params.optional_numbers(&LEVELS), Ok(Some(vec![1.0, 2.5])));
        for (query, kind) in [
            ("isochrones=1,,2", ProblemKind::InvalidType),
            ("isochrones=1,x", ProblemKind::InvalidType),
            ("isochrones=0.5", ProblemKind::OutOfRange),
            ("isochrones=1,NaN", ProblemKind::OutOfRange),
            ("isochrones=1,2,3,4", ProblemKind::OutOfRange),
        ] {
            let mut params = Params::from_query(Some(query), &WITH_LEVELS).unwrap();
            let err = params.optional_numbers(&LEVELS).unwrap_err();
            assert_eq!(
                (err.kind, err.parameter.as_deref()),
                (kind, Some("isochrones")),
                "{query}"
            );
        }
        for body in [r#"{"isochrones":2}"#, r#"{"isochrones":[1,"2"]}"#] {
            let mut params =
                Params::from_json_body(&json_headers(), body.as_bytes(), &WITH_LEVELS).unwrap();
            let err = params.optional_numbers(&LEVELS).unwrap_err();
            assert_eq!(err.kind, ProblemKind::InvalidType, "{body}");
        }
    }

    #[test]
    fn counts_must_be_whole_numbers_in_range() {
        for (query, kind) in [
            ("samples=1", ProblemKind::OutOfRange),
            ("samples=2.5", ProblemKind::OutOfRange),
            ("samples=-3", ProblemKind::OutOfRange),
            ("samples=ten", ProblemKind::InvalidType),
        ] {
            let mut params = Params::from_query(Some(query), &ALLOWED).unwrap();
            let err = params.optional_count(&FEW_SAMPLES).unwrap_err();
            assert_eq!(err.kind, kind, "{query}");
        }
    }
}
