//! Point location by walking, and Bowyer–Watson insertion over the adjacency arrays
//! (paper §3 iv–v: collect the elements whose circumcircles contain the new node, remove them,
//! and connect the node to the boundary of the opened block).

use super::{next, tagged_fixed, untag, Triangulation, FIXED};
use crate::geometry::{dist2, in_circle, orient, Orientation, Point};
use crate::mesh::NONE;

/// Bit 31 of a slot's first corner entry while an open cavity holds the triangle; as a whole
/// value, the mark of a fan origin in `fan_of`. Slot ids stay below it, and vertex ids below them
/// ([`super::MAX_VERTICES`]).
const MARK: u32 = 1 << 31;

const _: () = assert!(super::MAX_SLOTS < MARK as usize);

/// Where a walk ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Located {
    /// Inside or on the boundary of this triangle.
    In(u32),
    /// The straight path crosses this fixed halfedge first.
    Blocked(u32),
    /// The walk could not decide (degenerate path or step limit).
    Lost,
}

/// An opened Bowyer–Watson cavity, not yet committed.
pub struct Cavity {
    /// The triangles whose circumcircles contain the point.
    pub triangles: Vec<u32>,
    /// The cavity's boundary as halfedges of cavity triangles, in no particular order.
    pub boundary: Vec<u32>,
    /// The triangles of the fan, after a commit.
    pub created: Vec<u32>,
    /// Scratch for [`Triangulation::commit_cavity`]: the boundary edges recorded before their
    /// slots are overwritten (kept here so that a commit allocates nothing).
    edges: Vec<(u32, u32, u32, u32, bool)>,
}

impl Cavity {
    pub fn new() -> Cavity {
        Cavity { triangles: Vec::new(), boundary: Vec::new(), created: Vec::new(), edges: Vec::new() }
    }
}

impl Default for Cavity {
    fn default() -> Self {
        Cavity::new()
    }
}

impl Triangulation {
    /// Walks along the straight line from the centroid of triangle `from` to `p`, stopping at
    /// the first fixed edge crossed (unless `cross_fixed`).
    pub fn walk(&mut self, from: u32, p: Point, cross_fixed: bool) -> Located {
        let [a, b, c] = self.corners(from);
        let (pa, pb, pc) = (self.p(a), self.p(b), self.p(c));
        let o = [(pa[0] + pb[0] + pc[0]) / 3.0, (pa[1] + pb[1] + pc[1]) / 3.0];
        let mut t = from;
        let limit = self.slots() + 64;
        for _ in 0..limit {
            self.work += 1;
            // Find an edge of t that separates t from p and that the path o→p crosses.
            let mut exit = NONE;
            let mut outside_any = false;
            for i in 0..3 {
                let e = 3 * t + i;
                let u = self.p(self.tri[e as usize]);
                let v = self.p(self.tri[next(e) as usize]);
                if orient(u, v, p) == Orientation::Cw {
                    outside_any = true;
                    let su = orient(o, p, u);
                    let sv = orient(o, p, v);
                    // Seen from o towards p, the exit side has u on the right and v on the left
                    // (either may be on the line).
                    if su != Orientation::Ccw && sv != Orientation::Cw {
                        exit = e;
                        break;
                    }
                }
            }
            if !outside_any {
                return Located::In(t);
            }
            if exit == NONE {
                return Located::Lost;
            }
            let raw = self.twin[exit as usize];
            if tagged_fixed(raw) && !cross_fixed {
                return Located::Blocked(exit);
            }
            let f = untag(raw);
            if f == NONE {
                return Located::Lost;
            }
            t = f / 3;
        }
        Located::Lost
    }

    /// Visibility walk (crossing fixed edges) from triangle `from`, for placing vertices before
    /// constraints exist. Uses a rotating start edge so that it cannot cycle.
    pub fn locate(&mut self, from: u32, p: Point) -> Located {
        let mut t = from;
        let limit = 4 * self.slots() + 64;
        for _ in 0..limit {
            self.work += 1;
            self.walk_seed = self.walk_seed.wrapping_mul(1_103_515_245).wrapping_add(12_345);
            let r = (self.walk_seed >> 16) % 3;
            let mut moved = false;
            for k in 0..3 {
                let e = 3 * t + (r + k) % 3;
                let u = self.p(self.tri[e as usize]);
                let v = self.p(self.tri[next(e) as usize]);
                if orient(u, v, p) == Orientation::Cw {
                    let f = self.twin(e);
                    if f == NONE {
                        return Located::Lost;
                    }
                    t = f / 3;
                    moved = true;
                    break;
                }
            }
            if !moved {
                return Located::In(t);
            }
        }
        Located::Lost
    }

    /// Any live triangle (to start walks).
    pub fn any_triangle(&self) -> u32 {
        (0..self.slots() as u32).find(|&t| self.alive(t)).unwrap_or(0)
    }

    /// Collects the Bowyer–Watson cavity of `p` starting from the triangles `seeds` (which are
    /// always included): triangles reachable without crossing fixed edges (other than
    /// `crossable`, whose two triangles should be among the seeds) whose circumcircle strictly
    /// contains `p`. Returns false if the cavity cannot be filled by a valid fan around `p`.
    pub fn open_cavity(&mut self, p: Point, seeds: &[u32], crossable: u32, cav: &mut Cavity) -> bool {
        cav.triangles.clear();
        cav.boundary.clear();
        // Membership is marked in each cavity triangle's first corner entry ([`MARK`]), which the
        // search reads anyway, and cleared before the fan is checked.
        for &t in seeds {
            debug_assert!(self.alive(t));
            let first = &mut self.tri[3 * t as usize];
            if *first & MARK == 0 {
                *first |= MARK;
                cav.triangles.push(t);
            }
        }
        let crossable_twin = if crossable == NONE { NONE } else { self.twin(crossable) };
        let mut fixed_boundary = false;
        let mut k = 0;
        while k < cav.triangles.len() {
            let t = cav.triangles[k];
            k += 1;
            let i = 3 * t as usize;
            // The stored twins carry the fixed flags: no `seg` read.
            let twins = &self.twin[i..i + 3];
            for (j, &raw) in twins.iter().enumerate() {
                let e = i as u32 + j as u32;
                let fixed = tagged_fixed(raw) && e != crossable && e != crossable_twin;
                if raw == NONE || fixed {
                    fixed_boundary |= fixed;
                    cav.boundary.push(e);
                    continue;
                }
                let u = (raw & !FIXED) / 3;
                let [a, b, c] = self.corners(u);
                if a & MARK != 0 {
                    continue;
                }
                if in_circle(self.p(a), self.p(b), self.p(c), p) {
                    self.tri[3 * u as usize] = a | MARK;
                    cav.triangles.push(u);
                } else {
                    cav.boundary.push(e);
                }
            }
        }
        self.work += cav.triangles.len() as u64;
        // A boundary entry whose twin triangle is in the cavity can only be a fixed edge (the
        // in-circle test of a triangle does not change, so one found outside stays outside): such
        // an edge would be lost inside the cavity, which is then refused.
        let swallows_fixed_edge = fixed_boundary
            && cav.boundary.iter().any(|&e| {
                let f = self.twin(e);
                f != NONE && self.tri[3 * (f / 3) as usize] & MARK != 0
            });
        for &t in &cav.triangles {
            self.tri[3 * t as usize] &= !MARK;
        }
        if swallows_fixed_edge {
            return false;
        }
        // A disk triangulated without interior vertices has two more boundary edges than
        // triangles; anything else would orphan a vertex or leave a hole.
        if cav.boundary.len() != cav.triangles.len() + 2 {
            return false;
        }
        // The fan must be valid: every new triangle (origin, destination, p) strictly CCW, and
        // every boundary vertex the origin of exactly one boundary edge. The origins are marked
        // in their fan slots (`fan_of`, which every commit writes before it reads them), and
        // the marks cleared again.
        if cav.boundary.iter().any(|&e| {
            let (a, b) = (self.tri[e as usize], self.tri[next(e) as usize]);
            orient(self.p(a), self.p(b), p) != Orientation::Ccw
        }) {
            return false;
        }
        let mut marked = 0;
        let mut valid = true;
        for &e in &cav.boundary {
            let a = self.tri[e as usize] as usize;
            if self.fan_of[a] == MARK {
                valid = false;
                break;
            }
            self.fan_of[a] = MARK;
            marked += 1;
        }
        valid =
            valid && cav.boundary.iter().all(|&e| self.fan_of[self.tri[next(e) as usize] as usize] == MARK);
        for &e in &cav.boundary[..marked] {
            self.fan_of[self.tri[e as usize] as usize] = NONE;
        }
        valid
    }

    /// The distance from `p` to the nearest vertex of the cavity boundary: the shortest edge the
    /// new node would get (the paper's d(q) "evaluated assuming remeshing is done on the block").
    pub fn cavity_spacing(&self, p: Point, cav: &Cavity) -> f64 {
        cav.boundary
            .iter()
            .map(|&e| dist2(self.p(self.tri[e as usize]), p))
            .fold(f64::INFINITY, crate::geometry::min_length)
            .sqrt()
    }

    /// Fills an opened (and validated) cavity with the fan around new vertex `v`. New triangles
    /// inherit the region of the cavity triangle that owned their boundary edge; they are listed
    /// in `cav.created`.
    pub fn commit_cavity(&mut self, v: u32, cav: &mut Cavity) {
        // Record each boundary edge before overwriting the slots: its stored twin (with the
        // fixed flag) and, only for a fixed edge, its subsegment.
        let mut edges = std::mem::take(&mut cav.edges);
        edges.clear();
        edges.extend(cav.boundary.iter().map(|&e| {
            let i = e as usize;
            (self.tri[i], self.tri[next(e) as usize], self.twin[i], self.seg(e), self.inside[i / 3])
        }));
        // The fan reuses the cavity's slots, last first (as if they had gone through the free
        // list), then free or new ones; a fan always has two triangles more than its cavity, so
        // no cavity slot is left over to free (and none needs clearing first).
        let (m, n) = (cav.triangles.len(), edges.len());
        for &t in &cav.triangles[..m.saturating_sub(n)] {
            let i = 3 * t as usize;
            self.tri[i..i + 3].fill(NONE);
            self.free.push(t);
        }
        cav.created.clear();
        cav.created.extend(cav.triangles.iter().rev().take(n));
        for _ in m.min(n)..n {
            let t = self.alloc_triangle();
            cav.created.push(t);
        }
        for (&t, &(a, b, outer_raw, s, ins)) in cav.created.iter().zip(&edges) {
            let i = 3 * t as usize;
            self.tri[i..i + 3].copy_from_slice(&[a, b, v]);
            // The two fan sides are linked below; `seg` is written only for a fixed edge.
            self.twin[i..i + 3].copy_from_slice(&[outer_raw, NONE, NONE]);
            if s != NONE {
                self.set_seg(i as u32, s);
            }
            // (The outer side already carries the same fixed id and flag: twins share them.)
            if outer_raw != NONE {
                self.twin[(outer_raw & !FIXED) as usize] = i as u32 | (outer_raw & FIXED);
            }
            self.inside[t as usize] = ins;
            self.fan_of[a as usize] = t;
            self.vert_edge[a as usize] = i as u32;
        }
        if let Some(&t) = cav.created.last() {
            self.vert_edge[v as usize] = 3 * t + 2;
        }
        // Link the fan: edge b→v of the triangle on (a, b) is the twin of v→b of the triangle
        // whose boundary edge starts at b.
        for (&t, &(_, b, _, _, _)) in cav.created.iter().zip(&edges) {
            let u = self.fan_of[b as usize];
            let e = 3 * t + 1; // b → v
            let f = 3 * u + 2; // v → b
            self.twin[e as usize] = f;
            self.twin[f as usize] = e;
        }
        cav.edges = edges;
    }

    /// Inserts `p` as a new vertex if its cavity (from `seeds`) is valid; returns the vertex id.
    pub fn insert_with(&mut self, p: Point, seeds: &[u32], cav: &mut Cavity) -> Option<u32> {
        if !self.open_cavity(p, seeds, NONE, cav) {
            return None;
        }
        let v = self.push_point(p);
        self.commit_cavity(v, cav);
        Some(v)
    }

    /// Halfedge from new vertex `v` to `w` right after a commit (`w` on the cavity boundary).
    pub fn fan_edge_to(&self, v: u32, w: u32) -> Option<u32> {
        let t = self.fan_of[w as usize];
        if t != NONE && self.alive(t) && self.tri[3 * t as usize + 2] == v && self.tri[3 * t as usize] == w {
            return Some(3 * t + 2);
        }
        self.find_edge(v, w)
    }
}
