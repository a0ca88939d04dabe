//! Polygon union through `i_overlay`, cleaned up into one simple ring.
//!
//! `i_overlay` works on a fixed-point grid: coordinates are mapped to `i32` with a
//! power-of-two scale chosen from the bounding box of the input (about 2⁻²⁸ of its
//! half-size; [`grid_step`] gives it), so every output vertex lies within one grid step
//! of the exact union's boundary. Callers that need containment grow their input by a
//! margin of a few grid steps ([`snap_margin`]). Because the scale is a power of two and
//! integer coordinates are small, converting the grid back to `f64` is exact up to the
//! offset's rounding, far below a grid step; the output is checked again with the exact
//! predicates anyway.

use std::collections::HashMap;

use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay::ShapeType;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::overlay::FloatOverlay;
use i_overlay::i_float::adapter::FloatPointAdapter;
use i_overlay::i_float::float::rect::FloatRect;

use super::ring::{clean_ring, find_self_intersection};
use crate::Point;
use crate::polygon::{Bounds, signed_area};

/// Why a union failed. The callers turn it into their own errors.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub(crate) enum UnionError {
    /// The union is empty or falls apart into several pieces.
    #[error("the union has {0} separate pieces, expected one")]
    Pieces(usize),
    /// The cleaned outer ring is not simple.
    #[error("the union's boundary is not simple")]
    NotSimple,
    /// Coordinates out of the range the boolean library accepts.
    #[error("coordinates out of range for the polygon boolean library")]
    Range,
}

/// The union of some rings: its outer boundary and the holes in it (free space
/// enclosed by it), each counter-clockwise.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Union {
    /// The outer boundary: simple, counter-clockwise, no repeated or collinear
    /// consecutive vertices.
    pub(crate) outer: Vec<Point>,
    /// The holes, counter-clockwise (as polygons of their own).
    pub(crate) holes: Vec<Vec<Point>>,
}

/// The bounding box of some rings.
pub(crate) fn rings_bounds<'a>(rings: impl IntoIterator<Item = &'a [Point]>) -> Option<Bounds> {
    let mut min = Point::new(f64::INFINITY, f64::INFINITY);
    let mut max = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    let mut any = false;
    for ring in rings {
        for v in ring {
            any = true;
            min.x = min.x.min(v.x);
            min.y = min.y.min(v.y);
            max.x = max.x.max(v.x);
            max.y = max.y.max(v.y);
        }
    }
    any.then_some(Bounds { min, max })
}

fn adapter_for(b: &Bounds) -> Result<FloatPointAdapter<[f64; 2], i32>, UnionError> {
    let rect = FloatRect::new(b.min.x, b.max.x, b.min.y, b.max.y).map_err(|_| UnionError::Range)?;
    rect.validate().map_err(|_| UnionError::Range)?;
    Ok(FloatPointAdapter::new_conservative(rect))
}

/// The grid step `i_overlay` uses for input inside `b`.
pub(crate) fn grid_step(b: &Bounds) -> f64 {
    adapter_for(b).map(|a| a.inv_scale()).unwrap_or(0.0)
}

/// A safe containment margin for a union of rings inside `b`: 64 grid steps. The
/// library snaps intersections to grid points and, while it keeps finding new ones,
/// widens its snapping radius (by √2 per round, from one step); 64 steps leave room for
/// a dozen rounds.
pub(crate) fn snap_margin(b: &Bounds) -> f64 {
    64.0 * grid_step(b)
}

/// The union of counter-clockwise rings (non-zero fill), as one simple ring with its
/// holes. `bridge`, when given, is the half-size of the small squares laid over pinch
/// points (where the union's boundary touches itself) before the union is taken
/// again; without it a pinch is an error.
pub(crate) fn union(rings: &[Vec<Point>], bridge: Option<f64>) -> Result<Union, UnionError> {
    let mut rings: Vec<Vec<Point>> = rings.to_vec();
    for _attempt in 0..4 {
        let Some(b) = rings_bounds(rings.iter().map(Vec::as_slice)) else {
            return Err(UnionError::Pieces(0));
        };
        // Leave room for bridges and rounding.
        let pad = bridge.unwrap_or(0.0) * 2.0 + (b.max.x - b.min.x).max(b.max.y - b.min.y) * 1e-6;
        let padded = Bounds {
            min: Point::new(b.min.x - pad, b.min.y - pad),
            max: Point::new(b.max.x + pad, b.max.y + pad),
        };
        let adapter = adapter_for(&padded)?;
        let capacity = rings.iter().map(Vec::len).sum();
        let mut overlay = FloatOverlay::<[f64; 2], i32>::with_adapter(adapter, capacity);
        for ring in &rings {
            let contour: Vec<[f64; 2]> = ring.iter().map(|p| [p.x, p.y]).collect();
            overlay = overlay.unsafe_add_contour(&contour, ShapeType::Subject);
        }
        let shapes = overlay.overlay(OverlayRule::Subject, FillRule::NonZero);
        let shapes: Vec<Vec<Vec<Point>>> = shapes
            .into_iter()
            .map(|shape| {
                shape
                    .into_iter()
                    .map(|c| {
                        c.into_iter()
                            .map(|[x, y]| Point::new(x, y))
                            .collect::<Vec<_>>()
                    })
                    .filter(|c: &Vec<Point>| c.len() >= 3)
                    .collect::<Vec<_>>()
            })
            .filter(|s: &Vec<Vec<Point>>| !s.is_empty())
            .collect();
        let pinches = pinch_points(&shapes);
        if shapes.len() == 1 && pinches.is_empty() {
            let mut contours = shapes.into_iter().flatten();
            let outer = contours.next().ok_or(UnionError::Pieces(0))?;
            let outer = tidy(&outer).ok_or(UnionError::NotSimple)?;
            let holes = contours.filter_map(|h| tidy(&h)).collect();
            return Ok(Union { outer, holes });
        }
        match bridge {
            Some(s) if !pinches.is_empty() => {
                for q in pinches {
                    rings.push(super::merge::square(q, s));
                }
            }
            _ if shapes.len() != 1 => return Err(UnionError::Pieces(shapes.len())),
            _ => return Err(UnionError::NotSimple),
        }
    }
    Err(UnionError::NotSimple)
}

/// Vertices that occur more than once among the outer contours of the shapes (where
/// the union touches itself or two pieces touch).
fn pinch_points(shapes: &[Vec<Vec<Point>>]) -> Vec<Point> {
    let mut seen: HashMap<(u64, u64), usize> = HashMap::new();
    for shape in shapes {
        if let Some(outer) = shape.first() {
            for p in outer {
                *seen.entry((p.x.to_bits(), p.y.to_bits())).or_default() += 1;
            }
        }
    }
    let mut out: Vec<Point> = seen
        .into_iter()
        .filter(|&(_, n)| n > 1)
        .map(|((x, y), _)| Point::new(f64::from_bits(x), f64::from_bits(y)))
        .collect();
    out.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    out
}

/// A ring made counter-clockwise, cleaned of repeated and collinear vertices and
/// checked simple; `None` when that fails.
fn tidy(ring: &[Point]) -> Option<Vec<Point>> {
    let cleaned = clean_ring(ring);
    let mut out: Vec<Point> = cleaned.kept.iter().map(|&i| ring[i]).collect();
    if out.len() < 3 {
        return None;
    }
    if signed_area(&out) < 0.0 {
        out.reverse();
    }
    if find_self_intersection(&out).is_some() {
        return None;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sq(x: f64, y: f64, s: f64) -> Vec<Point> {
        vec![
            Point::new(x, y),
            Point::new(x + s, y),
            Point::new(x + s, y + s),
            Point::new(x, y + s),
        ]
    }

    #[test]
    fn union_of_overlapping_squares() {
        let u = union(&[sq(0.0, 0.0, 2.0), sq(1.0, 1.0, 2.0)], None).unwrap();
        assert_eq!(u.outer.len(), 8);
        assert!(u.holes.is_empty());
        assert!((signed_area(&u.outer) - 7.0).abs() < 1e-9);
    }

    #[test]
    fn corner_touch_is_bridged() {
        assert!(union(&[sq(0.0, 0.0, 1.0), sq(1.0, 1.0, 1.0)], None).is_err());
        let u = union(&[sq(0.0, 0.0, 1.0), sq(1.0, 1.0, 1.0)], Some(1e-3)).unwrap();
        assert!(signed_area(&u.outer) > 2.0);
        assert!(signed_area(&u.outer) < 2.0 + 1e-5);
    }

    #[test]
    fn ring_with_hole() {
        let rings = vec![sq(0.0, 0.0, 3.0)[..].to_vec(), sq(0.0, 0.0, 1.0)];
        let u = union(&rings, None).unwrap();
        assert_eq!(u.outer.len(), 4);
        // A frame: four bars around a hole.
        let frame = vec![
            vec![
                Point::new(0.0, 0.0),
                Point::new(3.0, 0.0),
                Point::new(3.0, 1.0),
                Point::new(0.0, 1.0),
            ],
            vec![
                Point::new(0.0, 2.0),
                Point::new(3.0, 2.0),
                Point::new(3.0, 3.0),
                Point::new(0.0, 3.0),
            ],
            vec![
                Point::new(0.0, 0.0),
                Point::new(1.0, 0.0),
                Point::new(1.0, 3.0),
                Point::new(0.0, 3.0),
            ],
            vec![
                Point::new(2.0, 0.0),
                Point::new(3.0, 0.0),
                Point::new(3.0, 3.0),
                Point::new(2.0, 3.0),
            ],
        ];
        let u = union(&frame, None).unwrap();
        assert_eq!(u.outer.len(), 4);
        assert_eq!(u.holes.len(), 1);
        assert!((signed_area(&u.holes[0]) - 1.0).abs() < 1e-9);
    }
}
