//! A constant-rate (open-loop) HTTP/1.1 load generator for `bench/load.sh`, in the
//! manner of wrk2: requests are scheduled at fixed intervals whatever the server
//! does, and each latency is measured from the instant the request was *meant* to be
//! sent. A stalled server therefore shows up as latency for every request it delayed,
//! instead of silently lowering the rate (coordinated omission).
//!
//! ```text
//! open_loop URL RATE SECONDS [CONNECTIONS] [ACCEPT-ENCODING]
//! ```
//!
//! One single-threaded tokio runtime per CPU it may run on, each driving its share of
//! keep-alive connections. The timer has a resolution of a millisecond, too coarse
//! here, so a connection sleeps until just before its slot and then spins (yielding
//! to the runtime, which keeps polling the sockets) to the exact instant: the
//! generator keeps its CPUs busy, which is why `bench/load.sh` gives it CPUs of its
//! own. Prints one JSON object: the rate achieved, p50/p99/p99.9/max in ms, and the
//! failures. Loopback only: the URL must be `http://127.0.0.1:PORT/...`. Run without
//! arguments (as `cargo bench` does), it prints a note and exits.

use std::net::SocketAddr;
use std::time::{Duration, Instant};
use tokio::io::{AsyncBufReadExt, AsyncWriteExt, BufReader};
use tokio::net::TcpStream;

struct Target {
    address: SocketAddr,
    request: Vec<u8>,
}

fn parse_target(url: &str, accept_encoding: &str) -> Result<Target, String> {
    let rest = url
        .strip_prefix("http://")
        .ok_or_else(|| format!("{url}: only http:// URLs"))?;
    let (authority, path) = rest.split_at(rest.find('/').unwrap_or(rest.len()));
    let address: SocketAddr = authority
        .parse()
        .map_err(|err| format!("{authority}: {err} (give an IP:PORT)"))?;
    if !address.ip().is_loopback() {
        return Err(format!(
            "{address}: this generator loads only loopback addresses"
        ));
    }
    let path = if path.is_empty() { "/" } else { path };
    let request = format!(
        "GET {path} HTTP/1.1\r\nHost: {authority}\r\nAccept-Encoding: {accept_encoding}\r\n\r\n"
    );
    Ok(Target {
        address,
        request: request.into_bytes(),
    })
}

fn invalid(what: &str) -> std::io::Error {
    std::io::Error::new(std::io::ErrorKind::InvalidData, what.to_owned())
}

/// Reads one response (Content-Length or chunked) and discards its body; returns its
/// status.
async fn read_response(
    reader: &mut BufReader<TcpStream>,
    line: &mut String,
) -> std::io::Result<u16> {
    line.clear();
    if reader.read_line(line).await? == 0 {
        return Err(std::io::Error::new(
            std::io::ErrorKind::UnexpectedEof,
            "connection closed",
        ));
    }
    let status = line
        .split(' ')
        .nth(1)
        .and_then(|status| status.parse().ok())
        .ok_or_else(|| invalid("no status line"))?;
    let (mut length, mut chunked) = (0u64, false);
    loop {
        line.clear();
        reader.read_line(line).await?;
        let header = line.trim_end();
        if header.is_empty() {
            break;
        }
        if let Some((name, value)) = header.split_once(':') {
            if name.eq_ignore_ascii_case("content-length") {
                length = value
                    .trim()
                    .parse()
                    .map_err(|_| invalid("content-length"))?;
            } else if name.eq_ignore_ascii_case("transfer-encoding") {
                chunked = value.to_ascii_lowercase().contains("chunked");
            }
        }
    }
    if !chunked {
        skip(reader, length).await?;
        return Ok(status);
    }
    loop {
        line.clear();
        reader.read_line(line).await?;
        let size = line.trim_end().split(';').next().unwrap_or("");
        let size = u64::from_str_radix(size, 16).map_err(|_| invalid("chunk size"))?;
        if size == 0 {
            loop {
                line.clear();
                if reader.read_line(line).await? == 0 || line.trim_end().is_empty() {
                    return Ok(status);
                }
            }
        }
        skip(reader, size + 2).await?;
    }
}

async fn skip(reader: &mut BufReader<TcpStream>, mut count: u64) -> std::io::Result<()> {
    while count > 0 {
        let available = reader.fill_buf().await?;
        if available.is_empty() {
            return Err(std::io::Error::new(
                std::io::ErrorKind::UnexpectedEof,
                "body cut short",
            ));
        }
        let n = available
            .len()
            .min(usize::try_from(count).unwrap_or(usize::MAX));
        reader.consume(n);
        count -= n as u64;
    }
    Ok(())
}

/// Sleeps until just before `when` (the timer is only good to a millisecond), then
/// yields to the runtime, which polls the sockets in between, until `when`.
async fn wait_until(when: Instant) {
    let margin = Duration::from_millis(2);
    if let Some(ahead) = when.checked_duration_since(Instant::now())
        && ahead > margin
    {
        tokio::time::sleep(ahead - margin).await;
    }
    while Instant::now() < when {
        tokio::task::yield_now().await;
    }
}

#[derive(Default)]
struct Tally {
    latencies: Vec<Duration>,
    non_2xx: u64,
    errors: u64,
}

impl Tally {
    fn add(&mut self, other: Tally) {
        self.latencies.extend(other.latencies);
        self.non_2xx += other.non_2xx;
        self.errors += other.errors;
    }
}

/// One connection's share of the schedule: slots `offset + k·interval` from `start`.
async fn connection(
    target: &Target,
    start: Instant,
    end: Instant,
    offset: Duration,
    interval: Duration,
) -> Tally {
    let mut tally = Tally::default();
    let mut reader: Option<BufReader<TcpStream>> = None;
    let mut line = String::new();
    for k in 0u32.. {
        let intended = start + offset + interval * k;
        if intended >= end {
            break;
        }
        wait_until(intended).await;
        if reader.is_none() {
            match TcpStream::connect(target.address).await {
                Ok(stream) => {
                    let _ = stream.set_nodelay(true);
                    reader = Some(BufReader::with_capacity(64 * 1024, stream));
                }
                Err(_) => {
                    tally.errors += 1;
                    continue;
                }
            }
        }
        let Some(connection) = reader.as_mut() else {
            continue;
        };
        let exchange = async {
            connection.get_mut().write_all(&target.request).await?;
            read_response(connection, &mut line).await
        };
        match tokio::time::timeout(Duration::from_secs(10), exchange).await {
            Ok(Ok(status)) => {
                tally.latencies.push(intended.elapsed());
                if !(200..300).contains(&status) {
                    tally.non_2xx += 1;
                }
            }
            Ok(Err(_)) | Err(_) => {
                tally.errors += 1;
                reader = None;
            }
        }
    }
    tally
}

/// Runs connections `first, first + step, …` on this thread's own runtime.
fn worker(
    target: &Target,
    (first, step, connections): (usize, usize, usize),
    start: Instant,
    end: Instant,
    interval: Duration,
) -> Tally {
    let runtime = match tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
    {
        Ok(runtime) => runtime,
        Err(_) => {
            return Tally {
                errors: 1,
                ..Tally::default()
            };
        }
    };
    runtime.block_on(async {
        let tasks = (first..connections).step_by(step).map(|c| {
            let offset = interval.mul_f64(c as f64 / connections as f64);
            connection(target, start, end, offset, interval)
        });
        let mut tally = Tally::default();
        for result in join_all(tasks.collect()).await {
            tally.add(result);
        }
        tally
    })
}

/// Polls all the futures together on this thread until every one is done.
async fn join_all<F: std::future::Future>(futures: Vec<F>) -> Vec<F::Output> {
    let mut futures: Vec<_> = futures.into_iter().map(Box::pin).collect();
    let mut outputs: Vec<Option<F::Output>> = futures.iter().map(|_| None).collect();
    std::future::poll_fn(|cx| {
        let mut pending = false;
        for (future, output) in futures.iter_mut().zip(outputs.iter_mut()) {
            if output.is_none() {
                match future.as_mut().poll(cx) {
                    std::task::Poll::Ready(value) => *output = Some(value),
                    std::task::Poll::Pending => pending = true,
                }
            }
        }
        if pending {
            std::task::Poll::Pending
        } else {
            std::task::Poll::Ready(())
        }
    })
    .await;
    outputs.into_iter().flatten().collect()
}

fn percentile(sorted: &[Duration], fraction: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let index = ((sorted.len() as f64 * fraction).ceil() as usize).clamp(1, sorted.len()) - 1;
    sorted[index].as_secs_f64() * 1e3
}

fn run(args: &[String]) -> Result<String, String> {
    let usage = "open_loop URL RATE SECONDS [CONNECTIONS] [ACCEPT-ENCODING]";
    let [url, rate, seconds, rest @ ..] = args else {
        return Err(usage.to_owned());
    };
    let number = |text: &str, what: &str| {
        text.parse::<f64>()
            .ok()
            .filter(|value| value.is_finite() && *value > 0.0)
            .ok_or_else(|| format!("{what} must be a positive number (got {text:?}); {usage}"))
    };
    let rate = number(rate, "RATE")?;
    let seconds = number(seconds, "SECONDS")?.min(600.0);
    let connections = match rest.first() {
        Some(text) => number(text, "CONNECTIONS")? as usize,
        None => 64,
    };
    let accept_encoding = rest.get(1).map_or("identity", String::as_str);
    let target = parse_target(url, accept_encoding)?;
    let interval = Duration::from_secs_f64(connections as f64 / rate);
    let start = Instant::now() + Duration::from_millis(200);
    let end = start + Duration::from_secs_f64(seconds);
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(connections);
    let tally = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|first| {
                let target = &target;
                scope.spawn(move || {
                    worker(target, (first, threads, connections), start, end, interval)
                })
            })
            .collect();
        let mut tally = Tally::default();
        for worker in workers {
            tally.add(worker.join().unwrap_or_default());
        }
        tally
    });
    let elapsed = start.elapsed().as_secs_f64();
    let Tally {
        mut latencies,
        non_2xx,
        errors,
    } = tally;
    latencies.sort_unstable();
    Ok(format!(
        "{{\"rate\":{rate},\"requests\":{},\"achieved_rps\":{:.1},\"p50_ms\":{:.3},\"p99_ms\":{:.3},\
         \"p999_ms\":{:.3},\"max_ms\":{:.3},\"non_2xx\":{non_2xx},\"errors\":{errors}}}",
        latencies.len(),
        latencies.len() as f64 / elapsed,
        percentile(&latencies, 0.5),
        percentile(&latencies, 0.99),
        percentile(&latencies, 0.999),
        percentile(&latencies, 1.0),
    ))
}

fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|arg| arg != "--bench")
        .collect();
    if args.is_empty() {
        eprintln!("open_loop: a load generator for bench/load.sh; nothing to benchmark here");
        return std::process::ExitCode::SUCCESS;
    }
    match run(&args) {
        Ok(report) => {
            println!("{report}");
            std::process::ExitCode::SUCCESS
        }
        Err(err) => {
            eprintln!("open_loop: {err}");
            std::process::ExitCode::from(2)
        }
    }
}
