//! Pinned links from wall corners and from walls at an angle: every map the loader
//! accepts decomposes, with every invariant ([`super::invariants`]).

use proptest::prelude::*;
use rcpso_geometry::generate::{GenerateOptions, generate};
use rcpso_geometry::{LinkEnd, LinkKind, MapSpec, PinnedLink, Point};

use super::invariants;

const PINNED_CORNER_EXIT1: &str = include_str!("data/pinned-corner-exit1.toml");

/// Where a random pinned link starts on the walls.
#[derive(Clone, Copy, Debug)]
enum WallStart {
    /// Corner `0..4` of the bounds.
    Corner(usize),
    /// Wall `0..4` (bottom, right, top, left) at this fraction of its length.
    Along(usize, f64),
}

fn wall_point(size: f64, start: WallStart) -> Point {
    match start {
        WallStart::Corner(c) => [
            Point::new(0.0, 0.0),
            Point::new(size, 0.0),
            Point::new(size, size),
            Point::new(0.0, size),
        ][c % 4],
        WallStart::Along(w, t) => {
            let s = t * size;
            [
                Point::new(s, 0.0),
                Point::new(size, s),
                Point::new(s, size),
                Point::new(0.0, s),
            ][w % 4]
        }
    }
}

fn wall_start() -> impl Strategy<Value = WallStart> {
    prop_oneof![
        (0usize..4).prop_map(WallStart::Corner),
        (0usize..4, 0.0f64..1.0).prop_map(|(w, t)| WallStart::Along(w, t)),
    ]
}

/// A generated map with pinned links from the walls to obstacle vertices (chosen by
/// index, modulo the vertex count).
fn with_wall_links(obstacles: usize, seed: u64, links: &[(WallStart, usize)]) -> MapSpec {
    let options = GenerateOptions {
        obstacles,
        seed,
        ..GenerateOptions::default()
    };
    let mut spec = generate(&options).unwrap();
    let vertices: Vec<Point> = spec.obstacles.iter().flatten().copied().collect();
    spec.pinned_links = links
        .iter()
        .map(|&(start, v)| PinnedLink {
            from: wall_point(options.size, start),
            to: vertices[v % vertices.len()],
        })
        .collect();
    spec
}

/// Whether the loader accepts the spec, if what it accepts is sound.
fn accepted_and_sound(spec: &MapSpec) -> Result<bool, String> {
    invariants::accepted_and_sound(spec).map(|found| found.is_some())
}

#[test]
fn a_pinned_link_from_a_corner_passing_close_by_a_vertex_decomposes() {
    let (_, d) = invariants::sound_file(PINNED_CORNER_EXIT1, "pinned-corner-exit1.toml");
    // Vertex 0 (21.1, 213.78) lies 0.08 beside the pinned link from the corner (0, 0):
    // what it sees past the link is the corner itself, and a link to it splits the
    // vertex's angle.
    let corner_link = d.links.iter().find(|l| {
        l.ends[0]
            == (LinkEnd::Vertex {
                obstacle: 0,
                vertex: 0,
            })
            && l.to == Point::new(0.0, 0.0)
    });
    assert!(
        corner_link.is_some_and(|l| l.kind == LinkKind::Wall),
        "{:?}",
        d.links
    );
    assert_eq!(d.links[0].kind, LinkKind::Pinned);
}

#[test]
fn random_maps_with_wall_pinned_links_decompose() {
    // The experiment: generated maps with a pinned link from a corner or from
    // a wall at an angle; 76 of 188 accepted ones could not be decomposed before.
    let mut accepted = 0;
    for seed in 0..160u64 {
        let start = if seed % 2 == 0 {
            WallStart::Corner((seed / 2) as usize)
        } else {
            WallStart::Along((seed / 2) as usize, (seed as f64 * 0.618_034) % 1.0)
        };
        let spec = with_wall_links(8, seed, &[(start, (seed * 7) as usize)]);
        match accepted_and_sound(&spec) {
            Ok(true) => accepted += 1,
            Ok(false) => {}
            Err(e) => panic!("seed {seed}: {e}"),
        }
    }
    assert!(accepted >= 60, "only {accepted} of 160 maps were accepted");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn accepted_maps_with_wall_pinned_links_decompose(
        obstacles in 1usize..16,
        seed in any::<u64>(),
        links in prop::collection::vec((wall_start(), any::<usize>()), 1..4),
    ) {
        let spec = with_wall_links(obstacles, seed, &links);
        if let Err(e) = accepted_and_sound(&spec) {
            return Err(TestCaseError::fail(e));
        }
    }
}
