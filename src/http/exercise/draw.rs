//! A student's problem: the parameters drawn from a definition for a seed (a pure
//! function of the two), redrawn until the problem is not degenerate, with the exact
//! answer of every part.

use super::definition::Definition;
use super::parts::Answer;
use crate::http::contract::error::{ApiError, ProblemKind};
use crate::http::contract::params::{JsonItem, Params};
use sha2::{Digest, Sha256};
use xxhash_rust::xxh3::xxh3_64;

/// The largest seed: seeds are 32-bit, so that every client reads them exactly.
pub const MAX_SEED: u64 = u32::MAX as u64;
/// The longest learner id.
pub const MAX_LEARNER_CHARS: usize = 200;
/// How many draws a seed gets before its problem is given up as degenerate.
const ATTEMPTS: u32 = 64;

/// The seed of a learner for an exercise: stable across servers and releases.
pub fn learner_seed(code: &str, learner: &str) -> u64 {
    let digest = Sha256::new()
        .chain_update(b"bangbang learner\0")
        .chain_update(code.as_bytes())
        .chain_update(b"\0")
        .chain_update(learner.as_bytes())
        .finalize();
    u64::from(u32::from_be_bytes([
        digest[0], digest[1], digest[2], digest[3],
    ]))
}

/// SplitMix64: a small generator whose output is fixed by its seed forever.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A whole number in [0, n), n ≥ 1, without bias.
    fn below(&mut self, n: u64) -> u64 {
        let zone = u64::MAX - u64::MAX % n;
        loop {
            let draw = self.next();
            if draw < zone {
                return draw % n;
            }
        }
    }
}

/// A problem as a student gets it.
#[derive(Debug, Clone)]
pub struct Drawn {
    /// Every drawn and fixed parameter, in the model's order.
    pub params: Vec<(&'static str, f64)>,
    /// The exact answer of each asked part, in the asked order.
    pub answers: Vec<Answer>,
}

/// `k·step`, written with 13 significant digits, so that 3·0.1 is 0.3.
fn on_grid(k: f64, step: f64) -> f64 {
    let value = k * step;
    format!("{value:.12e}").parse().unwrap_or(value)
}

/// The problem of `seed`: drawn again (from the same generator) while it is refused or
/// degenerate, up to [`ATTEMPTS`] times. The last refusal, named as the definition's
/// field, when no draw gives a problem.
pub fn draw(definition: &Definition, seed: u64) -> Result<Drawn, ApiError> {
    let code = definition.code();
    let mut rng = SplitMix(xxh3_64(code.as_bytes()) ^ seed.wrapping_mul(0xD1B5_4A32_D192_ED03));
    let mut refusal = None;
    for _ in 0..ATTEMPTS {
        let params = values(definition, &mut rng);
        match answers(definition, &params) {
            Ok(Some(answers)) => return Ok(Drawn { params, answers }),
            Ok(None) => {}
            Err(err) => refusal = Some(err),
        }
    }
    Err(refusal.map_or_else(
        || {
            ApiError::parameter(
                ProblemKind::OutOfRange,
                "ranges",
                format!(
                    "every problem drawn for seed {seed} is degenerate (already at the target, \
                     or with no switch where a switch is asked): widen the ranges"
                ),
            )
        },
        |err| as_definition_field(definition, err),
    ))
}

/// One draw of every ranged parameter, with the fixed ones.
fn values(definition: &Definition, rng: &mut SplitMix) -> Vec<(&'static str, f64)> {
    let step = definition.step;
    let drawn = definition.ranges.iter().map(|(spec, lo, hi)| {
        let (first, last) = ((lo / step).ceil(), (hi / step).floor());
        // The range's checks keep last − first below 1e12, so the count is exact.
        let count = (last - first) as u64 + 1;
        let k = first + rng.below(count) as f64;
        (spec.name, on_grid(k, step).clamp(*lo, *hi))
    });
    let fixed = definition
        .fixed
        .iter()
        .map(|(spec, value)| (spec.name, *value));
    let mut all: Vec<_> = drawn.chain(fixed).collect();
    let order: Vec<_> = super::definition::numeric_specs(definition.model)
        .map(|spec| spec.name)
        .collect();
    all.sort_by_key(|(name, _)| order.iter().position(|other| other == name));
    all
}

/// The asked parts' answers, or `None` when the problem is degenerate for them.
fn answers(
    definition: &Definition,
    params: &[(&'static str, f64)],
) -> Result<Option<Vec<Answer>>, ApiError> {
    let entries = params
        .iter()
        .map(|(name, value)| ((*name).to_owned(), serde_json::json!(value)))
        .collect();
    let mut params =
        Params::from_json_item(JsonItem::Object(entries), definition.model.operations[0])?;
    let all = (definition.exercise.answers)(&mut params)?;
    let mut asked = Vec::with_capacity(definition.ask.len());
    for part in &definition.ask {
        match all.iter().find(|answer| answer.ask == part.ask) {
            Some(answer) => asked.push(answer.clone()),
            None => return Ok(None),
        }
    }
    Ok(Some(asked))
}

/// A model's refusal of a drawn problem, named as the definition's field that set the
/// parameter (`ranges.x0`, `fixed.u_max`).
fn as_definition_field(definition: &Definition, mut err: ApiError) -> ApiError {
    if let Some(name) = err.parameter.clone() {
        let drawn = definition
            .ranges
            .iter()
            .any(|(spec, _, _)| spec.name == name);
        let fixed = definition.fixed.iter().any(|(spec, _)| spec.name == name);
        let field = match (drawn, fixed) {
            (true, _) => format!("ranges.{name}"),
            (_, true) => format!("fixed.{name}"),
            _ => "ranges".to_owned(),
        };
        err.detail = format!("{field}: {}", err.detail);
        err.parameter = Some(field);
    }
    err
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_generator_is_uniform_enough_over_a_small_range() {
        let mut rng = SplitMix(7);
        let mut counts = [0u32; 5];
        for _ in 0..50_000 {
            counts[rng.below(5) as usize] += 1;
        }
        for count in counts {
            assert!((9_500..10_500).contains(&count), "{counts:?}");
        }
    }

    #[test]
    fn a_grid_value_has_no_binary_tail() {
        assert_eq!(on_grid(3.0, 0.1), 0.3);
        assert_eq!(on_grid(-7.0, 0.5), -3.5);
        assert_eq!(on_grid(0.0, 0.25), 0.0);
    }

    #[test]
    fn a_learner_seed_is_stable_and_depends_on_both() {
        let seed = learner_seed("1.abc", "student-17");
        assert_eq!(seed, learner_seed("1.abc", "student-17"));
        assert_ne!(seed, learner_seed("1.abd", "student-17"));
        assert_ne!(seed, learner_seed("1.abc", "student-18"));
        assert!(seed <= MAX_SEED);
    }
}
