//! Exact orientation for the invariant checks, written for the tests and independent of
//! the crate's predicates: every `f64` is an integer times a power of two, so scaled by
//! the smallest power among the inputs the determinant is an integer, computed here in a
//! small big-integer arithmetic (no rounding, no underflow, subnormals included).

use std::cmp::Ordering;

use rcpso_geometry::Point;

/// A signed big integer: sign and little-endian 64-bit limbs without trailing zeros.
#[derive(Clone, Debug)]
struct Big {
    negative: bool,
    limbs: Vec<u64>,
}

/// `(negative, mantissa, exponent)` with `x = ±mantissa · 2^exponent`.
fn split(x: f64) -> (bool, u64, i32) {
    assert!(x.is_finite(), "exact arithmetic on {x}");
    let bits = x.to_bits();
    let negative = bits >> 63 == 1;
    let exponent = ((bits >> 52) & 0x7ff) as i32;
    let fraction = bits & ((1u64 << 52) - 1);
    if exponent == 0 {
        (negative, fraction, -1074)
    } else {
        (negative, fraction | (1 << 52), exponent - 1075)
    }
}

fn trim(mut limbs: Vec<u64>) -> Vec<u64> {
    while limbs.last() == Some(&0) {
        limbs.pop();
    }
    limbs
}

fn compare(a: &[u64], b: &[u64]) -> Ordering {
    a.len()
        .cmp(&b.len())
        .then_with(|| a.iter().rev().cmp(b.iter().rev()))
}

fn add_magnitudes(a: &[u64], b: &[u64]) -> Vec<u64> {
    let mut out = Vec::with_capacity(a.len().max(b.len()) + 1);
    let mut carry = 0u128;
    for i in 0..a.len().max(b.len()) {
        let s = u128::from(*a.get(i).unwrap_or(&0)) + u128::from(*b.get(i).unwrap_or(&0)) + carry;
        out.push(s as u64);
        carry = s >> 64;
    }
    out.push(carry as u64);
    trim(out)
}

/// `a - b` for `a >= b`.
fn sub_magnitudes(a: &[u64], b: &[u64]) -> Vec<u64> {
    let mut out = Vec::with_capacity(a.len());
    let mut borrow = 0i128;
    for (i, &x) in a.iter().enumerate() {
        let mut d = i128::from(x) - i128::from(*b.get(i).unwrap_or(&0)) - borrow;
        borrow = i128::from(d < 0);
        if d < 0 {
            d += 1i128 << 64;
        }
        out.push(d as u64);
    }
    trim(out)
}

impl Big {
    /// `x · 2^(-scale)`, which must be an integer.
    fn scaled(x: f64, scale: i32) -> Big {
        let (negative, mantissa, exponent) = split(x);
        let shift = usize::try_from(exponent - scale).expect("scale is the smallest exponent");
        let mut limbs = vec![0u64; shift / 64];
        let (lo, hi) = if shift % 64 == 0 {
            (mantissa, 0)
        } else {
            (mantissa << (shift % 64), mantissa >> (64 - shift % 64))
        };
        limbs.push(lo);
        limbs.push(hi);
        Big {
            negative,
            limbs: trim(limbs),
        }
    }

    fn add(&self, other: &Big) -> Big {
        if self.negative == other.negative {
            return Big {
                negative: self.negative,
                limbs: add_magnitudes(&self.limbs, &other.limbs),
            };
        }
        match compare(&self.limbs, &other.limbs) {
            Ordering::Less => Big {
                negative: other.negative,
                limbs: sub_magnitudes(&other.limbs, &self.limbs),
            },
            _ => Big {
                negative: self.negative,
                limbs: sub_magnitudes(&self.limbs, &other.limbs),
            },
        }
    }

    fn neg(&self) -> Big {
        Big {
            negative: !self.negative,
            limbs: self.limbs.clone(),
        }
    }

    fn sub(&self, other: &Big) -> Big {
        self.add(&other.neg())
    }

    fn mul(&self, other: &Big) -> Big {
        let mut out = vec![0u64; self.limbs.len() + other.limbs.len() + 1];
        for (i, &x) in self.limbs.iter().enumerate() {
            let mut carry = 0u128;
            for (j, &y) in other.limbs.iter().enumerate() {
                let t = u128::from(x) * u128::from(y) + u128::from(out[i + j]) + carry;
                out[i + j] = t as u64;
                carry = t >> 64;
            }
            let mut k = i + other.limbs.len();
            while carry > 0 {
                let t = u128::from(out[k]) + carry;
                out[k] = t as u64;
                carry = t >> 64;
                k += 1;
            }
        }
        Big {
            negative: self.negative != other.negative,
            limbs: trim(out),
        }
    }

    fn signum(&self) -> i8 {
        match (self.limbs.is_empty(), self.negative) {
            (true, _) => 0,
            (false, true) => -1,
            (false, false) => 1,
        }
    }
}

/// The exact sign of the cross product `(b - a) × (c - a)`: 1 if `a, b, c` turn left
/// (counter-clockwise), -1 if right, 0 if collinear.
pub fn orient(a: Point, b: Point, c: Point) -> i8 {
    let coords = [a.x, a.y, b.x, b.y, c.x, c.y];
    // Fast path: a floating-point determinant far from zero has the right sign.
    let det = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    let size = coords.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if det.is_finite() && det.abs() > 1e-12 * size * size && size > 1e-100 && size < 1e100 {
        return if det > 0.0 { 1 } else { -1 };
    }
    let scale = coords.iter().map(|&x| split(x).2).min().unwrap_or(0);
    let [ax, ay, bx, by, cx, cy] = coords.map(|x| Big::scaled(x, scale));
    let left = bx.sub(&ax).mul(&cy.sub(&ay));
    let right = by.sub(&ay).mul(&cx.sub(&ax));
    left.sub(&right).signum()
}

/// Whether `p` lies on the closed segment `ab` (exactly).
pub fn on_segment(p: Point, a: Point, b: Point) -> bool {
    orient(a, b, p) == 0
        && p.x >= a.x.min(b.x)
        && p.x <= a.x.max(b.x)
        && p.y >= a.y.min(b.y)
        && p.y <= a.y.max(b.y)
}

/// Whether the closed segments `ab` and `cd` have a point in common (exactly).
pub fn segments_meet(a: Point, b: Point, c: Point, d: Point) -> bool {
    let (o1, o2) = (orient(a, b, c), orient(a, b, d));
    let (o3, o4) = (orient(c, d, a), orient(c, d, b));
    if o1 * o2 < 0 && o3 * o4 < 0 {
        return true;
    }
    on_segment(c, a, b) || on_segment(d, a, b) || on_segment(a, c, d) || on_segment(b, c, d)
}

#[test]
fn exact_orientation_sees_what_floating_point_cannot() {
    let p = |x, y| Point::new(x, y);
    assert_eq!(orient(p(0.0, 0.0), p(1.0, 0.0), p(0.0, 1.0)), 1);
    assert_eq!(orient(p(0.0, 0.0), p(0.0, 1.0), p(1.0, 0.0)), -1);
    assert_eq!(orient(p(0.0, 0.0), p(1.0, 1.0), p(3.0, 3.0)), 0);
    // Subnormal offsets: the products underflow in f64.
    let tiny = 5e-324;
    assert_eq!(orient(p(0.0, 0.0), p(tiny, 0.0), p(tiny, tiny)), 1);
    assert_eq!(orient(p(0.0, 1.0), p(tiny, 2.0), p(0.0, 3.0)), 1);
    assert_eq!(orient(p(0.0, 1.0), p(0.0, 2.0), p(0.0, 3.0)), 0);
    // Nearly collinear points with large coordinates.
    let (a, b) = (p(0.5, 0.5), p(12.0, 12.0));
    let c = p(24.0, f64::from_bits(24.0f64.to_bits() + 1));
    assert_eq!(orient(a, b, c), 1);
    assert!(segments_meet(
        p(0.0, 0.0),
        p(2.0, 2.0),
        p(0.0, 2.0),
        p(2.0, 0.0)
    ));
    assert!(!segments_meet(
        p(0.0, 0.0),
        p(1.0, 1.0),
        p(0.0, 2.0),
        p(0.9, 1.1)
    ));
}
