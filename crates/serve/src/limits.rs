//! A bounded number of runs at once on tokio's blocking pool, a bounded queue before
//! them, and a time limit.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use axum::http::StatusCode;
use tokio::sync::{OwnedSemaphorePermit, Semaphore};

use crate::error::ApiError;

/// The run slots: `workers` permits, `queue` waiting places.
#[derive(Debug)]
pub struct Limits {
    slots: Arc<Semaphore>,
    waiting: AtomicUsize,
    queue: usize,
    time_limit: Duration,
}

/// A run slot, held while the run works; with the moment its time is up.
#[derive(Debug)]
pub struct Slot {
    _permit: OwnedSemaphorePermit,
    /// When the request's time limit is reached.
    pub deadline: Instant,
}

impl Limits {
    /// `workers` runs at once (at least one), `queue` waiting.
    pub fn new(workers: usize, queue: usize, time_limit: Duration) -> Self {
        Limits {
            slots: Arc::new(Semaphore::new(workers.max(1))),
            waiting: AtomicUsize::new(0),
            queue,
            time_limit,
        }
    }

    /// How many requests wait for a slot now.
    pub fn waiting(&self) -> usize {
        self.waiting.load(Ordering::Relaxed)
    }

    /// A slot: at once if one is free, else after waiting in the queue.
    ///
    /// # Errors
    /// 503 (`busy`) when the queue is full, 503 (`timeout`) when no slot came free
    /// within the time limit.
    pub async fn acquire(&self) -> Result<Slot, ApiError> {
        let deadline = Instant::now() + self.time_limit;
        if let Ok(permit) = Arc::clone(&self.slots).try_acquire_owned() {
            return Ok(Slot {
                _permit: permit,
                deadline,
            });
        }
        if self.waiting.fetch_add(1, Ordering::SeqCst) >= self.queue {
            self.waiting.fetch_sub(1, Ordering::SeqCst);
            return Err(ApiError::new(
                StatusCode::SERVICE_UNAVAILABLE,
                "busy",
                format!(
                    "the server is busy: every run slot is taken and {} requests wait already; try again later",
                    self.queue
                ),
            ));
        }
        let permit =
            tokio::time::timeout(self.time_limit, Arc::clone(&self.slots).acquire_owned()).await;
        self.waiting.fetch_sub(1, Ordering::SeqCst);
        match permit {
            Ok(Ok(permit)) => Ok(Slot {
                _permit: permit,
                deadline,
            }),
            Ok(Err(_closed)) => Err(ApiError::internal("the run slots are closed")),
            Err(_elapsed) => Err(self.timeout()),
        }
    }

    /// Runs `f` on the blocking pool in a slot, within the time limit.
    ///
    /// # Errors
    /// As [`Limits::acquire`]; 503 (`timeout`) when `f` has not finished by the
    /// deadline (its thread runs on, holding the slot, until `f` returns: the work
    /// budget bounds it); 500 when `f` panicked (logged).
    pub async fn run<T, F>(&self, f: F) -> Result<T, ApiError>
    where
        T: Send + 'static,
        F: FnOnce() -> Result<T, ApiError> + Send + 'static,
    {
        let slot = self.acquire().await?;
        let left = slot.deadline.saturating_duration_since(Instant::now());
        let task = tokio::task::spawn_blocking(move || {
            let result = f();
            drop(slot);
            result
        });
        match tokio::time::timeout(left, task).await {
            Ok(Ok(result)) => result,
            Ok(Err(join)) => Err(crate::stream::join_error(join)),
            Err(_elapsed) => Err(self.timeout()),
        }
    }

    fn timeout(&self) -> ApiError {
        ApiError::new(
            StatusCode::SERVICE_UNAVAILABLE,
            "timeout",
            format!(
                "the request was not done within the time limit of {} s (waiting included); ask for less work or try again later",
                self.time_limit.as_secs_f64()
            ),
        )
    }
}
