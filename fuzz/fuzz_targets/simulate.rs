//! `/simulate` on any settings: the parameters are read from a query string or a JSON
//! body as the handler reads them, and, separately, every field is drawn from the
//! input bytes (at a bound, inside the range, log-spread, or any f64 at all, NaN and
//! infinities included). A config is refused with an error naming a parameter, or it
//! runs: every output sample and metric is finite and within its meaning. Runs longer
//! than `STEP_BUDGET` steps are only configured, to keep the fuzzer fast.
#![no_main]

use axum::http::{HeaderMap, HeaderValue, header};
use bangbang::control::simulate::{Controller, MAX_STEPS, Param, Settings, SimConfig, simulate};
use bangbang::http::contract::params::Params;
use bangbang::http::contract::spec;
use bangbang::http::endpoints::simulate::config_params;
use libfuzzer_sys::fuzz_target;

const STEP_BUDGET: u64 = 20_000;

/// Reads bytes from the front of the input; zeros once it runs out.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn byte(&mut self) -> u8 {
        let Some((&first, rest)) = self.0.split_first() else {
            return 0;
        };
        self.0 = rest;
        first
    }

    fn word(&mut self) -> u64 {
        let mut word = [0u8; 8];
        for slot in &mut word {
            *slot = self.byte();
        }
        u64::from_le_bytes(word)
    }

    /// A value for `param`: its bounds, a point inside, a log-spread point, or raw bits.
    fn value(&mut self, param: Param) -> f64 {
        let mode = self.byte();
        let word = self.word();
        let Some(range) = param.range() else {
            return f64::from_bits(word);
        };
        let fraction = (word >> 11) as f64 / (1u64 << 53) as f64;
        match mode % 5 {
            0 => range.min,
            1 => range.max,
            2 => range.min + fraction * (range.max - range.min),
            3 if range.min > 0.0 => range.min * (range.max / range.min).powf(fraction),
            _ => f64::from_bits(word),
        }
    }
}

fn settings(bytes: &mut Bytes) -> Settings {
    let mut settings = Settings::new(
        bytes.value(Param::X0),
        bytes.value(Param::V0),
        bytes.value(Param::UMax),
    );
    if bytes.byte() & 1 == 1 {
        settings.x_target = bytes.value(Param::XTarget);
    }
    settings.controller = Controller::ALL[usize::from(bytes.byte()) % Controller::ALL.len()];
    for (param, field) in settings.numeric_fields_mut() {
        // Bit 0 of a flag byte keeps the default, so defaults are explored too.
        if bytes.byte() & 1 == 1 {
            *field = bytes.value(param);
        }
    }
    let options = bytes.byte();
    if options & 1 == 1 {
        settings.rate_limit = Some(bytes.value(Param::RateLimit));
    }
    if options & 2 == 2 {
        settings.duration = Some(bytes.value(Param::Duration));
    }
    settings.seed = bytes.word();
    settings.samples = usize::from(bytes.byte()) * 40;
    settings
}

fn run(config: &SimConfig) {
    assert!(config.steps() <= MAX_STEPS);
    if config.steps() > STEP_BUDGET {
        return;
    }
    let settings = config.settings();
    let run = simulate(config);
    let samples = &run.samples;
    assert_eq!(samples.len(), settings.samples, "{settings:?}");
    for column in [&samples.t, &samples.state.x, &samples.state.v, &samples.u] {
        assert!(column.iter().all(|n| n.is_finite()), "{settings:?}");
    }
    assert!(
        samples.u.iter().all(|u| u.abs() <= settings.u_max),
        "{settings:?}: a command beyond u_max"
    );
    assert!(
        samples.t.windows(2).all(|pair| pair[0] < pair[1]),
        "{settings:?}"
    );
    let m = run.metrics;
    for value in [
        m.final_x,
        m.final_v,
        m.overshoot,
        m.effort,
        m.ideal_t_final,
        m.duration,
    ] {
        assert!(value.is_finite(), "{settings:?}: {m:?}");
    }
    assert!(m.overshoot >= 0.0 && m.effort >= 0.0, "{settings:?}: {m:?}");
    // Each step is at most a few constant or ramped pieces (the open-loop schedule's
    // switch and stop can fall inside one), each adding at most one sign change.
    assert!(m.switches <= 2 * m.steps + 2, "{settings:?}: {m:?}");
    if let Some(settle) = m.settle_time {
        assert!((0.0..=m.duration).contains(&settle), "{settings:?}: {m:?}");
        let penalty = m.time_penalty.expect("a penalty with a settle time");
        assert!(penalty.is_finite(), "{settings:?}: {m:?}");
    } else {
        assert!(m.time_penalty.is_none(), "{settings:?}: {m:?}");
    }
}

fn parsed(params: Result<Params, bangbang::http::contract::error::ApiError>) {
    match params.and_then(|mut params| config_params(&mut params)) {
        Ok(config) => run(&config),
        Err(err) => {
            assert!(err.status().is_client_error(), "{err:?}");
            assert!(!err.detail.is_empty());
        }
    }
}

fuzz_target!(|data: &[u8]| {
    match data.split_first() {
        Some((0, text)) => {
            if let Ok(query) = std::str::from_utf8(text) {
                parsed(Params::from_query(Some(query), &spec::SIMULATE));
            }
            let mut headers = HeaderMap::new();
            headers.insert(
                header::CONTENT_TYPE,
                HeaderValue::from_static("application/json"),
            );
            parsed(Params::from_json_body(&headers, text, &spec::SIMULATE));
        }
        _ => {
            let settings = settings(&mut Bytes(data));
            match SimConfig::new(settings) {
                Ok(config) => run(&config),
                Err(err) => assert!(!err.to_string().is_empty(), "{settings:?}"),
            }
        }
    }
});
