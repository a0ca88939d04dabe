//! `POST /api/run`: a run's iterations as server-sent events, for the page to animate.
//!
//! The request is planned first (as `POST /api/plan` with `"view": true`): an invalid
//! request is answered with its status, as there. Then the same run is made again with
//! the same seed (bit-identical: one `ChaCha8Rng` per run), its solver wrapped so that
//! every iteration's swarm can be sent. Events, each `data` a JSON object:
//!
//! - `corridor`: `{"start", "goal", "links": [[from, to], ...], "algorithm",
//!   "particles", "iterations", "stride"}`;
//! - `iteration`, one per iteration: `{"t", "best", "e", "d", "best_position"}`, and
//!   every `stride`-th iteration `"positions"`: the swarm's p, coordinate after
//!   coordinate (link `j` of particle `i` at `j · particles + i`; PSO only);
//! - `stopped`: `{"t", "message"}` when the time limit ended the replay early;
//! - `done`: `POST /api/plan`'s answer with its view.
//!
//! `stride` keeps a stream under [`MAX_STREAMED`] coordinates.

use std::cell::{Cell, RefCell};
use std::convert::Infallible;
use std::time::Instant;

use axum::body::Bytes;
use axum::extract::State;
use axum::extract::rejection::BytesRejection;
use axum::http::HeaderMap;
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use rand_chacha::ChaCha8Rng;
use rcpso_plan::geometry::Point;
use rcpso_plan::graph::Corridor;
use rcpso_plan::optimizer::{
    Acs, Iteration, OptimizerError, ParticleSwarm, Solver, Step, run as run_solver,
};
use rcpso_plan::{Algorithm, CorridorProblem, PlanSettings};
use serde::Serialize;
use tokio::sync::{mpsc, oneshot};

use crate::error::ApiError;
use crate::input::{self, Request};
use crate::view::{self, DecompositionView, PlanResponse, PlanView};

/// The most swarm coordinates one stream sends (about 40 MB of JSON at most).
pub const MAX_STREAMED: usize = 2_000_000;

/// A panicked or cancelled blocking task, as an answer (a panic is logged).
pub fn join_error(e: tokio::task::JoinError) -> ApiError {
    if e.is_panic() {
        let panic = e.into_panic();
        let what = crate::error::panic_message(panic.as_ref());
        crate::log(&format!("internal error: a run panicked: {what}"));
        ApiError::internal(format!(
            "internal error: the run panicked ({what}); please report it with the request"
        ))
    } else {
        ApiError::internal("internal error: the run was cancelled")
    }
}

#[derive(Serialize)]
struct CorridorEvent<'a> {
    start: Point,
    goal: Point,
    links: &'a [(Point, Point)],
    algorithm: Algorithm,
    particles: usize,
    iterations: usize,
    stride: usize,
}

#[derive(Serialize)]
struct IterationEvent<'a> {
    t: usize,
    best: f64,
    e: f64,
    d: f64,
    best_position: &'a [f64],
    #[serde(skip_serializing_if = "Option::is_none")]
    positions: Option<&'a [f64]>,
}

#[derive(Serialize)]
struct StoppedEvent {
    t: usize,
    message: String,
}

/// `POST /api/run`.
///
/// # Errors
/// As `POST /api/plan`, before the stream starts.
pub async fn run(
    State(state): State<crate::State>,
    headers: HeaderMap,
    body: Result<Bytes, BytesRejection>,
) -> Result<Response, ApiError> {
    let started = Instant::now();
    let request = input::parse(&headers, body, state.config.max_body)?;
    let max_work = state.config.max_work;
    let slot = state.limits.acquire().await?;
    let (planned_tx, planned_rx) = oneshot::channel();
    let (tx, rx) = mpsc::channel::<Event>(64);
    let deadline = slot.deadline;
    let task = tokio::task::spawn_blocking(move || {
        let _slot = slot;
        let planned = plan_with_view(&request, max_work, started);
        let (response, settings, corridor) = match planned {
            Ok(p) => p,
            Err(e) => {
                let _ = planned_tx.send(Err(e));
                return;
            }
        };
        let _ = planned_tx.send(Ok(()));
        replay(&settings, &corridor, deadline, &tx);
        let _ = tx.blocking_send(event("done", &response));
    });
    match tokio::time::timeout(
        deadline.saturating_duration_since(Instant::now()),
        planned_rx,
    )
    .await
    {
        Ok(Ok(Ok(()))) => {}
        Ok(Ok(Err(e))) => return Err(e),
        Ok(Err(_dropped)) => {
            return Err(match task.await {
                Err(join) => join_error(join),
                Ok(()) => ApiError::internal("internal error: the run ended without an answer"),
            });
        }
        Err(_elapsed) => {
            return Err(ApiError::new(
                axum::http::StatusCode::SERVICE_UNAVAILABLE,
                "timeout",
                "the run was not planned within the time limit",
            ));
        }
    }
    let stream = futures_util::stream::unfold(rx, |mut rx| async move {
        rx.recv().await.map(|e| (Ok::<_, Infallible>(e), rx))
    });
    Ok(Sse::new(stream)
        .keep_alive(KeepAlive::default())
        .into_response())
}

/// Plans the request as `POST /api/plan` with its view; with the settings and corridor
/// to replay.
fn plan_with_view(
    request: &Request,
    max_work: u64,
    started: Instant,
) -> Result<(PlanResponse, PlanSettings, Corridor), ApiError> {
    let settings = request.settings.plan_settings(max_work)?;
    let loaded = input::load_map(request)?;
    let map = &loaded.map;
    let d = input::decompose(&loaded, request)?;
    let record = rcpso_plan::plan(map, &d, &settings).map_err(|e| ApiError::planning(&e))?;
    let corridor = view::optimized_corridor(map, &record);
    let view = PlanView {
        decomposition: DecompositionView::new(map, &d)?,
        exact: view::exact_path(&corridor)?,
        server_ms: started.elapsed().as_secs_f64() * 1e3,
    };
    Ok((
        PlanResponse {
            record,
            view: Some(view),
        },
        settings,
        corridor,
    ))
}

fn event(name: &str, data: &impl Serialize) -> Event {
    Event::default()
        .event(name)
        .json_data(data)
        .unwrap_or_else(|e| Event::default().event("error").data(e.to_string()))
}

/// Runs the optimizer again on `corridor`, sending its iterations, until the deadline.
fn replay(
    settings: &PlanSettings,
    corridor: &Corridor,
    deadline: Instant,
    tx: &mpsc::Sender<Event>,
) {
    let problem = CorridorProblem::new(corridor);
    let d = corridor.dimension();
    let (particles, iterations) = match settings.algorithm {
        Algorithm::Rcpso | Algorithm::Pso => (settings.pso.particles, settings.pso.iterations),
        Algorithm::Acs => (0, settings.acs.iterations),
        Algorithm::Exact => (0, 0),
    };
    let total = particles.saturating_mul(d).saturating_mul(iterations);
    let stride = total.div_ceil(MAX_STREAMED).max(1);
    let header = CorridorEvent {
        start: corridor.start,
        goal: corridor.goal,
        links: &corridor.links,
        algorithm: settings.algorithm,
        particles,
        iterations,
        stride,
    };
    if tx.blocking_send(event("corridor", &header)).is_err() || d == 0 {
        return;
    }
    let frame = RefCell::new(Vec::new());
    let halted = Cell::new(None::<usize>);
    let gone = Cell::new(false);
    let mut observer = |it: &Iteration<'_>| {
        if gone.get() || halted.get().is_some() {
            return;
        }
        let positions = frame.borrow();
        let data = IterationEvent {
            t: it.iteration,
            best: it.best_cost,
            e: it.e,
            d: it.d,
            best_position: it.best_position,
            positions: (it.iteration.is_multiple_of(stride) && !positions.is_empty())
                .then_some(positions.as_slice()),
        };
        if tx.blocking_send(event("iteration", &data)).is_err() {
            gone.set(true);
        }
    };
    let outcome = match settings.algorithm {
        Algorithm::Rcpso | Algorithm::Pso => ParticleSwarm::new(settings.swarm()).and_then(|s| {
            let mut solver = Recording {
                inner: s,
                frame: &frame,
                columns: ParticleSwarm::position_columns,
                deadline,
                halted: &halted,
                gone: &gone,
            };
            run_solver(&problem, &mut solver, settings.seed, &mut observer)
        }),
        Algorithm::Acs => Acs::new(settings.acs).and_then(|s| {
            let mut solver = Recording {
                inner: s,
                frame: &frame,
                columns: |_: &Acs| &[],
                deadline,
                halted: &halted,
                gone: &gone,
            };
            run_solver(&problem, &mut solver, settings.seed, &mut observer)
        }),
        Algorithm::Exact => return,
    };
    if let Err(e) = outcome {
        let _ = tx.blocking_send(event("error", &ApiErrorEvent::of(&e)));
    } else if let Some(t) = halted.get() {
        let stop = StoppedEvent {
            t,
            message: format!(
                "the replay reached the time limit at iteration {t}; the result is the full run's"
            ),
        };
        let _ = tx.blocking_send(event("stopped", &stop));
    }
}

#[derive(Serialize)]
struct ApiErrorEvent {
    error: &'static str,
    message: String,
}

impl ApiErrorEvent {
    fn of(e: &OptimizerError) -> Self {
        ApiErrorEvent {
            error: "internal",
            message: e.to_string(),
        }
    }
}

/// A solver that keeps its swarm's positions after every iteration in `frame`, and
/// stops working (empty iterations) once the deadline passed or the client left.
struct Recording<'a, S> {
    inner: S,
    frame: &'a RefCell<Vec<f64>>,
    columns: fn(&S) -> &[f64],
    deadline: Instant,
    halted: &'a Cell<Option<usize>>,
    gone: &'a Cell<bool>,
}

impl<P: ?Sized, S: Solver<P>> Solver<P> for Recording<'_, S> {
    fn iterations(&self) -> usize {
        self.inner.iterations()
    }

    fn init(&mut self, problem: &P, rng: &mut ChaCha8Rng) -> Result<Step, OptimizerError> {
        self.inner.init(problem, rng)
    }

    fn next_iter(&mut self, problem: &P, t: usize, rng: &mut ChaCha8Rng) -> Step {
        if self.halted.get().is_some() || self.gone.get() {
            return Step { evaluations: 0 };
        }
        if Instant::now() > self.deadline {
            self.halted.set(Some(t));
            return Step { evaluations: 0 };
        }
        let step = self.inner.next_iter(problem, t, rng);
        let mut frame = self.frame.borrow_mut();
        frame.clear();
        frame.extend_from_slice((self.columns)(&self.inner));
        step
    }

    fn best_cost(&self) -> f64 {
        self.inner.best_cost()
    }

    fn best_position(&self) -> &[f64] {
        self.inner.best_position()
    }

    fn population_costs(&self) -> &[f64] {
        self.inner.population_costs()
    }
}
