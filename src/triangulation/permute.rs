//! Renumbering of vertices and triangle slots (for memory locality), keeping the triangulation
//! the same; releasing what an output no longer needs.

use super::{Subsegment, Triangulation, FIXED};
use crate::mesh::NONE;

/// A renumbering of vertex or slot ids, both ways: `old[new]` is the old id of new id `new` (for
/// gathers), `new[old]` the new id of old id `old` (for the ids the arrays hold; [`NONE`] for an
/// id the renumbering drops).
pub struct IdMap {
    pub old: Vec<u32>,
    pub new: Vec<u32>,
}

impl Triangulation {
    /// Renumbers the vertices (a permutation that keeps the enclosing vertices 0, 1, 2) and the
    /// triangle slots (every live triangle exactly once; free slots are dropped), keeping the
    /// triangulation the same. The arrays are rebuilt one at a time, so the extra memory stays at
    /// about one of them. Returns a spent `u32` array as long as the vertex arrays, for the
    /// caller's next gather.
    pub fn permute(&mut self, vertices: &IdMap, slots: &IdMap) -> Vec<u32> {
        debug_assert_eq!(vertices.new.len(), self.pts.len());
        debug_assert_eq!(vertices.old.len(), self.pts.len());
        debug_assert_eq!(slots.new.len(), self.slots());
        let (new_vertex, old_slot) = (&vertices.new, &slots.old);
        let halfedge = |e: u32| if e == NONE { NONE } else { 3 * slots.new[(e / 3) as usize] + e % 3 };

        by_vertex(&mut self.pts, &vertices.old, Vec::new(), |p| p);
        let spent = by_vertex(&mut self.vert_edge, &vertices.old, Vec::new(), halfedge);
        // The fan slots are not carried over: one is written before it is read in every commit
        // (and `fan_edge_to` checks what it finds).
        self.fan_of.fill(NONE);
        for s in &mut self.subsegs {
            *s = Subsegment { a: new_vertex[s.a as usize], b: new_vertex[s.b as usize], ..*s };
        }
        self.tri = per_halfedge(&self.tri, old_slot, |_, _, v| new_vertex[v as usize]);
        // (The fixed flag stays with its halfedge.) The subsegments of the fixed halfedges are
        // listed during this pass under their new ids.
        let mut seg = super::SegMap::default();
        // (Gathering the twins into the spent corner array saves its pages here, but keeps glibc
        // from seeing a large free, and later calls in the process then get fresh pages for their
        // big arrays each time: bench/PROFILE.md, eighth round.)
        let twin = per_halfedge(&self.twin, old_slot, |old, new, raw| {
            if raw == NONE {
                return NONE;
            }
            if raw & FIXED != 0 {
                seg.insert(new, self.seg.get(&old).copied().unwrap_or(NONE));
            }
            halfedge(raw & !FIXED) | raw & FIXED
        });
        self.twin = twin;
        self.seg = seg;
        per_triangle(&mut self.inside, old_slot);
        self.free.clear();
        spent
    }
}

impl Triangulation {
    /// Frees the per-vertex arrays (coordinates included) and the fan slots, keeping the
    /// triangles, their adjacency and the subsegments: what an output still reads. Nothing else
    /// may be called afterwards.
    pub fn release_vertex_arrays(&mut self) {
        self.pts = Vec::new();
        self.vert_edge = Vec::new();
        self.fan_of = Vec::new();
    }

    /// The corner and twin arrays as [`Halfedges`]: taken out (`take`; the triangulation is then
    /// done for, as after [`Triangulation::release_vertex_arrays`], but its subsegment lookup
    /// still answers) or copied, the corners with room for `corner_room` entries.
    pub fn halfedges(
        &mut self,
        take: bool,
        corner_room: usize,
    ) -> Result<Halfedges, std::collections::TryReserveError> {
        if take {
            return Ok(Halfedges {
                corners: std::mem::take(&mut self.tri),
                twins: std::mem::take(&mut self.twin),
            });
        }
        let (mut corners, mut twins) = (Vec::new(), Vec::new());
        corners.try_reserve_exact(corner_room.max(self.tri.len()))?;
        twins.try_reserve_exact(self.twin.len())?;
        corners.extend_from_slice(&self.tri);
        twins.extend_from_slice(&self.twin);
        Ok(Halfedges { corners, twins })
    }

    /// The subsegment of halfedge `e` when its stored twin entry `raw` (from [`Halfedges`])
    /// carries the fixed flag, else NONE.
    pub fn seg_of(&self, e: u32, raw: u32) -> u32 {
        if super::tagged_fixed(raw) {
            self.fixed_seg(e)
        } else {
            NONE
        }
    }
}

/// A triangulation's corner and twin arrays, three entries per slot, for an output that rewrites
/// them in place: the twins as stored (read them with [`Halfedges::twin`]).
pub struct Halfedges {
    pub corners: Vec<u32>,
    pub twins: Vec<u32>,
}

impl Halfedges {
    /// The twin in stored entry `raw`, or NONE on the hull.
    #[inline]
    pub fn twin(raw: u32) -> u32 {
        super::untag(raw)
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

/// `values[old_vertex[v]]` moved to `v` (mapped): a gather in the new order (`old_vertex` is
/// new-to-old) into `spare` (its contents dropped, its capacity grown to that of `values` if
/// short). Returns the array `values` had, spent, for the next gather of the same type.
pub(crate) fn by_vertex<T: Copy>(
    values: &mut Vec<T>,
    old_vertex: &[u32],
    mut spare: Vec<T>,
    map: impl Fn(T) -> T,
) -> Vec<T> {
    spare.clear();
    spare.reserve(values.capacity());
    spare.extend(old_vertex.iter().map(|&o| map(values[o as usize])));
    std::mem::replace(values, spare)
}

/// The three halfedge values of each slot in `old_slot`, in that order (mapped), in an array with
/// the capacity `values` has (the room reserved for later triangles); `map` gets the old halfedge
/// id, the new one and the value.
fn per_halfedge(values: &Vec<u32>, old_slot: &[u32], mut map: impl FnMut(u32, u32, u32) -> u32) -> Vec<u32> {
    let mut out = Vec::with_capacity(values.capacity());
    for (n, &o) in old_slot.iter().enumerate() {
        let (old, new) = (3 * o, 3 * n as u32);
        let v = &values[old as usize..old as usize + 3];
        out.extend_from_slice(&[
            map(old, new, v[0]),
            map(old + 1, new + 1, v[1]),
            map(old + 2, new + 2, v[2]),
        ]);
    }
    out
}

/// The value of each slot in `old_slot`, in that order.
fn per_triangle<T: Copy>(values: &mut Vec<T>, old_slot: &[u32]) {
    let mut out = Vec::with_capacity(values.capacity());
    out.extend(old_slot.iter().map(|&o| values[o as usize]));
    *values = out;
}
