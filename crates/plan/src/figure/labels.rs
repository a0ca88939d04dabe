//! Where the link numbers go: beside each link, where no two labels' boxes meet.
//!
//! Nearly parallel links leaving one corner put their midpoints close together, so a
//! label at each midpoint piles up on its neighbours ("5 34 35"). Each label instead tries
//! candidate positions along its link, on either side, and a greedy pass keeps, link after
//! link (shortest on screen first: they have the fewest good places), the first candidate
//! that meets no label placed so far (nor a reserved box: the start and goal markers),
//! preferring among those the ones that cross no other line, leave no obstacle and stay
//! inside the map. The labels placed, the lines and the obstacles' boxes are kept in
//! R-trees, so a candidate looks only at what is near it.

use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{AABB, RTree};

/// A point on the figure, in pixels (y down).
pub(super) type Px = (f64, f64);

/// Width of one character of a link label (11 px sans-serif digits are about 6.1 px).
pub(super) const CHAR_WIDTH: f64 = 6.4;
/// Height of a label's box (11 px digits stand about 8 px tall; with a margin).
pub(super) const HEIGHT: f64 = 10.0;
/// The label's baseline lies this far below the centre of its box.
pub(super) const BASELINE_BELOW_CENTRE: f64 = 4.0;
/// Free space between a label's box and its own link.
const GAP: f64 = 3.0;
/// Where along its link a label may go, in order of preference.
const FRACTIONS: [f64; 13] = [
    0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8, 0.15, 0.85, 0.1, 0.9, 0.05, 0.95,
];
/// How far from its link a label may go, in units of the nearest distance, in order of
/// preference.
const DISTANCES: [f64; 3] = [1.0, 2.5, 4.0];

/// An axis-aligned box on the figure, in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct LabelBox {
    /// Left.
    pub x0: f64,
    /// Top.
    pub y0: f64,
    /// Right.
    pub x1: f64,
    /// Bottom.
    pub y1: f64,
}

impl LabelBox {
    /// The box of `text` centred on `centre`.
    pub(super) fn for_text(centre: Px, text: &str) -> Self {
        let half_w = CHAR_WIDTH * text.chars().count() as f64 / 2.0 + 1.0;
        let half_h = HEIGHT / 2.0;
        LabelBox {
            x0: centre.0 - half_w,
            y0: centre.1 - half_h,
            x1: centre.0 + half_w,
            y1: centre.1 + half_h,
        }
    }

    /// The box of `text` drawn centred on `x` with its baseline at `baseline`.
    #[cfg(test)]
    pub(super) fn for_anchor(x: f64, baseline: f64, text: &str) -> Self {
        Self::for_text((x, baseline - BASELINE_BELOW_CENTRE), text)
    }

    /// The centre.
    pub(super) fn centre(&self) -> Px {
        ((self.x0 + self.x1) / 2.0, (self.y0 + self.y1) / 2.0)
    }

    /// Whether the two boxes share interior points.
    pub(super) fn overlaps(&self, other: &LabelBox) -> bool {
        self.x0 < other.x1 && other.x0 < self.x1 && self.y0 < other.y1 && other.y0 < self.y1
    }

    /// The box as an R-tree envelope.
    fn envelope(&self) -> AABB<[f64; 2]> {
        AABB::from_corners([self.x0, self.y0], [self.x1, self.y1])
    }

    fn contains_box(&self, other: &LabelBox) -> bool {
        self.x0 <= other.x0 && other.x1 <= self.x1 && self.y0 <= other.y0 && other.y1 <= self.y1
    }

    /// Whether segment `a`–`b` meets the closed box (Liang and Barsky's clipping).
    fn meets(&self, a: Px, b: Px) -> bool {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
        for (p, q) in [
            (-dx, a.0 - self.x0),
            (dx, self.x1 - a.0),
            (-dy, a.1 - self.y0),
            (dy, self.y1 - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return false;
                }
            } else {
                let t = q / p;
                if p < 0.0 {
                    lo = lo.max(t);
                } else {
                    hi = hi.min(t);
                }
            }
        }
        lo <= hi
    }
}

/// What the labels should keep away from.
pub(super) struct Scene<'s> {
    /// The map's frame: labels should stay inside.
    pub frame: LabelBox,
    /// Lines labels should not cross: links, obstacle edges, paths, network edges.
    pub lines: &'s [(Px, Px)],
    /// Obstacles (closed rings): labels should not sit on them.
    pub areas: &'s [Vec<Px>],
    /// Boxes no label may meet (the start and goal markers).
    pub reserved: &'s [LabelBox],
}

/// An R-tree entry: a box and the index of what it bounds.
type Boxed = GeomWithData<Rectangle<[f64; 2]>, usize>;

/// The R-tree entry of the box with opposite corners `a` and `b`.
fn boxed(a: Px, b: Px, index: usize) -> Boxed {
    GeomWithData::new(Rectangle::from_corners([a.0, a.1], [b.0, b.1]), index)
}

/// The box of each label `texts[i]` for link `links[i]` (its ends on the figure).
///
/// # Complexity
/// O(n × c × (log(n + e) + k)) for n links, c = 78 candidates, e lines and k the labels,
/// lines and obstacle boxes met by a candidate's box (O(n + e) in the worst case: every
/// label in one place); each obstacle whose box holds a candidate's centre costs its
/// ring's size once more.
pub(super) fn place(links: &[(Px, Px)], texts: &[String], scene: &Scene<'_>) -> Vec<LabelBox> {
    let screen_length = |&(a, b): &(Px, Px)| (b.0 - a.0).hypot(b.1 - a.1);
    let mut order: Vec<usize> = (0..links.len().min(texts.len())).collect();
    order.sort_by(|&i, &j| screen_length(&links[i]).total_cmp(&screen_length(&links[j])));
    let mut placed: Vec<Option<LabelBox>> = vec![None; order.len()];
    let index = Index::new(scene);
    let mut boxes: Vec<LabelBox> = scene.reserved.to_vec();
    let mut taken: RTree<Boxed> = RTree::bulk_load(
        boxes
            .iter()
            .enumerate()
            .map(|(k, b)| boxed((b.x0, b.y0), (b.x1, b.y1), k))
            .collect(),
    );
    for i in order {
        let mut best: Option<((usize, usize), LabelBox)> = None;
        for candidate in candidates(links[i], &texts[i]) {
            // Counted only as far as they could still beat the best so far.
            let (most_hits, most_clutter) = best.map_or((usize::MAX, usize::MAX), |(s, _)| s);
            let hits = taken
                .locate_in_envelope_intersecting(&candidate.envelope())
                .filter(|t| boxes[t.data].overlaps(&candidate))
                .take(most_hits.saturating_add(1))
                .count();
            if hits > most_hits {
                continue;
            }
            let limit = if hits < most_hits {
                usize::MAX
            } else {
                most_clutter
            };
            let score = (hits, index.clutter(&candidate, scene, limit));
            if best.is_none_or(|(s, _)| score < s) {
                best = Some((score, candidate));
            }
            if score == (0, 0) {
                break;
            }
        }
        if let Some((_, b)) = best {
            taken.insert(boxed((b.x0, b.y0), (b.x1, b.y1), boxes.len()));
            boxes.push(b);
            placed[i] = Some(b);
        }
    }
    placed.into_iter().flatten().collect()
}

/// The scene's lines and obstacles' boxes in R-trees.
struct Index {
    lines: RTree<Boxed>,
    areas: RTree<Boxed>,
}

impl Index {
    fn new(scene: &Scene<'_>) -> Self {
        let lines = scene
            .lines
            .iter()
            .enumerate()
            .map(|(k, &(p, q))| boxed(p, q, k))
            .collect();
        let areas = scene
            .areas
            .iter()
            .enumerate()
            .filter(|(_, ring)| !ring.is_empty())
            .map(|(k, ring)| {
                let (mut lo, mut hi) = (ring[0], ring[0]);
                for &(x, y) in ring {
                    lo = (lo.0.min(x), lo.1.min(y));
                    hi = (hi.0.max(x), hi.1.max(y));
                }
                boxed(lo, hi, k)
            })
            .collect();
        Index {
            lines: RTree::bulk_load(lines),
            areas: RTree::bulk_load(areas),
        }
    }

    /// How much a candidate gets in the way: lines crossed, and 2 for sitting on an
    /// obstacle or reaching out of the map; counted up to `limit` + 1 at most (enough to
    /// tell it is more than `limit`).
    fn clutter(&self, b: &LabelBox, scene: &Scene<'_>, limit: usize) -> usize {
        let (x, y) = b.centre();
        let on_area = self
            .areas
            .locate_all_at_point(&[x, y])
            .any(|a| inside(&scene.areas[a.data], (x, y)));
        let fixed = 2 * usize::from(on_area) + 2 * usize::from(!scene.frame.contains_box(b));
        let crossed = self
            .lines
            .locate_in_envelope_intersecting(&b.envelope())
            .filter(|l| {
                let (p, q) = scene.lines[l.data];
                b.meets(p, q)
            })
            .take(limit.saturating_sub(fixed).saturating_add(1))
            .count();
        crossed + fixed
    }
}

/// The candidate boxes of a label for link `a`–`b`, most preferred first.
fn candidates((a, b): (Px, Px), text: &str) -> impl Iterator<Item = LabelBox> + '_ {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let length = dx.hypot(dy);
    // A point (zero length) has every direction: take the vertical.
    let (nx, ny) = if length > 0.0 {
        (-dy / length, dx / length)
    } else {
        (0.0, 1.0)
    };
    let probe = LabelBox::for_text((0.0, 0.0), text);
    // The box's extent along the normal: at this distance its corner touches the link.
    let support = nx.abs() * probe.x1 + ny.abs() * probe.y1;
    DISTANCES.iter().flat_map(move |&k| {
        FRACTIONS.iter().flat_map(move |&t| {
            [1.0, -1.0].map(move |side| {
                let d = side * (k * support + GAP);
                LabelBox::for_text((a.0 + t * dx + d * nx, a.1 + t * dy + d * ny), text)
            })
        })
    })
}

/// Whether `p` is inside the closed ring (even-odd rule).
fn inside(ring: &[Px], p: Px) -> bool {
    let mut inside = false;
    for (k, &a) in ring.iter().enumerate() {
        let b = ring[(k + 1) % ring.len()];
        if (a.1 > p.1) != (b.1 > p.1) && p.0 < a.0 + (p.1 - a.1) * (b.0 - a.0) / (b.1 - a.1) {
            inside = !inside;
        }
    }
    inside
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boxes_meet_segments_through_them_and_not_beside() {
        let b = LabelBox::for_text((10.0, 10.0), "12");
        assert!(b.meets((0.0, 10.0), (20.0, 10.0)));
        assert!(b.meets((10.0, 10.0), (10.0, 10.0)));
        assert!(b.meets((0.0, 0.0), (20.0, 20.0)));
        assert!(!b.meets((0.0, 0.0), (20.0, 0.0)));
        assert!(!b.meets((0.0, 20.0), (3.0, 40.0)));
        assert!(b.overlaps(&LabelBox::for_text((14.0, 12.0), "3")));
        assert!(!b.overlaps(&LabelBox::for_text((30.0, 10.0), "3")));
    }

    #[test]
    fn fanned_links_get_labels_apart() {
        // Ten links leaving one corner a few degrees apart, as at a vertex of the paper's
        // map: their midpoints are close, their labels must not be.
        let corner = (100.0, 100.0);
        let links: Vec<(Px, Px)> = (0..10)
            .map(|k| {
                let angle = 0.05 * k as f64;
                (
                    corner,
                    (
                        corner.0 + 120.0 * angle.cos(),
                        corner.1 - 120.0 * angle.sin(),
                    ),
                )
            })
            .collect();
        let texts: Vec<String> = (1..=10).map(|k| k.to_string()).collect();
        let scene = Scene {
            frame: LabelBox {
                x0: 0.0,
                y0: 0.0,
                x1: 400.0,
                y1: 400.0,
            },
            lines: &links,
            areas: &[],
            reserved: &[],
        };
        let boxes = place(&links, &texts, &scene);
        assert_eq!(boxes.len(), 10);
        for (i, a) in boxes.iter().enumerate() {
            for b in &boxes[i + 1..] {
                assert!(!a.overlaps(b), "{a:?} and {b:?}");
            }
        }
    }

    #[test]
    fn a_lone_link_is_labelled_beside_its_middle() {
        let link = ((0.0, 50.0), (100.0, 50.0));
        let scene = Scene {
            frame: LabelBox {
                x0: -10.0,
                y0: -10.0,
                x1: 200.0,
                y1: 200.0,
            },
            lines: &[link],
            areas: &[],
            reserved: &[],
        };
        let b = place(&[link], &["7".to_owned()], &scene)[0];
        let (x, y) = b.centre();
        assert!((x - 50.0).abs() < 1e-9);
        assert!((y - 50.0).abs() > HEIGHT / 2.0, "off the link: {y}");
    }
}
