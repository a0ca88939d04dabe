//! The 30-seed statistics behind the crate documentation's tables (run with
//! `cargo test -p rcpso-optimizer --release --test it -- --ignored --nocapture report`).

#![allow(clippy::print_stdout)]

use crate::corridor::{Corridor, GRID_OPTIMUM};
use crate::statistics::{Summary, acs_bests, pso_bests};
use rcpso_optimizer::{
    AcsConfig, Crossover, CrossoverOperator, CrossoverPartner, Inertia, Pheromone, PsoConfig,
    RandomFactors,
};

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
    for (base, name) in [
        (PsoConfig::rcpso(), "RCPSO"),
        (PsoConfig::basic(), "basic PSO"),
    ] {
        let config = PsoConfig {
            random_factors: RandomFactors::PerCoordinate,
            ..base
        };
        let s = Summary::of(pso_bests(&corridor, &config));
        println!(
            "| {name}, r1 and r2 per coordinate | constant 0.28 | {:.4} | {:.4} | {:.4} | {:.4} |",
            s.median, s.mean, s.min, s.max
        );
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

#[test]
#[ignore = "prints statistics; slow in debug builds"]
fn report_choices() {
    let corridor = Corridor::paper();
    use CrossoverOperator::{Arithmetic, Blend, Uniform};
    use CrossoverPartner::{GlobalBest, RandomPersonalBest};
    println!("| crossover | partner | median | mean | min | max |");
    for operator in [
        Arithmetic,
        Uniform,
        Blend { alpha: 0.5 },
        Blend { alpha: 0.7 },
        Blend { alpha: 1.0 },
        Blend { alpha: 1.5 },
        Blend { alpha: 2.0 },
    ] {
        for partner in [GlobalBest, RandomPersonalBest] {
            let config = PsoConfig {
                crossover: Some(Crossover { operator, partner }),
                ..PsoConfig::rcpso()
            };
            let s = Summary::of(pso_bests(&corridor, &config));
            println!(
                "| {operator:?} | {partner:?} | {:.4} | {:.4} | {:.4} | {:.4} |",
                s.median, s.mean, s.min, s.max
            );
        }
    }
    println!("| schedule | w_min | w_max | median | mean | min | max |");
    for (w_min, w_max) in [(0.1, 0.9), (0.4, 0.9), (0.2, 0.4), (0.1, 0.5)] {
        for linear in [true, false] {
            let inertia = if linear {
                Inertia::Linear { w_min, w_max }
            } else {
                Inertia::Exponential { w_min, w_max }
            };
            let config = PsoConfig {
                inertia,
                ..PsoConfig::rcpso()
            };
            let s = Summary::of(pso_bests(&corridor, &config));
            let name = if linear { "linear" } else { "exponential" };
            println!(
                "| {name} | {w_min} | {w_max} | {:.4} | {:.4} | {:.4} | {:.4} |",
                s.median, s.mean, s.min, s.max
            );
        }
    }
}
