//! Columnar samples as CSV: a header line, then one row per sample, floats in their
//! shortest round-trip form. Shared by the trajectories whose columns are not the
//! double integrator's.

use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};

/// The CSV text of `columns` (all of the same length) under `header`.
pub fn csv_bytes(header: &str, columns: &[&[f64]]) -> Vec<u8> {
    let rows = columns.first().map_or(0, |column| column.len());
    let mut out = Vec::with_capacity(header.len() + 1 + rows * 20 * columns.len());
    out.extend_from_slice(header.as_bytes());
    out.push(b'\n');
    let mut buffer = ryu::Buffer::new();
    for row in 0..rows {
        for (index, column) in columns.iter().enumerate() {
            if index > 0 {
                out.push(b',');
            }
            let value = column.get(row).copied().unwrap_or(f64::NAN);
            out.extend_from_slice(buffer.format(value).as_bytes());
        }
        out.push(b'\n');
    }
    out
}

/// A `text/csv` answer named `filename`.
pub fn csv_response(bytes: Vec<u8>, filename: &'static str) -> Response {
    let disposition = HeaderValue::from_str(&format!("inline; filename=\"{filename}\""))
        .unwrap_or_else(|_| HeaderValue::from_static("inline"));
    (
        [
            (
                header::CONTENT_TYPE,
                HeaderValue::from_static("text/csv; charset=utf-8; header=present"),
            ),
            (header::CONTENT_DISPOSITION, disposition),
        ],
        bytes,
    )
        .into_response()
}
