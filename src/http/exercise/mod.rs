//! Exercises: a teacher's definition becomes a code (`POST /exercise`); a code and a seed
//! (or a learner id) give each student a problem of their own (`GET /exercise/problem`);
//! the answers are checked exactly, with feedback and a signed receipt
//! (`POST /exercise/check`, `POST /exercise/verify`); and the exercise goes to a learning
//! platform as a SCORM 1.2 package (`GET /exercise/scorm.zip`). Nothing is stored: the code
//! is the definition, the problem a pure function of the code and the seed.
//!
//! Each model says what it can ask, and the exact answers, in its registry entry
//! ([`crate::http::models::Model::exercise`]).

pub mod check;
pub mod definition;
pub mod draw;
pub mod parts;
pub mod receipt;
mod request;
pub mod scorm;

use crate::http::contract::error::{ApiError, ProblemKind};
use crate::http::contract::params::{FromQuery, Params};
use crate::http::contract::response::json_response;
use crate::http::endpoints::assets;
use crate::http::endpoints::embed::{escape_attribute, origin};
use crate::http::lti::Lti;
use crate::http::models::{Model, exercised};
use axum::extract::{Extension, Request};
use axum::http::{HeaderMap, HeaderValue, Uri, header};
use axum::response::{IntoResponse, Response};
use check::PartResult;
use definition::Definition;
use draw::Drawn;
use parts::{Answer, Part};
use receipt::ReceiptKey;
use request::{
    MAX_TOKEN_CHARS, ProblemRequest, ScormRequest, body_problem, object_body, object_entries,
    refuse_unknown, take,
};
use serde::Serialize;
use serde_json::{Map, Value, json};
use std::sync::Arc;
use utoipa::ToSchema;
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;

/// What a model gives the exercises (its registry entry's `exercise`).
pub struct Exercise {
    /// Its name in a definition's `model`.
    pub key: &'static str,
    /// The parts a definition may ask.
    pub parts: &'static [Part],
    /// The exact answer of every part for the problem of these parameters (those of the
    /// model's solve); a part the problem makes degenerate (no switch to ask about, a start
    /// at the target) is left out.
    pub answers: fn(&mut Params) -> Result<Vec<Answer>, ApiError>,
}

/// The exercises' settings: the receipts' key, the address the links name, and the LTI
/// tool that grades go to.
#[derive(Debug, Clone)]
pub struct Settings {
    pub receipt_key: ReceiptKey,
    /// `--public-url`: the origin (and path prefix) the links and the SCORM package name;
    /// without it, the request's own.
    pub public_url: Option<String>,
    /// `--lti-config`: the LTI tool, when one is configured.
    pub lti: Option<Arc<Lti>>,
}

impl Settings {
    /// The origin the links name, without a trailing slash.
    pub(crate) fn origin(&self, uri: &Uri, headers: &HeaderMap) -> String {
        self.public_url
            .clone()
            .or_else(|| origin(uri, headers))
            .unwrap_or_default()
    }
}

/// The code of the README's example exercise (the double integrator, "Stop the cart"):
/// the OpenAPI document's example of `e`. A unit test checks that it is that definition's.
pub const EXAMPLE_CODE: &str = "1.WyJkb3VibGUiLFswLDEsMl0seyJ2MCI6Wy01LjAsNS4wXSwieDAiOlstMTAuMCwxMC4wXX0seyJ1X21heCI6Mi4wfSwwLjUsMC4wMSwiU3RvcCB0aGUgY2FydCJd";

/// Gives the exercise operations' `e` its example, a working code (the parameter table's
/// examples are numbers), and their POSTs' 413 their own body limit.
pub fn document_examples(doc: &mut utoipa::openapi::OpenApi) {
    for path in ["/exercise", "/exercise/check", "/exercise/verify"] {
        let operation = doc
            .paths
            .paths
            .get_mut(path)
            .and_then(|item| item.post.as_mut());
        if let Some(operation) = operation {
            let too_large = utoipa::openapi::ResponseBuilder::new()
                .description(format!("Body larger than {} KiB", BODY_LIMIT_BYTES / 1024))
                .content(
                    crate::http::contract::error::PROBLEM_JSON,
                    utoipa::openapi::ContentBuilder::new()
                        .schema(Some(utoipa::openapi::Ref::from_schema_name("Problem")))
                        .build(),
                )
                .build();
            operation
                .responses
                .responses
                .insert("413".to_owned(), too_large.into());
        }
    }
    for path in ["/exercise/problem", "/exercise/scorm.zip"] {
        let operation = doc
            .paths
            .paths
            .get_mut(path)
            .and_then(|item| item.get.as_mut());
        let parameters = operation
            .into_iter()
            .flat_map(|op| op.parameters.iter_mut().flatten());
        for parameter in parameters {
            let utoipa::openapi::RefOr::T(parameter) = parameter else {
                continue;
            };
            let example = match parameter.name.as_str() {
                "e" => json!(EXAMPLE_CODE),
                "seed" => json!(7),
                _ => continue,
            };
            *parameter = utoipa::openapi::path::ParameterBuilder::from(parameter.clone())
                .example(Some(example))
                .build();
        }
    }
}

/// The exercise operations' body limit: room for a code, a token and the answers even when
/// every character is written as a JSON escape (12 bytes for one outside the BMP).
pub const BODY_LIMIT_BYTES: usize = 64 * 1024;

pub fn router() -> OpenApiRouter {
    OpenApiRouter::new()
        .routes(routes!(create))
        .routes(routes!(models))
        .routes(routes!(problem))
        .routes(routes!(check_answers))
        .routes(routes!(verify))
        .routes(routes!(scorm_zip))
        .layer(axum::extract::DefaultBodyLimit::max(BODY_LIMIT_BYTES))
}

/// The pages: the student's play page and the teacher's builder.
pub async fn page_file(uri: Uri) -> Response {
    let name = match uri.path() {
        "/exercise/new" => "exercise/new.html",
        _ => "exercise/play.html",
    };
    assets::embedded(name).unwrap_or_else(|| {
        ApiError::new(
            ProblemKind::NotFound,
            format!("no resource at {}", uri.path()),
        )
        .into_response()
    })
}

/// How many seeds a new definition is tried on: a definition whose first seeds give no
/// problem is refused when it is made, not when a student opens it.
const TRIED_SEEDS: u64 = 8;

/// A new exercise's code and the three ways to give it to students.
#[derive(Debug, Serialize, ToSchema)]
pub struct CreatedBody {
    /// The definition, encoded: the exercise itself (no state is kept).
    code: String,
    /// The play page: `/exercise/play?e=CODE`; each visitor draws a seed of their own.
    url: String,
    /// An `<iframe>` of the play page, 800×600.
    embed: String,
    /// The SCORM 1.2 package: `/exercise/scorm.zip?e=CODE`.
    scorm: String,
}

/// An exercise definition, as `POST /exercise` takes it.
#[derive(Debug, ToSchema, serde::Deserialize)]
#[schema(as = ExerciseDefinition)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)]
pub struct DefinitionDoc {
    /// The model, one of those `GET /exercise/models` lists.
    #[schema(example = "double")]
    model: String,
    /// The parts asked, from the model's list (`GET /exercise/models`), each once.
    #[schema(min_items = 1, example = json!(["first_control", "t_switch", "t_final"]))]
    ask: Vec<String>,
    /// Drawn parameters: `{"x0": [-10, 10]}`, each within the parameter's allowed range
    /// and holding a multiple of `step`.
    #[schema(value_type = Option<Object>, example = json!({"x0": [-10, 10], "v0": [-5, 5]}))]
    ranges: Option<Map<String, Value>>,
    /// Fixed parameters: `{"u_max": 2}`. Every required parameter is drawn or fixed.
    #[schema(value_type = Option<Object>, example = json!({"u_max": 2}))]
    fixed: Option<Map<String, Value>>,
    /// The grid the drawn values lie on (> 0, at most 1e6).
    #[schema(exclusive_minimum = 0, maximum = 1e6, example = 0.5)]
    step: f64,
    /// The relative tolerance of a number: in (0, 0.5]; 0.01 when absent.
    #[schema(exclusive_minimum = 0, maximum = 0.5)]
    tolerance: Option<f64>,
    /// Up to 120 characters.
    #[schema(max_length = 120)]
    title: Option<String>,
}

/// Create an exercise.
///
/// Checks a definition (each fault a 4xx naming its field, such as `ranges.x0`) and
/// answers its code, with the play page's address, an iframe snippet and the SCORM
/// package's address. A definition whose ranges give only degenerate problems is refused.
#[utoipa::path(
    post,
    path = "/exercise",
    tag = "exercises",
    request_body(content = DefinitionDoc, content_type = "application/json", example = json!({
        "model": "double", "ask": ["first_control", "t_switch", "t_final"],
        "ranges": {"x0": [-10, 10], "v0": [-5, 5]}, "fixed": {"u_max": 2},
        "step": 0.5, "tolerance": 0.01, "title": "Stop the cart"
    })),
    responses((status = 200, description = "The exercise", body = CreatedBody))
)]
async fn create(
    Extension(settings): Extension<Settings>,
    request: Request,
) -> Result<Response, ApiError> {
    let (uri, headers) = (request.uri().clone(), request.headers().clone());
    let definition = Definition::read(object_body(request).await?)?;
    for seed in 0..TRIED_SEEDS {
        draw::draw(&definition, seed)?;
    }
    let code = definition.code();
    let origin = settings.origin(&uri, &headers);
    let url = format!("{origin}/exercise/play?e={code}");
    let embed = format!(
        "<iframe src=\"{}\" title=\"{}\" width=\"800\" height=\"600\" style=\"border: 0\"></iframe>",
        escape_attribute(&url),
        escape_attribute(&definition.title)
    );
    Ok(json_response(&CreatedBody {
        scorm: format!("{origin}/exercise/scorm.zip?e={code}"),
        code,
        url,
        embed,
    }))
}

/// A model that takes exercises, and its parts.
#[derive(Debug, Serialize, ToSchema)]
pub struct ExerciseModelBody {
    /// Its name in a definition.
    model: &'static str,
    name: &'static str,
    /// Its solve operation in the parameter table (`/js/spec.js`), whose numbers a
    /// definition ranges or fixes.
    operation: &'static str,
    /// Its page.
    page: String,
    parts: &'static [Part],
}

fn model_body((model, exercise): (&'static Model, &'static Exercise)) -> ExerciseModelBody {
    ExerciseModelBody {
        model: exercise.key,
        name: model.name,
        operation: model.operations[0].name,
        page: if model.page_key.is_empty() {
            "/".to_owned()
        } else {
            format!("/?model={}", model.page_key)
        },
        parts: exercise.parts,
    }
}

/// The models and their parts.
///
/// Every model that takes exercises, the parts a definition may ask of it, and its
/// solve operation, whose parameters a definition ranges or fixes.
#[utoipa::path(
    get,
    path = "/exercise/models",
    tag = "exercises",
    responses((status = 200, description = "The models", body = Vec<ExerciseModelBody>))
)]
async fn models() -> Response {
    json_response(&exercised().map(model_body).collect::<Vec<_>>())
}

/// A student's problem.
#[derive(Debug, Serialize, ToSchema)]
pub struct ProblemBodyOut {
    model: &'static str,
    title: String,
    /// Every drawn and fixed parameter of the model's solve.
    #[schema(value_type = Object)]
    params: Map<String, Value>,
    /// The parts asked, in order.
    ask: Vec<&'static str>,
    parts: Vec<&'static Part>,
    tolerance: f64,
    #[schema(minimum = 0, maximum = 4294967295_u64)]
    seed: u64,
}

fn params_json(drawn: &Drawn) -> Map<String, Value> {
    drawn
        .params
        .iter()
        .map(|(name, value)| ((*name).to_owned(), json!(value)))
        .collect()
}

/// A student's problem.
///
/// The problem of one seed (or of one learner's id, hashed to a seed): the parameters,
/// on the definition's grid inside its ranges, and the parts asked. The same code and
/// seed always give the same problem; nothing in it gives the answer away.
#[utoipa::path(
    get,
    path = "/exercise/problem",
    tag = "exercises",
    params(ProblemRequest),
    responses((status = 200, description = "The problem", body = ProblemBodyOut))
)]
async fn problem(
    Extension(settings): Extension<Settings>,
    FromQuery(request): FromQuery<ProblemRequest>,
) -> Result<Response, ApiError> {
    let request = request.resolve(&settings)?;
    let drawn = draw::draw(&request.definition, request.seed)?;
    let definition = &request.definition;
    Ok(json_response(&ProblemBodyOut {
        model: definition.exercise.key,
        title: definition.title.clone(),
        params: params_json(&drawn),
        ask: definition.ask.iter().map(|part| part.ask).collect(),
        parts: definition.ask.clone(),
        tolerance: definition.tolerance,
        seed: request.seed,
    }))
}

/// Answers to check, as `POST /exercise/check` takes them.
#[derive(Debug, ToSchema, serde::Deserialize)]
#[schema(as = ExerciseAnswers)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)]
pub struct AnswersDoc {
    /// The exercise's code (or `session`).
    #[schema(max_length = 2048, example = json!(EXAMPLE_CODE))]
    e: Option<String>,
    /// An LTI session token, in place of e, seed and learner.
    #[schema(max_length = 2048)]
    session: Option<String>,
    /// The problem's seed (or `learner`; exactly one).
    #[schema(minimum = 0, maximum = 4294967295_u64, example = 7)]
    seed: Option<u64>,
    /// A learner's id, hashed to the seed (or `seed`; exactly one).
    #[schema(max_length = 200)]
    learner: Option<String>,
    /// Each asked part's answer: a number, a whole number, `"+"`/`"-"`, or `{"x", "v"}`;
    /// a part left out, or null, counts as wrong.
    #[schema(value_type = Object, example = json!({"first_control": "+", "t_switch": 1.2, "t_final": 3.5}))]
    answers: Map<String, Value>,
}

/// The checked answers.
#[derive(Debug, Serialize, ToSchema)]
pub struct CheckedBody {
    model: &'static str,
    #[schema(minimum = 0, maximum = 4294967295_u64)]
    seed: u64,
    /// The problem's parameters, to play its solution.
    #[schema(value_type = Object)]
    params: Map<String, Value>,
    /// Parts right.
    score: usize,
    /// Parts asked.
    max: usize,
    /// score / max, to three decimals.
    scaled: f64,
    parts: Vec<PartResult>,
    /// A compact JWS (HS256) over the code, the seed, the score and the time, signed
    /// with the server's secret; `POST /exercise/verify` tells whether it is genuine.
    receipt: String,
    /// For a check in an LTI session with a gradebook column: whether the score reached
    /// the platform. Absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    lms: Option<crate::http::lti::Posted>,
}

/// The seconds since the epoch.
fn now() -> u64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |elapsed| elapsed.as_secs())
}

/// Check answers.
///
/// Checks each asked part exactly: a number within the exercise's relative tolerance,
/// a count equal, a sign the same, a point within the tolerance on each coordinate
/// (relative to the larger of its own magnitude and the start's). Each part says why,
/// and the answer carries a signed receipt of the score.
#[utoipa::path(
    post,
    path = "/exercise/check",
    tag = "exercises",
    request_body(content = AnswersDoc, content_type = "application/json", example = json!({
        "e": EXAMPLE_CODE, "seed": 7,
        "answers": {"first_control": "+", "t_switch": 1.2, "t_final": 3.5}
    })),
    responses((status = 200, description = "The checked answers", body = CheckedBody))
)]
async fn check_answers(
    Extension(settings): Extension<Settings>,
    request: Request,
) -> Result<Response, ApiError> {
    let mut entries = object_entries(request).await?;
    refuse_unknown(&entries, &["e", "seed", "learner", "session", "answers"])?;
    let answers = take(&mut entries, "answers").ok_or_else(|| {
        ApiError::parameter(
            ProblemKind::MissingParameter,
            "answers",
            "answers is required: an object of the asked parts and their values",
        )
    })?;
    let request = body_problem(&mut entries)?.resolve(&settings)?;
    let definition = &request.definition;
    let given = check::read_answers(definition, answers)?;
    let drawn = draw::draw(definition, request.seed)?;
    let parts = check::check(definition, &drawn, &given);
    let score = parts.iter().filter(|part| part.correct).count();
    let max = parts.len();
    let receipt = settings.receipt_key.sign(
        "receipt",
        &json!({
            "code": request.code,
            "seed": request.seed,
            "score": score,
            "max": max,
            "iat": now(),
        }),
    );
    let lms = match (&settings.lti, &request.session) {
        (Some(lti), Some(session)) => lti.post_score(session, score, max).await,
        _ => None,
    };
    Ok(json_response(&CheckedBody {
        model: definition.exercise.key,
        seed: request.seed,
        params: params_json(&drawn),
        score,
        max,
        scaled: (1000.0 * score as f64 / max as f64).round() / 1000.0,
        parts,
        receipt,
        lms,
    }))
}

/// A receipt to verify.
#[derive(Debug, ToSchema, serde::Deserialize)]
#[schema(as = ExerciseReceipt)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)]
pub struct ReceiptDoc {
    /// A receipt from `POST /exercise/check`.
    #[schema(
        max_length = 2048,
        example = "eyJhbGciOiJIUzI1NiIsInR5cCI6IkpXVCJ9.e30.c2lnbmF0dXJl"
    )]
    receipt: String,
}

/// Whether a receipt is genuine, and what it says.
#[derive(Debug, Serialize, ToSchema)]
pub struct VerifiedBody {
    valid: bool,
    /// The receipt's claims (`iss`, `code`, `seed`, `score`, `max`, `iat`) when it is
    /// genuine.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Object)]
    claims: Option<Value>,
}

/// The longest receipt read.
const MAX_RECEIPT_CHARS: usize = MAX_TOKEN_CHARS;

/// Verify a receipt.
///
/// Whether this server (or one sharing its `--secret`) signed the receipt, unaltered;
/// with its claims when it did. A forged or altered receipt is `{"valid": false}`.
#[utoipa::path(
    post,
    path = "/exercise/verify",
    tag = "exercises",
    request_body(content = ReceiptDoc, content_type = "application/json", example = json!({
        "receipt": "eyJhbGciOiJIUzI1NiIsInR5cCI6IkpXVCJ9.e30.c2lnbmF0dXJl"
    })),
    responses((status = 200, description = "Whether it is genuine", body = VerifiedBody))
)]
async fn verify(
    Extension(settings): Extension<Settings>,
    request: Request,
) -> Result<Response, ApiError> {
    let mut entries = object_entries(request).await?;
    refuse_unknown(&entries, &["receipt"])?;
    let receipt = match take(&mut entries, "receipt") {
        Some(Value::String(receipt)) if receipt.len() <= MAX_RECEIPT_CHARS => receipt,
        Some(_) => {
            return Err(ApiError::parameter(
                ProblemKind::InvalidType,
                "receipt",
                format!("receipt must be text of at most {MAX_RECEIPT_CHARS} characters"),
            ));
        }
        None => {
            return Err(ApiError::parameter(
                ProblemKind::MissingParameter,
                "receipt",
                "receipt is required: a receipt from POST /exercise/check",
            ));
        }
    };
    let claims = settings.receipt_key.verify("receipt", &receipt);
    Ok(json_response(&VerifiedBody {
        valid: claims.is_some(),
        claims,
    }))
}

/// The SCORM 1.2 package.
///
/// A zip a learning platform imports as it is: `imsmanifest.xml` (one SCO), `index.html`
/// and `scorm.js`. The page frames this server's play page with `learner` set to the
/// platform's `cmi.core.student_id`, so each student gets their own problem, and reports
/// the score (`cmi.core.score.raw`, `min`, `max`, and `cmi.core.lesson_status` `passed` at
/// full marks, else `failed`). The server's address is `--public-url`, or the request's.
#[utoipa::path(
    get,
    path = "/exercise/scorm.zip",
    tag = "exercises",
    params(ScormRequest),
    responses((status = 200, description = "The package", content_type = "application/zip", body = Vec<u8>))
)]
async fn scorm_zip(
    Extension(settings): Extension<Settings>,
    uri: Uri,
    headers: HeaderMap,
    FromQuery(request): FromQuery<ScormRequest>,
) -> Result<Response, ApiError> {
    let script = assets::embedded_file("exercise/scorm.js")
        .ok_or_else(|| ApiError::new(ProblemKind::Internal, "the SCORM script is not built in"))?;
    let play = format!(
        "{}/exercise/play?e={}",
        settings.origin(&uri, &headers),
        request.code
    );
    let bytes = scorm::package(&request.definition.title, &play, &script.data)
        .map_err(|err| ApiError::new(ProblemKind::Internal, format!("the package: {err}")))?;
    Ok((
        [
            (
                header::CONTENT_TYPE,
                HeaderValue::from_static("application/zip"),
            ),
            (
                header::CONTENT_DISPOSITION,
                HeaderValue::from_static("attachment; filename=\"bangbang-exercise.zip\""),
            ),
        ],
        bytes,
    )
        .into_response())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::http::contract::params::JsonItem;

    /// The documented example code is the README's example definition's.
    #[test]
    fn the_example_code_is_the_readmes_definition() {
        let definition: JsonItem = serde_json::from_str(
            r#"{"model": "double", "ask": ["first_control", "t_switch", "t_final"],
                "ranges": {"x0": [-10, 10], "v0": [-5, 5]}, "fixed": {"u_max": 2},
                "step": 0.5, "tolerance": 0.01, "title": "Stop the cart"}"#,
        )
        .unwrap();
        let code = Definition::read(definition).unwrap().code();
        assert_eq!(EXAMPLE_CODE, code);
    }
}
