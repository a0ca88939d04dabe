//! Shapes of the command line's output: numbers in text, documents in JSON.

use rcpso_plan::geometry::{Bounds, Decomposition, LinkKind, Point};
use serde::Serialize;

/// Coordinates in text output are rounded to within this share of the map's bounds'
/// diagonal (JSON keeps every bit).
const TEXT_RELATIVE_TOLERANCE: f64 = 1e-9;

/// Writes coordinates and lengths of one map as the shortest decimals within
/// [`TEXT_RELATIVE_TOLERANCE`] × its diagonal of the exact values: `61.5` for
/// 61.500000000063 on a map 360 wide, `37.500004` for 37.500003814697266.
pub(crate) struct Decimals {
    tolerance: f64,
}

impl Decimals {
    pub(crate) fn new(bounds: &Bounds) -> Self {
        let (w, h) = bounds.size();
        Decimals {
            tolerance: TEXT_RELATIVE_TOLERANCE * w.hypot(h),
        }
    }

    /// `x` with the fewest decimals that stay within the tolerance.
    pub(crate) fn number(&self, x: f64) -> String {
        if !x.is_finite() {
            return x.to_string();
        }
        // 17 decimals always round-trip below 10^12 (map coordinates are below).
        for decimals in 0..=17 {
            let text = format!("{x:.decimals$}");
            if text
                .parse::<f64>()
                .is_ok_and(|y| (y - x).abs() <= self.tolerance)
            {
                return if text == "-0" { "0".to_owned() } else { text };
            }
        }
        x.to_string()
    }

    /// `(x, y)`.
    pub(crate) fn point(&self, p: Point) -> String {
        format!("({}, {})", self.number(p.x), self.number(p.y))
    }
}

/// `[x, y]`.
pub(crate) type Xy = [f64; 2];

pub(crate) fn xy(p: Point) -> Xy {
    [p.x, p.y]
}

/// `rcpso maklink --json`.
#[derive(Serialize)]
pub(crate) struct DecompositionJson {
    links: Vec<LinkJson>,
    cells: Vec<Vec<Xy>>,
    obstacles: Vec<Vec<Xy>>,
}

#[derive(Serialize)]
struct LinkJson {
    from: Xy,
    to: Xy,
    kind: LinkKind,
}

impl DecompositionJson {
    pub(crate) fn new(d: &Decomposition) -> Self {
        let ring = |vs: &[Point]| vs.iter().map(|&p| xy(p)).collect();
        DecompositionJson {
            links: d
                .links
                .iter()
                .map(|l| LinkJson {
                    from: xy(l.from),
                    to: xy(l.to),
                    kind: l.kind,
                })
                .collect(),
            cells: d.cells.iter().map(|c| ring(c.polygon.vertices())).collect(),
            obstacles: d.obstacles.iter().map(|o| ring(o.vertices())).collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decimals(w: f64) -> Decimals {
        Decimals::new(&Bounds {
            min: Point::new(0.0, 0.0),
            max: Point::new(w, w),
        })
    }

    #[test]
    fn numbers_are_the_shortest_decimals_within_the_tolerance() {
        let d = decimals(360.0);
        assert_eq!(d.number(61.500000000063), "61.5");
        assert_eq!(d.number(37.500003814697266), "37.500004");
        assert_eq!(d.number(315.0), "315");
        assert_eq!(d.number(233.99999999999974), "234");
        assert_eq!(d.number(-1e-12), "0");
        assert_eq!(d.number(-2.25), "-2.25");
        assert_eq!(d.point(Point::new(0.1, 1.0 / 3.0)), "(0.1, 0.333333)");
        // A map a million times smaller keeps six more decimals.
        assert_eq!(decimals(360e-6).number(1.0 / 3.0), "0.333333333333");
    }
}
