//! The length at the printed p of every row of Tables I and II, as the reference doc
//! computes it. Each test is named after the published number it guards.

use crate::corridor::{Corridor, GRID_OPTIMUM};
use rcpso_optimizer::{LegProblem, Problem};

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
    assert_length([0.5; 9], 507.6919);
}

#[test]
fn published_439_249_rcpso_w1_row() {
    assert_length(
        [0.237, 0.143, 0.018, 0.0, 0.489, 0.445, 0.999, 1.0, 0.646],
        439.2458,
    );
}

#[test]
fn published_439_248_rcpso_table_ii_row() {
    // Table II prints p7 = 1 where Table I prints 0.999; both round to 439.2458.
    assert_length(
        [0.237, 0.143, 0.018, 0.0, 0.489, 0.445, 1.0, 1.0, 0.646],
        439.2458,
    );
}

#[test]
fn published_439_486_rcpso_w2_row() {
    assert_length(
        [0.254, 0.164, 0.029, 0.0, 0.498, 0.441, 0.999, 0.997, 0.636],
        439.4866,
    );
}

#[test]
fn published_439_824_rcpso_w3_row() {
    // 439.7971 at the printed (3-decimal) p; the paper's 439.824 is from unrounded p.
    assert_length(
        [0.279, 0.182, 0.071, 0.007, 0.549, 0.457, 0.999, 1.0, 0.664],
        439.7971,
    );
}

#[test]
fn published_460_180_basic_pso_row() {
    assert_length(
        [
            0.330, 0.247, 0.182, 0.555, 0.364, 0.229, 0.458, 0.865, 0.609,
        ],
        460.2003,
    );
}

#[test]
fn published_440_233_acs_row() {
    // The ACS row comes from another paper that orients link 7 the other way: its p7 = 0
    // is our p7 = 1.
    let printed = [0.2, 0.1, 0.0, 0.0, 0.5, 0.5, 0.0, 1.0, 0.7];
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
