//! `rcpso serve [--addr 127.0.0.1:8080] [--maps DIR]`: the web planner (rcpso-serve).

use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

use rcpso_serve::{Config, MapStore};

use crate::{Failure, bad_input};

/// Serve the web planner and its HTTP API.
#[derive(clap::Args)]
pub(crate) struct Args {
    /// The address to listen on (loopback by default: give 0.0.0.0:PORT to serve others).
    #[arg(long, default_value = "127.0.0.1:8080")]
    addr: SocketAddr,
    /// A folder of TOML maps to offer instead of the bundled ones (maps/ of the repository).
    #[arg(long, value_name = "DIR")]
    maps: Option<PathBuf>,
    /// Runs at once (default: the machine's cores); more wait in the queue.
    #[arg(long, value_name = "N")]
    workers: Option<usize>,
    /// Requests that may wait for a run slot; more are answered 503.
    #[arg(long, value_name = "N", default_value_t = 256)]
    queue: usize,
    /// The most work units one optimizer run may do (see `rcpso plan --max-work`).
    #[arg(long, value_name = "N", default_value_t = 100_000_000)]
    max_work: u64,
    /// Seconds a request may wait and run before it is answered 503.
    #[arg(long, value_name = "S", default_value_t = 10.0)]
    time_limit: f64,
}

pub(crate) fn run(args: Args) -> Result<(), Failure> {
    let mut config = Config::default();
    if let Some(dir) = &args.maps {
        config.maps = MapStore::from_dir(dir).map_err(bad_input)?;
    }
    if let Some(n) = args.workers {
        config.workers = n.max(1);
    }
    config.queue = args.queue;
    config.max_work = args.max_work;
    config.time_limit = Duration::try_from_secs_f64(args.time_limit)
        .map_err(|e| bad_input(anyhow::anyhow!("--time-limit {}: {e}", args.time_limit)))?;
    rcpso_serve::run(args.addr, config).map_err(Failure::Internal)
}
