//! Serving an application on a bound listener until a shutdown signal.
//!
//! `main` and the tests start the server the same way: bind (port 0 picks a free
//! port), then [`serve`] (or [`serve_with`] and a [`ServerConfig`]) with a shutdown
//! future.
//!
//! The connection layer is hyper's own (`axum::serve` cannot set timeouts), so that a
//! client is given bounded time for everything it must send:
//!
//! * the request head: a client that trickles its headers (slowloris), or opens a
//!   connection and says nothing, or leaves a keep-alive connection idle, is cut off
//!   after [`ServerConfig::header_read_timeout`];
//! * the body and the answer: bounded by the application's request timeout (see
//!   [`crate::http::Config`]).
//!
//! On shutdown the listener is dropped at once (new connections are refused), idle
//! connections are closed, requests in flight finish, and whatever is still open
//! after [`ServerConfig::shutdown_grace`] is dropped.

use axum::Router;
use axum::extract::ConnectInfo;
use hyper_util::rt::{TokioExecutor, TokioIo, TokioTimer};
use hyper_util::server::conn::auto;
use hyper_util::server::graceful::GracefulShutdown;
use hyper_util::service::TowerToHyperService;
use std::future::Future;
use std::sync::Arc;
use std::time::Duration;
use tokio::net::TcpListener;
use tokio::task::JoinSet;
use tower::ServiceExt;

/// Settings of the connection layer.
#[derive(Debug, Clone)]
pub struct ServerConfig {
    /// How long a client may take to send a request head (and how long a keep-alive
    /// connection may stay idle) before the connection is closed.
    pub header_read_timeout: Duration,
    /// After the shutdown signal, how long requests in flight may take to finish
    /// before their connections are dropped.
    pub shutdown_grace: Duration,
}

impl Default for ServerConfig {
    fn default() -> ServerConfig {
        ServerConfig {
            header_read_timeout: Duration::from_secs(5),
            shutdown_grace: Duration::from_secs(10),
        }
    }
}

/// Serves `router` on `listener` with the default [`ServerConfig`] until `shutdown`
/// completes; requests in flight then finish (within the grace period) before this
/// returns.
pub async fn serve(
    listener: TcpListener,
    router: Router,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    serve_with(listener, router, shutdown, ServerConfig::default()).await
}

/// Serves `router` on `listener` with the given connection settings until
/// `shutdown` completes, then shuts down gracefully within `config.shutdown_grace`.
pub async fn serve_with(
    listener: TcpListener,
    router: Router,
    shutdown: impl Future<Output = ()> + Send + 'static,
    config: ServerConfig,
) -> std::io::Result<()> {
    let mut builder = auto::Builder::new(TokioExecutor::new());
    builder
        .http1()
        .timer(TokioTimer::new())
        .header_read_timeout(config.header_read_timeout);
    // HTTP/2 (prior knowledge only, there is no TLS here) has no head timeout in
    // hyper; keep-alive pings at least drop peers that went away.
    builder
        .http2()
        .timer(TokioTimer::new())
        .keep_alive_interval(Some(config.header_read_timeout))
        .keep_alive_timeout(config.header_read_timeout)
        .max_concurrent_streams(64);
    let builder = Arc::new(builder);
    let graceful = GracefulShutdown::new();
    let mut connections = JoinSet::new();
    let mut shutdown = std::pin::pin!(shutdown);
    loop {
        tokio::select! {
            () = &mut shutdown => break,
            Some(_) = connections.join_next(), if !connections.is_empty() => {}
            accepted = listener.accept() => {
                let (stream, peer) = match accepted {
                    Ok(accepted) => accepted,
                    Err(err) => {
                        accept_error(err).await;
                        continue;
                    }
                };
                if let Err(err) = stream.set_nodelay(true) {
                    tracing::debug!(%err, "cannot set TCP_NODELAY");
                }
                // The peer address, for the optional per-client rate limit.
                let service = TowerToHyperService::new(router.clone().map_request(
                    move |mut request: axum::http::Request<hyper::body::Incoming>| {
                        request.extensions_mut().insert(ConnectInfo(peer));
                        request
                    },
                ));
                let builder = Arc::clone(&builder);
                let watcher = graceful.watcher();
                connections.spawn(async move {
                    let connection = builder.serve_connection(TokioIo::new(stream), service);
                    if let Err(err) = watcher.watch(connection).await {
                        tracing::debug!(%err, "connection ended with an error");
                    }
                });
            }
        }
    }
    drop(listener);
    tracing::info!(
        open = connections.len(),
        grace = ?config.shutdown_grace,
        "no longer accepting connections; waiting for requests in flight"
    );
    match tokio::time::timeout(config.shutdown_grace, graceful.shutdown()).await {
        Ok(()) => tracing::info!("all connections closed"),
        Err(_) => tracing::warn!(
            dropped = connections.len(),
            "grace period over; dropping the remaining connections"
        ),
    }
    connections.shutdown().await;
    Ok(())
}

/// An error from `accept` concerns one connection (reset before it was accepted) or
/// the process (out of file descriptors); neither should stop the server. Back off
/// briefly on the second kind so a full descriptor table does not spin the loop.
async fn accept_error(err: std::io::Error) {
    use std::io::ErrorKind;
    if matches!(
        err.kind(),
        ErrorKind::ConnectionAborted | ErrorKind::ConnectionReset | ErrorKind::ConnectionRefused
    ) {
        return;
    }
    tracing::error!(%err, "cannot accept a connection; retrying in 100 ms");
    tokio::time::sleep(Duration::from_millis(100)).await;
}

/// A future that completes on Ctrl+C (SIGINT) or SIGTERM.
///
/// The handlers are installed when this is called, not when the future is first
/// polled, so a signal that arrives while the server is still starting is not lost
/// (nor does it kill the process with the default action). Call it inside the runtime.
pub fn shutdown_signal() -> impl Future<Output = ()> + Send + 'static {
    #[cfg(unix)]
    {
        use tokio::signal::unix::{SignalKind, signal};
        let interrupt = signal(SignalKind::interrupt());
        let terminate = signal(SignalKind::terminate());
        async move {
            let (mut interrupt, mut terminate) = match (interrupt, terminate) {
                (Ok(interrupt), Ok(terminate)) => (interrupt, terminate),
                (Err(err), _) | (_, Err(err)) => {
                    tracing::error!(%err, "cannot listen for SIGINT or SIGTERM");
                    return std::future::pending().await;
                }
            };
            tokio::select! {
                _ = interrupt.recv() => tracing::info!("SIGINT received, shutting down"),
                _ = terminate.recv() => tracing::info!("SIGTERM received, shutting down"),
            }
        }
    }
    #[cfg(not(unix))]
    async {
        match tokio::signal::ctrl_c().await {
            Ok(()) => tracing::info!("Ctrl+C received, shutting down"),
            Err(err) => {
                tracing::error!(%err, "cannot listen for Ctrl+C");
                std::future::pending::<()>().await;
            }
        }
    }
}
