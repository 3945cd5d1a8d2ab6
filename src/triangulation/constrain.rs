//! Constraint recovery: making a boundary edge part of the triangulation by flipping away the
//! edges that cross it (Sloan 1993), then restoring the constrained Delaunay property.

use super::{next, prev, Triangulation};
use crate::geometry::{orient, Orientation};
use crate::mesh::NONE;
use std::collections::VecDeque;

/// Why a constraint could not be inserted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ConstrainError {
    /// A vertex lies exactly on the open segment.
    VertexOnSegment(u32),
    /// The segment crosses an already fixed edge (between these two vertices).
    CrossesFixed(u32, u32),
    /// The flip loop did not converge (never expected).
    Stuck,
}

impl Triangulation {
    /// Makes `u`–`v` an edge of the triangulation and fixes it as subsegment `s`.
    pub fn insert_constraint(&mut self, u: u32, v: u32, s: u32) -> Result<(), ConstrainError> {
        if let Some(e) = self.find_edge(u, v) {
            self.fix(e, s);
            return Ok(());
        }
        let crossing = self.crossing_edges(u, v)?;
        let (pu, pv) = (self.p(u), self.p(v));
        let mut queue: VecDeque<(u32, u32)> = crossing.into();
        let mut created: Vec<(u32, u32)> = Vec::new();
        let mut stalls = 0usize;
        while let Some((a, b)) = queue.pop_front() {
            let Some(e) = self.find_edge(a, b) else {
                return Err(ConstrainError::Stuck);
            };
            if !self.flippable(e) {
                queue.push_back((a, b));
                stalls += 1;
                if stalls > 4 * queue.len() + 16 {
                    return Err(ConstrainError::Stuck);
                }
                continue;
            }
            stalls = 0;
            let dc = self.flip(e);
            let d = self.tri[dc as usize];
            let c = self.tri[next(dc) as usize];
            let (sc, sd) = (orient(pu, pv, self.p(c)), orient(pu, pv, self.p(d)));
            let crosses = c != u && c != v && d != u && d != v && sc != sd;
            if crosses && sc != Orientation::Collinear && sd != Orientation::Collinear {
                queue.push_back((c, d));
            } else {
                created.push((c, d));
            }
        }
        let Some(e) = self.find_edge(u, v) else {
            return Err(ConstrainError::Stuck);
        };
        self.fix(e, s);
        // Restore the constrained Delaunay property around the new edges.
        let mut stack: Vec<u32> = Vec::new();
        for (c, d) in created {
            if let Some(e) = self.find_edge(c, d) {
                stack.push(e);
            }
        }
        self.legalize(&mut stack);
        Ok(())
    }

    /// The edges crossing the open segment u→v, as vertex pairs, found by walking from `u`.
    fn crossing_edges(&self, u: u32, v: u32) -> Result<Vec<(u32, u32)>, ConstrainError> {
        let (pu, pv) = (self.p(u), self.p(v));
        // Find the triangle around u whose wedge contains the direction to v.
        let start = self.vert_edge[u as usize];
        if start == NONE {
            return Err(ConstrainError::Stuck);
        }
        let mut e = start;
        let mut found = NONE;
        let mut guard = 0usize;
        loop {
            // Triangle (u, x, y): e = u→x.
            let x = self.tri[next(e) as usize];
            let y = self.tri[prev(e) as usize];
            let ox = orient(pu, pv, self.p(x));
            let oy = orient(pu, pv, self.p(y));
            if ox == Orientation::Collinear && dot(pu, pv, self.p(x)) > 0.0 {
                return Err(ConstrainError::VertexOnSegment(x));
            }
            if ox == Orientation::Cw && oy == Orientation::Ccw {
                found = next(e);
                break;
            }
            e = self.rotate_ccw(e);
            guard += 1;
            if e == NONE || e == start || guard > self.slots() {
                break;
            }
        }
        if found == NONE {
            return Err(ConstrainError::Stuck);
        }
        let mut out = Vec::new();
        let mut h = found; // right → left, crossing
        loop {
            let (r, l) = (self.tri[h as usize], self.tri[next(h) as usize]);
            if self.is_fixed(h) {
                return Err(ConstrainError::CrossesFixed(r, l));
            }
            out.push((r, l));
            let f = self.twin(h);
            if f == NONE {
                return Err(ConstrainError::Stuck);
            }
            let z = self.tri[prev(f) as usize];
            if z == v {
                return Ok(out);
            }
            match orient(pu, pv, self.p(z)) {
                Orientation::Ccw => h = next(f),
                Orientation::Cw => h = prev(f),
                Orientation::Collinear => return Err(ConstrainError::VertexOnSegment(z)),
            }
            if out.len() > self.slots() {
                return Err(ConstrainError::Stuck);
            }
        }
    }
}

/// (x − u)·(v − u): positive when x lies ahead of u in the direction of v.
fn dot(u: [f64; 2], v: [f64; 2], x: [f64; 2]) -> f64 {
    (x[0] - u[0]) * (v[0] - u[0]) + (x[1] - u[1]) * (v[1] - u[1])
}
