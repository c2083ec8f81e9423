//! The `bangbang` binary: serve the API and page, or print the OpenAPI spec.

use bangbang::{http, server};
use std::io::Write;
use std::process::ExitCode;

const USAGE: &str = "\
bangbang — exact time-optimal (bang-bang) control of the double integrator

USAGE:
    bangbang [serve] [--addr HOST:PORT]   serve the API and the page
    bangbang openapi                      print the OpenAPI spec as YAML

OPTIONS:
    --addr HOST:PORT   address to listen on (env BANGBANG_ADDR; default 127.0.0.1:8080;
                       port 0 picks a free port)
    -h, --help         print this help
    -V, --version      print the version

Logs go to stderr; set RUST_LOG (e.g. RUST_LOG=debug) to change the level.";

const DEFAULT_ADDR: &str = "127.0.0.1:8080";

enum Command {
    Serve { addr: String },
    OpenApi,
    Help,
    Version,
}

fn parse_args(args: impl Iterator<Item = String>) -> Result<Command, String> {
    let mut addr = std::env::var("BANGBANG_ADDR").unwrap_or_else(|_| DEFAULT_ADDR.to_owned());
    let mut command = None;
    let mut args = args.peekable();
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "-h" | "--help" => return Ok(Command::Help),
            "-V" | "--version" => return Ok(Command::Version),
            "--addr" => {
                addr = args
                    .next()
                    .ok_or_else(|| "--addr needs a value, HOST:PORT".to_owned())?;
            }
            other if other.starts_with("--addr=") => {
                addr = other["--addr=".len()..].to_owned();
            }
            "serve" | "openapi" if command.is_none() => command = Some(arg),
            other => return Err(format!("unexpected argument {other:?}")),
        }
    }
    match command.as_deref() {
        Some("openapi") => Ok(Command::OpenApi),
        _ => Ok(Command::Serve { addr }),
    }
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
        Command::Serve { addr } => serve(&addr),
    }
}

fn serve(addr: &str) -> ExitCode {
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
    runtime.block_on(async {
        let listener = match tokio::net::TcpListener::bind(addr).await {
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
        tracing::info!(%local, "listening");
        match server::serve(
            listener,
            http::app(http::Config::default()),
            server::shutdown_signal(),
        )
        .await
        {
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
