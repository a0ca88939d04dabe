//! Build once, query many: [`Navigator`] on navigation meshes side by side with the
//! `polyanya` crate (Cui and Harabor's Polyanya, f32, no preprocessing) on the same
//! meshes and the same scenario queries ([`rcpso_benches::meshes::mesh_cases`]:
//! `shared/data/real/arena.mesh` with `arena.map.scen`, and, where the `polyanya`
//! crate's sources are found, its `arena-merged.mesh` with the same scenario,
//! `aurora.mesh` (34,707 vertices) and `aurora-merged.mesh` (the same map in larger
//! polygons) with `aurora.scen`, and its version-3 `scene_mp_2p_01.mesh` with its
//! scenario). Each sample runs the same queries once (at most [`QUERIES`], spread evenly
//! over the file, so every bucket of distances is in); criterion's time divided by their
//! count is the mean per query. Preprocessing (parsing, cells, the mesh) is timed
//! separately. The example `versus` runs the same queries alternately and gives medians.
#![allow(missing_docs, clippy::expect_used, clippy::print_stderr)]

#[path = "../common/peer.rs"]
mod peer;

use peer::{peer_mesh, peer_queries};

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rcpso_benches::meshes::{load_mesh, mesh_cases, mesh_decomposition};
use rcpso_geometry::Point;
use rcpso_graph::Navigator;

/// The most queries a sample runs per mesh.
const QUERIES: usize = 200;

fn bench_queries(c: &mut Criterion) {
    for case in mesh_cases() {
        let loaded = load_mesh(&case, QUERIES);
        let text = std::str::from_utf8(&loaded.bytes).expect("a text mesh");
        let step = loaded.queries.len().div_ceil(QUERIES).max(1);
        let points: Vec<(Point, Point)> = loaded.queries.iter().step_by(step).copied().collect();
        let mut group = c.benchmark_group(format!("queries/{}", case.name));
        group.sample_size(10);
        group.throughput(Throughput::Elements(points.len() as u64));
        group.bench_function("rcpso-preprocess", |b| b.iter(|| mesh_decomposition(text)));
        let d = &loaded.decomposition;
        group.bench_function("rcpso-navigator-new", |b| {
            b.iter(|| Navigator::new(d).expect("a mesh"))
        });
        let navigator = Navigator::new(d).expect("a mesh");
        group.bench_function("rcpso", |b| {
            b.iter(|| {
                points
                    .iter()
                    .map(|&(s, g)| navigator.shortest_path(s, g).map_or(0.0, |p| p.length))
                    .sum::<f64>()
            })
        });
        let peer = peer_mesh(&loaded.bytes);
        let peer_points = peer_queries(&points);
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
