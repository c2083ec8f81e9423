//! The maximum principle's certificate on the wire, written once for every model: the
//! `certificate` and `certificate_reason` fields of a solution, and the costate and σ
//! as columns of a trajectory (JSON and CSV).

use crate::control::certificate::{Costate, SigmaPiece, Uncertified, sigma_pieces};
use crate::http::contract::error::ApiError;
use crate::http::contract::spec;
use serde::ser::{Serialize, SerializeMap, Serializer};
use utoipa::ToSchema;

/// The costate that certifies a time-optimal answer by the maximum principle, with the
/// cost multiplier λ0 = 1: H = 1 + λ·(A·x + B·u) is 0 along the path, u is at its upper
/// bound where σ = Bᵀ·λ < 0 and at its lower bound where σ > 0, and σ is 0 at every
/// switch and nowhere else inside an arc. λ(t) = e^(−Aᵀ·t)·λ(0).
#[derive(Debug, serde::Serialize, ToSchema)]
#[schema(as = Certificate)]
pub struct CertificateBody {
    /// The state's entries, in order; the costate's entries follow them.
    #[schema(example = json!(["x", "v"]))]
    state: Vec<&'static str>,
    /// λ(0), one entry per state entry.
    costate: Vec<f64>,
    /// Which combination of the costate σ is, in the state's names.
    #[schema(example = "lambda_v")]
    switching_function: &'static str,
}

/// What `certificate=true` adds to a solution (nothing without it).
#[derive(Debug, Default, serde::Serialize, ToSchema)]
pub struct CertificateFields {
    /// With certificate=true: the costate that certifies the answer, or null when
    /// there is none of this form (certificate_reason says why).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<CertificateBody>)]
    certificate: Option<Option<Box<CertificateBody>>>,
    /// With certificate=true and a null certificate: why there is none (the start is
    /// the target, a velocity or acceleration limit is active, or the costate is beyond
    /// floating point at the problem's scale).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false, value_type = Option<String>)]
    certificate_reason: Option<Box<str>>,
}

impl CertificateFields {
    /// Whether certificate=true asked for these fields.
    pub fn is_asked(&self) -> bool {
        self.certificate.is_some()
    }

    /// The fields for an answer's certificate (or its absence), when `asked`; `costate`
    /// is computed only then.
    pub fn of<const N: usize, C: Costate<N>>(
        asked: bool,
        costate: impl FnOnce() -> Result<C, Uncertified>,
    ) -> CertificateFields {
        if !asked {
            return CertificateFields::default();
        }
        match costate() {
            Ok(costate) => CertificateFields {
                certificate: Some(Some(Box::new(CertificateBody {
                    state: C::STATE.to_vec(),
                    costate: costate.initial().to_vec(),
                    switching_function: C::SWITCHING_FUNCTION,
                }))),
                certificate_reason: None,
            },
            Err(why) => CertificateFields {
                certificate: Some(None),
                certificate_reason: Some(why.to_string().into()),
            },
        }
    }
}

/// The costate and σ at each sample time: `lambda_<state entry>` for each entry, then
/// `sigma`. Written into a trajectory's JSON beside its other columns, and after them
/// in its CSV.
#[derive(Debug, Default)]
pub struct CostateColumns {
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
    /// σ as cubic Bézier pieces, for drawing it exactly (JSON only).
    curve: Vec<SigmaPiece>,
}

impl CostateColumns {
    /// The columns at `times`, when asked and the answer has a certificate; none
    /// otherwise.
    pub fn of<const N: usize, C: Costate<N>>(
        asked: bool,
        costate: impl FnOnce() -> Result<C, Uncertified>,
        times: &[f64],
        arcs: impl Iterator<Item = (f64, f64)>,
    ) -> CostateColumns {
        if !asked {
            return CostateColumns::default();
        }
        let Ok(costate) = costate() else {
            return CostateColumns::default();
        };
        let mut columns = vec![Vec::with_capacity(times.len()); N + 1];
        for &t in times {
            let (lambda, sigma) = costate.at(t);
            for (column, value) in columns.iter_mut().zip(lambda.into_iter().chain([sigma])) {
                // + 0.0 writes a zero as 0.0, never -0.0.
                column.push(value + 0.0);
            }
        }
        let names = C::STATE
            .iter()
            .map(|name| format!("lambda_{name}"))
            .chain(["sigma".to_owned()])
            .collect();
        CostateColumns {
            names,
            columns,
            curve: sigma_pieces(&costate, arcs),
        }
    }

    /// How many columns there are (0 when not asked or uncertified).
    pub fn len(&self) -> usize {
        self.columns.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.columns.is_empty()
    }

    /// `header` with the columns' names after it (unchanged when there are none).
    pub fn csv_header(&self, header: &str) -> String {
        self.names
            .iter()
            .fold(header.to_owned(), |line, name| line + "," + name)
    }

    /// `columns` with these after them.
    pub fn csv_columns<'a>(&'a self, columns: &[&'a [f64]]) -> Vec<&'a [f64]> {
        let mut all = columns.to_vec();
        all.extend(self.columns.iter().map(Vec::as_slice));
        all
    }
}

impl Serialize for CostateColumns {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.names.len() + 1))?;
        for (name, column) in self.names.iter().zip(&self.columns) {
            map.serialize_entry(name, column)?;
        }
        if !self.names.is_empty() {
            map.serialize_entry("sigma_curve", &CurveColumns(&self.curve))?;
        }
        map.end()
    }
}

/// σ's pieces as Bézier columns: start (x0, y0), controls (c1x, c1y) and (c2x, c2y), end
/// (x1, y1), with x the time and y σ.
struct CurveColumns<'a>(&'a [SigmaPiece]);

impl Serialize for CurveColumns<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let pieces = self.0;
        let column =
            |f: &dyn Fn(&SigmaPiece) -> f64| pieces.iter().map(|p| f(p) + 0.0).collect::<Vec<_>>();
        let mut map = serializer.serialize_map(Some(8))?;
        map.serialize_entry("x0", &column(&|p| p.t0))?;
        map.serialize_entry("y0", &column(&|p| p.s0))?;
        map.serialize_entry("c1x", &column(&|p| p.controls()[0].0))?;
        map.serialize_entry("c1y", &column(&|p| p.controls()[0].1))?;
        map.serialize_entry("c2x", &column(&|p| p.controls()[1].0))?;
        map.serialize_entry("c2y", &column(&|p| p.controls()[1].1))?;
        map.serialize_entry("x1", &column(&|p| p.t1))?;
        map.serialize_entry("y1", &column(&|p| p.s1))?;
        map.end()
    }
}

// The columns' schema is the registry's (`crate::http::models`): it lists each model's
// costate entries.

/// The `certificate` flag of a request (false when absent).
pub fn asked(params: &mut crate::http::contract::params::Params) -> Result<bool, ApiError> {
    params.flag_or_default(&spec::CERTIFICATE)
}
