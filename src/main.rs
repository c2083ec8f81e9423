//! The `bangbang` binary: serve the API and page, print the OpenAPI spec, or check a
//! running server's health.
//!
//! The command line is clap's derive: each flag names its environment variable and
//! takes its default from [`http::Config::default`] or [`server::ServerConfig::default`],
//! so a default is stated once, there, and `--help` shows it.

use bangbang::{http, server};
use clap::{Args, Parser, Subcommand};
use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream, ToSocketAddrs};
use std::process::ExitCode;
use std::time::Duration;

/// Where `serve` listens, and where `healthcheck` asks, unless told otherwise.
const DEFAULT_ADDR: &str = "127.0.0.1:8080";

const AFTER_HELP: &str = "\
Flags win over environment variables. SECS may have a fraction (0.5).
Logs go to stderr; set RUST_LOG (e.g. RUST_LOG=debug for one line per request) to change
the level.";

/// bangbang — exact time-optimal (bang-bang) control, served as a JSON API, figures and a page
#[derive(Debug, Parser)]
#[command(
    name = "bangbang",
    version,
    after_help = AFTER_HELP,
    // `bangbang --addr …` serves, as `bangbang serve --addr …` does.
    args_conflicts_with_subcommands = true
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    serve: ServeArgs,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Serve the API and the page (what `bangbang` does with no subcommand)
    Serve(ServeArgs),
    /// Print the OpenAPI spec as YAML
    Openapi,
    /// GET /healthz from a running server; exit 0 if it answers 200 within 3 s (for Docker)
    Healthcheck(Listen),
}

#[derive(Debug, Args)]
struct Listen {
    /// The server's address; port 0 picks a free port
    #[arg(long, env = "BANGBANG_ADDR", value_name = "HOST:PORT", default_value = DEFAULT_ADDR)]
    addr: String,
}

#[derive(Debug, Args)]
struct ServeArgs {
    #[command(flatten)]
    listen: Listen,
    /// Who may embed the page in a frame: the CSP frame-ancestors sources, e.g.
    /// "'self' https://school.example" or "'none'" (* is any site)
    #[arg(
        long,
        env = "BANGBANG_FRAME_ANCESTORS",
        value_name = "SOURCES",
        default_value_t = http::Config::default().frame_ancestors,
        value_parser = frame_ancestors
    )]
    frame_ancestors: String,
    /// Requests handled at once; more are refused at once with 503 and Retry-After
    #[arg(
        long,
        env = "BANGBANG_MAX_CONCURRENT",
        value_name = "N",
        default_value_t = http::Config::default().max_concurrent_requests,
        value_parser = count_from_one,
        allow_negative_numbers = true
    )]
    max_concurrent: usize,
    /// Longest a request may take, body included; then 503
    #[arg(
        long,
        env = "BANGBANG_REQUEST_TIMEOUT",
        value_name = "SECS",
        default_value_t = Seconds(http::Config::default().request_timeout),
        value_parser = positive_seconds,
        allow_negative_numbers = true
    )]
    request_timeout: Seconds,
    /// Longest a client may take to send a request head, and longest a keep-alive
    /// connection may idle; then the connection is closed
    #[arg(
        long,
        env = "BANGBANG_HEADER_TIMEOUT",
        value_name = "SECS",
        default_value_t = Seconds(server::ServerConfig::default().header_read_timeout),
        value_parser = positive_seconds,
        allow_negative_numbers = true
    )]
    header_timeout: Seconds,
    /// On SIGTERM or Ctrl+C, new connections are refused at once and requests in flight
    /// get this long to finish
    #[arg(
        long,
        env = "BANGBANG_SHUTDOWN_GRACE",
        value_name = "SECS",
        default_value_t = Seconds(server::ServerConfig::default().shutdown_grace),
        value_parser = positive_seconds,
        allow_negative_numbers = true
    )]
    shutdown_grace: Seconds,
    /// Per client address, at most N requests a second on average; beyond it 429 with
    /// Retry-After. Off unless given: a classroom behind one NAT address is one address.
    /// Behind a reverse proxy, limit at the proxy
    #[arg(
        long,
        env = "BANGBANG_RATE_LIMIT",
        value_name = "N",
        value_parser = count_from_one,
        allow_negative_numbers = true
    )]
    rate_limit: Option<usize>,
    /// Requests a client address may send at once under --rate-limit [default: 2 × N]
    #[arg(
        long,
        env = "BANGBANG_RATE_BURST",
        value_name = "N",
        requires = "rate_limit",
        value_parser = count_from_one,
        allow_negative_numbers = true
    )]
    rate_burst: Option<usize>,
    /// How long browsers and shared caches may keep a GET answer of the API
    /// (Cache-Control: public, max-age), in whole seconds; 0 for no-cache, revalidate
    /// every time
    #[arg(
        long,
        env = "BANGBANG_CACHE_MAX_AGE",
        value_name = "SECS",
        default_value_t = WholeSeconds(http::Config::default().cache_max_age),
        value_parser = whole_seconds,
        allow_negative_numbers = true
    )]
    cache_max_age: WholeSeconds,
    /// How many finished GET API answers (solved, serialized and compressed) are kept for
    /// repeated questions; 0 for none
    #[arg(
        long,
        env = "BANGBANG_ANSWER_CACHE",
        value_name = "N",
        default_value_t = http::Config::default().answer_cache_entries,
        value_parser = count_from_zero,
        allow_negative_numbers = true
    )]
    answer_cache: usize,
    /// The secret the exercises' receipts are signed with (HMAC-SHA-256). Without it a
    /// random key is drawn at start: receipts then verify only on this process, so
    /// replicas behind one address need the same secret
    #[arg(long, env = "BANGBANG_SECRET", value_name = "TEXT", hide_env_values = true, value_parser = secret)]
    secret: Option<String>,
    /// The address this server is reached at, as the exercises' links and SCORM
    /// packages name it (https://bangbang.school.example); without it, the request's own
    #[arg(long, env = "BANGBANG_PUBLIC_URL", value_name = "URL", value_parser = public_url)]
    public_url: Option<String>,
    /// The LTI 1.3 configuration (TOML: the tool's key and the registered platforms);
    /// without it the /lti/ routes answer 404
    #[arg(long, env = "BANGBANG_LTI_CONFIG", value_name = "PATH", value_parser = lti_config)]
    lti_config: Option<std::sync::Arc<http::lti::Lti>>,
}

/// The LTI configuration file, read and checked: a bad file names the key and the reason.
fn lti_config(path: &str) -> Result<std::sync::Arc<http::lti::Lti>, String> {
    let config = http::lti::config::load(std::path::Path::new(path))?;
    http::lti::Lti::new(config).map(std::sync::Arc::new)
}

/// A receipt secret: at least 16 bytes, so that it is not guessed.
fn secret(text: &str) -> Result<String, String> {
    let short = format!(
        "the secret must be at least 16 bytes long (got {})",
        text.len()
    );
    (text.len() >= 16).then(|| text.to_owned()).ok_or(short)
}

/// A public address: http or https, a host, an optional path; no query, no fragment.
/// A trailing slash is dropped.
fn public_url(text: &str) -> Result<String, String> {
    let url = text.trim().trim_end_matches('/');
    let rest = url
        .strip_prefix("https://")
        .or_else(|| url.strip_prefix("http://"))
        .ok_or("the public URL must start with http:// or https://")?;
    let host = rest.split('/').next().unwrap_or("");
    let host_ok = !host.is_empty()
        && host
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || ".-:[]_".contains(c));
    if !host_ok {
        return Err(format!("the public URL names no valid host (got {host:?})"));
    }
    if rest.contains(['?', '#', ' ', '"', '<', '>']) {
        return Err(
            "the public URL takes no query, fragment, space, quote or angle bracket".to_owned(),
        );
    }
    Ok(url.to_owned())
}

/// A duration given in seconds, possibly with a fraction.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Seconds(Duration);

impl std::fmt::Display for Seconds {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.0.as_secs_f64())
    }
}

/// A duration given in whole seconds, zero allowed.
#[derive(Debug, Clone, Copy, PartialEq)]
struct WholeSeconds(Duration);

impl std::fmt::Display for WholeSeconds {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.0.as_secs())
    }
}

fn positive_seconds(text: &str) -> Result<Seconds, String> {
    text.trim()
        .parse::<f64>()
        .ok()
        .filter(|secs| *secs > 0.0)
        .and_then(|secs| Duration::try_from_secs_f64(secs).ok())
        .map(Seconds)
        .ok_or_else(|| "must be a positive number of seconds".to_owned())
}

fn whole_seconds(text: &str) -> Result<WholeSeconds, String> {
    text.trim()
        .parse::<u64>()
        .map(|secs| WholeSeconds(Duration::from_secs(secs)))
        .map_err(|_| "must be a whole number of seconds from 0".to_owned())
}

fn count_from_one(text: &str) -> Result<usize, String> {
    text.trim()
        .parse::<usize>()
        .ok()
        .filter(|n| *n > 0)
        .ok_or_else(|| "must be a whole number from 1".to_owned())
}

fn count_from_zero(text: &str) -> Result<usize, String> {
    text.trim()
        .parse::<usize>()
        .map_err(|_| "must be a whole number from 0".to_owned())
}

fn frame_ancestors(text: &str) -> Result<String, String> {
    http::middleware::security::check_frame_ancestors(text)?;
    Ok(text.trim().to_owned())
}

#[derive(Debug)]
struct ServeOptions {
    addr: String,
    app: http::Config,
    server: server::ServerConfig,
}

impl From<ServeArgs> for ServeOptions {
    fn from(args: ServeArgs) -> ServeOptions {
        let rate_limit = args
            .rate_limit
            .map(|per_second| http::middleware::ratelimit::RateLimit {
                per_second: per_second as f64,
                burst: u32::try_from(args.rate_burst.unwrap_or(per_second.saturating_mul(2)))
                    .unwrap_or(u32::MAX),
            });
        ServeOptions {
            addr: args.listen.addr,
            app: http::Config {
                frame_ancestors: args.frame_ancestors,
                max_concurrent_requests: args.max_concurrent,
                request_timeout: args.request_timeout.0,
                rate_limit,
                cache_max_age: args.cache_max_age.0,
                answer_cache_entries: args.answer_cache,
                exercise: http::exercise::Settings {
                    receipt_key: args.secret.as_deref().map_or_else(
                        http::exercise::receipt::ReceiptKey::random,
                        http::exercise::receipt::ReceiptKey::from_secret,
                    ),
                    public_url: args.public_url,
                    lti: args.lti_config,
                },
                ..http::Config::default()
            },
            server: server::ServerConfig {
                header_read_timeout: args.header_timeout.0,
                shutdown_grace: args.shutdown_grace.0,
            },
        }
    }
}

fn main() -> ExitCode {
    // Help and version print and exit 0; a bad flag or value says which and exits 2.
    let cli = Cli::try_parse().unwrap_or_else(|err| err.exit());
    match cli.command {
        Some(Command::Openapi) => match http::openapi_yaml() {
            // A closed pipe (`bangbang openapi | head`) is an error to report, not a panic.
            Ok(yaml) => match std::io::stdout().lock().write_all(yaml.as_bytes()) {
                Ok(()) => ExitCode::SUCCESS,
                Err(err) => {
                    eprintln!("bangbang: cannot write the OpenAPI spec: {err}");
                    ExitCode::FAILURE
                }
            },
            Err(err) => {
                eprintln!("bangbang: cannot render the OpenAPI spec: {err}");
                ExitCode::FAILURE
            }
        },
        Some(Command::Healthcheck(listen)) => match healthcheck(&listen.addr) {
            Ok(()) => ExitCode::SUCCESS,
            Err(err) => {
                eprintln!("bangbang: unhealthy: {err}");
                ExitCode::FAILURE
            }
        },
        Some(Command::Serve(args)) => serve(args.into()),
        None => serve(cli.serve.into()),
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
    use clap::CommandFactory;

    fn parse(args: &[&str]) -> Result<ServeOptions, String> {
        let cli = Cli::try_parse_from(std::iter::once("bangbang").chain(args.iter().copied()))
            .map_err(|err| err.to_string())?;
        match cli.command {
            Some(Command::Serve(args)) => Ok(args.into()),
            None => Ok(cli.serve.into()),
            Some(other) => Err(format!("not serve: {other:?}")),
        }
    }

    #[test]
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn with_no_flags_the_defaults_are_the_configs_defaults() {
        let options = parse(&[]).expect("no flags parse");
        let (app, server) = (http::Config::default(), server::ServerConfig::default());
        assert_eq!(options.addr, DEFAULT_ADDR);
        assert_eq!(options.app.frame_ancestors, app.frame_ancestors);
        assert_eq!(
            options.app.max_concurrent_requests,
            app.max_concurrent_requests
        );
        assert_eq!(options.app.request_timeout, app.request_timeout);
        assert_eq!(options.app.rate_limit, app.rate_limit);
        assert_eq!(options.app.cache_max_age, app.cache_max_age);
        assert_eq!(options.app.answer_cache_entries, app.answer_cache_entries);
        assert_eq!(
            options.server.header_read_timeout,
            server.header_read_timeout
        );
        assert_eq!(options.server.shutdown_grace, server.shutdown_grace);
    }

    #[test]
    fn flags_set_the_limits_and_timeouts() {
        let options = parse(&[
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
            "--answer-cache=0",
        ])
        .expect("the flags parse");
        assert_eq!(options.addr, "127.0.0.1:0");
        assert_eq!(options.app.frame_ancestors, "'self' https://school.example");
        assert_eq!(options.app.max_concurrent_requests, 8);
        assert_eq!(options.app.request_timeout, Duration::from_millis(2500));
        assert_eq!(options.server.header_read_timeout, Duration::from_secs(1));
        assert_eq!(options.server.shutdown_grace, Duration::from_secs(3));
        assert_eq!(options.app.rate_limit, None, "off unless asked for");
        assert_eq!(options.app.cache_max_age, Duration::from_secs(86_400));
        assert_eq!(options.app.answer_cache_entries, 0);
    }

    #[test]
    fn the_subcommands_take_their_own_arguments() {
        let cli = Cli::try_parse_from(["bangbang", "healthcheck", "--addr", "0.0.0.0:9"])
            .expect("healthcheck parses");
        let Some(Command::Healthcheck(listen)) = cli.command else {
            panic!("healthcheck: {:?}", cli.command);
        };
        assert_eq!(listen.addr, "0.0.0.0:9");
        let cli = Cli::try_parse_from(["bangbang", "openapi"]).expect("openapi parses");
        assert!(matches!(cli.command, Some(Command::Openapi)));
        let err = Cli::try_parse_from(["bangbang", "openapi", "--addr", "x"])
            .expect_err("openapi takes no flags");
        assert!(err.to_string().contains("--addr"), "{err}");
    }

    #[test]
    fn the_cache_max_age_is_whole_seconds_and_may_be_zero() {
        for (arg, secs) in [("--cache-max-age=0", 0), ("--cache-max-age=600", 600)] {
            let options = parse(&[arg]).unwrap_or_else(|err| panic!("{arg}: {err}"));
            assert_eq!(options.app.cache_max_age, Duration::from_secs(secs));
        }
    }

    #[test]
    fn the_rate_limit_is_off_by_default_and_its_burst_defaults_to_two_seconds_worth() {
        let options = parse(&["--rate-limit", "30"]).expect("the flags parse");
        let rate = options.app.rate_limit.expect("a rate limit");
        assert_eq!((rate.per_second, rate.burst), (30.0, 60));
        let options = parse(&["--rate-limit=5", "--rate-burst=7"]).expect("the flags parse");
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
            (&["--request-timeout", "1e300"][..], "--request-timeout"),
            (&["--header-timeout", "soon"][..], "--header-timeout"),
            (
                &["--frame-ancestors", "*; script-src *"][..],
                "--frame-ancestors",
            ),
            (&["--shutdown-grace"][..], "--shutdown-grace"),
            (&["--rate-limit", "0"][..], "--rate-limit"),
            (&["--cache-max-age", "-1"][..], "--cache-max-age"),
            (&["--cache-max-age", "1.5"][..], "--cache-max-age"),
            (&["--answer-cache", "-1"][..], "--answer-cache"),
            (
                &["--rate-limit", "2", "--rate-burst", "x"][..],
                "--rate-burst",
            ),
            (&["--no-such-flag"][..], "--no-such-flag"),
        ] {
            let err = parse(args).expect_err("refused");
            assert!(err.contains(flag), "{err}");
        }
    }

    #[test]
    fn every_flag_its_variable_and_its_default_are_in_the_help() {
        let help = Cli::command().render_long_help().to_string();
        for text in [
            "--addr",
            "BANGBANG_ADDR",
            DEFAULT_ADDR,
            "--frame-ancestors",
            "BANGBANG_FRAME_ANCESTORS",
            "--max-concurrent",
            "BANGBANG_MAX_CONCURRENT",
            "[default: 512]",
            "--request-timeout",
            "BANGBANG_REQUEST_TIMEOUT",
            "--header-timeout",
            "BANGBANG_HEADER_TIMEOUT",
            "--shutdown-grace",
            "BANGBANG_SHUTDOWN_GRACE",
            "--rate-limit",
            "BANGBANG_RATE_LIMIT",
            "--rate-burst",
            "BANGBANG_RATE_BURST",
            "--cache-max-age",
            "BANGBANG_CACHE_MAX_AGE",
            "[default: 86400]",
            "--answer-cache",
            "BANGBANG_ANSWER_CACHE",
            "[default: 4096]",
            "healthcheck",
            "openapi",
            "--version",
        ] {
            assert!(help.contains(text), "{text} in\n{help}");
        }
    }
}
