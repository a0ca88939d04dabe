//! `rcpso check MAP`.

use std::fmt::Write as _;

use crate::load::{self, Endpoints, MapInput};
use crate::output::Decimals;
use crate::{Failure, emit};

/// Validate a map file and print a summary.
#[derive(clap::Args)]
pub(crate) struct Args {
    #[command(flatten)]
    input: MapInput,
    #[command(flatten)]
    ends: Endpoints,
}

pub(crate) fn run(args: Args) -> Result<(), Failure> {
    let map = load::read(&args.input)?.map(&args.ends, false)?;
    let vertices: usize = map.obstacles().iter().map(|o| o.polygon.len()).sum();
    let merged = map
        .obstacles()
        .iter()
        .filter(|o| o.sources.len() > 1)
        .count();
    let n = Decimals::new(&map.bounds());
    let mut out = String::new();
    writeln!(out, "{}: ok", args.input.map.display())?;
    if let Some(name) = map.name() {
        writeln!(out, "  name:         {name}")?;
    }
    writeln!(
        out,
        "  bounds:       [{}, {}] x [{}, {}]",
        n.number(map.bounds().min.x),
        n.number(map.bounds().max.x),
        n.number(map.bounds().min.y),
        n.number(map.bounds().max.y)
    )?;
    writeln!(out, "  start:        {}", n.point(map.start()))?;
    writeln!(out, "  goal:         {}", n.point(map.goal()))?;
    writeln!(out, "  robot radius: {}", n.number(map.robot_radius()))?;
    writeln!(
        out,
        "  obstacles:    {} ({} merged from several), {} vertices",
        map.obstacles().len(),
        merged,
        vertices
    )?;
    if !map.is_rectangular() {
        let ring_vertices: usize = map.boundary().iter().map(|r| r.len()).sum();
        writeln!(
            out,
            "  free space:   {} outer ring{} ({ring_vertices} vertices); obstacles are its holes",
            map.boundary().len(),
            if map.boundary().len() == 1 { "" } else { "s" },
        )?;
    }
    writeln!(out, "  pinned links: {}", map.pinned_links().len())?;
    emit(&out)
}
