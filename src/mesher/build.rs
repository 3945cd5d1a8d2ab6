//! Paper §3 steps i–ii: the boundary nodes (and interior density nodes) triangulated so that
//! every boundary edge is present (constrained Delaunay), then the domain marked by even–odd
//! flooding.

use super::Generator;
use crate::domain::{Boundary, SizePoint};
use crate::error::{Error, Result};
use crate::mesh::NONE;
use crate::triangulation::{ConstrainError, Located, Subsegment, Triangulation};

impl Generator<'_> {
    /// Inserts the boundary nodes, the density points and the boundary edges.
    pub(super) fn build(&mut self, boundary: &Boundary, sizes: &[SizePoint]) -> Result<()> {
        let total: usize = boundary.loops.iter().map(|l| l.len()).sum();
        // Coarse to fine: node k of a loop goes in with the nodes of its level (the number of
        // trailing zero bits of k), every 2^j-th node before the ones between them. Inserted
        // one after another along a side, each node would fall in the circumcircles of the
        // whole fan built on the previous nodes, which is quadratic.
        let mut order: Vec<(u32, u32, u32)> = Vec::with_capacity(total);
        for (li, nodes) in boundary.loops.iter().enumerate() {
            for k in 0..nodes.len() as u32 {
                order.push((u32::MAX - k.trailing_zeros(), li as u32, k));
            }
        }
        crate::sort::sort_u32_triples(&mut order);
        let mut loop_vertices: Vec<Vec<u32>> = boundary.loops.iter().map(|l| vec![NONE; l.len()]).collect();
        let mut hint = 0u32;
        for &(_, li, k) in &order {
            let (li, k) = (li as usize, k as usize);
            let node = &boundary.loops[li][k];
            let p = [node.point[0] - self.shift[0], node.point[1] - self.shift[1]];
            let v = self.insert_free(p, &mut hint).ok_or(Error::SelfIntersection {
                loop_a: li,
                loop_b: li,
                at: node.point,
            })?;
            self.vcurve[v as usize] = node.curve;
            self.vt[v as usize] = node.t;
            self.h[v as usize] = node.h;
            loop_vertices[li][k] = v;
        }
        self.report.boundary_nodes = total as u32;
        if let Some(r) = self.trace.as_deref_mut() {
            r.boundary_nodes(self.shift, &loop_vertices, boundary, &self.tri)?;
        }
        // Boundary edges as fixed subsegments.
        for (li, nodes) in boundary.loops.iter().enumerate() {
            let ids = &loop_vertices[li];
            let n = nodes.len();
            for i in 0..n {
                let j = (i + 1) % n;
                let (a, b) = (ids[i], ids[j]);
                let curve = nodes[i].curve;
                let tb = if nodes[j].curve == curve && j != 0 && nodes[j].t > nodes[i].t {
                    nodes[j].t
                } else {
                    1.0
                };
                let s = self.tri.subsegs.len() as u32;
                self.tri.subsegs.push(Subsegment { a, b, curve, ta: nodes[i].t, tb });
                self.tri.insert_constraint(a, b, s).map_err(|e| {
                    let at = match e {
                        ConstrainError::VertexOnSegment(v) | ConstrainError::CrossesFixed(v, _) => {
                            let p = self.tri.p(v);
                            [p[0] + self.shift[0], p[1] + self.shift[1]]
                        }
                        ConstrainError::Stuck => nodes[i].point,
                    };
                    let other = self.loop_of_vertex(&loop_vertices, e).unwrap_or(li);
                    Error::SelfIntersection { loop_a: li, loop_b: other, at }
                })?;
            }
        }
        self.tri.flood_regions();
        self.mark_sharp_corners(&loop_vertices);
        // Interior density nodes (paper §3 i): inserted where they fall inside the domain.
        for sp in sizes {
            let p = [sp.at[0] - self.shift[0], sp.at[1] - self.shift[1]];
            let Located::In(t) = self.tri.locate(hint, p) else { continue };
            hint = t;
            if !self.tri.inside[t as usize] {
                continue;
            }
            if let Some(v) = self.tri.insert_with(p, &[t], &mut self.cav) {
                self.grow_vertex_arrays();
                self.h[v as usize] = sp.h;
                hint = self.cav.created[0];
            }
        }
        Ok(())
    }

    /// Flags the boundary vertices whose interior angle (the sum of the domain triangles' angles
    /// there) is below 60°.
    fn mark_sharp_corners(&mut self, loops: &[Vec<u32>]) {
        let mut ring = Vec::new();
        for &v in loops.iter().flatten() {
            if !self.tri.ring(v, &mut ring) {
                continue;
            }
            let p = self.tri.p(v);
            let mut total = 0.0;
            for &e in &ring {
                if self.tri.inside[(e / 3) as usize] {
                    let b = self.tri.p(self.tri.tri[crate::triangulation::next(e) as usize]);
                    let c = self.tri.p(self.tri.tri[crate::triangulation::prev(e) as usize]);
                    total += super::refine::angle_at(p, b, c);
                }
            }
            self.sharp[v as usize] = total < 60.0;
        }
    }

    /// Which loop a vertex named by a constraint error belongs to.
    fn loop_of_vertex(&self, loops: &[Vec<u32>], e: ConstrainError) -> Option<usize> {
        let v = match e {
            ConstrainError::VertexOnSegment(v) | ConstrainError::CrossesFixed(v, _) => v,
            ConstrainError::Stuck => return None,
        };
        loops.iter().position(|l| l.contains(&v))
    }

    /// Inserts a vertex before any constraint exists (boundary nodes): locate, then Bowyer–Watson.
    /// `None` when it coincides with an existing vertex.
    fn insert_free(&mut self, p: crate::geometry::Point, hint: &mut u32) -> Option<u32> {
        if !self.tri.alive(*hint) {
            *hint = self.tri.any_triangle();
        }
        let Located::In(t) = self.tri.locate(*hint, p) else { return None };
        let v = self.tri.insert_with(p, &[t], &mut self.cav)?;
        self.grow_vertex_arrays();
        *hint = self.cav.created[0];
        Some(v)
    }

    /// Keeps the per-vertex arrays as long as the triangulation's vertex list.
    pub(super) fn grow_vertex_arrays(&mut self) {
        let n = self.tri.pts.len();
        self.h.resize(n, f64::INFINITY);
        self.vcurve.resize(n, NONE);
        self.vt.resize(n, 0.0);
        self.sharp.resize(n, false);
    }
}

/// A triangulation whose enclosing triangle comfortably contains every point within `radius`
/// of the origin.
pub(super) fn enclosing(radius: f64) -> Triangulation {
    Triangulation::with_super_triangle(radius.max(f64::MIN_POSITIVE) * 16.0)
}
