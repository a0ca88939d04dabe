use super::*;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Polygon {
    Polygon::new(vec![p(x0, y0), p(x1, y0), p(x1, y1), p(x0, y1)]).unwrap()
}

#[test]
fn apart_obstacles_at_radius_zero_stay_bit_identical() {
    let room = rect(0.0, 0.0, 10.0, 10.0);
    let obstacles = vec![
        Polygon::new(vec![p(1.1, 1.3), p(3.7, 1.9), p(2.2, 3.3)]).unwrap(),
        rect(5.0, 5.0, 7.3, 8.9),
    ];
    let s = FreeSpace::new(&room, &obstacles, 0.0).unwrap();
    assert_eq!(s.components().len(), 1);
    assert_eq!(s.components()[0].outer(), &room);
    assert_eq!(s.components()[0].holes(), &obstacles[..]);
    let expected = 100.0 - obstacles.iter().map(Polygon::area).sum::<f64>();
    assert_eq!(s.area(), expected);
}

#[test]
fn obstacle_across_the_wall_is_cut_off() {
    let room = rect(0.0, 0.0, 10.0, 10.0);
    // Reaches 2 outside the right wall: only its inside part [8, 10] x [4, 6] counts.
    let s = FreeSpace::new(&room, &[rect(8.0, 4.0, 12.0, 6.0)], 0.0).unwrap();
    assert_eq!(s.components().len(), 1);
    assert!(
        s.components()[0].holes().is_empty(),
        "it is part of the wall now"
    );
    assert!((s.area() - 96.0).abs() < 1e-9, "{}", s.area());
    assert!(!s.contains(p(9.0, 5.0)));
    assert!(s.contains(p(9.0, 3.0)));
    assert!(s.contains(p(10.0, 3.0)), "closed");
    // Exact coordinates survive the grid here (multiples of its step).
    assert!(s.components()[0].outer().vertices().contains(&p(8.0, 4.0)));
}

#[test]
fn wall_to_wall_obstacle_splits_the_room() {
    let room = rect(0.0, 0.0, 10.0, 10.0);
    let s = FreeSpace::new(&room, &[rect(-1.0, 4.0, 11.0, 6.0)], 0.0).unwrap();
    assert_eq!(s.components().len(), 2);
    // Ordered by lowest vertex: the bottom half first.
    assert_eq!(s.component_of(p(5.0, 1.0)), Some(0));
    assert_eq!(s.component_of(p(5.0, 9.0)), Some(1));
    assert_eq!(s.component_of(p(5.0, 5.0)), None);
    assert!((s.area() - 80.0).abs() < 1e-9);
}

#[test]
fn radius_closes_a_gap() {
    let room = rect(0.0, 0.0, 10.0, 10.0);
    // A wall across the room with a gap of width 1 in the middle.
    let wall = [rect(0.0, 4.0, 4.5, 6.0), rect(5.5, 4.0, 10.0, 6.0)];
    let open = FreeSpace::new(&room, &wall, 0.3).unwrap();
    assert_eq!(open.components().len(), 1);
    let closed = FreeSpace::new(&room, &wall, 0.6).unwrap();
    assert_eq!(closed.components().len(), 2);
    // The walls shrank the free space by at least the radius.
    let b = closed.bounds();
    assert!(
        b.min.x >= 0.6 && b.min.y >= 0.6 && b.max.x <= 9.4 && b.max.y <= 9.4,
        "{b:?}"
    );
    assert!(b.min.x < 0.6 + 1e-3, "but not by much more: {b:?}");
    assert!(!closed.contains(p(0.5, 1.0)));
    assert!(closed.contains(p(0.7, 1.0)));
}

#[test]
fn obstacles_meeting_at_a_corner_give_touching_holes() {
    let room = rect(0.0, 0.0, 10.0, 10.0);
    let s = FreeSpace::new(
        &room,
        &[rect(2.0, 2.0, 4.0, 4.0), rect(4.0, 4.0, 6.0, 6.0)],
        0.0,
    )
    .unwrap();
    assert_eq!(s.components().len(), 1);
    let c = &s.components()[0];
    assert_eq!(c.holes().len(), 2, "{c:?}");
    assert!(c.holes().iter().all(|h| h.len() == 4));
    assert!((s.area() - 92.0).abs() < 1e-9);
    assert!(s.contains(p(4.0, 4.0)));
}

#[test]
fn pinched_free_space_splits_into_two_components() {
    // Two obstacles from the walls meet at one point: the room is cut in two.
    let room = rect(0.0, 0.0, 10.0, 10.0);
    let a = Polygon::new(vec![p(-1.0, 4.0), p(5.0, 4.0), p(5.0, 5.0), p(-1.0, 6.0)]).unwrap();
    let b = Polygon::new(vec![p(5.0, 5.0), p(11.0, 4.0), p(11.0, 6.0), p(6.0, 6.0)]).unwrap();
    let s = FreeSpace::new(&room, &[a, b], 0.0).unwrap();
    assert_eq!(s.components().len(), 2, "{s:?}");
}

#[test]
fn errors_name_the_problem() {
    let room = rect(0.0, 0.0, 10.0, 10.0);
    assert_eq!(
        FreeSpace::new(&room, &[], -1.0),
        Err(FreeSpaceError::InvalidRadius { radius: -1.0 })
    );
    let bowtie = Polygon::new(vec![p(1.0, 1.0), p(3.0, 3.0), p(3.0, 1.0), p(1.0, 3.0)]).unwrap();
    let e = FreeSpace::new(&room, &[rect(5.0, 5.0, 6.0, 6.0), bowtie], 0.0).unwrap_err();
    assert!(
        matches!(e, FreeSpaceError::ObstacleNotSimple { obstacle: 1, .. }),
        "{e}"
    );
    assert!(e.to_string().contains("obstacle 1"));
    assert_eq!(
        FreeSpace::new(&room, &[rect(-1.0, -1.0, 11.0, 11.0)], 0.0),
        Err(FreeSpaceError::NoFreeSpace)
    );
    assert_eq!(
        FreeSpace::new(&room, &[], 6.0),
        Err(FreeSpaceError::NoFreeSpace)
    );
}

#[test]
fn from_parts_checks() {
    let outer = rect(0.0, 0.0, 10.0, 10.0);
    let ok = FreeSpace::from_parts(vec![
        Component::new(rect(20.0, 0.0, 30.0, 10.0), vec![]),
        Component::new(outer.clone(), vec![rect(1.0, 1.0, 2.0, 2.0)]),
    ])
    .unwrap();
    assert_eq!(
        ok.components()[0].outer(),
        &outer,
        "sorted by lowest, leftmost vertex"
    );
    let e = FreeSpace::from_parts(vec![Component::new(
        outer.clone(),
        vec![rect(9.0, 1.0, 11.0, 2.0)],
    )]);
    assert!(matches!(e, Err(FreeSpaceError::RingsCross { .. })), "{e:?}");
    let e = FreeSpace::from_parts(vec![Component::new(
        outer.clone(),
        vec![rect(11.0, 1.0, 12.0, 2.0)],
    )]);
    assert_eq!(
        e,
        Err(FreeSpaceError::HoleOutside {
            component: 0,
            hole: 0
        })
    );
    let e = FreeSpace::from_parts(vec![Component::new(
        outer.clone(),
        vec![rect(1.0, 1.0, 5.0, 5.0), rect(2.0, 2.0, 3.0, 3.0)],
    )]);
    assert!(
        matches!(
            e,
            Err(FreeSpaceError::HolesNested {
                hole: 1,
                other: 0,
                ..
            })
        ),
        "{e:?}"
    );
    let e = FreeSpace::from_parts(vec![
        Component::new(outer.clone(), vec![]),
        Component::new(rect(2.0, 2.0, 3.0, 3.0), vec![]),
    ]);
    assert!(
        matches!(e, Err(FreeSpaceError::ComponentsOverlap { .. })),
        "{e:?}"
    );
    // Inside a hole is fine.
    FreeSpace::from_parts(vec![
        Component::new(outer.clone(), vec![rect(1.0, 1.0, 5.0, 5.0)]),
        Component::new(rect(2.0, 2.0, 3.0, 3.0), vec![]),
    ])
    .unwrap();
    // Sharing a piece of an edge is not.
    let e = FreeSpace::from_parts(vec![Component::new(
        outer.clone(),
        vec![rect(0.0, 1.0, 2.0, 2.0)],
    )]);
    assert!(matches!(e, Err(FreeSpaceError::RingsCross { .. })), "{e:?}");
    let collinear =
        Polygon::new(vec![p(0.0, 0.0), p(5.0, 0.0), p(10.0, 0.0), p(0.0, 10.0)]).unwrap();
    let e = FreeSpace::from_parts(vec![Component::new(collinear, vec![])]);
    assert!(
        matches!(e, Err(FreeSpaceError::CollinearVertex { vertex: 1, .. })),
        "{e:?}"
    );
}

#[test]
fn stadium_contains_the_disk_around_the_segment() {
    let (a, b) = (p(1.0, 2.0), p(4.0, -1.0));
    let s = Polygon::new(stadium(a, b, 0.5, 4)).unwrap();
    assert!(s.is_convex());
    for k in 0..64 {
        let t = k as f64 * std::f64::consts::TAU / 64.0;
        let d = Vector::new(t.cos(), t.sin()) * (0.5 * (1.0 - 1e-9));
        for c in [a, b, p(2.5, 0.5)] {
            assert_ne!(s.locate(c + d), Location::Outside);
        }
    }
    assert_eq!(
        s.locate(p(2.5, 0.5) + Vector::new(0.4, 0.4)),
        Location::Outside
    );
}
