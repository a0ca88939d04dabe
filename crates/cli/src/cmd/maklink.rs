//! `rcpso maklink MAP [--json] [--svg FILE]`.

use std::fmt::Write as _;
use std::path::PathBuf;

use rcpso_plan::MapFigure;
use rcpso_plan::geometry::{Decomposition, LinkKind};

use crate::load::{self, DecompositionOpt, Endpoints, MapInput};
use crate::output::{Decimals, DecompositionJson};
use crate::{Failure, emit};

/// Build a decomposition of a map (MAKLINK, a triangulation or a mesh's own cells, as
/// `--decomposition` says): free links and convex cells.
#[derive(clap::Args)]
pub(crate) struct Args {
    #[command(flatten)]
    input: MapInput,
    #[command(flatten)]
    ends: Endpoints,
    #[command(flatten)]
    decomposition: DecompositionOpt,
    /// Print the decomposition as JSON on stdout (links, cells, obstacles), every
    /// coordinate with its full f64 precision (text output rounds them).
    #[arg(long)]
    json: bool,
    /// Draw the map, its links and their midpoints as SVG into FILE (the paper's Fig. 1).
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
}

pub(crate) fn run(args: Args) -> Result<(), Failure> {
    if let Some(svg) = &args.svg {
        super::refuse_overwriting_inputs(svg, &[&args.input.map])?;
    }
    let source = load::read(&args.input)?;
    let map = source.map(&args.ends, false)?;
    let d = source.decomposition(args.decomposition.decomposition)?;
    if let Some(svg) = &args.svg {
        let title = format!(
            "{}: {} free links, {} cells",
            map.name().unwrap_or("map"),
            d.links.len(),
            d.cells.len()
        );
        let figure = MapFigure::of_map(&map, &d).title(title);
        let what = format!(
            "Fig. 1: the map, its {} free links numbered, their midpoints, start and goal",
            d.links.len()
        );
        super::write_file(svg, &figure.to_svg(), &what)?;
    }
    let mut out = String::new();
    if args.json {
        out = serde_json::to_string(&DecompositionJson::new(&d))?;
        out.push('\n');
    } else {
        let n = Decimals::new(&map.bounds());
        writeln!(
            out,
            "{}: {} free links ({} pinned, {} obstacle, {} wall, {} shared), {} cells",
            args.input.map.display(),
            d.links.len(),
            count(&d, LinkKind::Pinned),
            count(&d, LinkKind::Obstacle),
            count(&d, LinkKind::Wall),
            count(&d, LinkKind::Shared),
            d.cells.len()
        )?;
        for (i, l) in d.links.iter().enumerate() {
            writeln!(
                out,
                "  {:>3} {:<8} {} -> {}",
                i + 1,
                kind_name(l.kind),
                n.point(l.from),
                n.point(l.to)
            )?;
        }
    }
    emit(&out)
}

fn count(d: &Decomposition, kind: LinkKind) -> usize {
    d.links.iter().filter(|l| l.kind == kind).count()
}

fn kind_name(kind: LinkKind) -> &'static str {
    match kind {
        LinkKind::Obstacle => "obstacle",
        LinkKind::Wall => "wall",
        LinkKind::Pinned => "pinned",
        LinkKind::Shared => "shared",
    }
}
