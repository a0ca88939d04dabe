//! A real navigation mesh against an independent peer: [`global_shortest_path`] on
//! `shared/data/real/arena.mesh` (decomposed from its faces by
//! [`Decomposition::from_cells`]) against the `polyanya` crate's `Mesh::path` (Cui and
//! Harabor's Polyanya, a Euclidean shortest path search on navigation meshes, in f32),
//! for every query of `arena.map.scen` read as mesh coordinates (the mesh was built from
//! the grid's corners; see the data's README).
//!
//! Also checked without the peer: every path starts at start and ends at goal, and stays
//! in the mesh's traversable polygons (sampled, by a point-in-convex-polygon test written
//! here); and the two lengths the data's README quotes from polyanya's own tests.
//!
//! Skipped, with a note on stderr, where `shared/data/real` is not beside the clone (as
//! rcpso-formats' tests do).
#![allow(clippy::print_stderr)]

use std::path::PathBuf;

use glam::Vec2;
use rcpso_formats::{NavMesh, parse_mesh, parse_scen};
use rcpso_geometry::{Decomposition, Point, Polygon};
use rcpso_graph::global_shortest_path;

/// Lengths agree within this share of the length, plus this much absolute.
///
/// Polyanya works in f32 (unit roundoff u = 2⁻²⁴ ≈ 6.0e-8). The arena's vertices and the
/// queries' points are integers below 2²⁴, exact in f32, so the error is in its
/// arithmetic: each segment's length √(dx² + dy²) is within about 3u of the true one
/// relative, the sum of k segments adds k·u·L, and the search's interval ends (points
/// on edges, rounded to f32: 48 · 2⁻²⁴ ≈ 2.9e-6 apart at the arena's largest
/// coordinates) can move a turning point by an ulp where it is not a vertex. With paths
/// of at most a few dozen segments and lengths below 100: (3 + 40) u L ≈ 2.6e-6 L, plus a
/// few ulps of the coordinates ≈ 1e-5 absolute. We allow 1e-5 relative + 2e-5 absolute,
/// about four times that; a wrong corner (the smallest detour on integer corners, such as
/// √2 + 1 against √5 over the same span) changes a length by more than 1e-2.
const RELATIVE: f64 = 1e-5;
/// See [`RELATIVE`].
const ABSOLUTE: f64 = 2e-5;

/// Samples per path segment for the free-space check, ends included.
const SAMPLES: usize = 64;

/// `shared/data/real`, beside the clone (CI and `/work/main`) or a worktree's parent;
/// `$RCPSO_REAL_DATA` first. `None` (and a note) when absent.
pub(crate) fn real_dir() -> Option<PathBuf> {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let candidates = std::env::var_os("RCPSO_REAL_DATA")
        .map(PathBuf::from)
        .into_iter()
        .chain([
            manifest.join("../../../shared/data/real"),
            manifest.join("../../../../shared/data/real"),
        ]);
    let found = candidates
        .into_iter()
        .find(|d| d.join("arena.mesh").is_file());
    if found.is_none() {
        eprintln!(
            "skipped: no shared/data/real beside the clone (set RCPSO_REAL_DATA to its directory)"
        );
    }
    found
}

/// The arena: our parse and decomposition, polyanya's mesh, and the traversable
/// polygons' corners for the free-space check.
struct Arena {
    mesh: NavMesh,
    decomposition: Decomposition,
    peer: polyanya::Mesh,
    dir: PathBuf,
}

fn arena() -> Option<Arena> {
    let dir = real_dir()?;
    let bytes = std::fs::read(dir.join("arena.mesh")).unwrap();
    let mesh = parse_mesh(std::str::from_utf8(&bytes).unwrap()).unwrap();
    let cells: Vec<Polygon> = (0..mesh.polygons().len())
        .filter(|&i| mesh.polygons()[i].traversable())
        .map(|i| Polygon::new(mesh.polygon_points(i)).unwrap())
        .collect();
    let decomposition = Decomposition::from_cells(cells).unwrap();
    let peer: polyanya::Mesh = polyanya::PolyanyaFile::from_bytes(&bytes)
        .try_into()
        .unwrap();
    Some(Arena {
        mesh,
        decomposition,
        peer,
        dir,
    })
}

/// Whether `p` lies in the closed convex counter-clockwise polygon `corners` (within
/// 1e-9 of an edge: sample points on a wall are computed with rounding).
fn in_convex(corners: &[Point], p: Point) -> bool {
    let n = corners.len();
    (0..n).all(|i| {
        let (a, b) = (corners[i], corners[(i + 1) % n]);
        let cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
        cross >= -1e-9 * (b - a).norm()
    })
}

/// Whether `p` lies in a traversable polygon of `mesh`.
fn in_free_space(mesh: &NavMesh, p: Point) -> bool {
    (0..mesh.polygons().len())
        .filter(|&i| mesh.polygons()[i].traversable())
        .any(|i| in_convex(&mesh.polygon_points(i), p))
}

/// Our length for `start → goal`, with the path checked: at start and goal, and every
/// sample in the free space.
fn checked_length(a: &Arena, start: Point, goal: Point) -> f64 {
    let path = global_shortest_path(&a.decomposition, start, goal)
        .unwrap_or_else(|e| panic!("{start} -> {goal}: {e}"));
    assert_eq!(path.points.first(), Some(&start));
    assert_eq!(path.points.last(), Some(&goal));
    for w in path.points.windows(2) {
        for k in 0..=SAMPLES {
            let t = k as f64 / SAMPLES as f64;
            let p = w[0] + (w[1] - w[0]) * t;
            assert!(
                in_free_space(&a.mesh, p),
                "{start} -> {goal}: the path leaves the free space at {p} (segment {} -> {})",
                w[0],
                w[1]
            );
        }
    }
    let polyline: f64 = path.points.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
    assert!(
        (polyline - path.length).abs() <= 1e-9 * (1.0 + path.length),
        "{start} -> {goal}: length {} but the polyline is {polyline}",
        path.length
    );
    path.length
}

fn peer_length(a: &Arena, start: Point, goal: Point) -> Option<f64> {
    let v = |p: Point| Vec2::new(p.x as f32, p.y as f32);
    a.peer
        .path(v(start), v(goal))
        .map(|path| f64::from(path.length))
}

#[test]
fn every_arena_query_agrees_with_polyanya() {
    let Some(a) = arena() else { return };
    let text = std::fs::read_to_string(a.dir.join("arena.map.scen")).unwrap();
    let queries = parse_scen(&text).unwrap();
    assert_eq!(queries.len(), 160);
    let mut worst = 0.0f64;
    for q in &queries {
        let start = Point::new(q.start[0], q.start[1]);
        let goal = Point::new(q.goal[0], q.goal[1]);
        let ours = checked_length(&a, start, goal);
        let theirs = peer_length(&a, start, goal)
            .unwrap_or_else(|| panic!("line {}: polyanya finds no path", q.line));
        let gap = (ours - theirs).abs();
        assert!(
            gap <= RELATIVE * ours + ABSOLUTE,
            "line {}: {start} -> {goal}: ours {ours}, polyanya {theirs}",
            q.line
        );
        worst = worst.max(gap / (1.0 + ours));
    }
    eprintln!("arena: 160 queries agree with polyanya; worst gap / (1 + length) {worst:.2e}");
}

#[test]
fn the_readmes_two_lengths() {
    let Some(a) = arena() else { return };
    for ((s, g), expected) in [
        (((1.0, 13.0), (4.0, 12.0)), 10f64.sqrt()),
        (((1.0, 3.0), (3.0, 1.0)), 2.0 + 2f64.sqrt()),
    ] {
        let (start, goal) = (Point::new(s.0, s.1), Point::new(g.0, g.1));
        let ours = checked_length(&a, start, goal);
        // The README prints 3.16228 and 3.41421: √10 and 2 + √2 (a corner at (2, 2)).
        assert!((ours - expected).abs() < 1e-12, "{start} -> {goal}: {ours}");
        let printed = if s.1 == 13.0 { 3.16228 } else { 3.41421 };
        assert!((ours - printed).abs() < 5e-6, "{ours} against {printed}");
    }
}
