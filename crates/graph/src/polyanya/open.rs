//! Polyanya's open-list entries, packed into integers (a standard `BinaryHeap` holds
//! them: a four-ary heap measured slower).

/// What an open-list entry is, in the order ties pop.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(super) enum Kind {
    /// The goal, seen from the node of that index.
    Goal,
    /// A root at a bend whose views are still to be made, by root index.
    Bend,
    /// A node, by index.
    Node,
}

/// An open-list entry: smallest `f` first, then the goal, a bend, a node, then the
/// oldest; packed into one integer whose largest value is that first (`BinaryHeap` is a
/// max-heap), so that a comparison is one integer comparison.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(super) struct Open(u128);

impl Open {
    /// The entry for `key` at `f` (the order of [`f64::total_cmp`], then of the key).
    pub(super) fn new(f: f64, (kind, index): (Kind, u32)) -> Self {
        let bits = f.to_bits();
        // Monotone in `total_cmp`: negative values flipped, positive ones above them.
        let order = if bits >> 63 == 1 {
            !bits
        } else {
            bits | 1 << 63
        };
        let key = (kind as u64) << 32 | u64::from(index);
        Open(!(u128::from(order) << 64 | u128::from(key)))
    }

    /// The entry's key.
    pub(super) fn key(self) -> (Kind, u32) {
        let key = !self.0 as u64;
        let kind = match key >> 32 {
            0 => Kind::Goal,
            1 => Kind::Bend,
            _ => Kind::Node,
        };
        (kind, key as u32)
    }
}
