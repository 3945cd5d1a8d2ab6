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
use crate::geometry::{circumcenter, dist2, math, midpoint, sides_shortest_first, Point};
use crate::mesh::NONE;
use crate::triangulation::{next, prev, Located, Subsegment};

impl Generator<'_> {
    pub(super) fn refine(&mut self) -> Result<()> {
        let bound = self.options.min_angle;
        if bound <= 0.0 && self.options.max_area.is_none() {
            return Ok(());
        }
        let cos2 = {
            let c = math::cos(bound.to_radians());
            c * c
        };
        let budget = (4 * self.node_count() + 10_000).min(self.options.max_nodes as usize);
        let mut segq: Vec<u32> = Vec::new();
        for e in 0..self.tri.tri.len() as u32 {
            if self.tri.is_fixed(e) && self.tri.alive(e / 3) && self.tri.inside[(e / 3) as usize] {
                segq.push(e);
            }
        }
        let mut triq: Vec<u32> = (0..self.tri.slots() as u32)
            .filter(|&t| self.tri.alive(t) && self.tri.inside[t as usize])
            .collect();
        let mut head = 0usize;
        // Every bad element refinement looked at (the only ones that can still be bad at the
        // end: elements never change shape here, and every new one is queued).
        let mut looked_at: Vec<u32> = Vec::new();
        loop {
            // Encroached subsegments first.
            while let Some(e) = segq.pop() {
                if self.node_count() >= budget {
                    break;
                }
                if !self.tri.alive(e / 3) || self.tri.seg(e) == NONE || !self.tri.inside[(e / 3) as usize] {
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
            looked_at.push(t);
            // What stays bad is collected into the report at the end.
            if self.unimprovable(t) {
                continue;
            }
            let [a, b, c] = self.tri.corners(t);
            let Some(cc) = circumcenter(self.tri.p(a), self.tri.p(b), self.tri.p(c)) else { continue };
            match self.tri.walk(t, cc, false) {
                Located::Blocked(e) => {
                    if self.split_segment(e)? {
                        self.queue_created(&mut segq, &mut triq);
                        triq.push(t);
                    }
                }
                Located::Lost => {}
                Located::In(home) => {
                    if !self.tri.inside[home as usize]
                        || !self.tri.open_cavity(cc, &[home], NONE, &mut self.cav)
                    {
                        continue;
                    }
                    // A circumcentre that encroaches a subsegment is not inserted: split it instead.
                    let encroached: Vec<u32> = self
                        .cav
                        .boundary
                        .iter()
                        .copied()
                        .filter(|&e| self.tri.is_fixed(e) && self.inside_diametral(e, cc))
                        .collect();
                    if !encroached.is_empty() {
                        let mut split_any = false;
                        for e in encroached {
                            if self.tri.alive(e / 3) && self.tri.is_fixed(e) && self.split_segment(e)? {
                                split_any = true;
                                self.queue_created(&mut segq, &mut triq);
                            }
                        }
                        if split_any {
                            triq.push(t);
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
        // Report what is left below the bounds, in slot order: of the elements looked at and
        // those still queued when the budget stopped refinement.
        looked_at.extend_from_slice(&triq[head.min(triq.len())..]);
        looked_at.sort_unstable();
        looked_at.dedup();
        let mut left: Vec<Point> = Vec::new();
        for t in looked_at {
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
                if self.tri.is_fixed(e) {
                    segq.push(e);
                }
            }
            // The far side of the fan's outer edge may now see a fixed edge encroached.
            let outer = self.tri.twin(3 * t);
            if outer != NONE {
                for k in [outer, next(outer), prev(outer)] {
                    if self.tri.is_fixed(k) {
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
        // cos² of the smallest angle against the bound's, without the square root.
        let (s, o1, o2) = sides_shortest_first(pa, pb, pc);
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
        // Elements at the precision limit of the user's coordinates are left as they are.
        if short < self.min_edge * self.min_edge {
            return true;
        }
        let e_out = 3 * t + k as u32; // leaves the small-angle vertex
        let e_in = prev(e_out);
        if self.tri.is_fixed(e_out) && self.tri.is_fixed(e_in) {
            return true;
        }
        // Shortest side joining two boundary curves that meet at a sharp corner c, its ends at
        // the same distance from c: no split can do better than the wedge (Shewchuk's rule for
        // small input angles, with concentric-shell splitting).
        let v = self.tri.corners(t);
        let (x, y) = (v[(k + 1) % 3], v[(k + 2) % 3]);
        let (cx, cy) = (self.vcurve[x as usize], self.vcurve[y as usize]);
        if cx == NONE || cy == NONE || cx == cy {
            return false;
        }
        let Some(c) = self.shared_corner(cx, cy) else { return false };
        let (px, py) = (self.tri.p(x), self.tri.p(y));
        let (rx, ry) = (dist2(c, px).sqrt(), dist2(c, py).sqrt());
        // Shell splitting puts the nodes of both sides at the same radii; a shortest side
        // between two such nodes spans the wedge itself.
        angle_at(c, px, py) < 60.0 && (rx - ry).abs() <= 0.05 * rx.max(ry)
    }

    /// The corner where curves `a` and `b` meet (in meshing coordinates), if they are neighbours.
    fn shared_corner(&self, a: u32, b: u32) -> Option<Point> {
        let (ca, cb) = (self.curves.get(a as usize)?, self.curves.get(b as usize)?);
        let close = |p: Point, q: Point| {
            let scale = p[0].abs().max(p[1].abs()).max(q[0].abs()).max(q[1].abs()).max(f64::MIN_POSITIVE);
            dist2(p, q).sqrt() <= 1e-9 * scale
        };
        let corner = if close(ca.end(), cb.start()) {
            cb.start()
        } else if close(cb.end(), ca.start()) {
            ca.start()
        } else {
            return None;
        };
        Some([corner[0] - self.shift[0], corner[1] - self.shift[1]])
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

    /// Where to split subsegment a–b (parameters ta–tb): the parameter midpoint, except next to a
    /// sharp corner, where the split lies on a concentric shell around the corner (radius a power
    /// of two times [`Generator::unit`], between a third and two thirds of the way) so that the
    /// nodes on both sides of a small angle end up at matching distances.
    fn split_parameter(&self, a: u32, b: u32, ta: f64, tb: f64) -> f64 {
        let mid = 0.5 * (ta + tb);
        let (sa, sb) = (self.sharp[a as usize], self.sharp[b as usize]);
        if sa == sb {
            return mid;
        }
        let len = dist2(self.tri.p(a), self.tri.p(b)).sqrt();
        if !(len > 0.0) {
            return mid;
        }
        let mut r = self.unit;
        while r > len * (2.0 / 3.0) {
            r *= 0.5;
        }
        while r < len / 3.0 {
            r *= 2.0;
        }
        let f = (r / len).clamp(0.25, 0.75);
        if sa {
            ta + f * (tb - ta)
        } else {
            tb - f * (tb - ta)
        }
    }

    /// Splits the subsegment of fixed halfedge `e` at its curve's parameter midpoint. Returns
    /// false when the split point cannot be inserted validly (the subsegment is then kept).
    pub(super) fn split_segment(&mut self, e: u32) -> Result<bool> {
        let s = self.tri.seg(e);
        let Subsegment { a, b, curve, ta, tb } = self.tri.subsegs[s as usize];
        if dist2(self.tri.p(a), self.tri.p(b)) < 4.0 * self.min_edge * self.min_edge {
            return Ok(false);
        }
        let tm = self.split_parameter(a, b, ta, tb);
        if !(tm > ta && tm < tb) {
            return Ok(false);
        }
        let Some(cv) = self.curves.get(curve as usize) else { return Ok(false) };
        let q = cv.point(tm);
        let p = [q[0] - self.shift[0], q[1] - self.shift[1]];
        let f = self.tri.twin(e);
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
                self.tri.fix(h, id);
            }
        }
        Ok(true)
    }
}

/// The angle x–c–y at `c`, in degrees.
pub(super) fn angle_at(c: Point, x: Point, y: Point) -> f64 {
    crate::quality::triangle_angles(c, x, y)[0]
}
