//! Property tests on random maps (convex and concave obstacles).

use proptest::prelude::*;
use rcpso_graph::{dijkstra_path, exact_corridor, global_shortest_path};

use crate::common::{brute_force_shortest, collision_free, nearly_collision_free, random};

proptest! {
    /// global <= exact on the Dijkstra corridor <= Dijkstra midpoint length; every path
    /// is collision-free from start to goal; the global corridor's exact optimum is the
    /// global path.
    #[test]
    fn lengths_are_ordered_and_paths_free(
        obstacles in 0usize..30,
        seed in any::<u64>(),
        concave in prop_oneof![Just(0.0), Just(0.5), Just(1.0)],
    ) {
        let (map, dec) = random(obstacles, seed, concave);
        let dijkstra = dijkstra_path(&dec, map.start(), map.goal()).unwrap();
        let exact = exact_corridor(&dijkstra.corridor).unwrap();
        let global = global_shortest_path(&dec, map.start(), map.goal()).unwrap();
        let tol = 1e-9 * (1.0 + dijkstra.length);
        prop_assert!(global.length <= exact.length + tol, "global {} > exact {}", global.length, exact.length);
        prop_assert!(exact.length <= dijkstra.length + tol, "exact {} > dijkstra {}", exact.length, dijkstra.length);
        prop_assert!(nearly_collision_free(&dijkstra.points, &map, 1e-9));
        prop_assert!(nearly_collision_free(&exact.points, &map, 1e-9));
        prop_assert!(collision_free(&global.points, &map), "global path {:?}", global.points);
        let through = exact_corridor(&global.corridor).unwrap();
        prop_assert!((through.length - global.length).abs() <= tol,
            "global {} but its corridor gives {}", global.length, through.length);
        prop_assert_eq!(global.corridor.dimension(), global.links.len());
        prop_assert_eq!(dijkstra.corridor.dimension(), dijkstra.links.len());
    }

    /// On small maps the global length equals a brute-force visibility graph's.
    #[test]
    fn global_equals_brute_force(
        obstacles in 0usize..10,
        seed in any::<u64>(),
        concave in prop_oneof![Just(0.0), Just(0.5), Just(1.0)],
    ) {
        let (map, dec) = random(obstacles, seed, concave);
        let global = global_shortest_path(&dec, map.start(), map.goal()).unwrap();
        let brute = brute_force_shortest(&map).unwrap();
        prop_assert!((global.length - brute).abs() <= 1e-9 * (1.0 + brute),
            "global {} brute force {}", global.length, brute);
    }
}

/// The brute-force comparison on larger maps (slow in debug: run with
/// `cargo test -p rcpso-graph --release -- --ignored`).
#[test]
#[ignore = "slow: brute force is cubic"]
fn global_equals_brute_force_on_larger_maps() {
    for seed in 0..20u64 {
        for obstacles in [40, 80] {
            let (map, dec) = random(obstacles, seed, 0.5);
            let global = global_shortest_path(&dec, map.start(), map.goal()).unwrap();
            let brute = brute_force_shortest(&map).unwrap();
            assert!(
                (global.length - brute).abs() <= 1e-9 * (1.0 + brute),
                "{obstacles} obstacles, seed {seed}: global {} brute force {brute}",
                global.length
            );
            assert!(collision_free(&global.points, &map));
        }
    }
}
