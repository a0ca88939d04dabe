//! `rcpso maklink MAP [--json] [--svg FILE]`.

use std::path::PathBuf;

use rcpso_experiments::figure::MapFigure;

use std::fmt::Write as _;

use crate::output::DecompositionJson;
use crate::{Failure, emit};

/// Build the MAKLINK decomposition of a map: free links and convex cells.
#[derive(clap::Args)]
pub(crate) struct Args {
    /// The map file (TOML).
    map: PathBuf,
    /// Print the decomposition as JSON on stdout (links, cells, obstacles).
    #[arg(long)]
    json: bool,
    /// Draw the map, its links and their midpoints as SVG into FILE (the paper's Fig. 1).
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
}

pub(crate) fn run(args: Args) -> Result<(), Failure> {
    let map = super::load_map(&args.map)?;
    let d = super::decompose(&map, &args.map)?;
    if let Some(svg) = &args.svg {
        let title = format!(
            "{}: {} free links, {} cells",
            map.name().unwrap_or("map"),
            d.links.len(),
            d.cells.len()
        );
        let figure = MapFigure::new(&d, map.start(), map.goal()).title(title);
        super::write_file(svg, &figure.to_svg())?;
    }
    let mut out = String::new();
    if args.json {
        out = serde_json::to_string(&DecompositionJson::new(&d))?;
        out.push('\n');
    } else {
        writeln!(
            out,
            "{}: {} free links ({} pinned, {} obstacle, {} wall), {} cells",
            args.map.display(),
            d.links.len(),
            count(&d, rcpso_geometry::LinkKind::Pinned),
            count(&d, rcpso_geometry::LinkKind::Obstacle),
            count(&d, rcpso_geometry::LinkKind::Wall),
            d.cells.len()
        )?;
        for (i, l) in d.links.iter().enumerate() {
            writeln!(
                out,
                "  {:>3} {:<8} ({}, {}) -> ({}, {})",
                i + 1,
                kind_name(l.kind),
                l.from.x,
                l.from.y,
                l.to.x,
                l.to.y
            )?;
        }
    }
    emit(&out)
}

fn count(d: &rcpso_geometry::Decomposition, kind: rcpso_geometry::LinkKind) -> usize {
    d.links.iter().filter(|l| l.kind == kind).count()
}

pub(crate) fn kind_name(kind: rcpso_geometry::LinkKind) -> &'static str {
    match kind {
        rcpso_geometry::LinkKind::Obstacle => "obstacle",
        rcpso_geometry::LinkKind::Wall => "wall",
        rcpso_geometry::LinkKind::Pinned => "pinned",
    }
}
