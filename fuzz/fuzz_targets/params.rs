//! Request parsing as the handlers do it: any query string and any JSON body become
//! parameters or a client error, and valid parameters are solved and sampled; nothing
//! panics, and every error is a 4xx.
#![no_main]

use axum::http::{HeaderMap, HeaderValue, header};
use bangbang::http::error::ApiError;
use bangbang::http::params::Params;
use bangbang::http::solve::{SAMPLES_MAX, SAMPLES_MIN, solve_params};
use libfuzzer_sys::fuzz_target;

const ALLOWED: &[&str] = &["x0", "v0", "u_max", "samples", "format"];

fn answer(params: Result<Params, ApiError>) {
    let result = params.and_then(|mut params| {
        let solution = solve_params(&mut params)?;
        let samples = params
            .optional_count("samples", SAMPLES_MIN, SAMPLES_MAX)?
            .unwrap_or(SAMPLES_MIN);
        params.optional_choice("format", &["json", "csv"])?;
        let samples = solution.sample(usize::try_from(samples).unwrap_or(usize::MAX));
        assert!(
            samples
                .t
                .iter()
                .chain(&samples.x)
                .chain(&samples.v)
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
        answer(Params::from_query(Some(query), ALLOWED));
    }
    let mut headers = HeaderMap::new();
    headers.insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static("application/json"),
    );
    answer(Params::from_json_body(&headers, data, ALLOWED));
});
