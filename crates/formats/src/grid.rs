//! [`Grid`]: blocked and free unit cells, and their blocked area traced into polygons.
//!
//! Cell (x, y) is the unit square [x, x+1] × [y, y+1]. The boundary of the blocked
//! cells is traced along the lattice lines into [`Region`]s:
//!
//! - Blocked cells sharing an edge belong to one region (4-connectivity); its outer ring
//!   and holes follow the lattice, with collinear vertices dropped.
//! - **Diagonal contacts.** Two blocked cells meeting only at a corner belong to
//!   different regions (unless an edge-connected path joins them) that share that corner
//!   as a vertex; likewise a free pocket meeting the rest of the free cells only at a
//!   corner is a hole whose ring touches the outer ring there. The tracer turns left at
//!   every such saddle point and then splits any ring that comes back to a vertex into
//!   two, so every ring is simple and rings touch only at isolated lattice points. The
//!   regions are closed sets, so the contact point itself is blocked: free space does
//!   not pass between two diagonal blocked cells.
//!
//! The union of the regions is exactly the union of the blocked cells (the property
//! tests check the area and every cell centre).

use rcpso_geometry::Point;
use rcpso_geometry::polygon::{Location, Polygon, PolygonError};

use crate::Region;

/// A rectangular grid of cells, each blocked or free.
///
/// Invariant: `blocked.len() == width * height`, stored row after row (row `y` holds
/// cells `(0, y) .. (width - 1, y)`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Grid {
    width: usize,
    height: usize,
    blocked: Vec<bool>,
}

/// Why cells cannot be a [`Grid`] or be traced.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GridError {
    /// The cell list's length is not width × height.
    #[error("a {width} × {height} grid needs {} cells, {len} given", width.saturating_mul(*height))]
    Size {
        /// The width asked for.
        width: usize,
        /// The height asked for.
        height: usize,
        /// How many cells were given.
        len: usize,
    },
    /// A traced ring is not a valid polygon once mapped to coordinates (only possible
    /// when the mapping collapses lattice points, e.g. a resolution too small for the
    /// origin's magnitude).
    #[error("the traced boundary through corner ({x}, {y}) is not a valid polygon: {source}")]
    Ring {
        /// The lattice corner where the ring starts.
        x: usize,
        /// The lattice corner where the ring starts.
        y: usize,
        /// What is wrong with it.
        source: PolygonError,
    },
}

impl Grid {
    /// A grid from its cells, row after row (`true` for blocked).
    ///
    /// # Errors
    /// [`GridError::Size`] when `blocked.len() != width * height`.
    pub fn new(width: usize, height: usize, blocked: Vec<bool>) -> Result<Self, GridError> {
        if width.checked_mul(height) != Some(blocked.len()) {
            return Err(GridError::Size {
                width,
                height,
                len: blocked.len(),
            });
        }
        Ok(Grid {
            width,
            height,
            blocked,
        })
    }

    /// The number of columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// The number of rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Whether cell (x, y) is blocked; cells outside the grid are not.
    pub fn is_blocked(&self, x: usize, y: usize) -> bool {
        x < self.width && y < self.height && self.blocked[y * self.width + x]
    }

    /// The cells, row after row (`true` for blocked).
    pub fn cells(&self) -> &[bool] {
        &self.blocked
    }

    /// How many cells are blocked.
    pub fn blocked_count(&self) -> usize {
        self.blocked.iter().filter(|&&b| b).count()
    }

    /// The blocked cells as regions, in cell units (cell (x, y) is [x, x+1] × [y, y+1]).
    ///
    /// # Errors
    /// None in practice: lattice points are distinct integers; the `Result` is that of
    /// [`Grid::trace_with`].
    ///
    /// # Complexity
    /// O(width × height).
    pub fn trace(&self) -> Result<Vec<Region>, GridError> {
        self.trace_with(|x, y| Point::new(x as f64, y as f64))
    }

    /// The blocked cells as regions, lattice corner (x, y) mapped to `corner(x, y)`.
    ///
    /// The mapping must preserve orientation (a positive scale and a translation, say);
    /// the regions are listed by their lowest (then leftmost) blocked cell.
    ///
    /// # Errors
    /// [`GridError::Ring`] when a mapped ring is not a [`Polygon`] (mapped corners that
    /// coincide, or are not finite).
    ///
    /// # Complexity
    /// O(width × height), plus O(h × r) for a region with several outer rings (never
    /// produced by 4-connected components in practice) and h holes of r vertices.
    pub fn trace_with(
        &self,
        corner: impl Fn(usize, usize) -> Point,
    ) -> Result<Vec<Region>, GridError> {
        // Without a blocked cell there is nothing to trace, and the lattice of a grid
        // with no rows can still be (width + 1) points per row: never allocate it.
        if !self.blocked.contains(&true) {
            return Ok(Vec::new());
        }
        let rings = Tracer::new(self).rings();
        let components = self.components();
        let count = components.1;
        let mut outers: Vec<Vec<Polygon>> = vec![Vec::new(); count];
        let mut holes: Vec<Vec<(Point, Polygon)>> = vec![Vec::new(); count];
        for ring in rings {
            let (sx, sy) = ring.corners[0];
            let polygon = Polygon::new(ring.corners.iter().map(|&(x, y)| corner(x, y)).collect())
                .map_err(|source| GridError::Ring {
                x: sx,
                y: sy,
                source,
            })?;
            let component = components.0[ring.left_cell] as usize;
            if ring.twice_area > 0 {
                outers[component].push(polygon);
            } else {
                let (fx, fy) = (ring.right_cell % self.width, ring.right_cell / self.width);
                let centre = mid(corner(fx, fy), corner(fx + 1, fy + 1));
                holes[component].push((centre, polygon));
            }
        }
        let mut regions = Vec::with_capacity(count);
        for (outer_rings, hole_rings) in outers.into_iter().zip(holes) {
            if let [_] = outer_rings[..] {
                let holes = hole_rings.into_iter().map(|(_, h)| h).collect();
                regions.extend(
                    outer_rings
                        .into_iter()
                        .next()
                        .map(|o| Region::new(o, holes)),
                );
                continue;
            }
            let mut parts: Vec<(Polygon, Vec<Polygon>)> =
                outer_rings.into_iter().map(|o| (o, Vec::new())).collect();
            for (centre, hole) in hole_rings {
                if let Some(part) = parts
                    .iter_mut()
                    .find(|(o, _)| o.locate(centre) == Location::Inside)
                {
                    part.1.push(hole);
                }
            }
            regions.extend(parts.into_iter().map(|(o, h)| Region::new(o, h)));
        }
        Ok(regions)
    }

    /// The 4-connected components of the blocked cells: a label per cell (blocked cells
    /// only; free cells get `u32::MAX`) and their number, labelled in scan order.
    fn components(&self) -> (Vec<u32>, usize) {
        let (w, h) = (self.width, self.height);
        let mut label = vec![u32::MAX; w * h];
        let mut count = 0u32;
        let mut stack = Vec::new();
        for start in 0..w * h {
            if !self.blocked[start] || label[start] != u32::MAX {
                continue;
            }
            label[start] = count;
            stack.push(start);
            while let Some(c) = stack.pop() {
                let (x, y) = (c % w, c / w);
                let mut visit = |n: usize| {
                    if self.blocked[n] && label[n] == u32::MAX {
                        label[n] = count;
                        stack.push(n);
                    }
                };
                if x > 0 {
                    visit(c - 1);
                }
                if x + 1 < w {
                    visit(c + 1);
                }
                if y > 0 {
                    visit(c - w);
                }
                if y + 1 < h {
                    visit(c + w);
                }
            }
            count += 1;
        }
        (label, count as usize)
    }
}

fn mid(a: Point, b: Point) -> Point {
    Point::new(a.x / 2.0 + b.x / 2.0, a.y / 2.0 + b.y / 2.0)
}

/// Directions of lattice edges, as bits.
const EAST: u8 = 1;
const NORTH: u8 = 2;
const WEST: u8 = 4;
const SOUTH: u8 = 8;

/// The direction a quarter turn counter-clockwise from `d`.
fn left(d: u8) -> u8 {
    match d {
        EAST => NORTH,
        NORTH => WEST,
        WEST => SOUTH,
        _ => EAST,
    }
}

/// One simple ring of the boundary, corners only.
struct Ring {
    corners: Vec<(usize, usize)>,
    /// Twice the signed area in cell units (positive: counter-clockwise, an outer ring).
    twice_area: i64,
    /// The blocked cell on the left of the ring's first edge.
    left_cell: usize,
    /// The cell on the right of the ring's first edge (free, inside a hole; only read
    /// for holes, whose right side is always inside the grid).
    right_cell: usize,
}

/// The boundary edges of the blocked cells, directed with the blocked cell on the left.
struct Tracer<'a> {
    grid: &'a Grid,
    /// Lattice row length: width + 1.
    stride: usize,
    /// Per lattice vertex, the directions of the boundary edges leaving it.
    outs: Vec<u8>,
}

impl<'a> Tracer<'a> {
    fn new(grid: &'a Grid) -> Self {
        let (w, h) = (grid.width, grid.height);
        let stride = w + 1;
        let mut outs = vec![0u8; stride * (h + 1)];
        for y in 0..h {
            for x in 0..w {
                if !grid.blocked[y * w + x] {
                    continue;
                }
                if y == 0 || !grid.blocked[(y - 1) * w + x] {
                    outs[y * stride + x] |= EAST;
                }
                if !grid.is_blocked(x + 1, y) {
                    outs[y * stride + x + 1] |= NORTH;
                }
                if !grid.is_blocked(x, y + 1) {
                    outs[(y + 1) * stride + x + 1] |= WEST;
                }
                if x == 0 || !grid.blocked[y * w + x - 1] {
                    outs[(y + 1) * stride + x] |= SOUTH;
                }
            }
        }
        Tracer { grid, stride, outs }
    }

    fn step(&self, v: usize, d: u8) -> usize {
        match d {
            EAST => v + 1,
            NORTH => v + self.stride,
            WEST => v - 1,
            _ => v - self.stride,
        }
    }

    /// Every ring of the boundary, split into simple rings.
    fn rings(&self) -> Vec<Ring> {
        let mut used = vec![0u8; self.outs.len()];
        // Position of a vertex on the walk's stack, to split rings at repeated vertices.
        let mut on_stack = vec![u32::MAX; self.outs.len()];
        let mut stack: Vec<(usize, u8)> = Vec::new();
        let mut rings = Vec::new();
        for start in 0..self.outs.len() {
            while self.outs[start] & !used[start] != 0 {
                let remaining = self.outs[start] & !used[start];
                let first = remaining & remaining.wrapping_neg();
                let (mut v, mut d) = (start, first);
                loop {
                    used[v] |= d;
                    if on_stack[v] != u32::MAX {
                        let at = on_stack[v] as usize;
                        rings.push(self.ring(&stack[at..]));
                        for &(u, _) in &stack[at..] {
                            on_stack[u] = u32::MAX;
                        }
                        stack.truncate(at);
                    }
                    on_stack[v] = stack.len() as u32;
                    stack.push((v, d));
                    v = self.step(v, d);
                    let o = self.outs[v];
                    let next = if o.count_ones() == 2 { left(d) } else { o };
                    if (v == start && next == first) || used[v] & next != 0 || next == 0 {
                        // Closed (the last two conditions cannot happen on a boundary
                        // traced from cells; they only stop the walk).
                        break;
                    }
                    d = next;
                }
                if !stack.is_empty() {
                    rings.push(self.ring(&stack));
                }
                for &(u, _) in &stack {
                    on_stack[u] = u32::MAX;
                }
                stack.clear();
            }
        }
        rings
    }

    /// A closed walk (vertex, direction leaving it) as a ring of corners.
    fn ring(&self, walk: &[(usize, u8)]) -> Ring {
        let n = walk.len();
        let mut corners = Vec::new();
        for (i, &(v, d)) in walk.iter().enumerate() {
            let incoming = walk[(i + n - 1) % n].1;
            if incoming != d {
                corners.push((v % self.stride, v / self.stride));
            }
        }
        let m = corners.len();
        let mut twice_area = 0i64;
        for i in 0..m {
            let (x0, y0) = corners[i];
            let (x1, y1) = corners[(i + 1) % m];
            twice_area += x0 as i64 * y1 as i64 - x1 as i64 * y0 as i64;
        }
        let (v, d) = walk[0];
        let (x, y) = (v % self.stride, v / self.stride);
        let w = self.grid.width;
        let (left_cell, right) = match d {
            EAST => ((x, y), (Some(x), y.checked_sub(1))),
            NORTH => ((x.wrapping_sub(1), y), (Some(x), Some(y))),
            WEST => (
                (x.wrapping_sub(1), y.wrapping_sub(1)),
                (x.checked_sub(1), Some(y)),
            ),
            _ => ((x, y.wrapping_sub(1)), (x.checked_sub(1), y.checked_sub(1))),
        };
        let right_cell = match right {
            (Some(rx), Some(ry)) if rx < w && ry < self.grid.height => ry * w + rx,
            _ => 0,
        };
        Ring {
            corners,
            twice_area,
            left_cell: left_cell.1 * w + left_cell.0,
            right_cell,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(rows: &[&str]) -> Grid {
        let h = rows.len();
        let w = rows[0].len();
        let cells = rows
            .iter()
            .flat_map(|r| r.bytes().map(|b| b == b'#'))
            .collect();
        Grid::new(w, h, cells).unwrap()
    }

    fn corners(p: &Polygon) -> Vec<(f64, f64)> {
        p.vertices().iter().map(|v| (v.x, v.y)).collect()
    }

    #[test]
    fn one_cell_is_a_unit_square_counter_clockwise() {
        let g = grid(&["..", ".#"]);
        let r = g.trace().unwrap();
        assert_eq!(r.len(), 1);
        assert_eq!(
            corners(r[0].outer()),
            vec![(1.0, 1.0), (2.0, 1.0), (2.0, 2.0), (1.0, 2.0)]
        );
        assert!(r[0].holes().is_empty());
    }

    #[test]
    fn a_row_drops_collinear_vertices() {
        let r = grid(&["###"]).trace().unwrap();
        assert_eq!(r.len(), 1);
        assert_eq!(r[0].outer().len(), 4);
        assert_eq!(r[0].area(), 3.0);
    }

    #[test]
    fn a_ring_of_cells_has_a_hole() {
        let r = grid(&["###", "#.#", "###"]).trace().unwrap();
        assert_eq!(r.len(), 1);
        assert_eq!(r[0].holes().len(), 1);
        assert_eq!(r[0].area(), 8.0);
        assert_eq!(r[0].locate(Point::new(1.5, 1.5)), Location::Outside);
        assert_eq!(r[0].locate(Point::new(0.5, 1.5)), Location::Inside);
    }

    #[test]
    fn diagonal_cells_are_two_regions_sharing_a_corner() {
        let r = grid(&["#.", ".#"]).trace().unwrap();
        assert_eq!(r.len(), 2);
        for region in &r {
            assert_eq!(region.area(), 1.0);
            assert!(region.outer().vertices().contains(&Point::new(1.0, 1.0)));
        }
    }

    #[test]
    fn a_pocket_open_at_a_corner_is_a_hole_touching_the_outer_ring() {
        // The free cell (1, 1) meets the outside only at the corner (2, 2).
        let r = grid(&["###.", "#.##", "####"]).trace().unwrap();
        assert_eq!(r.len(), 1);
        assert_eq!(r[0].holes().len(), 1);
        assert_eq!(r[0].area(), 10.0);
        let outer = r[0].outer().vertices();
        let mut seen = outer.to_vec();
        seen.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
        seen.dedup();
        assert_eq!(seen.len(), outer.len(), "outer ring repeats a vertex");
    }

    #[test]
    fn size_is_checked() {
        assert!(matches!(
            Grid::new(2, 2, vec![true; 3]),
            Err(GridError::Size { len: 3, .. })
        ));
        assert!(Grid::new(usize::MAX, 2, vec![]).is_err());
    }

    #[test]
    fn empty_grids_trace_to_nothing() {
        assert!(Grid::new(0, 0, vec![]).unwrap().trace().unwrap().is_empty());
        assert!(grid(&["..."]).trace().unwrap().is_empty());
    }

    /// Guards the fuzzer's out-of-memory find: a PBM header of 4004000000 × 0 pixels
    /// made the tracer allocate a 4 GB lattice for a grid without cells.
    #[test]
    fn zero_height_grid_allocates_no_lattice() {
        let g = Grid::new(4_004_000_000, 0, vec![]).unwrap();
        assert!(g.trace().unwrap().is_empty());
    }
}
