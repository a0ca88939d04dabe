//! The length at the printed p of every row of Tables I and II, as the reference doc
//! computes it. Each test is named after the published number it guards and states the
//! expected length itself (that number is the point of the test); the printed p vectors
//! come from `rcpso-reference`.

use crate::corridor::{Corridor, GRID_OPTIMUM};
use rcpso_optimizer::{LegProblem, Problem};
use rcpso_reference::published::{TABLE_I, TABLE_II};

/// The reference doc gives these lengths to 4 decimals.
fn assert_length(p: [f64; 9], expected: f64) {
    let corridor = Corridor::paper();
    let length = corridor.cost(&p);
    assert!(
        (length - expected).abs() <= 5e-5,
        "length at {p:?} is {length:.6}, expected {expected}"
    );
    // The leg decomposition ACS uses agrees with the cost.
    assert!((corridor.sum_of_legs(&p) - length).abs() < 1e-9);
}

#[test]
fn published_507_692_dijkstra_row() {
    assert_length(TABLE_II[0].p, 507.6919);
}

#[test]
fn published_439_249_rcpso_w1_row() {
    assert_length(TABLE_I[0].p, 439.2458);
}

#[test]
fn published_439_248_rcpso_table_ii_row() {
    // Table II prints p7 = 1 where Table I prints 0.999; both round to 439.2458.
    assert_length(TABLE_II[3].p, 439.2458);
}

#[test]
fn published_439_486_rcpso_w2_row() {
    assert_length(TABLE_I[1].p, 439.4866);
}

#[test]
fn published_439_824_rcpso_w3_row() {
    // 439.7971 at the printed (3-decimal) p; the paper's 439.824 is from unrounded p.
    assert_length(TABLE_I[2].p, 439.7971);
}

#[test]
fn published_460_180_basic_pso_row() {
    assert_length(TABLE_II[1].p, 460.2003);
}

#[test]
fn published_440_233_acs_row() {
    // The ACS row comes from another paper that orients link 7 the other way: its p7 = 0
    // is our p7 = 1.
    let printed = TABLE_II[2].p;
    assert_length(printed, 476.2581);
    let mut ours = printed;
    ours[6] = 1.0 - printed[6];
    assert_length(ours, GRID_OPTIMUM);
}

#[test]
fn published_440_233_is_the_grid_optimum() {
    // Brute force over the 0.1 grid would be 11^9 points; the corridor is a chain, so a
    // dynamic program over (link, grid point) finds the grid optimum exactly.
    let corridor = Corridor::paper();
    let grid: Vec<f64> = (0..=10).map(|m| m as f64 / 10.0).collect();
    let mut best: Vec<f64> = grid
        .iter()
        .map(|&p| corridor.leg_cost(0, None, Some(p)))
        .collect();
    for leg in 1..9 {
        best = grid
            .iter()
            .map(|&to| {
                grid.iter()
                    .zip(&best)
                    .map(|(&from, b)| b + corridor.leg_cost(leg, Some(from), Some(to)))
                    .fold(f64::INFINITY, f64::min)
            })
            .collect();
    }
    let optimum = grid
        .iter()
        .zip(&best)
        .map(|(&from, b)| b + corridor.leg_cost(9, Some(from), None))
        .fold(f64::INFINITY, f64::min);
    assert!(
        (optimum - GRID_OPTIMUM).abs() <= 5e-5,
        "grid optimum {optimum}"
    );
}
