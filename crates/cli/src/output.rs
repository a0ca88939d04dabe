//! JSON shapes of the command line's output.

use rcpso_plan::geometry::{Decomposition, LinkKind, Point};
use serde::Serialize;

/// `[x, y]`.
pub(crate) type Xy = [f64; 2];

pub(crate) fn xy(p: Point) -> Xy {
    [p.x, p.y]
}

/// `rcpso maklink --json`.
#[derive(Serialize)]
pub(crate) struct DecompositionJson {
    links: Vec<LinkJson>,
    cells: Vec<Vec<Xy>>,
    obstacles: Vec<Vec<Xy>>,
}

#[derive(Serialize)]
struct LinkJson {
    from: Xy,
    to: Xy,
    kind: LinkKind,
}

impl DecompositionJson {
    pub(crate) fn new(d: &Decomposition) -> Self {
        let ring = |vs: &[Point]| vs.iter().map(|&p| xy(p)).collect();
        DecompositionJson {
            links: d
                .links
                .iter()
                .map(|l| LinkJson {
                    from: xy(l.from),
                    to: xy(l.to),
                    kind: l.kind,
                })
                .collect(),
            cells: d.cells.iter().map(|c| ring(c.polygon.vertices())).collect(),
            obstacles: d.obstacles.iter().map(|o| ring(o.vertices())).collect(),
        }
    }
}
