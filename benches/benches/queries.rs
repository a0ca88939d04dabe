//! Build once, query many: [`Navigator`] on navigation meshes side by side with the
//! `polyanya` crate (Cui and Harabor's Polyanya, f32, no preprocessing) on the same
//! meshes and the same scenario queries: `shared/data/real/arena.mesh` with
//! `arena.map.scen`, and, where the `polyanya` crate's sources are found (through
//! `cargo metadata`), its `aurora.mesh` (34,707 vertices) with `aurora.scen` and its
//! version-3 `scene_mp_2p_01.mesh` with its scenario. Each sample runs the same queries
//! once (at most [`QUERIES`], spread evenly over the file, so every bucket of distances
//! is in); criterion's time divided by their count is the mean per query.
//! Preprocessing (parsing, cells, the mesh) is timed separately.
#![allow(missing_docs, clippy::expect_used, clippy::print_stderr)]

use std::path::{Path, PathBuf};
use std::process::Command;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec2;
use rcpso_formats::{parse_mesh, parse_scen};
use rcpso_geometry::{Decomposition, Point, Polygon};
use rcpso_graph::Navigator;

/// The most queries a sample runs per mesh: on aurora a pass over all 2,991 takes
/// minutes today (see the README's "Speed").
const QUERIES: usize = 200;

/// A mesh file and its scenario file.
struct Case {
    name: &'static str,
    mesh: PathBuf,
    scen: PathBuf,
}

/// The `polyanya` crate's source directory, from `cargo metadata`.
fn polyanya_dir() -> Option<PathBuf> {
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

fn cases() -> Vec<Case> {
    // Beside the clone (`/work/main`), or beside a worktree's parent; `$RCPSO_REAL_DATA`
    // first.
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let real = std::env::var_os("RCPSO_REAL_DATA")
        .map(PathBuf::from)
        .into_iter()
        .chain([
            manifest.join("../../shared/data/real"),
            manifest.join("../../../shared/data/real"),
        ])
        .find(|d| d.join("arena.mesh").is_file())
        .unwrap_or_else(|| manifest.join("../../shared/data/real"));
    let mut cases = vec![Case {
        name: "arena",
        mesh: real.join("arena.mesh"),
        scen: real.join("arena.map.scen"),
    }];
    match polyanya_dir() {
        Some(dir) => {
            cases.push(Case {
                name: "aurora",
                mesh: dir.join("meshes/v2/aurora.mesh"),
                scen: dir.join("scenarios/aurora.scen"),
            });
            cases.push(Case {
                name: "scene_mp_2p_01",
                mesh: dir.join("meshes/v3/scene_mp_2p_01.mesh"),
                scen: dir.join("meshes/v3/scene_mp_2p_01.mesh.scen"),
            });
        }
        None => eprintln!("polyanya's meshes not found (cargo metadata): arena only"),
    }
    cases
        .into_iter()
        .filter(|c| c.mesh.is_file() && c.scen.is_file())
        .collect()
}

fn bench_queries(c: &mut Criterion) {
    for case in cases() {
        let bytes = std::fs::read(&case.mesh).expect("the mesh reads");
        let text = std::str::from_utf8(&bytes).expect("a text mesh");
        let queries = parse_scen(&std::fs::read_to_string(&case.scen).expect("the scenario reads"))
            .expect("the scenario parses");
        let step = queries.len().div_ceil(QUERIES).max(1);
        let points: Vec<(Point, Point)> = queries
            .iter()
            .step_by(step)
            .map(|q| {
                (
                    Point::new(q.start[0], q.start[1]),
                    Point::new(q.goal[0], q.goal[1]),
                )
            })
            .collect();
        let mut group = c.benchmark_group(format!("queries/{}", case.name));
        group.sample_size(10);
        group.throughput(Throughput::Elements(points.len() as u64));
        group.bench_function("rcpso-preprocess", |b| {
            b.iter(|| {
                let mesh = parse_mesh(text).expect("the mesh parses");
                let cells: Vec<Polygon> = (0..mesh.polygons().len())
                    .filter(|&i| mesh.polygons()[i].traversable())
                    .map(|i| Polygon::new(mesh.polygon_points(i)).expect("a cell"))
                    .collect();
                Decomposition::from_cells(cells).expect("cells")
            })
        });
        let mesh = parse_mesh(text).expect("the mesh parses");
        let cells: Vec<Polygon> = (0..mesh.polygons().len())
            .filter(|&i| mesh.polygons()[i].traversable())
            .map(|i| Polygon::new(mesh.polygon_points(i)).expect("a cell"))
            .collect();
        let d = Decomposition::from_cells(cells).expect("cells");
        group.bench_function("rcpso-navigator-new", |b| {
            b.iter(|| Navigator::new(&d).expect("a mesh"))
        });
        let navigator = Navigator::new(&d).expect("a mesh");
        group.bench_function("rcpso", |b| {
            b.iter(|| {
                points
                    .iter()
                    .map(|&(s, g)| navigator.shortest_path(s, g).map_or(0.0, |p| p.length))
                    .sum::<f64>()
            })
        });
        let peer: polyanya::Mesh = polyanya::PolyanyaFile::from_bytes(&bytes)
            .try_into()
            .expect("polyanya reads the mesh");
        let peer_points: Vec<(Vec2, Vec2)> = points
            .iter()
            .map(|(s, g)| {
                (
                    Vec2::new(s.x as f32, s.y as f32),
                    Vec2::new(g.x as f32, g.y as f32),
                )
            })
            .collect();
        group.bench_function("polyanya", |b| {
            b.iter(|| {
                peer_points
                    .iter()
                    .map(|&(s, g)| peer.path(s, g).map_or(0.0, |p| p.length))
                    .sum::<f32>()
            })
        });
        group.finish();
    }
}

criterion_group!(benches, bench_queries);
criterion_main!(benches);
