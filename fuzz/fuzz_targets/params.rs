//! Request parsing as the handlers do it: any query string and any JSON body become
//! parameters or a client error, and valid parameters are solved and sampled; nothing
//! panics, and every error is a 4xx.
#![no_main]

use axum::http::{HeaderMap, HeaderValue, header};
use bangbang::control::{Arcs, solve};
use bangbang::http::contract::error::ApiError;
use bangbang::http::contract::params::{FromParams, Params};
use bangbang::http::contract::spec;
use bangbang::http::endpoints::solve::TrajectoryRequest;
use libfuzzer_sys::fuzz_target;

fn answer(params: Result<Params, ApiError>) {
    let result = params.and_then(|mut params| {
        let request = TrajectoryRequest::from_params(&mut params)?;
        let Ok(solution) = solve(&request.problem) else {
            return Ok(());
        };
        let samples = solution.sample(request.samples.min(10_000));
        assert!(
            samples
                .t
                .iter()
                .chain(&samples.state.x)
                .chain(&samples.state.v)
                .all(|n| n.is_finite())
        );
        Ok(())
    });
    if let Err(err) = result {
        assert!(err.status().is_client_error(), "{err:?}");
        assert!(!err.detail.is_empty());
    }
}

fuzz_target!(|data: &[u8]| {
    if let Ok(query) = std::str::from_utf8(data) {
        answer(Params::from_query(Some(query), &spec::TRAJECTORY));
    }
    let mut headers = HeaderMap::new();
    headers.insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static("application/json"),
    );
    answer(Params::from_json_body(&headers, data, &spec::TRAJECTORY));
});
