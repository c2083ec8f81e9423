//! What the exercise operations read: a code with a seed or a learner, or an LTI session
//! (the query's parameters, stated once in specs), and a POST's JSON object body.

use super::BODY_LIMIT_BYTES;
use super::Settings;
use super::definition::{Definition, MAX_CODE_CHARS};
use super::draw::{self, MAX_LEARNER_CHARS, MAX_SEED};
use crate::http::contract::error::{ApiError, ProblemKind};
use crate::http::contract::params::{
    FromParams, JsonItem, Params, body_bytes, has_content_type, refuse_query,
};
use crate::http::contract::response::documented_by_spec;
use crate::http::contract::spec::{Kind, Operation, Spec};
use axum::extract::Request;
use serde_json::Value;

pub(super) static CODE: Spec = Spec {
    name: "e",
    kind: Kind::Text {
        max_len: MAX_CODE_CHARS,
    },
    required: false,
    default: None,
    absent: Some("session is given instead"),
    unit: "",
    description: "The exercise's code, as POST /exercise gave it.",
    example: None,
    slider: None,
};

pub(super) static SEED: Spec = Spec {
    name: "seed",
    kind: Kind::Count {
        min: 0,
        max: MAX_SEED,
    },
    required: false,
    absent: Some("learner is given instead; exactly one of seed and learner is required"),
    description: "The problem's seed: the same code and seed give the same problem.",
    ..CODE
};

pub(super) static LEARNER: Spec = Spec {
    name: "learner",
    kind: Kind::Text {
        max_len: MAX_LEARNER_CHARS,
    },
    required: false,
    absent: Some("seed is given instead; exactly one of seed and learner is required"),
    description: "A learner's id (a learning platform's student id), hashed stably to their seed.",
    ..CODE
};

/// The longest session token or receipt read (they are under 1,000 characters).
pub(super) const MAX_TOKEN_CHARS: usize = 2048;

pub(super) static SESSION: Spec = Spec {
    name: "session",
    kind: Kind::Text {
        max_len: MAX_TOKEN_CHARS,
    },
    required: false,
    absent: Some("e with seed or learner are given instead"),
    description: "An LTI launch's session token (the play page's `bangbang-session` meta tag): the exercise and the learner, in place of e, seed and learner.",
    ..CODE
};

pub(super) static PROBLEM: Operation = Operation {
    name: "exercise/problem",
    params: &[&CODE, &SEED, &LEARNER, &SESSION],
};

pub(super) static SCORM: Operation = Operation {
    name: "exercise/scorm.zip",
    params: &[&CODE],
};

/// A code, read and decoded.
pub(super) fn definition_of(params: &mut Params) -> Result<(String, Definition), ApiError> {
    let code = params.optional_text(&CODE)?.ok_or_else(|| {
        ApiError::parameter(
            ProblemKind::MissingParameter,
            CODE.name,
            "e is required: the exercise's code, as POST /exercise gave it",
        )
    })?;
    let definition = Definition::decode(&code, CODE.name)?;
    Ok((code, definition))
}

/// The seed from `seed` or `learner`, exactly one of them.
pub(super) fn seed_of(
    code: &str,
    seed: Option<u64>,
    learner: Option<String>,
) -> Result<u64, ApiError> {
    match (seed, learner) {
        (Some(seed), None) => Ok(seed),
        (None, Some(learner)) if !learner.is_empty() => Ok(draw::learner_seed(code, &learner)),
        (Some(_), Some(_)) => Err(ApiError::parameter(
            ProblemKind::OutOfRange,
            LEARNER.name,
            "give one of seed and learner, not both",
        )),
        _ => Err(ApiError::parameter(
            ProblemKind::MissingParameter,
            SEED.name,
            format!("one of seed (0 to {MAX_SEED}) and learner (a non-empty id) is required"),
        )),
    }
}

/// The parameters of `GET /exercise/problem` (and the problem of a check): a code with
/// a seed or a learner, or an LTI session token.
#[derive(Debug)]
pub enum ProblemRequest {
    Seeded {
        code: String,
        definition: Definition,
        seed: u64,
    },
    Session(String),
}

impl FromParams for ProblemRequest {
    const OPERATION: &'static Operation = &PROBLEM;
    fn from_params(params: &mut Params) -> Result<ProblemRequest, ApiError> {
        if let Some(session) = params.optional_text(&SESSION)? {
            if [&CODE, &SEED, &LEARNER].iter().any(|spec| params.has(spec)) {
                return Err(ApiError::parameter(
                    ProblemKind::OutOfRange,
                    SESSION.name,
                    "a session names the exercise and the learner: give session alone",
                ));
            }
            return Ok(ProblemRequest::Session(session));
        }
        let (code, definition) = definition_of(params)?;
        let seed = params.optional_count(&SEED)?;
        let learner = params.optional_text(&LEARNER)?;
        let seed = seed_of(&code, seed, learner)?;
        Ok(ProblemRequest::Seeded {
            code,
            definition,
            seed,
        })
    }
}
documented_by_spec!(ProblemRequest, "ExerciseProblemRequest");

/// A problem request made concrete: the exercise, the seed, and the LTI session's claims.
pub struct Resolved {
    pub code: String,
    pub definition: Definition,
    pub seed: u64,
    pub session: Option<Value>,
}

impl ProblemRequest {
    pub(super) fn resolve(self, settings: &Settings) -> Result<Resolved, ApiError> {
        match self {
            ProblemRequest::Seeded {
                code,
                definition,
                seed,
            } => Ok(Resolved {
                code,
                definition,
                seed,
                session: None,
            }),
            ProblemRequest::Session(token) => {
                let claims = settings.receipt_key.verify("lti-session", &token).ok_or_else(|| {
                    ApiError::parameter(
                        ProblemKind::OutOfRange,
                        SESSION.name,
                        "session is not this server's, or it has expired: launch the activity again",
                    )
                })?;
                let code = claims["code"].as_str().unwrap_or_default().to_owned();
                let definition = Definition::decode(&code, SESSION.name)?;
                let learner = format!(
                    "{}\0{}",
                    claims["platform"].as_str().unwrap_or_default(),
                    claims["sub"].as_str().unwrap_or_default()
                );
                Ok(Resolved {
                    seed: draw::learner_seed(&code, &learner),
                    code,
                    definition,
                    session: Some(claims),
                })
            }
        }
    }
}

/// The parameters of `GET /exercise/scorm.zip`.
#[derive(Debug)]
pub struct ScormRequest {
    pub(super) code: String,
    pub(super) definition: Definition,
}

impl FromParams for ScormRequest {
    const OPERATION: &'static Operation = &SCORM;
    fn from_params(params: &mut Params) -> Result<ScormRequest, ApiError> {
        let (code, definition) = definition_of(params)?;
        Ok(ScormRequest { code, definition })
    }
}
documented_by_spec!(ScormRequest, "ExerciseScormRequest");

/// A POST's JSON object body.
pub(super) async fn object_body(request: Request) -> Result<JsonItem, ApiError> {
    refuse_query(&request)?;
    if !has_content_type(request.headers(), "application/json") {
        return Err(ApiError::new(
            ProblemKind::UnsupportedMediaType,
            "a POST body must be a JSON object sent with Content-Type: application/json",
        ));
    }
    let body = body_bytes(request, &(), BODY_LIMIT_BYTES).await?;
    let item: JsonItem = serde_json::from_slice(&body).map_err(|err| {
        ApiError::new(
            ProblemKind::MalformedRequest,
            format!("the body is not valid JSON: {err}"),
        )
    })?;
    match item {
        JsonItem::Object(_) => Ok(item),
        JsonItem::NotAnObject(kind) => Err(ApiError::new(
            ProblemKind::MalformedRequest,
            format!("the body must be a JSON object (got {kind})"),
        )),
    }
}

/// The entries of a POST's JSON object body.
pub(super) async fn object_entries(request: Request) -> Result<Vec<(String, Value)>, ApiError> {
    match object_body(request).await? {
        JsonItem::Object(entries) => Ok(entries),
        JsonItem::NotAnObject(kind) => Err(ApiError::new(
            ProblemKind::MalformedRequest,
            format!("the body must be a JSON object (got {kind})"),
        )),
    }
}

/// Takes the named field out of a body's entries.
pub(super) fn take(entries: &mut Vec<(String, Value)>, name: &str) -> Option<Value> {
    let index = entries.iter().position(|(key, _)| key == name)?;
    Some(entries.swap_remove(index).1)
}

/// Refuses a field a body does not take.
pub(super) fn refuse_unknown(entries: &[(String, Value)], known: &[&str]) -> Result<(), ApiError> {
    for (index, (name, _)) in entries.iter().enumerate() {
        if entries[..index].iter().any(|(earlier, _)| earlier == name) {
            return Err(ApiError::parameter(
                ProblemKind::DuplicateParameter,
                name,
                format!("{name} is given more than once"),
            ));
        }
        if !known.contains(&name.as_str()) {
            return Err(ApiError::parameter(
                ProblemKind::UnknownParameter,
                name,
                format!("unknown field {name:?}; this takes: {}", known.join(", ")),
            ));
        }
    }
    Ok(())
}

/// Reads `e`, `seed` or `learner` from a body through the query rules.
pub(super) fn body_problem(entries: &mut Vec<(String, Value)>) -> Result<ProblemRequest, ApiError> {
    let fields: Vec<(String, Value)> = ["e", "seed", "learner", "session"]
        .into_iter()
        .filter_map(|name| take(entries, name).map(|value| (name.to_owned(), value)))
        .filter(|(_, value)| !value.is_null())
        .collect();
    let mut params = Params::from_json_item(JsonItem::Object(fields), &PROBLEM)?;
    ProblemRequest::from_params(&mut params)
}
