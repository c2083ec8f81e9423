//! The `bangbang` binary: serve the API and page, print the OpenAPI spec, or check a
//! running server's health.

use bangbang::{http, server};
use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream, ToSocketAddrs};
use std::process::ExitCode;
use std::time::Duration;

const USAGE: &str = "\
bangbang — exact time-optimal (bang-bang) control of the double integrator

USAGE:
    bangbang [serve] [OPTIONS]             serve the API and the page
    bangbang openapi                       print the OpenAPI spec as YAML
    bangbang healthcheck [--addr HOST:PORT]
                                           GET /healthz from a running server; exit 0
                                           if it answers 200 within 3 s (for Docker)

OPTIONS:
    --addr HOST:PORT          address to listen on (env BANGBANG_ADDR; default
                              127.0.0.1:8080; port 0 picks a free port)
    --frame-ancestors SOURCES who may embed the page in a frame: the CSP
                              frame-ancestors sources, e.g. \"'self' https://school.example\"
                              or \"'none'\" (env BANGBANG_FRAME_ANCESTORS; default *, any site)
    --max-concurrent N        requests handled at once; more are refused at once with 503
                              and Retry-After (env BANGBANG_MAX_CONCURRENT; default 512)
    --request-timeout SECS    longest a request may take, body included; then 503
                              (env BANGBANG_REQUEST_TIMEOUT; default 10)
    --header-timeout SECS     longest a client may take to send a request head, and
                              longest a keep-alive connection may idle; then the
                              connection is closed (env BANGBANG_HEADER_TIMEOUT; default 5)
    --shutdown-grace SECS     on SIGTERM or Ctrl+C, new connections are refused at once and
                              requests in flight get this long to finish
                              (env BANGBANG_SHUTDOWN_GRACE; default 10)
    --rate-limit N            per client address, at most N requests a second on average;
                              beyond it 429 with Retry-After (env BANGBANG_RATE_LIMIT;
                              default off: a classroom behind one NAT address is one
                              address). Behind a reverse proxy, limit at the proxy.
    --rate-burst N            requests a client address may send at once under
                              --rate-limit (env BANGBANG_RATE_BURST; default 2 × N)
    --cache-max-age SECS      how long browsers and shared caches may keep a GET answer
                              of the API (Cache-Control: public, max-age); 0 for no-cache,
                              revalidate every time (env BANGBANG_CACHE_MAX_AGE; default
                              86400, a day)
    --answer-cache N          how many finished GET API answers (solved, serialized and
                              compressed) are kept for repeated questions; 0 for none
                              (env BANGBANG_ANSWER_CACHE; default 4096)
    -h, --help                print this help
    -V, --version             print the version

Flags win over environment variables. SECS may have a fraction (0.5).
Logs go to stderr; set RUST_LOG (e.g. RUST_LOG=debug for one line per request) to change
the level.";

const DEFAULT_ADDR: &str = "127.0.0.1:8080";

#[derive(Debug)]
enum Command {
    Serve(Box<ServeOptions>),
    OpenApi,
    Healthcheck { addr: String },
    Help,
    Version,
}

#[derive(Debug)]
struct ServeOptions {
    addr: String,
    app: http::Config,
    server: server::ServerConfig,
}

/// One option, read from its flag or else from its environment variable.
struct Setting {
    flag: &'static str,
    env: &'static str,
    value: Option<String>,
}

impl Setting {
    fn new(flag: &'static str, env: &'static str) -> Setting {
        Setting {
            flag,
            env,
            value: None,
        }
    }

    fn get(&self) -> Option<(String, String)> {
        match &self.value {
            Some(value) => Some((self.flag.to_owned(), value.clone())),
            None => std::env::var(self.env)
                .ok()
                .map(|value| (self.env.to_owned(), value)),
        }
    }

    fn seconds(&self, default: Duration) -> Result<Duration, String> {
        let Some((source, text)) = self.get() else {
            return Ok(default);
        };
        text.trim()
            .parse::<f64>()
            .ok()
            .filter(|secs| *secs > 0.0)
            .and_then(|secs| Duration::try_from_secs_f64(secs).ok())
            .ok_or_else(|| format!("{source} must be a positive number of seconds (got {text:?})"))
    }

    fn whole_seconds(&self, default: Duration) -> Result<Duration, String> {
        let Some((source, text)) = self.get() else {
            return Ok(default);
        };
        text.trim()
            .parse::<u64>()
            .map(Duration::from_secs)
            .map_err(|_| {
                format!("{source} must be a whole number of seconds from 0 (got {text:?})")
            })
    }

    fn count(&self, default: usize) -> Result<usize, String> {
        let Some((source, text)) = self.get() else {
            return Ok(default);
        };
        text.trim()
            .parse::<usize>()
            .ok()
            .filter(|n| *n > 0)
            .ok_or_else(|| format!("{source} must be a whole number from 1 (got {text:?})"))
    }
}

fn parse_args(args: impl Iterator<Item = String>) -> Result<Command, String> {
    let mut addr = Setting::new("--addr", "BANGBANG_ADDR");
    let mut frame_ancestors = Setting::new("--frame-ancestors", "BANGBANG_FRAME_ANCESTORS");
    let mut max_concurrent = Setting::new("--max-concurrent", "BANGBANG_MAX_CONCURRENT");
    let mut request_timeout = Setting::new("--request-timeout", "BANGBANG_REQUEST_TIMEOUT");
    let mut header_timeout = Setting::new("--header-timeout", "BANGBANG_HEADER_TIMEOUT");
    let mut shutdown_grace = Setting::new("--shutdown-grace", "BANGBANG_SHUTDOWN_GRACE");
    let mut rate_limit = Setting::new("--rate-limit", "BANGBANG_RATE_LIMIT");
    let mut rate_burst = Setting::new("--rate-burst", "BANGBANG_RATE_BURST");
    let mut cache_max_age = Setting::new("--cache-max-age", "BANGBANG_CACHE_MAX_AGE");
    let mut answer_cache = Setting::new("--answer-cache", "BANGBANG_ANSWER_CACHE");
    let mut command = None;
    let mut args = args.peekable();
    while let Some(arg) = args.next() {
        let (name, inline) = match arg.split_once('=') {
            Some((name, value)) if name.starts_with("--") => (name, Some(value.to_owned())),
            _ => (arg.as_str(), None),
        };
        let setting = match name {
            "-h" | "--help" => return Ok(Command::Help),
            "-V" | "--version" => return Ok(Command::Version),
            "serve" | "openapi" | "healthcheck" if command.is_none() => {
                command = Some(arg.clone());
                continue;
            }
            "--addr" => &mut addr,
            "--frame-ancestors" => &mut frame_ancestors,
            "--max-concurrent" => &mut max_concurrent,
            "--request-timeout" => &mut request_timeout,
            "--header-timeout" => &mut header_timeout,
            "--shutdown-grace" => &mut shutdown_grace,
            "--rate-limit" => &mut rate_limit,
            "--rate-burst" => &mut rate_burst,
            "--cache-max-age" => &mut cache_max_age,
            "--answer-cache" => &mut answer_cache,
            _ => return Err(format!("unexpected argument {arg:?}")),
        };
        let value = match inline {
            Some(value) => value,
            None => args
                .next()
                .ok_or_else(|| format!("{} needs a value", setting.flag))?,
        };
        setting.value = Some(value);
    }
    let addr = addr
        .get()
        .map_or_else(|| DEFAULT_ADDR.to_owned(), |(_, value)| value);
    match command.as_deref() {
        Some("openapi") => return Ok(Command::OpenApi),
        Some("healthcheck") => return Ok(Command::Healthcheck { addr }),
        _ => {}
    }
    let app_defaults = http::Config::default();
    let server_defaults = server::ServerConfig::default();
    let frame_ancestors = match frame_ancestors.get() {
        Some((source, value)) => {
            http::middleware::security::check_frame_ancestors(&value)
                .map_err(|err| format!("{source}: {err}"))?;
            value.trim().to_owned()
        }
        None => app_defaults.frame_ancestors.clone(),
    };
    let rate_limit = match rate_limit.get() {
        None => {
            if let Some((source, _)) = rate_burst.get() {
                return Err(format!(
                    "{source} needs --rate-limit (or BANGBANG_RATE_LIMIT)"
                ));
            }
            None
        }
        Some(_) => {
            let per_second = rate_limit.count(1)?;
            let burst = rate_burst.count(per_second.saturating_mul(2))?;
            Some(http::middleware::ratelimit::RateLimit {
                per_second: per_second as f64,
                burst: u32::try_from(burst).unwrap_or(u32::MAX),
            })
        }
    };
    Ok(Command::Serve(Box::new(ServeOptions {
        addr,
        app: http::Config {
            frame_ancestors,
            max_concurrent_requests: max_concurrent.count(app_defaults.max_concurrent_requests)?,
            request_timeout: request_timeout.seconds(app_defaults.request_timeout)?,
            rate_limit,
            cache_max_age: cache_max_age.whole_seconds(app_defaults.cache_max_age)?,
            answer_cache_entries: match answer_cache.get() {
                None => app_defaults.answer_cache_entries,
                Some((source, text)) => text.trim().parse::<usize>().map_err(|_| {
                    format!("{source} must be a whole number from 0 (got {text:?})")
                })?,
            },
            ..app_defaults
        },
        server: server::ServerConfig {
            header_read_timeout: header_timeout.seconds(server_defaults.header_read_timeout)?,
            shutdown_grace: shutdown_grace.seconds(server_defaults.shutdown_grace)?,
        },
    })))
}

fn main() -> ExitCode {
    let command = match parse_args(std::env::args().skip(1)) {
        Ok(command) => command,
        Err(err) => {
            eprintln!("bangbang: {err}\n\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    match command {
        Command::Help => {
            println!("{USAGE}");
            ExitCode::SUCCESS
        }
        Command::Version => {
            println!("bangbang {}", env!("CARGO_PKG_VERSION"));
            ExitCode::SUCCESS
        }
        Command::OpenApi => match http::openapi_yaml() {
            Ok(yaml) => {
                print!("{yaml}");
                ExitCode::SUCCESS
            }
            Err(err) => {
                eprintln!("bangbang: cannot render the OpenAPI spec: {err}");
                ExitCode::FAILURE
            }
        },
        Command::Healthcheck { addr } => match healthcheck(&addr) {
            Ok(()) => ExitCode::SUCCESS,
            Err(err) => {
                eprintln!("bangbang: unhealthy: {err}");
                ExitCode::FAILURE
            }
        },
        Command::Serve(options) => serve(*options),
    }
}

/// A minimal HTTP/1.1 GET of `/healthz`, so the container image needs no HTTP client.
/// A wildcard listen address (0.0.0.0, [::]) is checked on loopback.
fn healthcheck(addr: &str) -> Result<(), String> {
    let timeout = Duration::from_secs(3);
    let targets: Vec<SocketAddr> = addr
        .to_socket_addrs()
        .map_err(|err| format!("cannot resolve {addr}: {err}"))?
        .map(|mut target| {
            if target.ip().is_unspecified() {
                target.set_ip(match target {
                    SocketAddr::V4(_) => std::net::Ipv4Addr::LOCALHOST.into(),
                    SocketAddr::V6(_) => std::net::Ipv6Addr::LOCALHOST.into(),
                });
            }
            target
        })
        .collect();
    let target = targets
        .first()
        .ok_or_else(|| format!("{addr} resolves to no address"))?;
    let mut stream = TcpStream::connect_timeout(target, timeout)
        .map_err(|err| format!("cannot connect to {target}: {err}"))?;
    let io = |err: std::io::Error| format!("talking to {target}: {err}");
    stream.set_read_timeout(Some(timeout)).map_err(io)?;
    stream.set_write_timeout(Some(timeout)).map_err(io)?;
    write!(
        stream,
        "GET /healthz HTTP/1.1\r\nHost: {target}\r\nConnection: close\r\n\r\n"
    )
    .map_err(io)?;
    let mut answer = Vec::new();
    stream.take(4096).read_to_end(&mut answer).map_err(io)?;
    let answer = String::from_utf8_lossy(&answer);
    let status_line = answer.lines().next().unwrap_or("");
    let ok = status_line.split(' ').nth(1) == Some("200")
        && answer.split("\r\n\r\n").nth(1) == Some("ok");
    if ok {
        Ok(())
    } else {
        Err(format!("{target}/healthz answered {status_line:?}"))
    }
}

fn serve(options: ServeOptions) -> ExitCode {
    tracing_subscriber::fmt()
        .with_writer(std::io::stderr)
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info")),
        )
        .init();
    let runtime = match tokio::runtime::Runtime::new() {
        Ok(runtime) => runtime,
        Err(err) => {
            eprintln!("bangbang: cannot start the runtime: {err}");
            return ExitCode::FAILURE;
        }
    };
    let ServeOptions { addr, app, server } = options;
    runtime.block_on(async {
        // Before the "listening" line: a SIGTERM from then on is a graceful shutdown.
        let shutdown = server::shutdown_signal();
        let listener = match tokio::net::TcpListener::bind(&addr).await {
            Ok(listener) => listener,
            Err(err) => {
                eprintln!("bangbang: cannot listen on {addr}: {err}");
                return ExitCode::FAILURE;
            }
        };
        let local = match listener.local_addr() {
            Ok(local) => local,
            Err(err) => {
                eprintln!("bangbang: cannot read the bound address: {err}");
                return ExitCode::FAILURE;
            }
        };
        println!("listening on http://{local}");
        let _ = std::io::stdout().flush();
        tracing::info!(%local, ?app, ?server, "listening");
        match server::serve_with(listener, http::app(app), shutdown, server).await {
            Ok(()) => {
                tracing::info!("stopped");
                ExitCode::SUCCESS
            }
            Err(err) => {
                eprintln!("bangbang: server error: {err}");
                ExitCode::FAILURE
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(args: &[&str]) -> Result<Command, String> {
        parse_args(args.iter().map(|arg| (*arg).to_owned()))
    }

    #[test]
    fn flags_set_the_limits_and_timeouts() {
        let Ok(Command::Serve(options)) = parse(&[
            "serve",
            "--addr=127.0.0.1:0",
            "--frame-ancestors",
            "'self' https://school.example",
            "--max-concurrent",
            "8",
            "--request-timeout=2.5",
            "--header-timeout",
            "1",
            "--shutdown-grace",
            "3",
        ]) else {
            panic!("the flags parse");
        };
        assert_eq!(options.addr, "127.0.0.1:0");
        assert_eq!(options.app.frame_ancestors, "'self' https://school.example");
        assert_eq!(options.app.max_concurrent_requests, 8);
        assert_eq!(options.app.request_timeout, Duration::from_millis(2500));
        assert_eq!(options.server.header_read_timeout, Duration::from_secs(1));
        assert_eq!(options.server.shutdown_grace, Duration::from_secs(3));
        assert_eq!(options.app.rate_limit, None, "off unless asked for");
        assert_eq!(options.app.cache_max_age, Duration::from_secs(86_400));
    }

    #[test]
    fn the_cache_max_age_is_whole_seconds_and_may_be_zero() {
        for (arg, secs) in [("--cache-max-age=0", 0), ("--cache-max-age=600", 600)] {
            let Ok(Command::Serve(options)) = parse(&[arg]) else {
                panic!("{arg} parses");
            };
            assert_eq!(options.app.cache_max_age, Duration::from_secs(secs));
        }
    }

    #[test]
    fn the_rate_limit_is_off_by_default_and_its_burst_defaults_to_two_seconds_worth() {
        let Ok(Command::Serve(options)) = parse(&["--rate-limit", "30"]) else {
            panic!("the flags parse");
        };
        let rate = options.app.rate_limit.expect("a rate limit");
        assert_eq!((rate.per_second, rate.burst), (30.0, 60));
        let Ok(Command::Serve(options)) = parse(&["--rate-limit=5", "--rate-burst=7"]) else {
            panic!("the flags parse");
        };
        let rate = options.app.rate_limit.expect("a rate limit");
        assert_eq!((rate.per_second, rate.burst), (5.0, 7));
        let err = parse(&["--rate-burst", "7"]).expect_err("a burst needs a rate");
        assert!(
            err.contains("--rate-burst") && err.contains("--rate-limit"),
            "{err}"
        );
    }

    #[test]
    fn bad_values_are_refused_with_the_flag_named() {
        for (args, flag) in [
            (&["--max-concurrent", "0"][..], "--max-concurrent"),
            (&["--request-timeout", "-1"][..], "--request-timeout"),
            (&["--header-timeout", "soon"][..], "--header-timeout"),
            (
                &["--frame-ancestors", "*; script-src *"][..],
                "--frame-ancestors",
            ),
            (&["--shutdown-grace"][..], "--shutdown-grace"),
            (&["--rate-limit", "0"][..], "--rate-limit"),
            (&["--cache-max-age", "-1"][..], "--cache-max-age"),
            (&["--cache-max-age", "1.5"][..], "--cache-max-age"),
            (
                &["--rate-limit", "2", "--rate-burst", "x"][..],
                "--rate-burst",
            ),
        ] {
            let err = parse(args).expect_err("refused");
            assert!(err.contains(flag), "{err}");
        }
    }

    #[test]
    fn every_flag_is_in_the_help() {
        for flag in [
            "--addr",
            "--frame-ancestors",
            "--max-concurrent",
            "--request-timeout",
            "--header-timeout",
            "--shutdown-grace",
            "--rate-limit",
            "--rate-burst",
            "--cache-max-age",
            "BANGBANG_CACHE_MAX_AGE",
            "healthcheck",
            "BANGBANG_FRAME_ANCESTORS",
        ] {
            assert!(USAGE.contains(flag), "{flag}");
        }
    }
}
