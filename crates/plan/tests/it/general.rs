//! The whole pipeline on generated general maps: a star-shaped `[boundary]` with
//! rectangles and triangles that touch and cross it and each other, radius 0 or not,
//! through [`super::invariants::check_pipeline`] (loader, triangulation, every optimizer
//! in both corridors, the global optimum; paths sampled inside the free space).

use proptest::prelude::*;

use super::invariants::{Outcome, check_pipeline};

fn xy(x: f64, y: f64) -> String {
    format!("[{x}, {y}]")
}

/// A map text: boundary vertices at increasing angles round (50, 50), obstacles on
/// integer coordinates, start and goal drawn near the centre.
fn map_text(
    radii: &[(f64, f64)],
    obstacles: &[(i32, i32, i32, i32, bool)],
    start: (f64, f64),
    goal: (f64, f64),
    robot_radius: f64,
) -> String {
    let n = radii.len() as f64;
    let ring: Vec<String> = radii
        .iter()
        .enumerate()
        .map(|(i, &(jitter, r))| {
            let t = (i as f64 + jitter) / n * std::f64::consts::TAU;
            xy(
                ((50.0 + r * t.cos()) * 100.0).round() / 100.0,
                ((50.0 + r * t.sin()) * 100.0).round() / 100.0,
            )
        })
        .collect();
    let mut text = format!(
        "start = {}\ngoal = {}\nrobot_radius = {robot_radius}\n\n[boundary]\nvertices = [{}]\n",
        xy(start.0, start.1),
        xy(goal.0, goal.1),
        ring.join(", ")
    );
    for &(x, y, w, h, triangle) in obstacles {
        let (x0, y0, x1, y1) = (x, y, x + w, y + h);
        let vs = if triangle {
            format!("[[{x0}, {y0}], [{x1}, {y0}], [{x0}, {y1}]]")
        } else {
            format!("[[{x0}, {y0}], [{x1}, {y0}], [{x1}, {y1}], [{x0}, {y1}]]")
        };
        text.push_str(&format!("\n[[obstacle]]\nvertices = {vs}\n"));
    }
    text
}

fn case() -> impl Strategy<Value = String> {
    (
        prop::collection::vec((0.2f64..0.8, 20.0f64..48.0), 3..10),
        prop::collection::vec(
            (0i32..100, 0i32..100, 1i32..25, 1i32..25, any::<bool>()),
            0..10,
        ),
        // Within 20 of the centre (inside every boundary), left and right of it.
        (36.0f64..44.0, 36.0f64..64.0),
        (56.0f64..64.0, 36.0f64..64.0),
        prop_oneof![Just(0.0), 0.1f64..2.0],
    )
        .prop_map(|(radii, obstacles, s, g, r)| map_text(&radii, &obstacles, s, g, r))
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(256),
        ..ProptestConfig::default()
    })]

    #[test]
    fn general_maps_plan_soundly_or_are_refused(text in case()) {
        if let Err(e) = check_pipeline(&text) {
            prop_assert!(false, "pipeline: {e}\n{text}");
        }
    }
}

#[test]
fn a_good_share_of_the_general_maps_plans() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let strategy = case();
    let planned = (0..200)
        .filter(|_| {
            let text = strategy.new_tree(&mut runner).unwrap().current();
            matches!(check_pipeline(&text), Ok(Outcome::Planned(_)))
        })
        .count();
    // 162 of 200 plan today; a start or goal in an obstacle is refused.
    assert!(planned >= 120, "{planned} of 200 planned");
}
