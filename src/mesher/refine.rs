//! Delaunay refinement on top of density control (Ruppert / Shewchuk): elements with an angle
//! below the bound (or larger than the area bound) get their circumcentre inserted; boundary
//! subsegments that are encroached (a vertex inside their diametral circle) or that a
//! circumcentre falls behind are split at their curve's parameter midpoint, so new boundary nodes
//! stay on the exact curve.
//!
//! Guarantee: away from input angles below 60°, refinement with bound θ ≤ 28.6° terminates with
//! every angle ≥ θ. Elements inside a small input angle cannot be improved and are left alone (the
//! two sides at their smallest angle are both boundary, or their shortest side joins two segments
//! that meet at a corner below 60°). Beyond that, a node budget stops refinement; the report then
//! says `refinement_complete: false` and lists where it stopped.

use super::Generator;
use crate::error::Result;
use crate::geometry::{circumcenter, dist2, midpoint, Point};
use crate::mesh::NONE;
use crate::triangulation::{next, prev, Located, Subsegment};

impl Generator<'_> {
    pub(super) fn refine(&mut self) -> Result<()> {
        let bound = self.options.min_angle;
        if bound <= 0.0 && self.options.max_area.is_none() {
            return Ok(());
        }
        let cos2 = {
            let c = bound.to_radians().cos();
            c * c
        };
        let budget = (4 * self.node_count() + 10_000).min(self.options.max_nodes as usize);
        let mut segq: Vec<u32> = Vec::new();
        for e in 0..self.tri.tri.len() as u32 {
            if self.tri.seg[e as usize] != NONE && self.tri.alive(e / 3) && self.tri.inside[(e / 3) as usize]
            {
                segq.push(e);
            }
        }
        let mut triq: Vec<u32> = (0..self.tri.slots() as u32)
            .filter(|&t| self.tri.alive(t) && self.tri.inside[t as usize])
            .collect();
        let mut head = 0usize;
        let mut unresolved: Vec<u32> = Vec::new();
        loop {
            // Encroached subsegments first.
            while let Some(e) = segq.pop() {
                if self.node_count() >= budget {
                    break;
                }
                if !self.tri.alive(e / 3)
                    || self.tri.seg[e as usize] == NONE
                    || !self.tri.inside[(e / 3) as usize]
                {
                    continue;
                }
                if self.encroached(e) && self.split_segment(e)? {
                    self.queue_created(&mut segq, &mut triq);
                }
            }
            if self.node_count() >= budget {
                self.report.refinement_complete = false;
                break;
            }
            if head >= triq.len() {
                break;
            }
            let t = triq[head];
            head += 1;
            if !self.tri.alive(t) || !self.tri.inside[t as usize] || !self.is_bad(t, cos2) {
                continue;
            }
            if self.unimprovable(t) {
                unresolved.push(t);
                continue;
            }
            let [a, b, c] = self.tri.corners(t);
            let Some(cc) = circumcenter(self.tri.p(a), self.tri.p(b), self.tri.p(c)) else { continue };
            match self.tri.walk(t, cc, false) {
                Located::Blocked(e) => {
                    if self.split_segment(e)? {
                        self.queue_created(&mut segq, &mut triq);
                        triq.push(t);
                    } else {
                        unresolved.push(t);
                    }
                }
                Located::Lost => unresolved.push(t),
                Located::In(home) => {
                    if !self.tri.inside[home as usize]
                        || !self.tri.open_cavity(cc, &[home], NONE, &mut self.cav)
                    {
                        unresolved.push(t);
                        continue;
                    }
                    // A circumcentre that encroaches a subsegment is not inserted: split it instead.
                    let encroached: Vec<u32> = self
                        .cav
                        .boundary
                        .iter()
                        .copied()
                        .filter(|&e| self.tri.seg[e as usize] != NONE && self.inside_diametral(e, cc))
                        .collect();
                    if !encroached.is_empty() {
                        let mut split_any = false;
                        for e in encroached {
                            if self.tri.alive(e / 3)
                                && self.tri.seg[e as usize] != NONE
                                && self.split_segment(e)?
                            {
                                split_any = true;
                                self.queue_created(&mut segq, &mut triq);
                            }
                        }
                        if split_any {
                            triq.push(t);
                        } else {
                            unresolved.push(t);
                        }
                        continue;
                    }
                    let h = self.spacing_at(home, cc);
                    self.commit(cc, h, NONE, 0.0)?;
                    self.report.refinement_nodes += 1;
                    self.queue_created(&mut segq, &mut triq);
                }
            }
            if head > 1 << 16 && head * 2 > triq.len() {
                triq.drain(..head);
                head = 0;
            }
        }
        // Report what is left below the bounds.
        let mut left: Vec<Point> = Vec::new();
        for t in 0..self.tri.slots() as u32 {
            if self.tri.alive(t) && self.tri.inside[t as usize] && self.is_bad(t, cos2) {
                let [a, b, c] = self.tri.corners(t);
                let (pa, pb, pc) = (self.tri.p(a), self.tri.p(b), self.tri.p(c));
                left.push([
                    (pa[0] + pb[0] + pc[0]) / 3.0 + self.shift[0],
                    (pa[1] + pb[1] + pc[1]) / 3.0 + self.shift[1],
                ]);
                if left.len() >= 1000 {
                    break;
                }
            }
        }
        let _ = unresolved;
        self.report.unresolved = left;
        Ok(())
    }

    /// Pushes what the last commit created onto the queues.
    fn queue_created(&self, segq: &mut Vec<u32>, triq: &mut Vec<u32>) {
        for &t in &self.cav.created {
            if !self.tri.inside[t as usize] {
                continue;
            }
            triq.push(t);
            for i in 0..3 {
                let e = 3 * t + i;
                if self.tri.seg[e as usize] != NONE {
                    segq.push(e);
                }
            }
            // The far side of the fan's outer edge may now see a fixed edge encroached.
            let outer = self.tri.twin[3 * t as usize];
            if outer != NONE {
                for k in [outer, next(outer), prev(outer)] {
                    if self.tri.seg[k as usize] != NONE {
                        segq.push(k);
                    }
                }
            }
        }
    }

    /// Below the angle bound or above the area bound.
    fn is_bad(&self, t: u32, cos2: f64) -> bool {
        let [a, b, c] = self.tri.corners(t);
        let (pa, pb, pc) = (self.tri.p(a), self.tri.p(b), self.tri.p(c));
        if let Some(max_area) = self.options.max_area {
            if 0.5 * crate::geometry::area2(pa, pb, pc) > max_area {
                return true;
            }
        }
        if self.options.min_angle <= 0.0 {
            return false;
        }
        // Smallest angle is opposite the shortest side: cos² of it vs the bound.
        let (la, lb, lc) = (dist2(pb, pc), dist2(pc, pa), dist2(pa, pb));
        let (s, o1, o2) = if la <= lb && la <= lc {
            (la, lb, lc)
        } else if lb <= lc {
            (lb, lc, la)
        } else {
            (lc, la, lb)
        };
        // Law of cosines: cos A = (o1 + o2 − s) / (2 √(o1 o2)).
        let num = o1 + o2 - s;
        num > 0.0 && num * num > cos2 * 4.0 * o1 * o2
    }

    /// Elements sitting in a small input angle, which refinement cannot improve.
    fn unimprovable(&self, t: u32) -> bool {
        let [a, b, c] = self.tri.corners(t);
        let (pa, pb, pc) = (self.tri.p(a), self.tri.p(b), self.tri.p(c));
        let (la, lb, lc) = (dist2(pb, pc), dist2(pc, pa), dist2(pa, pb));
        // Vertex at the smallest angle, and the halfedges of its two sides.
        let (k, short) = if la <= lb && la <= lc {
            (0, la)
        } else if lb <= lc {
            (1, lb)
        } else {
            (2, lc)
        };
        let e_out = 3 * t + k as u32; // leaves the small-angle vertex
        let e_in = prev(e_out);
        if self.tri.seg[e_out as usize] != NONE && self.tri.seg[e_in as usize] != NONE {
            return true;
        }
        // Shortest side joining two different boundary curves, seen from a boundary vertex at
        // an angle below 60°: a sharp input corner lies here and splitting only shrinks
        // elements towards it.
        let _ = short;
        let v = self.tri.corners(t);
        let (apex, x, y) = (v[k], v[(k + 1) % 3], v[(k + 2) % 3]);
        let (cx, cy) = (self.vcurve[x as usize], self.vcurve[y as usize]);
        if cx == NONE || cy == NONE || cx == cy || self.vcurve[apex as usize] == NONE {
            return false;
        }
        let (pa, px, py) = (self.tri.p(apex), self.tri.p(x), self.tri.p(y));
        let (o1, o2) = (dist2(pa, px), dist2(pa, py));
        let num = o1 + o2 - dist2(px, py);
        num > 0.0 && num * num > o1 * o2 // cos > 1/2: angle below 60°
    }

    /// True when fixed halfedge `e` (on an inside triangle) has its apex in its diametral circle.
    fn encroached(&self, e: u32) -> bool {
        let a = self.tri.p(self.tri.tri[e as usize]);
        let b = self.tri.p(self.tri.tri[next(e) as usize]);
        let c = self.tri.p(self.tri.tri[prev(e) as usize]);
        (a[0] - c[0]) * (b[0] - c[0]) + (a[1] - c[1]) * (b[1] - c[1]) <= 0.0
    }

    pub(super) fn inside_diametral(&self, e: u32, p: Point) -> bool {
        let a = self.tri.p(self.tri.tri[e as usize]);
        let b = self.tri.p(self.tri.tri[next(e) as usize]);
        let m = midpoint(a, b);
        dist2(m, p) < 0.25 * dist2(a, b)
    }

    /// Splits the subsegment of fixed halfedge `e` at its curve's parameter midpoint. Returns
    /// false when the split point cannot be inserted validly (the subsegment is then kept).
    pub(super) fn split_segment(&mut self, e: u32) -> Result<bool> {
        let s = self.tri.seg[e as usize];
        let Subsegment { a, b, curve, ta, tb } = self.tri.subsegs[s as usize];
        let tm = 0.5 * (ta + tb);
        if !(tm > ta && tm < tb) {
            return Ok(false);
        }
        let Some(cv) = self.curves.get(curve as usize) else { return Ok(false) };
        let q = cv.point(tm);
        let p = [q[0] - self.shift[0], q[1] - self.shift[1]];
        let f = self.tri.twin[e as usize];
        let mut seeds = vec![e / 3];
        if f != NONE {
            seeds.push(f / 3);
        }
        if !self.tri.open_cavity(p, &seeds, e, &mut self.cav) {
            return Ok(false);
        }
        let h = 0.5 * (self.h[a as usize] + self.h[b as usize]);
        let v = self.commit(p, h, curve, tm)?;
        self.report.refinement_nodes += 1;
        // Fix the two halves.
        let s2 = self.tri.subsegs.len() as u32;
        self.tri.subsegs[s as usize] = Subsegment { a, b: v, curve, ta, tb: tm };
        self.tri.subsegs.push(Subsegment { a: v, b, curve, ta: tm, tb });
        for (w, id) in [(a, s), (b, s2)] {
            if let Some(h) = self.tri.fan_edge_to(v, w) {
                self.tri.seg[h as usize] = id;
                let tw = self.tri.twin[h as usize];
                if tw != NONE {
                    self.tri.seg[tw as usize] = id;
                }
            }
        }
        Ok(true)
    }
}
