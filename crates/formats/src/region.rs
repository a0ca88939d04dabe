//! [`Region`]: a closed polygonal region, one outer polygon minus holes.

use rcpso_geometry::Point;
use rcpso_geometry::polygon::{Location, Polygon};

/// A closed region of the plane: the outer polygon minus the interiors of its holes.
///
/// Both the outer ring and the holes are [`Polygon`]s, so counter-clockwise (a hole's
/// vertices are listed counter-clockwise too: it is the polygon cut out). Regions traced
/// from grids are rectilinear, every ring is simple, no two consecutive edges are
/// collinear, and rings touch one another only at isolated vertices (where two blocked
/// cells meet diagonally); regions read from GeoJSON keep the file's rings, which this
/// crate does not check for simplicity (that is the map loader's job).
#[derive(Clone, Debug, PartialEq)]
pub struct Region {
    outer: Polygon,
    holes: Vec<Polygon>,
}

impl Region {
    /// A region from its outer polygon and holes (not checked to lie inside it).
    pub fn new(outer: Polygon, holes: Vec<Polygon>) -> Self {
        Region { outer, holes }
    }

    /// The outer boundary, counter-clockwise.
    pub fn outer(&self) -> &Polygon {
        &self.outer
    }

    /// The holes, each counter-clockwise.
    pub fn holes(&self) -> &[Polygon] {
        &self.holes
    }

    /// The area: the outer polygon's less the holes'.
    pub fn area(&self) -> f64 {
        self.outer.area() - self.holes.iter().map(Polygon::area).sum::<f64>()
    }

    /// Where `p` lies: inside (strictly inside the outer ring and outside every hole's
    /// closure), on the boundary (on any ring), or outside.
    ///
    /// # Complexity
    /// O(n) in the number of vertices of all rings.
    pub fn locate(&self, p: Point) -> Location {
        match self.outer.locate(p) {
            Location::Inside => {}
            other => return other,
        }
        for hole in &self.holes {
            match hole.locate(p) {
                Location::Outside => {}
                Location::Boundary => return Location::Boundary,
                Location::Inside => return Location::Outside,
            }
        }
        Location::Inside
    }
}
