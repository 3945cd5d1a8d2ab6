//! Spatial renumbering between density insertion and refinement.
//!
//! Density insertion over the whole domain creates nodes and reuses triangle slots in the order
//! of its queue, which sweeps the domain several times; refinement, smoothing and the output then
//! walk the arrays in id order and, once the mesh outgrows the caches, miss on nearly every
//! access. Renumbering the interior nodes along a Hilbert curve, and the triangles in the order of
//! their nodes, once makes those stages walk memory in order. The boundary nodes (and the user's
//! density points) keep their ids, first. After density insertion tile by tile (see `density`)
//! the arrays are in runs of one tile each, and this is skipped: it would cost more than it saves
//! in the stages after it.

use super::Generator;
use crate::delaunay::radix_sort_high32;
use crate::error::Result;
use crate::geometry::{hilbert_index, max, min, Point};
use crate::mesh::NONE;
use crate::triangulation::{by_vertex, inverse, IdMap};

/// Meshes with fewer triangles fit the caches as they are: renumbering them buys nothing.
pub(super) const REORDER_FROM: usize = 1 << 15;

impl Generator<'_> {
    /// Renumbers the vertices from `first` on along a Hilbert curve, and the triangles by their
    /// lowest new corner id.
    pub(super) fn reorder(&mut self, first: usize) -> Result<()> {
        // The last sort: its buffers are freed on the way out.
        let [mut keys, mut tmp] = std::mem::take(&mut self.sort_buffers);
        let tri = &self.tri;
        if tri.slots() < REORDER_FROM {
            return Ok(());
        }
        // The box of the nodes that came before density insertion (the boundary's and the
        // user's density points): the density nodes lie in the domain, so inside it (and a
        // point outside would only be clamped to the box's edge cells).
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in &tri.pts[3..first] {
            for k in 0..2 {
                lo[k] = min(lo[k], p[k]);
                hi[k] = max(hi[k], p[k]);
            }
        }
        let side = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        if !(side > 0.0) {
            return Ok(());
        }
        // About eight grid cells per vertex.
        let bits = ((usize::BITS - tri.slots().leading_zeros()) / 2 + 1).clamp(1, 16);
        let cells = f64::from((1u32 << bits) - 1);
        let key = |p: Point| {
            let x = ((p[0] - lo[0]) * (cells / side)).clamp(0.0, cells) as u32;
            let y = ((p[1] - lo[1]) * (cells / side)).clamp(0.0, cells) as u32;
            u64::from(hilbert_index(x, y, bits)) << 32
        };

        let n = tri.pts.len();
        keys.clear();
        keys.extend((first..n).map(|v| key(tri.pts[v]) | v as u64));
        radix_sort_high32(&mut keys, &mut tmp, 2 * bits)?;
        let old: Vec<u32> = (0..first as u32).chain(keys.iter().map(|&k| k as u32)).collect();
        drop((keys, tmp));
        let vertices = IdMap { new: inverse(&old, n), old };

        // Triangles by the new id of their lowest corner (ties by slot), a counting sort: the
        // fans follow the nodes' order. Each live slot's key is found once (NONE: a free slot),
        // and replaced by the slot's new id when the sort places it.
        let low = |t: u32| tri.corners(t).iter().map(|&v| vertices.new[v as usize]).min().unwrap_or(0);
        let mut new_slot: Vec<u32> =
            (0..tri.slots() as u32).map(|t| if tri.alive(t) { low(t) } else { NONE }).collect();
        let mut start = vec![0u32; n + 1];
        for &l in new_slot.iter().filter(|&&l| l != NONE) {
            start[l as usize + 1] += 1;
        }
        for v in 0..n {
            start[v + 1] += start[v];
        }
        let mut old_slot = vec![0u32; start[n] as usize];
        for (t, slot) in new_slot.iter_mut().enumerate().filter(|(_, l)| **l != NONE) {
            let at = &mut start[*slot as usize];
            old_slot[*at as usize] = t as u32;
            *slot = *at;
            *at += 1;
        }
        drop(start);

        // Each gather fills the array the one before it spent.
        let spent = self.tri.permute(&vertices, &IdMap { old: old_slot, new: new_slot });
        let old_vertex = &vertices.old;
        by_vertex(&mut self.vcurve, old_vertex, spent, |x| x);
        let spent = by_vertex(&mut self.h, old_vertex, Vec::new(), |x| x);
        by_vertex(&mut self.vt, old_vertex, spent, |x| x);
        by_vertex(&mut self.sharp, old_vertex, Vec::new(), |x| x);
        Ok(())
    }
}

// A traced run is never renumbered (see `Generator::start`); traces are capped well below the
// size from which renumbering would start anyway, so tracing never changes the mesh.
const _: () = assert!(4 * crate::trace::TRACE_MAX_NODES as usize <= REORDER_FROM);
