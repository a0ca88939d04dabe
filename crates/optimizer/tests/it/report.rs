//! The 30-seed statistics behind the crate documentation's tables (run with
//! `cargo test -p rcpso-optimizer --release --test it -- --ignored --nocapture report`).

#![allow(clippy::print_stdout)]

use crate::corridor::{Corridor, GRID_OPTIMUM};
use crate::statistics::{Summary, acs_bests, pso_bests};
use rcpso_optimizer::{AcsConfig, Inertia, Pheromone, PsoConfig};

#[test]
#[ignore = "prints statistics; slow in debug builds"]
fn report() {
    let corridor = Corridor::paper();
    let schedules = [
        ("constant 0.28", Inertia::default()),
        ("linear 0.1-0.9", Inertia::linear()),
        ("exponential 0.1-0.9", Inertia::exponential()),
    ];
    println!("| algorithm | inertia | median | mean | min | max |");
    println!("|---|---|---|---|---|---|");
    for (base, name) in [
        (PsoConfig::rcpso(), "RCPSO"),
        (PsoConfig::basic(), "basic PSO"),
    ] {
        for (label, inertia) in schedules {
            let config = PsoConfig { inertia, ..base };
            let s = Summary::of(pso_bests(&corridor, &config));
            println!(
                "| {name} | {label} | {:.4} | {:.4} | {:.4} | {:.4} |",
                s.median, s.mean, s.min, s.max
            );
        }
    }
    for (label, config) in [
        ("ACS (points, local search)", AcsConfig::default()),
        (
            "ACS (points, no local search)",
            AcsConfig {
                local_search: false,
                ..AcsConfig::default()
            },
        ),
        (
            "ACS (legs, no local search)",
            AcsConfig {
                local_search: false,
                pheromone: Pheromone::Legs,
                ..AcsConfig::default()
            },
        ),
    ] {
        let bests = acs_bests(&corridor, &config);
        let hits = bests
            .iter()
            .filter(|b| (**b - GRID_OPTIMUM).abs() <= 1e-3)
            .count();
        let s = Summary::of(bests);
        println!(
            "| {label} | - | {:.4} | {:.4} | {:.4} | {:.4} | grid optimum in {hits}/30 |",
            s.median, s.mean, s.min, s.max
        );
    }
}
