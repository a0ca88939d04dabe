//! Polyanya navigation meshes (`.mesh`), text format versions 2 and 3.
//!
//! The format is whitespace insensitive (numbers in order; line breaks only make it
//! readable), and this parser reads it so, naming the line of the offending number.
//!
//! - **Version 2**: `mesh`, `2`, `V P`; V vertices `x y n p₁ … pₙ` (the n polygons
//!   around the vertex, counter-clockwise, `-1` for none: outside or obstacle); P
//!   polygons `n v₁ … vₙ p₁ … pₙ` (vertex indices counter-clockwise, and pᵢ the polygon
//!   across the edge v₍ᵢ₋₁₎ → vᵢ, `-1` for none). Indices from 0. Every polygon is
//!   traversable.
//! - **Version 3**: `mesh`, `3`, `V F`; V vertices `x y`; F faces `t n v₁ … vₙ k₁ … kₙ`
//!   with `t` 1 for traversable, 0 for not, vertex ids from 1, and kᵢ for the edge
//!   v₍ᵢ₋₁₎ → vᵢ: `k > 0` the face k (from 1) can be reached across it, `k < 0` face −k
//!   lies across but cannot be crossed to, `0` no face (the mesh's edge).
//!
//! Checked: indices in range, every polygon convex and counter-clockwise (exactly, with
//! collinear vertices allowed but no spikes), and adjacency symmetric (the polygon
//! across an edge lists this one across the same edge reversed).

use std::collections::HashMap;

use rcpso_geometry::Point;
use rcpso_geometry::predicates::{Orientation, orient};

/// What lies across a polygon's edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Neighbour {
    /// Nothing: the edge is on the mesh's boundary (or, in version 2, an obstacle's).
    None,
    /// This polygon, reachable across the edge.
    Open(usize),
    /// This polygon, which cannot be crossed to (version 3's negative ids).
    Closed(usize),
}

impl Neighbour {
    /// The polygon across the edge, reachable or not.
    pub fn polygon(self) -> Option<usize> {
        match self {
            Neighbour::None => None,
            Neighbour::Open(p) | Neighbour::Closed(p) => Some(p),
        }
    }
}

/// One convex polygon of a mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshPolygon {
    vertices: Vec<usize>,
    neighbours: Vec<Neighbour>,
    traversable: bool,
}

impl MeshPolygon {
    /// Vertex indices (from 0), counter-clockwise.
    pub fn vertices(&self) -> &[usize] {
        &self.vertices
    }

    /// `neighbours()[i]` lies across the edge from `vertices()[i]` to
    /// `vertices()[(i + 1) % n]` (the file's list rotated by one to say so).
    pub fn neighbours(&self) -> &[Neighbour] {
        &self.neighbours
    }

    /// Whether the polygon is free space (always in version 2).
    pub fn traversable(&self) -> bool {
        self.traversable
    }
}

/// A parsed navigation mesh: vertices, convex counter-clockwise polygons, adjacency.
#[derive(Clone, Debug, PartialEq)]
pub struct NavMesh {
    version: u32,
    vertices: Vec<Point>,
    vertex_polygons: Vec<Vec<Option<usize>>>,
    polygons: Vec<MeshPolygon>,
}

impl NavMesh {
    /// The file's format version, 2 or 3.
    pub fn version(&self) -> u32 {
        self.version
    }

    /// The vertices.
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }

    /// Version 2's polygons around each vertex as the file lists them (`None` for -1);
    /// empty for version 3, which does not give them.
    pub fn vertex_polygons(&self) -> &[Vec<Option<usize>>] {
        &self.vertex_polygons
    }

    /// The polygons.
    pub fn polygons(&self) -> &[MeshPolygon] {
        &self.polygons
    }

    /// A polygon's corner points, counter-clockwise.
    pub fn polygon_points(&self, polygon: usize) -> Vec<Point> {
        self.polygons.get(polygon).map_or_else(Vec::new, |p| {
            p.vertices.iter().map(|&v| self.vertices[v]).collect()
        })
    }
}

/// Why a `.mesh` file was refused. Lines count from 1; polygons and vertices from 0
/// (also in version 3, whose file ids start at 1: id k is index k − 1).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MeshError {
    /// A number is missing, malformed or out of range.
    #[error("line {line}: expected {expected}, found {found}")]
    Token {
        /// The line (of the end of the file when a number is missing).
        line: usize,
        /// What the format wants there.
        expected: String,
        /// What is there.
        found: String,
    },
    /// Text follows the last polygon.
    #[error("line {line}: text after the last polygon")]
    Trailing {
        /// The line.
        line: usize,
    },
    /// A polygon's shape is wrong.
    #[error("polygon {polygon} (line {line}): {problem}")]
    Shape {
        /// The polygon.
        polygon: usize,
        /// Its line.
        line: usize,
        /// What is wrong.
        problem: ShapeProblem,
    },
    /// Two polygons disagree about what lies between them.
    #[error("polygon {polygon} (line {line}), edge {from} → {to}: {problem}")]
    Adjacency {
        /// The polygon.
        polygon: usize,
        /// Its line.
        line: usize,
        /// The edge's first vertex.
        from: usize,
        /// The edge's second vertex.
        to: usize,
        /// What is wrong.
        problem: String,
    },
}

/// What is wrong with a polygon's shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ShapeProblem {
    /// Two consecutive vertices are at the same point.
    #[error("vertices {0} and {1} are at the same point")]
    RepeatedPoint(usize, usize),
    /// The vertices go round clockwise.
    #[error("its vertices are clockwise (the format lists them counter-clockwise)")]
    Clockwise,
    /// The polygon turns right, folds back, or winds more than once.
    #[error("not convex at vertex {0}")]
    NotConvex(usize),
    /// All vertices are collinear.
    #[error("its vertices are collinear (zero area)")]
    Degenerate,
}

/// Whitespace-separated numbers with their lines.
struct Tokens<'a> {
    rest: &'a str,
    line: usize,
}

impl<'a> Tokens<'a> {
    fn next(&mut self) -> Option<(usize, &'a str)> {
        loop {
            let c = self.rest.chars().next()?;
            if !c.is_whitespace() {
                break;
            }
            if c == '\n' {
                self.line += 1;
            }
            self.rest = &self.rest[c.len_utf8()..];
        }
        let end = self
            .rest
            .find(char::is_whitespace)
            .unwrap_or(self.rest.len());
        let (token, rest) = self.rest.split_at(end);
        self.rest = rest;
        Some((self.line, token))
    }

    fn expect<T: std::str::FromStr>(
        &mut self,
        what: &dyn Fn() -> String,
    ) -> Result<(usize, T), MeshError> {
        match self.next() {
            None => Err(MeshError::Token {
                line: self.line,
                expected: what(),
                found: "the end of the file".into(),
            }),
            Some((line, t)) => t
                .parse::<T>()
                .map(|v| (line, v))
                .map_err(|_| MeshError::Token {
                    line,
                    expected: what(),
                    found: format!("{:?}", t.chars().take(40).collect::<String>()),
                }),
        }
    }
}

fn out_of_range(line: usize, expected: String, value: i64) -> MeshError {
    MeshError::Token {
        line,
        expected,
        found: value.to_string(),
    }
}

/// Parses a `.mesh` file's text (version 2 or 3).
///
/// # Errors
/// A [`MeshError`] naming the line, the polygon or the edge, and what is wrong.
///
/// # Complexity
/// O(length of the text) (expected, for the edge map).
pub fn parse_mesh(text: &str) -> Result<NavMesh, MeshError> {
    let mut t = Tokens {
        rest: text,
        line: 1,
    };
    let header = t.next();
    if header.map(|(_, h)| h) != Some("mesh") {
        return Err(MeshError::Token {
            line: header.map_or(1, |(l, _)| l),
            expected: "the header `mesh`".into(),
            found: header.map_or("the end of the file".into(), |(_, h)| format!("{h:?}")),
        });
    }
    let (line, version) = t.expect::<u32>(&|| "the version, 2 or 3".into())?;
    if !(version == 2 || version == 3) {
        return Err(out_of_range(
            line,
            "the version, 2 or 3".into(),
            version.into(),
        ));
    }
    let (_, nv) = t.expect::<usize>(&|| "the vertex count".into())?;
    let (_, np) = t.expect::<usize>(&|| "the polygon count".into())?;
    let v3 = version == 3;
    let polygon_index =
        |line: usize, k: i64, what: &dyn Fn() -> String| -> Result<Neighbour, MeshError> {
            let bad = || out_of_range(line, what(), k);
            if v3 {
                let index = usize::try_from(k.unsigned_abs()).map_err(|_| bad())?;
                match k {
                    0 => Ok(Neighbour::None),
                    _ if index > np => Err(bad()),
                    _ if k > 0 => Ok(Neighbour::Open(index - 1)),
                    _ => Ok(Neighbour::Closed(index - 1)),
                }
            } else {
                match usize::try_from(k) {
                    Ok(i) if i < np => Ok(Neighbour::Open(i)),
                    _ if k == -1 => Ok(Neighbour::None),
                    _ => Err(bad()),
                }
            }
        };
    let mut vertices = Vec::new();
    let mut vertex_polygons = Vec::new();
    for v in 0..nv {
        let mut coordinate = |axis: &str| -> Result<f64, MeshError> {
            let (line, x) = t.expect::<f64>(&|| format!("vertex {v}'s {axis} coordinate"))?;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(MeshError::Token {
                    line,
                    expected: format!("a finite {axis} coordinate for vertex {v}"),
                    found: x.to_string(),
                })
            }
        };
        let (x, y) = (coordinate("x")?, coordinate("y")?);
        vertices.push(Point::new(x, y));
        if !v3 {
            let (_, n) = t.expect::<usize>(&|| format!("vertex {v}'s polygon count"))?;
            let mut around = Vec::new();
            for _ in 0..n {
                let what = || {
                    format!(
                        "a polygon index (0 to {}, or -1) around vertex {v}",
                        np.saturating_sub(1)
                    )
                };
                let (line, k) = t.expect::<i64>(&what)?;
                around.push(polygon_index(line, k, &what)?.polygon());
            }
            vertex_polygons.push(around);
        }
    }
    let mut polygons = Vec::new();
    let mut lines = Vec::new();
    for p in 0..np {
        let traversable = if v3 {
            let (line, flag) =
                t.expect::<u8>(&|| format!("polygon {p}'s traversable flag, 0 or 1"))?;
            if flag > 1 {
                return Err(out_of_range(
                    line,
                    format!("polygon {p}'s traversable flag, 0 or 1"),
                    flag.into(),
                ));
            }
            flag == 1
        } else {
            true
        };
        let (line, n) = t.expect::<usize>(&|| format!("polygon {p}'s vertex count"))?;
        if n < 3 {
            return Err(out_of_range(
                line,
                format!("polygon {p}'s vertex count (at least 3)"),
                n as i64,
            ));
        }
        let mut corners = Vec::new();
        for _ in 0..n {
            let what = || {
                if v3 {
                    format!("a vertex id (1 to {nv}) of polygon {p}")
                } else {
                    format!(
                        "a vertex index (0 to {}) of polygon {p}",
                        nv.saturating_sub(1)
                    )
                }
            };
            let (l, k) = t.expect::<i64>(&what)?;
            let index = if v3 { k.checked_sub(1) } else { Some(k) };
            match index.and_then(|i| usize::try_from(i).ok()) {
                Some(i) if i < nv => corners.push(i),
                _ => return Err(out_of_range(l, what(), k)),
            }
        }
        let mut across = Vec::new();
        for _ in 0..n {
            let what = || {
                if v3 {
                    format!("a neighbour id (-{np} to {np}) of polygon {p}")
                } else {
                    format!(
                        "a neighbour index (0 to {}, or -1) of polygon {p}",
                        np.saturating_sub(1)
                    )
                }
            };
            let (l, k) = t.expect::<i64>(&what)?;
            across.push(polygon_index(l, k, &what)?);
        }
        // The file's p[i] is across v[i-1] → v[i]; ours is across v[i] → v[i+1].
        across.rotate_left(1);
        polygons.push(MeshPolygon {
            vertices: corners,
            neighbours: across,
            traversable,
        });
        lines.push(line);
    }
    if let Some((line, _)) = t.next() {
        return Err(MeshError::Trailing { line });
    }
    let mesh = NavMesh {
        version,
        vertices,
        vertex_polygons,
        polygons,
    };
    for (p, polygon) in mesh.polygons.iter().enumerate() {
        convex(&mesh.vertices, &polygon.vertices).map_err(|problem| MeshError::Shape {
            polygon: p,
            line: lines[p],
            problem,
        })?;
    }
    check_adjacency(&mesh, &lines)?;
    Ok(mesh)
}

/// Checks that every edge's neighbour lists the edge back.
fn check_adjacency(mesh: &NavMesh, lines: &[usize]) -> Result<(), MeshError> {
    let mut edges: HashMap<(usize, usize), (usize, Neighbour)> = HashMap::new();
    for (p, edge, neighbour) in directed_edges(mesh) {
        if edges.insert(edge, (p, neighbour)).is_some() {
            return Err(adjacency(
                p,
                lines[p],
                edge,
                "another polygon has the same edge in the same direction (they overlap)".into(),
            ));
        }
    }
    for (p, edge, neighbour) in directed_edges(mesh) {
        let Some(q) = neighbour.polygon() else {
            continue;
        };
        let problem = match edges.get(&(edge.1, edge.0)) {
            _ if q == p => "the polygon is its own neighbour".to_string(),
            None => format!(
                "polygon {q} is said to be across, but it has no edge {} → {}",
                edge.1, edge.0
            ),
            Some(&(other, _)) if other != q => {
                format!("polygon {q} is said to be across, but polygon {other} is")
            }
            Some(&(_, nb)) if nb.polygon() != Some(p) => {
                format!("polygon {q} is across, but lists {nb:?} there instead of polygon {p}")
            }
            Some(_) => continue,
        };
        return Err(adjacency(p, lines[p], edge, problem));
    }
    Ok(())
}

/// Every polygon's edges: (polygon, (from, to), what lies across).
fn directed_edges(mesh: &NavMesh) -> impl Iterator<Item = (usize, (usize, usize), Neighbour)> + '_ {
    mesh.polygons.iter().enumerate().flat_map(|(p, polygon)| {
        let v = &polygon.vertices;
        (0..v.len()).map(move |i| (p, (v[i], v[(i + 1) % v.len()]), polygon.neighbours[i]))
    })
}

fn adjacency(
    polygon: usize,
    line: usize,
    (from, to): (usize, usize),
    problem: String,
) -> MeshError {
    MeshError::Adjacency {
        polygon,
        line,
        from,
        to,
        problem,
    }
}

/// Checks exactly that the ring is convex and counter-clockwise: no right turn, no
/// spike (a collinear vertex must continue forward), at least one left turn, and the
/// edges' x direction changes sign exactly twice (so the ring winds once).
///
/// # Complexity
/// O(n).
pub(crate) fn convex(points: &[Point], ring: &[usize]) -> Result<(), ShapeProblem> {
    let n = ring.len();
    let at = |i: usize| points[ring[i % n]];
    for i in 0..n {
        if at(i) == at(i + 1) {
            return Err(ShapeProblem::RepeatedPoint(ring[i], ring[(i + 1) % n]));
        }
    }
    let (mut left, mut right, mut first_bad) = (0, 0, None);
    for i in 0..n {
        let (a, b, c) = (at(i + n - 1), at(i), at(i + 1));
        match orient(a, b, c) {
            Orientation::Left => left += 1,
            Orientation::Right => {
                right += 1;
                first_bad.get_or_insert(i);
            }
            Orientation::Collinear => {
                let same = |u: f64, v: f64| (u > 0.0) == (v > 0.0) && (u < 0.0) == (v < 0.0);
                if !(same(b.x - a.x, c.x - b.x) && same(b.y - a.y, c.y - b.y)) {
                    first_bad.get_or_insert(i);
                }
            }
        }
    }
    if left == 0 && right == 0 {
        return Err(ShapeProblem::Degenerate);
    }
    if left == 0 {
        return Err(ShapeProblem::Clockwise);
    }
    if let Some(i) = first_bad {
        return Err(ShapeProblem::NotConvex(ring[i]));
    }
    let signs: Vec<bool> = (0..n)
        .map(|i| at(i + 1).x - at(i).x)
        .filter(|&dx| dx != 0.0)
        .map(|dx| dx > 0.0)
        .collect();
    let changes = (0..signs.len())
        .filter(|&i| signs[i] != signs[(i + 1) % signs.len()])
        .count();
    if changes != 2 {
        return Err(ShapeProblem::NotConvex(ring[0]));
    }
    Ok(())
}

#[cfg(test)]
mod tests;
