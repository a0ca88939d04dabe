//! The work budget of a query ([`Navigator::with_max_work`]): a search past it stops
//! with [`PlanError::SearchBudget`] and the work done, never with another answer; at
//! or above the work a query needs, the answer is the unbounded one, bit for bit.

use rcpso_geometry::{Decomposition, Point};
use rcpso_graph::{GlobalPath, Navigator, PlanError};

use crate::common::circle;

fn query(dec: &Decomposition, budget: u64) -> Result<GlobalPath, PlanError> {
    let navigator = Navigator::new(dec).unwrap().with_max_work(budget);
    assert_eq!(navigator.max_work(), budget);
    navigator.shortest_path(Point::new(10.0, 10.0), Point::new(990.0, 990.0))
}

/// The largest cell's vertex count: what one look into a cell adds to the work.
fn largest_cell(dec: &Decomposition) -> u64 {
    dec.cells
        .iter()
        .map(|c| c.polygon.vertices().len() as u64)
        .max()
        .unwrap()
}

/// Over the budget: the work done is reported, just past the budget (by at most one
/// cell), the same every time; the least budget that suffices gives the unbounded path
/// bit for bit, one unit less stops. Round the circle the search hands over to the
/// visibility graph, and the budget holds across the hand-over.
#[test]
fn a_search_over_its_budget_stops_and_one_within_it_is_unchanged() {
    let dec = circle(2000);
    let step = largest_cell(&dec);
    let unbounded = query(&dec, u64::MAX).unwrap();
    assert!(unbounded.points.len() > 50, "the path hugs the arc");
    let stopped = |budget: u64| match query(&dec, budget) {
        Err(PlanError::SearchBudget { work, budget: b }) => {
            assert_eq!(b, budget);
            assert!(
                work > budget && work <= budget + step,
                "{work} for {budget}"
            );
            true
        }
        Ok(path) => {
            assert_eq!(path, unbounded);
            false
        }
        Err(e) => panic!("{e}"),
    };
    assert!(stopped(0));
    assert!(stopped(1_000));
    assert_eq!(query(&dec, 1_000), query(&dec, 1_000), "deterministic");
    // The least budget that suffices, by bisection: `lo` stops, `hi` does not.
    let (mut lo, mut hi) = (1_000u64, 1u64 << 40);
    assert!(!stopped(hi));
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if stopped(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // Past the Polyanya search's hand-over (eight nodes per cell vertex, at least 2^16,
    // each node at least three vertices looked at): the visibility graph's work counts
    // too.
    let vertices: u64 = dec
        .cells
        .iter()
        .map(|c| c.polygon.vertices().len() as u64)
        .sum();
    let hand_over = (8 * vertices).max(1 << 16);
    assert!(
        hi > 3 * hand_over,
        "needs {hi}, hands over past {hand_over} nodes"
    );
    assert_eq!(query(&dec, hi).unwrap(), unbounded);
    assert!(matches!(
        query(&dec, hi - 1),
        Err(PlanError::SearchBudget { work, .. }) if work >= hi
    ));
}

/// On an ordinary map a small budget stops the Polyanya search itself.
#[test]
fn a_budget_stops_the_polyanya_search_too() {
    let dec = circle(12);
    let path = query(&dec, u64::MAX).unwrap();
    assert!(path.points.len() > 2);
    assert!(matches!(
        query(&dec, 3),
        Err(PlanError::SearchBudget { budget: 3, .. })
    ));
    assert_eq!(query(&dec, 1_000_000).unwrap(), path);
}
