//! Degenerate geometry as a property: vertices on, 5e-324, 1e-300, 1e-15 and 1e-9 from
//! walls and from each other, repeated points, collinear runs, pinned links through
//! corners. Every map the loader accepts decomposes with every invariant
//! ([`super::invariants`]).

use proptest::prelude::*;
use rcpso_geometry::{Bounds, MapSpec, PinnedLink, Point};

use super::exact::orient;
use super::invariants;

const VERTEX_1E15_FROM_WALL: &str = include_str!("data/vertex-1e-15-from-wall-false-refusal.toml");

/// Absolute and relative offsets that have broken something at some point.
const OFFSETS: [f64; 7] = [0.0, 5e-324, 1e-300, 1e-200, 1e-15, 1e-12, 1e-9];

/// Whether the loader accepts the spec, if what it accepts is sound.
fn accepted_and_sound(spec: &MapSpec) -> Result<bool, String> {
    invariants::accepted_and_sound(spec).map(|found| found.is_some())
}

fn spec(bounds: Bounds, obstacles: Vec<Vec<Point>>, pinned: Vec<PinnedLink>) -> MapSpec {
    let (w, h) = bounds.size();
    MapSpec {
        name: None,
        start: Point::new(bounds.min.x + 0.01 * w, bounds.max.y - 0.01 * h),
        goal: Point::new(bounds.max.x - 0.01 * w, bounds.min.y + 0.01 * h),
        robot_radius: 0.0,
        bounds,
        boundary: None,
        obstacles,
        pinned_links: pinned,
    }
}

#[test]
fn a_vertex_1e_15_right_of_a_wall_keeps_cells_tiling_the_free_space() {
    let (map, d) = invariants::sound_file(VERTEX_1E15_FROM_WALL, "vertex-1e-15.toml");
    // The start is 50 units from the only obstacle: in a cell, not on one's edge.
    let start = map.start();
    let holding = d
        .cells
        .iter()
        .filter(|c| {
            let ring = c.polygon.vertices();
            (0..ring.len()).all(|i| orient(ring[i], ring[(i + 1) % ring.len()], start) > 0)
        })
        .count();
    assert_eq!(holding, 1);
}

/// The same obstacle with its vertex 2 at each offset right of the wall `x = 0`, and
/// mirrored against the other walls.
#[test]
fn a_vertex_at_any_offset_from_any_wall_is_refused_or_decomposes() {
    let text = VERTEX_1E15_FROM_WALL;
    let base = MapSpec::from_toml_str(text, "vertex-1e-15.toml").unwrap();
    let mut accepted = 0;
    for offset in OFFSETS {
        for mirror in 0..4 {
            let flip = |p: Point| {
                let q = Point::new(if mirror & 1 == 1 { 360.0 - p.x } else { p.x }, p.y);
                if mirror & 2 == 2 {
                    Point::new(q.y, q.x)
                } else {
                    q
                }
            };
            let mut s = base.clone();
            s.obstacles[0][2].x = offset;
            s.obstacles[0] = s.obstacles[0].iter().map(|&p| flip(p)).collect();
            s.start = flip(s.start);
            s.goal = flip(s.goal);
            match accepted_and_sound(&s) {
                Ok(a) => accepted += usize::from(a),
                Err(e) => panic!("offset {offset:e}, mirror {mirror}: {e}"),
            }
        }
    }
    // At the walls x = 0 and y = 0: offset 0 is on the wall, a general free space
    // (triangulated, 2 maps); 5e-324 to 1e-200 are refused as tiny numbers; 1e-15, 1e-12
    // and 1e-9 are accepted (6 maps). At x = 360 and y = 360, 360 - 0 and 360 minus
    // 5e-324 to 1e-15 round onto the wall (general: 10 maps), and 1e-12 and 1e-9 remain
    // (4 maps). Every accepted map decomposes soundly.
    assert_eq!(accepted, 22);
}

/// What to do to a random convex obstacle.
#[derive(Clone, Copy, Debug)]
enum Change {
    /// Move its vertex extreme towards wall `w` to this offset from the wall (a share
    /// of the bounds' size if `relative`).
    ToWall(usize, usize, bool),
    /// Repeat vertex `v`.
    Repeat(usize),
    /// Put `k` points on edge `e` (at k-th fractions: collinear in decimal, not always
    /// in binary).
    Collinear(usize, usize),
    /// A small triangle with a vertex this offset (index into [`OFFSETS`]) outside the
    /// obstacle's vertex `v`.
    Neighbour(usize, usize),
    /// A pinned link from corner `c` to vertex `v`.
    PinFromCorner(usize, usize),
    /// A pinned link from the wall `w` at fraction `t` to vertex `v`.
    PinFromWall(usize, f64, usize),
}

fn change() -> impl Strategy<Value = Change> {
    prop_oneof![
        (0usize..4, 0..OFFSETS.len(), any::<bool>()).prop_map(|(w, o, r)| Change::ToWall(w, o, r)),
        any::<usize>().prop_map(Change::Repeat),
        (any::<usize>(), 1usize..4).prop_map(|(e, k)| Change::Collinear(e, k)),
        (any::<usize>(), 0..OFFSETS.len()).prop_map(|(v, o)| Change::Neighbour(v, o)),
        (0usize..4, any::<usize>()).prop_map(|(c, v)| Change::PinFromCorner(c, v)),
        (0usize..4, 0.0f64..1.0, any::<usize>()).prop_map(|(w, t, v)| Change::PinFromWall(w, t, v)),
    ]
}

fn corner(b: &Bounds, c: usize) -> Point {
    b.corners()[c % 4]
}

fn on_wall(b: &Bounds, w: usize, t: f64) -> Point {
    let (lo, hi) = (b.min, b.max);
    let along = |a: f64, z: f64| a + (z - a) * t;
    match w % 4 {
        0 => Point::new(along(lo.x, hi.x), lo.y),
        1 => Point::new(hi.x, along(lo.y, hi.y)),
        2 => Point::new(along(lo.x, hi.x), hi.y),
        _ => Point::new(lo.x, along(lo.y, hi.y)),
    }
}

/// A map from a convex obstacle (angles and radius around the centre) and changes.
fn degenerate_map(
    bounds: Bounds,
    centre: (f64, f64),
    radius: f64,
    angles: &[f64],
    changes: &[Change],
) -> MapSpec {
    let (w, h) = bounds.size();
    let size = w.max(h);
    let c = Point::new(bounds.min.x + centre.0 * w, bounds.min.y + centre.1 * h);
    let mut ring: Vec<Point> = angles
        .iter()
        .map(|&a| c + nalgebra::Vector2::new(a.cos(), a.sin()) * radius * size)
        .collect();
    let mut obstacles = Vec::new();
    let mut pinned = Vec::new();
    for &ch in changes {
        let n = ring.len();
        match ch {
            Change::ToWall(wall, o, relative) => {
                let offset = if relative {
                    OFFSETS[o] * size
                } else {
                    OFFSETS[o]
                };
                let key = |p: &Point| match wall {
                    0 => p.y,
                    1 => -p.x,
                    2 => -p.y,
                    _ => p.x,
                };
                let i = (0..n)
                    .min_by(|&i, &j| key(&ring[i]).total_cmp(&key(&ring[j])))
                    .unwrap_or(0);
                match wall {
                    0 => ring[i].y = bounds.min.y + offset,
                    1 => ring[i].x = bounds.max.x - offset,
                    2 => ring[i].y = bounds.max.y - offset,
                    _ => ring[i].x = bounds.min.x + offset,
                }
            }
            Change::Repeat(v) => {
                let p = ring[v % n];
                ring.insert(v % n, p);
            }
            Change::Collinear(e, k) => {
                let (a, b) = (ring[e % n], ring[(e + 1) % n]);
                for j in (1..=k).rev() {
                    let t = j as f64 / (k + 1) as f64;
                    ring.insert(e % n + 1, a + (b - a) * t);
                }
            }
            Change::Neighbour(v, o) => {
                let p = ring[v % n];
                let out = (p - c).normalize();
                let q = p + out * OFFSETS[o];
                let side = nalgebra::Vector2::new(-out.y, out.x) * 0.05 * size;
                obstacles.push(vec![
                    q,
                    q + out * 0.05 * size + side,
                    q + out * 0.05 * size - side,
                ]);
            }
            Change::PinFromCorner(k, v) => pinned.push(PinnedLink {
                from: corner(&bounds, k),
                to: ring[v % n],
            }),
            Change::PinFromWall(wall, t, v) => pinned.push(PinnedLink {
                from: on_wall(&bounds, wall, t),
                to: ring[v % n],
            }),
        }
    }
    obstacles.insert(0, ring);
    spec(bounds, obstacles, pinned)
}

fn bounds() -> impl Strategy<Value = Bounds> {
    prop_oneof![
        Just(Bounds {
            min: Point::new(0.0, 0.0),
            max: Point::new(360.0, 360.0)
        }),
        Just(Bounds {
            min: Point::new(0.0, 0.0),
            max: Point::new(1.0, 1.0)
        }),
        Just(Bounds {
            min: Point::new(-1e6, -1e6),
            max: Point::new(1e6, 1e6)
        }),
        Just(Bounds {
            min: Point::new(-1.0, 0.0),
            max: Point::new(3.0, 2.0)
        }),
    ]
}

/// Two triangles meeting the origin: one with a vertex at it, one with a vertex at
/// `(dx, dy)`, on either side.
#[test]
fn triangles_5e_324_to_1e_9_apart_near_the_origin_are_refused_or_decompose() {
    let b = Bounds {
        min: Point::new(-4.0, -4.0),
        max: Point::new(4.0, 4.0),
    };
    let p = Point::new;
    for dx in OFFSETS {
        for dy in [0.0, 5e-324, 1e-300, 1e-9] {
            let left = vec![p(0.0, 0.0), p(-2.0, 1.0), p(-2.0, -1.0)];
            let right = vec![p(dx, dy), p(2.0, -1.0), p(2.0, 1.0)];
            let s = spec(b, vec![left, right], Vec::new());
            if let Err(e) = accepted_and_sound(&s) {
                panic!("dx {dx:e}, dy {dy:e}: {e}");
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn accepted_degenerate_maps_decompose(
        bounds in bounds(),
        centre in (0.3f64..0.7, 0.3f64..0.7),
        radius in 0.05f64..0.25,
        mut angles in prop::collection::vec(0.0f64..std::f64::consts::TAU, 3..9),
        changes in prop::collection::vec(change(), 1..5),
    ) {
        angles.sort_by(f64::total_cmp);
        let spec = degenerate_map(bounds, centre, radius, &angles, &changes);
        if let Err(e) = accepted_and_sound(&spec) {
            return Err(TestCaseError::fail(e));
        }
    }
}

/// A free pocket enclosed by three overlapping triangles touches their union at a
/// point, where a link of the free space round them starts: sound, pocket included.
#[test]
fn a_free_pocket_touching_its_obstacle_at_a_point_decomposes() {
    let text = include_str!("data/pocket-touching-its-obstacle.toml");
    let (map, d) = invariants::sound_file(text, "pocket-touching-its-obstacle.toml");
    assert!(!map.is_rectangular());
    // The pocket is a free component of its own, sharing the point with the obstacle.
    let pinch = Point::new(312.8760901233237, 148.80580027062564);
    assert_eq!(d.boundary.len(), 2);
    assert!(d.boundary.iter().any(|r| r.vertices().contains(&pinch)));
    assert!(d.links.iter().any(|l| l.from == pinch || l.to == pinch));
}
