//! Navigation meshes and their queries for the query benchmarks (bench `queries`, example
//! `versus`): `shared/data/real/arena.mesh` with `arena.map.scen`, and, where the
//! `polyanya` crate's sources are found (through `cargo metadata`), its meshes
//! `arena-merged.mesh` (the arena as 55 larger polygons, with the arena's scenario),
//! `aurora.mesh` (34,707 vertices) and `aurora-merged.mesh` (the same map in 19,244
//! polygons) with `aurora.scen`, and the version-3 `scene_mp_2p_01.mesh` with its
//! scenario. A mesh without a scenario gets random free point pairs from a fixed seed.
//!
//! Reads files and runs `cargo metadata`: bench fixtures only.

use std::path::{Path, PathBuf};
use std::process::Command;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rcpso_formats::{parse_mesh, parse_scen};
use rcpso_geometry::polygon::Location;
use rcpso_geometry::{Decomposition, Point, Polygon};

/// A mesh file and its scenario file, if it has one.
#[derive(Clone, Debug)]
pub struct MeshCase {
    /// A short name (the file's stem).
    pub name: String,
    /// The `.mesh` file.
    pub mesh: PathBuf,
    /// The `.scen` file whose points are the mesh's coordinates, if any.
    pub scen: Option<PathBuf>,
}

/// A mesh read: its bytes (for the `polyanya` crate), its traversable polygons as a
/// decomposition, and the queries.
pub struct LoadedMesh {
    /// The file's bytes.
    pub bytes: Vec<u8>,
    /// The traversable polygons, through [`Decomposition::from_cells`].
    pub decomposition: Decomposition,
    /// Start and goal of each query, in file order.
    pub queries: Vec<(Point, Point)>,
}

/// The `polyanya` crate's source directory, from `cargo metadata`.
pub fn polyanya_dir() -> Option<PathBuf> {
    let out = Command::new(env!("CARGO"))
        .args(["metadata", "--format-version", "1"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .ok()?;
    let text = String::from_utf8(out.stdout).ok()?;
    let at = text.find("\"name\":\"polyanya\"")?;
    let rest = &text[at..];
    let key = "\"manifest_path\":\"";
    let start = rest.find(key)? + key.len();
    let end = rest[start..].find('"')? + start;
    Path::new(&rest[start..end]).parent().map(Path::to_path_buf)
}

/// `shared/data/real`: `$RCPSO_REAL_DATA`, else beside the clone (`/work/main`) or
/// beside a worktree's parent.
pub fn real_dir() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    std::env::var_os("RCPSO_REAL_DATA")
        .map(PathBuf::from)
        .into_iter()
        .chain([
            manifest.join("../../shared/data/real"),
            manifest.join("../../../shared/data/real"),
        ])
        .find(|d| d.join("arena.mesh").is_file())
        .unwrap_or_else(|| manifest.join("../../shared/data/real"))
}

/// The meshes measured, those whose files exist: arena, arena-merged, aurora,
/// aurora-merged, scene_mp_2p_01 (all but the first from the `polyanya` crate's sources).
pub fn mesh_cases() -> Vec<MeshCase> {
    let real = real_dir();
    let case = |name: &str, mesh: PathBuf, scen: PathBuf| MeshCase {
        name: name.to_owned(),
        mesh,
        scen: Some(scen),
    };
    let arena_scen = real.join("arena.map.scen");
    let mut cases = vec![case("arena", real.join("arena.mesh"), arena_scen.clone())];
    if let Some(dir) = polyanya_dir() {
        let v2 = dir.join("meshes/v2");
        let aurora_scen = dir.join("scenarios/aurora.scen");
        cases.push(case(
            "arena-merged",
            v2.join("arena-merged.mesh"),
            arena_scen,
        ));
        cases.push(case("aurora", v2.join("aurora.mesh"), aurora_scen.clone()));
        cases.push(case(
            "aurora-merged",
            v2.join("aurora-merged.mesh"),
            aurora_scen,
        ));
        cases.push(case(
            "scene_mp_2p_01",
            dir.join("meshes/v3/scene_mp_2p_01.mesh"),
            dir.join("meshes/v3/scene_mp_2p_01.mesh.scen"),
        ));
    }
    cases
        .into_iter()
        .filter(|c| c.mesh.is_file() && c.scen.as_ref().is_none_or(|s| s.is_file()))
        .collect()
}

/// The traversable polygons of a mesh's text as a decomposition.
pub fn mesh_decomposition(text: &str) -> Decomposition {
    // tidy: allow(unwrap) a bench fixture from a known-valid input; a failure is a broken checkout
    let mesh = parse_mesh(text).expect("the mesh parses");
    let cells: Vec<Polygon> = (0..mesh.polygons().len())
        .filter(|&i| mesh.polygons()[i].traversable())
        // tidy: allow(unwrap) a bench fixture from a known-valid input; a failure is a broken checkout
        .map(|i| Polygon::new(mesh.polygon_points(i)).expect("a cell"))
        .collect();
    // tidy: allow(unwrap) a bench fixture from a known-valid input; a failure is a broken checkout
    Decomposition::from_cells(cells).expect("the cells make a decomposition")
}

/// Reads `case`: the scenario's queries, or `random` free point pairs (seed 7) when it
/// has none.
pub fn load_mesh(case: &MeshCase, random: usize) -> LoadedMesh {
    // tidy: allow(unwrap) a bench fixture from a known-valid input; a failure is a broken checkout
    let bytes = std::fs::read(&case.mesh).expect("the mesh reads");
    // tidy: allow(unwrap) a bench fixture from a known-valid input; a failure is a broken checkout
    let decomposition = mesh_decomposition(std::str::from_utf8(&bytes).expect("a text mesh"));
    let queries = match &case.scen {
        Some(scen) => {
            // tidy: allow(unwrap) a bench fixture from a known-valid input; a failure is a broken checkout
            let text = std::fs::read_to_string(scen).expect("the scenario reads");
            // tidy: allow(unwrap) a bench fixture from a known-valid input; a failure is a broken checkout
            let queries = parse_scen(&text).expect("the scenario parses");
            queries
                .iter()
                .map(|q| {
                    (
                        Point::new(q.start[0], q.start[1]),
                        Point::new(q.goal[0], q.goal[1]),
                    )
                })
                .collect()
        }
        None => random_queries(&decomposition, random, 7),
    };
    LoadedMesh {
        bytes,
        decomposition,
        queries,
    }
}

/// `n` pairs of points strictly inside cells of `d`, drawn uniformly from the cells'
/// bounding box (rejecting the others) by a ChaCha8 stream of `seed`; coordinates are
/// `f32` values, so that the `polyanya` crate (f32) gets the very same points.
pub fn random_queries(d: &Decomposition, n: usize, seed: u64) -> Vec<(Point, Point)> {
    let (mut lo, mut hi) = (
        Point::new(f64::INFINITY, f64::INFINITY),
        Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    for c in &d.cells {
        let b = c.polygon.bounds();
        lo = Point::new(lo.x.min(b.min.x), lo.y.min(b.min.y));
        hi = Point::new(hi.x.max(b.max.x), hi.y.max(b.max.y));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let boxes: Vec<_> = d.cells.iter().map(|c| c.polygon.bounds()).collect();
    let mut free = || loop {
        let x = f64::from(rng.random_range(lo.x as f32..=hi.x as f32));
        let y = f64::from(rng.random_range(lo.y as f32..=hi.y as f32));
        let p = Point::new(x, y);
        let inside = d
            .cells
            .iter()
            .zip(&boxes)
            .any(|(c, b)| b.contains(p) && c.polygon.locate(p) == Location::Inside);
        if inside {
            return p;
        }
    };
    (0..n).map(|_| (free(), free())).collect()
}
