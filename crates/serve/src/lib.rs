//! The rcpso web planner: `rcpso serve`, an HTTP API over [`rcpso_plan`] and the page
//! that draws a map and watches the algorithms run on it.
//!
//! [`router`] builds the axum [`Router`] (everything, no socket: the tests drive it with
//! `tower::ServiceExt::oneshot`); [`serve`] binds it to an address. The API, documented
//! by the OpenAPI document at `/api/openapi.json` (`assets/openapi.json`):
//!
//! - `POST /api/check`, `/api/maklink`, `/api/plan`, `/api/figure`, `/api/scen`,
//!   `/api/run` (a run's iterations as server-sent events): a JSON request naming the
//!   map as TOML text or as a [`MapSpec`](rcpso_plan::geometry::map::MapSpec) object, or
//!   a TOML map as the whole body (`Content-Type: application/toml`);
//! - `GET /api/maps`, `/api/maps/{name}`: the bundled maps ([`maps`]);
//! - `GET /`, `/app.js`, `/style.css`: the page, embedded in the binary ([`assets`]).
//!
//! Limits ([`Config`]): request bodies over [`Config::max_body`] are answered 413; bad
//! JSON, TOML and maps 400 with the messages of the command line (the map file is
//! called `request`); runs over the work budget [`Config::max_work`] 422 before they
//! start (a global search 422 when it has spent it); at most [`Config::workers`] runs at once on tokio's blocking pool, at most
//! [`Config::queue`] more waiting, the rest 503; a run not answered within
//! [`Config::time_limit`] 503 (its thread finishes, bounded by the work budget); a panic
//! in a handler 500 and logged on stderr. Errors are JSON: `{"error": KIND, "message":
//! TEXT}`.
//!
//! This is an application crate, like the command line: it opens sockets, reads the
//! `--maps` folder and logs on stderr.

pub mod api;
pub mod assets;
pub mod error;
pub mod input;
pub mod limits;
pub mod maps;
pub mod stream;
pub mod view;

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;

use anyhow::Context as _;
use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::response::IntoResponse as _;
use axum::routing::{get, post};

pub use error::ApiError;
pub use limits::Limits;
pub use maps::MapStore;

/// One mebibyte.
const MIB: usize = 1 << 20;

/// What a server serves and its limits.
#[derive(Clone, Debug)]
pub struct Config {
    /// The maps of `GET /api/maps`.
    pub maps: MapStore,
    /// The largest request body, in bytes (default 8 MiB); larger ones are answered 413.
    pub max_body: usize,
    /// The most work units one optimizer run may do ([`rcpso_plan::budget`]), and one
    /// global search (`Navigator::with_max_work` of rcpso-graph); a request may ask for
    /// less (`max_work`), never more. Default 10⁸ (about 0.6 s of CPU for an optimizer,
    /// 1.5 s for a search).
    pub max_work: u64,
    /// Runs at once (default: the machine's cores).
    pub workers: usize,
    /// Runs waiting for a worker beyond those; more are answered 503 (default 256).
    pub queue: usize,
    /// How long a request may wait and run before it is answered 503 (default 10 s).
    pub time_limit: Duration,
    /// The most queries of one `POST /api/scen` (default 10,000).
    pub max_queries: usize,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            maps: MapStore::bundled(),
            max_body: 8 * MIB,
            max_work: 100_000_000,
            workers: std::thread::available_parallelism().map_or(2, |n| n.get()),
            queue: 256,
            time_limit: Duration::from_secs(10),
            max_queries: 10_000,
        }
    }
}

/// What every handler shares.
#[derive(Debug)]
pub struct AppState {
    /// The configuration.
    pub config: Config,
    /// The run slots and the queue.
    pub limits: Limits,
}

/// The shared state as handlers take it.
pub type State = Arc<AppState>;

/// The whole application: API, page and limits, with no socket.
pub fn router(config: Config) -> Router {
    let max_body = config.max_body;
    let limits = Limits::new(config.workers, config.queue, config.time_limit);
    let state: State = Arc::new(AppState { config, limits });
    let routes = Router::new()
        .route("/", get(assets::index))
        .route("/app.js", get(assets::script))
        .route("/style.css", get(assets::style))
        .route("/api/openapi.json", get(assets::openapi))
        .route("/api/maps", get(api::list_maps))
        .route("/api/maps/{name}", get(api::get_map))
        .route("/api/check", post(api::check))
        .route("/api/maklink", post(api::maklink))
        .route("/api/plan", post(api::plan))
        .route("/api/figure", post(api::figure))
        .route("/api/scen", post(api::scen))
        .route("/api/run", post(stream::run))
        .fallback(api::not_found)
        .method_not_allowed_fallback(api::method_not_allowed)
        .with_state(state);
    layered(routes, max_body)
}

/// The middleware of [`router`] around `routes`: the body limit (`max_body` bytes: a
/// request whose `Content-Length` says more is answered 413 before its body is read;
/// handlers read bodies as bytes and answer one that turns out larger 413 too, both
/// with a JSON error) and the panic catcher (500, logged).
pub fn layered(routes: Router, max_body: usize) -> Router {
    routes
        .layer(DefaultBodyLimit::max(max_body))
        .layer(axum::middleware::from_fn(
            move |request: axum::extract::Request, next: axum::middleware::Next| async move {
                match input::declared_too_large(request.headers(), max_body) {
                    Some(refusal) => refusal.into_response(),
                    None => next.run(request).await,
                }
            },
        ))
        .layer(tower_http::catch_panic::CatchPanicLayer::custom(
            error::panic_response,
        ))
}

/// Serves [`router`] on `addr` until Ctrl-C.
///
/// # Errors
/// When the address cannot be bound, or the server fails.
pub async fn serve(addr: SocketAddr, config: Config) -> anyhow::Result<()> {
    let listener = tokio::net::TcpListener::bind(addr)
        .await
        .with_context(|| format!("cannot listen on {addr}"))?;
    let local = listener.local_addr()?;
    log(&format!(
        "serving on http://{local}/ ({} maps, {} workers, queue {}, max work {}, time limit {} s)",
        config.maps.names().len(),
        config.workers,
        config.queue,
        config.max_work,
        config.time_limit.as_secs_f64()
    ));
    axum::serve(listener, router(config))
        .with_graceful_shutdown(async {
            let _ = tokio::signal::ctrl_c().await;
        })
        .await
        .context("the server failed")
}

/// [`serve`] on a tokio runtime of its own (what `rcpso serve` runs): the blocking pool
/// runs the planning, so `config.workers` sizes nothing here but the run slots.
///
/// # Errors
/// As [`serve`], and when the runtime cannot start.
pub fn run(addr: SocketAddr, config: Config) -> anyhow::Result<()> {
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("cannot start the tokio runtime")?
        .block_on(serve(addr, config))
}

/// One line on stderr, prefixed `rcpso serve:`.
#[allow(clippy::print_stderr)]
pub fn log(line: &str) {
    // tidy: allow(print) the server's log
    eprintln!("rcpso serve: {line}");
}
