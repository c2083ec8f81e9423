//! Optional per-client rate limiting, off by default: one school's NAT address is a
//! whole classroom, so a limit per address only suits deployments that know their
//! clients. When on, each client address has a token bucket: `per_second` tokens a
//! second, up to `burst`; a request takes one token, and a request that finds none is
//! answered 429 with `Retry-After` (whole seconds until a token is back) and is not
//! handled. IPv6 clients are counted per /64 (one host's usual allocation), IPv4 per
//! address. The address is the TCP peer's: behind a reverse proxy every client looks
//! alike, so limit at the proxy instead. CORS preflights are answered before this.
//!
//! Memory is bounded: at most [`MAX_CLIENTS`] buckets are kept; when the table is full,
//! buckets that have refilled (clients idle long enough) are dropped, and if none has,
//! a new client is let through uncounted rather than refused.

use super::error::{ApiError, ProblemKind, problem_response};
use axum::extract::{ConnectInfo, Request, State};
use axum::http::{HeaderValue, header};
use axum::middleware::Next;
use axum::response::Response;
use std::collections::HashMap;
use std::net::{IpAddr, Ipv6Addr, SocketAddr};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, Instant};

/// The most client buckets kept at once.
pub const MAX_CLIENTS: usize = 65_536;

/// A per-client rate: `per_second` requests a second on average, `burst` at once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateLimit {
    pub per_second: f64,
    pub burst: u32,
}

#[derive(Debug, Clone, Copy)]
struct Bucket {
    tokens: f64,
    updated: Instant,
}

/// The buckets of every client seen recently.
#[derive(Debug)]
pub struct Limiter {
    rate: RateLimit,
    buckets: Mutex<HashMap<IpAddr, Bucket>>,
}

impl Limiter {
    pub fn new(rate: RateLimit) -> Limiter {
        Limiter {
            rate: RateLimit {
                per_second: rate.per_second.max(f64::MIN_POSITIVE),
                burst: rate.burst.max(1),
            },
            buckets: Mutex::new(HashMap::new()),
        }
    }

    /// Takes a token for `client` at `now`, or says how long until one is back.
    pub fn check(&self, client: IpAddr, now: Instant) -> Result<(), Duration> {
        let RateLimit { per_second, burst } = self.rate;
        let burst = f64::from(burst);
        let refilled = |bucket: &Bucket| {
            let elapsed = now.saturating_duration_since(bucket.updated).as_secs_f64();
            (bucket.tokens + elapsed * per_second).min(burst)
        };
        // A panic elsewhere cannot leave a bucket half-written: each update is one store.
        let mut buckets = self.buckets.lock().unwrap_or_else(PoisonError::into_inner);
        let key = client_key(client);
        if !buckets.contains_key(&key) && buckets.len() >= MAX_CLIENTS {
            buckets.retain(|_, bucket| refilled(bucket) < burst);
            if buckets.len() >= MAX_CLIENTS {
                tracing::warn!("rate-limit table full; a new client goes uncounted");
                return Ok(());
            }
        }
        let bucket = buckets.entry(key).or_insert(Bucket {
            tokens: burst,
            updated: now,
        });
        let tokens = refilled(bucket);
        bucket.updated = now;
        if tokens >= 1.0 {
            bucket.tokens = tokens - 1.0;
            Ok(())
        } else {
            bucket.tokens = tokens;
            Err(Duration::from_secs_f64((1.0 - tokens) / per_second))
        }
    }

    pub fn rate(&self) -> RateLimit {
        self.rate
    }
}

/// IPv4 (and IPv4-mapped IPv6) addresses as they are; other IPv6 addresses by /64.
fn client_key(address: IpAddr) -> IpAddr {
    match address {
        IpAddr::V4(_) => address,
        IpAddr::V6(v6) => match v6.to_ipv4_mapped() {
            Some(v4) => IpAddr::V4(v4),
            None => IpAddr::V6(Ipv6Addr::from_bits(v6.to_bits() & !u128::from(u64::MAX))),
        },
    }
}

/// The middleware: requests without a peer address (in-process calls) pass.
pub async fn limit(State(limiter): State<Arc<Limiter>>, request: Request, next: Next) -> Response {
    let peer = request
        .extensions()
        .get::<ConnectInfo<SocketAddr>>()
        .map(|ConnectInfo(peer)| peer.ip());
    let Some(peer) = peer else {
        return next.run(request).await;
    };
    match limiter.check(peer, Instant::now()) {
        Ok(()) => next.run(request).await,
        Err(wait) => too_many(limiter.rate(), wait),
    }
}

fn too_many(rate: RateLimit, wait: Duration) -> Response {
    let seconds = wait.as_secs_f64().ceil().max(1.0);
    tracing::debug!(retry_after = seconds, "rate limit reached");
    let detail = format!(
        "this client address may send {} requests a second on average and {} at once; \
         retry after the time in the Retry-After header",
        rate.per_second, rate.burst
    );
    let mut response = problem_response(&ApiError::new(ProblemKind::TooManyRequests, detail));
    // At most u32::MAX seconds; with a rate of at least MIN_POSITIVE a wait is finite.
    let header_value = HeaderValue::from(seconds.min(f64::from(u32::MAX)) as u64);
    response
        .headers_mut()
        .insert(header::RETRY_AFTER, header_value);
    response
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_client_gets_its_burst_then_one_request_per_token() {
        let limiter = Limiter::new(RateLimit {
            per_second: 2.0,
            burst: 3,
        });
        let client: IpAddr = "192.0.2.7".parse().expect("an address");
        let start = Instant::now();
        for _ in 0..3 {
            assert_eq!(limiter.check(client, start), Ok(()));
        }
        let wait = limiter
            .check(client, start)
            .expect_err("the burst is spent");
        assert_eq!(wait, Duration::from_millis(500), "one token at 2/s");
        // Half a second later exactly one token is back.
        let later = start + Duration::from_millis(500);
        assert_eq!(limiter.check(client, later), Ok(()));
        assert!(limiter.check(client, later).is_err());
        // Another client is not affected.
        let other: IpAddr = "192.0.2.8".parse().expect("an address");
        assert_eq!(limiter.check(other, later), Ok(()));
        // Long idle refills only up to the burst.
        let much_later = start + Duration::from_secs(3600);
        for _ in 0..3 {
            assert_eq!(limiter.check(client, much_later), Ok(()));
        }
        assert!(limiter.check(client, much_later).is_err());
    }

    #[test]
    fn ipv6_clients_share_a_bucket_per_64_and_mapped_ipv4_is_ipv4() {
        let limiter = Limiter::new(RateLimit {
            per_second: 1.0,
            burst: 1,
        });
        let now = Instant::now();
        let a: IpAddr = "2001:db8:1:2::1".parse().expect("an address");
        let b: IpAddr = "2001:db8:1:2:ffff::9".parse().expect("an address");
        let c: IpAddr = "2001:db8:1:3::1".parse().expect("an address");
        assert_eq!(limiter.check(a, now), Ok(()));
        assert!(limiter.check(b, now).is_err(), "same /64");
        assert_eq!(limiter.check(c, now), Ok(()), "another /64");
        let v4: IpAddr = "198.51.100.1".parse().expect("an address");
        let mapped: IpAddr = "::ffff:198.51.100.1".parse().expect("an address");
        assert_eq!(limiter.check(v4, now), Ok(()));
        assert!(limiter.check(mapped, now).is_err(), "the same IPv4 client");
    }

    #[test]
    fn a_full_table_drops_refilled_buckets_and_never_refuses_a_new_client() {
        let limiter = Limiter::new(RateLimit {
            per_second: 1000.0,
            burst: 1,
        });
        let start = Instant::now();
        for i in 0..MAX_CLIENTS as u32 {
            let client = IpAddr::V4((0x0a00_0000 + i).into());
            assert_eq!(limiter.check(client, start), Ok(()));
        }
        let newcomer: IpAddr = "203.0.113.1".parse().expect("an address");
        // All buckets are empty at `start`: the table stays full, the newcomer passes.
        assert_eq!(limiter.check(newcomer, start), Ok(()));
        assert!(limiter.buckets.lock().expect("lock").len() <= MAX_CLIENTS);
        // A millisecond later every bucket has refilled and is dropped.
        let later = start + Duration::from_millis(1);
        assert_eq!(limiter.check(newcomer, later), Ok(()));
        assert_eq!(limiter.buckets.lock().expect("lock").len(), 1);
    }
}
