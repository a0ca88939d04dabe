//! A load test of the web planner on loopback, bounded in time and count.
//!
//! ```sh
//! cargo run --release -p rcpso-serve --example load -- [--addr HOST:PORT --pid PID]
//!     [--clients 64] [--seconds 10] [--warmup 2] [--malformed-every 10] [--max-requests N]
//! ```
//!
//! Without `--addr` it starts the server in-process on a free loopback port. Each of
//! `--clients` connections (HTTP/1.1, kept alive) sends `POST /api/plan` of the paper's
//! map (RCPSO, the paper's settings) back to back for `--seconds`, every
//! `--malformed-every`-th request a malformed one instead (truncated JSON, a TOML syntax
//! error, a self-intersecting obstacle, an unknown field, a run over the work budget, a
//! body over 8 MiB, a wrong method, in turn). Before that, `--warmup` seconds of the same
//! load; the server's resident memory (`/proc/PID/status`, VmRSS) is read after the
//! warm-up and after the run.
//!
//! Prints throughput and latency percentiles of the valid requests; fails (exit 1) on any
//! valid request not answered 200, any malformed one not answered 4xx, or memory that
//! grew by more than a quarter plus 8 MiB.
#![allow(clippy::print_stdout, clippy::print_stderr)]

use std::net::SocketAddr;
use std::time::{Duration, Instant};

use anyhow::{Context as _, anyhow, bail};
use tokio::io::{AsyncReadExt as _, AsyncWriteExt as _};
use tokio::net::TcpStream;

const PAPER: &str = include_str!("../../../maps/paper.toml");

struct Options {
    addr: Option<SocketAddr>,
    pid: Option<u32>,
    clients: usize,
    seconds: f64,
    warmup: f64,
    malformed_every: usize,
    max_requests: usize,
}

fn options() -> anyhow::Result<Options> {
    let mut o = Options {
        addr: None,
        pid: None,
        clients: 64,
        seconds: 10.0,
        warmup: 2.0,
        malformed_every: 10,
        max_requests: 1_000_000,
    };
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let value = args
            .next()
            .with_context(|| format!("{flag} needs a value"))?;
        match flag.as_str() {
            "--addr" => o.addr = Some(value.parse()?),
            "--pid" => o.pid = Some(value.parse()?),
            "--clients" => o.clients = value.parse()?,
            "--seconds" => o.seconds = value.parse()?,
            "--warmup" => o.warmup = value.parse()?,
            "--malformed-every" => o.malformed_every = value.parse::<usize>()?.max(1),
            "--max-requests" => o.max_requests = value.parse()?,
            _ => bail!("unknown flag {flag}"),
        }
    }
    Ok(o)
}

/// One request: method, path, body, and whether it is a malformed one.
#[derive(Clone)]
struct Shot {
    method: &'static str,
    body: Vec<u8>,
    /// Content-Length to declare (larger than the body for the oversized one).
    declared: usize,
    malformed: bool,
}

fn shots() -> (Shot, Vec<Shot>) {
    let json = |v: serde_json::Value| serde_json::to_vec(&v).unwrap_or_default();
    let shot = |body: Vec<u8>, malformed| Shot {
        method: "POST",
        declared: body.len(),
        body,
        malformed,
    };
    let valid = shot(json(serde_json::json!({"map": PAPER})), false);
    let bowtie = PAPER.replacen(
        "vertices = [[40, 288], [40, 151], [66, 151], [66, 288]]",
        "vertices = [[40, 288], [66, 151], [40, 151], [66, 288]]",
        1,
    );
    let syntax = PAPER.replacen("goal = [315.0, 35.0]", "goal = [315.0, 35.0", 1);
    let mut oversized = shot(b"{\"map\": \"".to_vec(), true);
    oversized.declared = 9 << 20;
    let malformed = vec![
        shot(b"{\"map\": [1,".to_vec(), true),
        shot(json(serde_json::json!({"map": syntax})), true),
        shot(json(serde_json::json!({"map": bowtie})), true),
        shot(json(serde_json::json!({"map": PAPER, "colour": 1})), true),
        shot(
            json(
                serde_json::json!({"map": PAPER, "settings": {"particles": 100000, "iterations": 1000}}),
            ),
            true,
        ),
        oversized,
        Shot {
            method: "GET",
            body: Vec::new(),
            declared: 0,
            malformed: true,
        },
    ];
    (valid, malformed)
}

/// Sends `shot` on `stream` and reads the answer's status.
async fn send(stream: &mut TcpStream, shot: &Shot) -> anyhow::Result<u16> {
    let head = format!(
        "{} /api/plan HTTP/1.1\r\nhost: load\r\ncontent-type: application/json\r\ncontent-length: {}\r\n\r\n",
        shot.method, shot.declared
    );
    stream.write_all(head.as_bytes()).await?;
    stream.write_all(&shot.body).await?;
    let mut buffer = Vec::with_capacity(64 * 1024);
    let mut chunk = [0u8; 16 * 1024];
    let (status, end, length) = loop {
        let n = stream.read(&mut chunk).await?;
        if n == 0 {
            bail!("the connection closed before the answer");
        }
        buffer.extend_from_slice(&chunk[..n]);
        if let Some(end) = buffer.windows(4).position(|w| w == b"\r\n\r\n") {
            let head = std::str::from_utf8(&buffer[..end])?;
            let status: u16 = head
                .split_whitespace()
                .nth(1)
                .ok_or_else(|| anyhow!("no status"))?
                .parse()?;
            let length = head
                .lines()
                .find_map(|l| {
                    let (k, v) = l.split_once(':')?;
                    k.eq_ignore_ascii_case("content-length")
                        .then(|| v.trim().parse::<usize>().ok())?
                })
                .ok_or_else(|| anyhow!("no content-length"))?;
            break (status, end + 4, length);
        }
    };
    while buffer.len() < end + length {
        let n = stream.read(&mut chunk).await?;
        if n == 0 {
            bail!("the connection closed in the answer's body");
        }
        buffer.extend_from_slice(&chunk[..n]);
    }
    Ok(status)
}

#[derive(Default)]
struct Tally {
    latencies_us: Vec<u64>,
    valid_failures: Vec<String>,
    malformed: usize,
    malformed_wrong: Vec<String>,
    statuses: std::collections::BTreeMap<u16, usize>,
}

/// One client's loop until `until` or `budget` requests.
async fn client(addr: SocketAddr, k: usize, until: Instant, budget: usize, every: usize) -> Tally {
    let (valid, malformed) = shots();
    let mut tally = Tally::default();
    let mut stream: Option<TcpStream> = None;
    let mut n = k; // clients start at different points of the rotation
    while Instant::now() < until && tally.latencies_us.len() + tally.malformed < budget {
        n += 1;
        let shot = if n.is_multiple_of(every) {
            &malformed[(n / every) % malformed.len()]
        } else {
            &valid
        };
        let mut s = match stream.take() {
            Some(s) => s,
            None => match TcpStream::connect(addr).await {
                Ok(s) => s,
                Err(e) => {
                    tally.valid_failures.push(format!("connect: {e}"));
                    continue;
                }
            },
        };
        let t = Instant::now();
        let answer = match tokio::time::timeout(Duration::from_secs(30), send(&mut s, shot)).await {
            Ok(answer) => answer,
            Err(_) => Err(anyhow!("no answer within 30 s")),
        };
        let us = t.elapsed().as_micros() as u64;
        // A refused oversized body ends its connection; so may any error.
        let reusable = answer.is_ok() && shot.declared == shot.body.len();
        if reusable {
            stream = Some(s);
        }
        match (shot.malformed, answer) {
            (false, Ok(200)) => tally.latencies_us.push(us),
            (false, Ok(status)) => tally.valid_failures.push(format!("status {status}")),
            (false, Err(e)) => tally.valid_failures.push(e.to_string()),
            (true, Ok(status)) => {
                tally.malformed += 1;
                *tally.statuses.entry(status).or_default() += 1;
                if !(400..500).contains(&status) {
                    tally.malformed_wrong.push(format!("status {status}"));
                }
            }
            (true, Err(e)) => {
                tally.malformed += 1;
                tally.malformed_wrong.push(e.to_string());
            }
        }
    }
    tally
}

async fn phase(o: &Options, addr: SocketAddr, seconds: f64) -> (Tally, f64) {
    let started = Instant::now();
    let until = started + Duration::from_secs_f64(seconds);
    let budget = o.max_requests.div_ceil(o.clients);
    let tasks: Vec<_> = (0..o.clients)
        .map(|k| tokio::spawn(client(addr, k, until, budget, o.malformed_every)))
        .collect();
    let mut all = Tally::default();
    for t in tasks {
        if let Ok(t) = t.await {
            all.latencies_us.extend(t.latencies_us);
            all.valid_failures.extend(t.valid_failures);
            all.malformed += t.malformed;
            all.malformed_wrong.extend(t.malformed_wrong);
            for (s, c) in t.statuses {
                *all.statuses.entry(s).or_default() += c;
            }
        }
    }
    (all, started.elapsed().as_secs_f64())
}

/// The resident memory of process `pid` (or this one), in KiB.
fn rss_kib(pid: Option<u32>) -> Option<u64> {
    let path = match pid {
        Some(p) => format!("/proc/{p}/status"),
        None => "/proc/self/status".to_owned(),
    };
    let text = std::fs::read_to_string(path).ok()?;
    text.lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
}

fn percentile(sorted: &[u64], share: f64) -> f64 {
    let k = ((share * sorted.len() as f64).ceil() as usize).saturating_sub(1);
    sorted.get(k).copied().unwrap_or(0) as f64 / 1e3
}

#[tokio::main]
async fn main() -> anyhow::Result<()> {
    let o = options()?;
    let addr = match o.addr {
        Some(a) => a,
        None => {
            let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await?;
            let addr = listener.local_addr()?;
            let app = rcpso_serve::router(rcpso_serve::Config::default());
            tokio::spawn(async move { axum::serve(listener, app).await });
            addr
        }
    };
    let (warm, _) = phase(&o, addr, o.warmup).await;
    let before = rss_kib(o.pid);
    let (t, elapsed) = phase(&o, addr, o.seconds).await;
    let after = rss_kib(o.pid);
    let mut lat = t.latencies_us.clone();
    lat.sort_unstable();
    let valid = lat.len();
    println!(
        "load: {} clients for {:.1} s on {addr} (after {} warm-up requests): {valid} valid requests, {:.0}/s; latency p50 {:.1} ms, p99 {:.1} ms, max {:.1} ms",
        o.clients,
        elapsed,
        warm.latencies_us.len() + warm.malformed,
        valid as f64 / elapsed,
        percentile(&lat, 0.5),
        percentile(&lat, 0.99),
        percentile(&lat, 1.0),
    );
    println!(
        "load: {} malformed requests, answered {:?} (status: count); {} valid requests failed, {} malformed ones not answered 4xx",
        t.malformed,
        t.statuses,
        t.valid_failures.len() + warm.valid_failures.len(),
        t.malformed_wrong.len() + warm.malformed_wrong.len()
    );
    let mut failed = false;
    for f in t.valid_failures.iter().chain(&warm.valid_failures).take(5) {
        println!("load: valid request failed: {f}");
        failed = true;
    }
    for f in t
        .malformed_wrong
        .iter()
        .chain(&warm.malformed_wrong)
        .take(5)
    {
        println!("load: malformed request answered wrongly: {f}");
        failed = true;
    }
    if let (Some(b), Some(a)) = (before, after) {
        println!(
            "load: server memory (VmRSS{}) {:.1} MiB after the warm-up, {:.1} MiB after the run",
            if o.pid.is_some() {
                ""
            } else {
                ", this process"
            },
            b as f64 / 1024.0,
            a as f64 / 1024.0
        );
        if a > b + b / 4 + 8 * 1024 {
            println!("load: the server's memory grew");
            failed = true;
        }
    }
    if valid == 0 {
        println!("load: no valid request was answered");
        failed = true;
    }
    if failed {
        std::process::exit(1);
    }
    Ok(())
}
