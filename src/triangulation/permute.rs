//! Renumbering of vertices and triangle slots (for memory locality), keeping the triangulation
//! the same; releasing what an output no longer needs.

use super::{Subsegment, Triangulation, FIXED};
use crate::mesh::NONE;

impl Triangulation {
    /// Renumbers the vertices (`new_vertex[old]` is the new id of vertex `old`, a permutation
    /// that keeps the enclosing vertices 0, 1, 2) and the triangles (`old_slot[new]` is the old
    /// slot of the triangle that gets slot `new`; every live triangle exactly once). Free slots
    /// are dropped. `old_vertex` is the inverse of `new_vertex` (`old_vertex[new]` = old id).
    /// The arrays are rebuilt one at a time, so the extra memory stays at about one of them.
    pub fn permute(&mut self, new_vertex: &[u32], old_vertex: &[u32], old_slot: &[u32]) {
        debug_assert_eq!(new_vertex.len(), self.pts.len());
        debug_assert_eq!(old_vertex.len(), self.pts.len());
        let new_slot = inverse(old_slot, self.slots());
        let halfedge = |e: u32| if e == NONE { NONE } else { 3 * new_slot[(e / 3) as usize] + e % 3 };

        by_vertex(&mut self.pts, old_vertex, |p| p);
        by_vertex(&mut self.vert_edge, old_vertex, halfedge);
        // The cavity scratch is not carried over: a fan slot is written before it is read in
        // every commit (and `fan_edge_to` checks what it finds), and every stamp is older than
        // the next cavity search's generation, whichever vertex or slot it ends up on.
        self.fan_of.fill(NONE);
        for s in &mut self.subsegs {
            *s = Subsegment { a: new_vertex[s.a as usize], b: new_vertex[s.b as usize], ..*s };
        }
        per_halfedge(&mut self.tri, old_slot, |v| new_vertex[v as usize]);
        // (The fixed flag stays with its halfedge.) `seg` is read only for fixed halfedges, and
        // they are few (the boundary's): their entries are listed during this pass and moved in
        // place after it, the other entries left stale.
        let mut fixed: Vec<(u32, u32)> = Vec::new();
        let mut twin = Vec::with_capacity(self.twin.capacity());
        for (n, &o) in old_slot.iter().enumerate() {
            for k in 0..3 {
                let (old, new) = (3 * o + k, 3 * n as u32 + k);
                let raw = self.twin[old as usize];
                twin.push(if raw == NONE {
                    NONE
                } else {
                    if raw & FIXED != 0 {
                        fixed.push((new, self.seg[old as usize]));
                    }
                    halfedge(raw & !FIXED) | raw & FIXED
                });
            }
        }
        self.twin = twin;
        self.seg.truncate(self.twin.len());
        for (e, s) in fixed {
            self.seg[e as usize] = s;
        }
        per_triangle(&mut self.inside, old_slot);
        self.stamp.truncate(old_slot.len());
        self.free.clear();
    }
}

impl Triangulation {
    /// Frees the per-vertex arrays (coordinates included) and the cavity stamps, keeping the
    /// triangles, their adjacency and the subsegments: what an output still reads. Nothing else
    /// may be called afterwards.
    pub fn release_vertex_arrays(&mut self) {
        self.pts = Vec::new();
        self.vert_edge = Vec::new();
        self.fan_of = Vec::new();
        self.fan_stamp = Vec::new();
        self.stamp = Vec::new();
    }
}

/// The old-to-new map of a new-to-old `order` over `n` ids (`order[new] = old`, each old id at
/// most once): `inverse[old] = new`, [`NONE`] for an id `order` leaves out.
pub(crate) fn inverse(order: &[u32], n: usize) -> Vec<u32> {
    let mut inverse = vec![NONE; n];
    for (new, &old) in order.iter().enumerate() {
        inverse[old as usize] = new as u32;
    }
    inverse
}

/// `values[old_vertex[v]]` moved to `v` (mapped), keeping the capacity: a gather in the new
/// order (`old_vertex` is new-to-old).
pub(crate) fn by_vertex<T: Copy>(values: &mut Vec<T>, old_vertex: &[u32], map: impl Fn(T) -> T) {
    let mut out = Vec::with_capacity(values.capacity());
    out.extend(old_vertex.iter().map(|&o| map(values[o as usize])));
    *values = out;
}

/// The three halfedge values of each slot in `old_slot`, in that order (mapped).
fn per_halfedge(values: &mut Vec<u32>, old_slot: &[u32], map: impl Fn(u32) -> u32) {
    let mut out = Vec::with_capacity(values.capacity());
    for &o in old_slot {
        let i = 3 * o as usize;
        out.extend(values[i..i + 3].iter().map(|&x| map(x)));
    }
    *values = out;
}

/// The value of each slot in `old_slot`, in that order.
fn per_triangle<T: Copy>(values: &mut Vec<T>, old_slot: &[u32]) {
    let mut out = Vec::with_capacity(values.capacity());
    out.extend(old_slot.iter().map(|&o| values[o as usize]));
    *values = out;
}
