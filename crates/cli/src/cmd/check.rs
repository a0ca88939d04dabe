//! `rcpso check MAP`.

use std::path::PathBuf;

use crate::Failure;

/// Validate a map file and print a summary.
#[derive(clap::Args)]
pub(crate) struct Args {
    /// The map file (TOML).
    map: PathBuf,
}

pub(crate) fn run(args: Args) -> Result<(), Failure> {
    let map = super::load_map(&args.map)?;
    let vertices: usize = map.obstacles.iter().map(|o| o.polygon.len()).sum();
    let merged = map.obstacles.iter().filter(|o| o.sources.len() > 1).count();
    println!("{}: ok", args.map.display());
    if let Some(name) = &map.name {
        println!("  name:         {name}");
    }
    println!(
        "  bounds:       [{}, {}] x [{}, {}]",
        map.bounds.min.x, map.bounds.max.x, map.bounds.min.y, map.bounds.max.y
    );
    println!("  start:        ({}, {})", map.start.x, map.start.y);
    println!("  goal:         ({}, {})", map.goal.x, map.goal.y);
    println!("  robot radius: {}", map.robot_radius);
    println!(
        "  obstacles:    {} ({} merged from several), {} vertices",
        map.obstacles.len(),
        merged,
        vertices
    );
    println!("  pinned links: {}", map.pinned_links.len());
    Ok(())
}
