//! Boundary nodes on the exact curves, graded by arc length, forming a valid straight-line
//! boundary.
//!
//! On a segment of length `L` the spacing runs linearly in arc length from `h_start` to `h_end`
//! (and is clamped by the size field, where there is one). The segment gets
//! `n = max(1, round(∫ ds / h))` chords with nodes at equal increments of `∫ ds / h`; curved
//! segments get enough nodes that the tangent turns by at most 45° between neighbours (a full
//! circle has at least 8 chords). Then the chords of all loops are checked for contacts with exact
//! predicates; chords that meet only because the discretisation is coarse are split at their
//! parameter midpoint until they do not, or until they are 1e-9 of the domain's size, when the
//! exact curves are taken to meet and the result is [`Error::SelfIntersection`]. Finally the exact
//! curves between the nodes are checked for touching or crossing other pieces ([`super::gaps`]),
//! which chords alone miss (a circle tangent to a side between two nodes).

use super::crossings::find_contacts;
use super::gaps::curve_contact;
use super::{Curve, Domain, Segment, SizeGrid};
use crate::error::{Error, Result};
use crate::geometry::{dist, math, Point};
use std::f64::consts::FRAC_PI_4;

/// A boundary node: where it is, on which curve and at which parameter, and the spacing wanted
/// there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundaryNode {
    /// Exact path vertex for corners (`t == 0`), `curve.point(t)` otherwise.
    pub point: Point,
    /// Index into [`Boundary::curves`].
    pub curve: u32,
    /// Parameter on that curve, in `[0, 1)`; 0 exactly at the corner where the curve starts.
    pub t: f64,
    /// Target spacing at this node.
    pub h: f64,
}

/// The discretised boundary. `curves` holds every segment of every loop, in loop order (curve id
/// = index), `markers[c]` the marker of curve `c`. Each loop is a cycle of nodes in the loop's
/// own orientation; the edge from node `i` to node `i + 1` (cyclically) lies on curve
/// `nodes[i].curve`, from `nodes[i].t` to `nodes[i + 1].t` when the next node is further along
/// the same curve, else to `t = 1` (the next node is then the corner where the next curve
/// starts). [`Boundary::edge_span`] applies this rule.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Boundary {
    pub curves: Vec<Curve>,
    pub markers: Vec<i32>,
    pub loops: Vec<Vec<BoundaryNode>>,
}

impl Boundary {
    /// `(curve, t0, t1)` of the edge from node `i` to node `i + 1` of loop `l`, `None` when out
    /// of range.
    pub fn edge_span(&self, l: usize, i: usize) -> Option<(u32, f64, f64)> {
        let nodes = self.loops.get(l)?;
        let a = nodes.get(i)?;
        let b = nodes.get((i + 1) % nodes.len())?;
        let t1 = if b.curve == a.curve && b.t > a.t { b.t } else { 1.0 };
        Some((a.curve, a.t, t1))
    }

    /// Total number of nodes.
    pub fn node_count(&self) -> usize {
        self.loops.iter().map(Vec::len).sum()
    }
}

/// Most splitting rounds of the crossing repair (each halves the offending chords).
const MAX_ROUNDS: usize = 64;

/// Spacing along one segment: linear in arc length, clamped by the size field.
struct Spacing<'a> {
    curve: Curve,
    len: f64,
    h0: f64,
    h1: f64,
    grid: Option<&'a SizeGrid>,
}

impl Spacing<'_> {
    fn linear(&self, s: f64) -> f64 {
        if self.len > 0.0 {
            self.h0 + (self.h1 - self.h0) * (s / self.len).clamp(0.0, 1.0)
        } else {
            self.h0
        }
    }

    fn at(&self, s: f64, p: Point) -> f64 {
        let h = self.linear(s);
        match self.grid.and_then(|g| g.h_at(p)) {
            Some(g) => h.min(g),
            None => h,
        }
    }

    /// `∫ ds / h` of the linear spacing over the whole segment.
    fn phi_linear(&self) -> f64 {
        let (h0, h1) = (self.h0, self.h1);
        if (h1 - h0).abs() <= 1e-12 * h0.max(h1) {
            2.0 * self.len / (h0 + h1)
        } else {
            self.len * math::ln(h1 / h0) / (h1 - h0)
        }
    }

    /// Arc length where `∫ ds / h` of the linear spacing reaches `phi`.
    fn s_at_phi_linear(&self, phi: f64) -> f64 {
        let (h0, h1) = (self.h0, self.h1);
        if (h1 - h0).abs() <= 1e-12 * h0.max(h1) {
            phi * 0.5 * (h0 + h1)
        } else {
            h0 * math::exp_m1(phi * (h1 - h0) / self.len) * self.len / (h1 - h0)
        }
    }

    /// Whether the size field can matter on this segment.
    fn field_applies(&self) -> bool {
        let Some(g) = self.grid else { return false };
        let b = self.curve.bounds();
        let gx1 = g.origin[0] + g.step[0] * (g.nx.saturating_sub(1)) as f64;
        let gy1 = g.origin[1] + g.step[1] * (g.ny.saturating_sub(1)) as f64;
        !(b[2] < g.origin[0] || b[0] > gx1 || b[3] < g.origin[1] || b[1] > gy1)
    }

    /// Samples `(t, s, ∫ds/h, h)` at `m + 1` equally spaced parameters (size-field case).
    fn samples(&self, m: usize) -> Vec<(f64, f64, f64, f64)> {
        let mut out = Vec::with_capacity(m + 1);
        let (mut s, mut phi) = (0.0, 0.0);
        let mut prev_t = 0.0;
        let mut prev_h = self.at(0.0, self.curve.point(0.0));
        out.push((0.0, 0.0, 0.0, prev_h));
        for k in 1..=m {
            let t = k as f64 / m as f64;
            let ds = self.curve.length_between(prev_t, t);
            s += ds;
            let h = self.at(s, self.curve.point(t));
            phi += ds * 0.5 * (1.0 / prev_h + 1.0 / h);
            out.push((t, s, phi, h));
            prev_t = t;
            prev_h = h;
        }
        out
    }

    fn sample_count(&self) -> usize {
        let (step, h_min) = self.grid.map_or((f64::INFINITY, f64::INFINITY), |g| {
            (g.step[0].min(g.step[1]), g.h.iter().copied().fold(f64::INFINITY, f64::min))
        });
        // Enough samples to see every grid cell and the finest spacing anywhere on the field.
        let n = 8.0 * self.len / step + 2.0 * self.phi_linear() + 4.0 * self.len / h_min;
        n.clamp(16.0, 65536.0) as usize
    }
}

/// Total turning of the tangent over `[t0, t1]`, from `k` sampled directions.
fn turning(c: &Curve, t0: f64, t1: f64, k: usize) -> f64 {
    match *c {
        Curve::Line { .. } => 0.0,
        Curve::Arc { rx, ry, dtheta, .. } if rx == ry => dtheta.abs() * (t1 - t0),
        _ => {
            let mut total = 0.0;
            let mut prev: Option<Point> = None;
            for j in 0..=k {
                let d = c.tangent(t0 + (t1 - t0) * j as f64 / k as f64);
                if d[0] == 0.0 && d[1] == 0.0 {
                    continue;
                }
                if let Some(p) = prev {
                    total += math::atan2(p[0] * d[1] - p[1] * d[0], p[0] * d[0] + p[1] * d[1]).abs();
                }
                prev = Some(d);
            }
            total
        }
    }
}

/// How one segment will be divided.
struct Plan {
    n: u64,
    sampled: bool,
    phi: f64,
}

fn plan(sp: &Spacing, closed: bool) -> Plan {
    let sampled = sp.field_applies();
    let phi =
        if sampled { sp.samples(sp.sample_count()).last().map_or(0.0, |x| x.2) } else { sp.phi_linear() };
    // `as` saturates (NaN → 0): no overflow for absurd ratios of length to spacing.
    let n_h = (phi.round() as u64).max(1);
    let n_turn = if sp.curve.is_line() {
        1
    } else {
        (turning(&sp.curve, 0.0, 1.0, 64) / FRAC_PI_4 - 1e-9).ceil() as u64
    };
    let n_closed = if closed { 3 } else { 1 };
    Plan { n: n_h.max(n_turn).max(n_closed), sampled, phi }
}

/// The nodes `(t, h)` of one segment, corner first, `t` strictly increasing in `[0, 1)`.
fn place(sp: &Spacing, plan: &Plan) -> Vec<(f64, f64)> {
    let n = plan.n as usize;
    let mut out = Vec::with_capacity(n);
    if plan.sampled {
        let smp = sp.samples(sp.sample_count());
        out.push((0.0, smp[0].3));
        let mut k = 1;
        for j in 1..n {
            let target = plan.phi * j as f64 / n as f64;
            while k + 1 < smp.len() && smp[k].2 < target {
                k += 1;
            }
            let (a, b) = (smp[k - 1], smp[k]);
            let f = if b.2 > a.2 { ((target - a.2) / (b.2 - a.2)).clamp(0.0, 1.0) } else { 0.0 };
            let t = a.0 + f * (b.0 - a.0);
            out.push((t, sp.at(a.1 + f * (b.1 - a.1), sp.curve.point(t))));
        }
    } else {
        let phi = sp.phi_linear();
        out.push((0.0, sp.h0));
        let (mut t, mut s) = (0.0, 0.0);
        for j in 1..n {
            let s_j = sp.s_at_phi_linear(phi * j as f64 / n as f64);
            t = sp.curve.param_at_length_from(t, s_j - s);
            s = s_j;
            out.push((t, sp.linear(s_j)));
        }
    }
    out.retain(|&(t, _)| t < 1.0);
    out.dedup_by(|b, a| !(b.0 > a.0));
    out
}

/// Splits intervals where the tangent turns by more than 45°, counting nodes against `budget`.
fn limit_turning(
    c: &Curve,
    nodes: Vec<(f64, f64)>,
    min_chord: f64,
    used: &mut u64,
    limit: u64,
) -> Result<Vec<(f64, f64)>> {
    if c.is_line() {
        return Ok(nodes);
    }
    let mut out = Vec::with_capacity(nodes.len());
    for (i, &(ta, ha)) in nodes.iter().enumerate() {
        let (tb, hb) = nodes.get(i + 1).copied().unwrap_or((1.0, ha));
        // Depth-first over [ta, tb]: emit the left end of each accepted interval.
        let mut stack = vec![(ta, ha, tb, hb, 0u32)];
        while let Some((a, h_a, b, h_b, depth)) = stack.pop() {
            let m = 0.5 * (a + b);
            let split = depth < 40
                && m > a
                && m < b
                && turning(c, a, b, 8) > FRAC_PI_4 + 1e-9
                && dist(c.point(a), c.point(b)) > min_chord;
            if split {
                *used += 1;
                if *used > limit {
                    return Err(Error::TooLarge { requested: *used, limit, what: "boundary nodes" });
                }
                let hm = 0.5 * (h_a + h_b);
                stack.push((m, hm, b, h_b, depth + 1));
                stack.push((a, h_a, m, hm, depth + 1));
            } else {
                out.push((a, h_a));
            }
        }
    }
    Ok(out)
}

/// Places the boundary nodes of `domain` (validated first) and makes the chords a valid planar
/// straight-line boundary. Fails with [`Error::TooLarge`] before allocating when more than
/// `max_nodes` nodes would be needed, with [`Error::SelfIntersection`] when loops cross or touch.
pub fn discretize(domain: &Domain, max_nodes: u32) -> Result<Boundary> {
    domain.validate()?;
    let grid = domain.size_field.as_ref();
    let bb = domain.bbox().unwrap_or([0.0; 4]);
    let diag = math::hypot(bb[2] - bb[0], bb[3] - bb[1]);
    let limit = max_nodes as u64;
    let spacing = |s: &Segment| {
        let curve = s.curve;
        let len = curve.length();
        let mut sp = Spacing { curve, len, h0: s.h_start, h1: s.h_end, grid: None };
        // The end spacings are clamped by the field too, so the closed forms see them.
        if let Some(g) = grid {
            sp.h0 = g.h_at(curve.start()).map_or(sp.h0, |v| v.min(sp.h0));
            sp.h1 = g.h_at(curve.end()).map_or(sp.h1, |v| v.min(sp.h1));
        }
        sp.grid = grid;
        sp
    };

    // Pass 1: count.
    let mut plans = Vec::new();
    let mut total: u64 = 0;
    for lp in &domain.loops {
        let closed = lp.segments.len() == 1;
        for s in &lp.segments {
            let p = plan(&spacing(s), closed);
            total = total.saturating_add(p.n);
            if total > limit {
                return Err(Error::TooLarge { requested: total, limit, what: "boundary nodes" });
            }
            plans.push(p);
        }
    }

    // Pass 2: place.
    let mut b = Boundary::default();
    let mut used = total;
    let mut k = 0;
    for (l, lp) in domain.loops.iter().enumerate() {
        let corners = domain.loop_corners(l);
        let mut nodes = Vec::new();
        for (i, s) in lp.segments.iter().enumerate() {
            let start = corners.get(i).copied().unwrap_or(s.curve.start());
            let sp = spacing(s);
            let id = b.curves.len() as u32;
            let placed = place(&sp, &plans[k]);
            let min_chord = 1e-9 * diag;
            let placed = limit_turning(&s.curve, placed, min_chord, &mut used, limit)?;
            for (t, h) in placed {
                let point = if t == 0.0 { start } else { s.curve.point(t) };
                nodes.push(BoundaryNode { point, curve: id, t, h });
            }
            b.curves.push(s.curve);
            b.markers.push(s.marker);
            k += 1;
        }
        b.loops.push(nodes);
    }
    repair_contacts(&mut b, 1e-9 * diag, &mut used, limit)?;
    // The chords are now a valid straight-line boundary; the exact curves between the nodes may
    // still touch or cross (a circle tangent to a side). Closer than 1e-9 of the domain's size
    // counts as touching, as for the chords. (Far from the origin, rounding may hide a contact
    // of this size; a larger tolerance there would flag the pieces by a sharp corner instead.)
    if let Some((loop_a, loop_b, at)) = curve_contact(&b, 1e-9 * diag) {
        return Err(Error::SelfIntersection { loop_a, loop_b, at });
    }
    Ok(b)
}

/// Chords `(loop, chord, split parameter)` whose lens (the region between the chord and its
/// curve) holds another loop entirely. Such a loop crosses no chord, yet the straight-line
/// boundary would nest it differently from the exact curves. A loop without contacts lies in a
/// lens exactly when its first node does; the lens is approximated by 16 curve points.
fn swallowed_loops(b: &Boundary, min_chord: f64) -> Vec<(u32, u32, f64)> {
    let mut out = Vec::new();
    if b.loops.len() < 2 {
        return out;
    }
    let mut reps: Vec<(Point, u32)> =
        b.loops.iter().enumerate().filter_map(|(l, n)| n.first().map(|n| (n.point, l as u32))).collect();
    crate::sort::sort_by_u64_key(&mut reps, |r| crate::sort::f64_key(r.0[0]));
    for (l, nodes) in b.loops.iter().enumerate() {
        for i in 0..nodes.len() {
            let Some((c, t0, t1)) = b.edge_span(l, i) else { continue };
            let Some(curve) = b.curves.get(c as usize) else { continue };
            let (pa, pb) = (nodes[i].point, nodes[(i + 1) % nodes.len()].point);
            let len = dist(pa, pb);
            if curve.is_line() || !(len > min_chord) {
                continue;
            }
            // Cheap filter: the chord's box grown by half its length holds the lens (the
            // tangent turns by at most 45° along it).
            let g = 0.5 * len;
            let bx = [pa[0].min(pb[0]) - g, pa[1].min(pb[1]) - g, pa[0].max(pb[0]) + g, pa[1].max(pb[1]) + g];
            let from = reps.partition_point(|r| r.0[0] < bx[0]);
            let mut poly: Vec<Point> = Vec::new();
            for r in reps[from..].iter().take_while(|r| r.0[0] <= bx[2]) {
                if r.1 == l as u32 || r.0[1] < bx[1] || r.0[1] > bx[3] {
                    continue;
                }
                if poly.is_empty() {
                    poly.push(pa);
                    poly.extend((1..16).map(|k| curve.point(t0 + (t1 - t0) * k as f64 / 16.0)));
                    poly.push(pb);
                }
                if in_polygon(&poly, r.0) {
                    let tm = 0.5 * (t0 + t1);
                    if tm > t0 && tm < t1 {
                        out.push((l as u32, i as u32, tm));
                    }
                    break;
                }
            }
        }
    }
    out
}

/// Even–odd point in polygon, in floats (only used to decide whether to refine).
fn in_polygon(poly: &[Point], p: Point) -> bool {
    let mut inside = false;
    let n = poly.len();
    for i in 0..n {
        let (a, c) = (poly[i], poly[(i + 1) % n]);
        if (a[1] > p[1]) != (c[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) * (c[0] - a[0]) / (c[1] - a[1]);
            if x > p[0] {
                inside = !inside;
            }
        }
    }
    inside
}

/// Splits chords on curves that meet other chords until no contacts remain.
fn repair_contacts(b: &mut Boundary, min_chord: f64, used: &mut u64, limit: u64) -> Result<()> {
    let mut first_count = None;
    for _ in 0..MAX_ROUNDS {
        let pts: Vec<Vec<Point>> = b.loops.iter().map(|l| l.iter().map(|n| n.point).collect()).collect();
        let contacts = find_contacts(&pts, 1 << 16);
        // Contacts from coarse chords go away as chords split; curves that overlap along a stretch
        // make them multiply instead. That is a real intersection: stop before the node budget.
        let first = *first_count.get_or_insert(contacts.len());
        if let Some(c) = contacts.first() {
            if contacts.len() > 64 && contacts.len() > 2 * first {
                return Err(Error::SelfIntersection {
                    loop_a: c.a.0 as usize,
                    loop_b: c.b.0 as usize,
                    at: c.at,
                });
            }
        }
        let mut splits = Vec::new();
        if contacts.is_empty() {
            // No crossings; a whole loop may still sit between a chord and its curve.
            splits = swallowed_loops(b, min_chord);
            if splits.is_empty() {
                return Ok(());
            }
        }
        let splittable = |(l, i): (u32, u32)| -> Option<(u32, u32, f64)> {
            let (c, t0, t1) = b.edge_span(l as usize, i as usize)?;
            let curve = b.curves.get(c as usize)?;
            let tm = 0.5 * (t0 + t1);
            let long = {
                let nodes = &b.loops[l as usize];
                dist(nodes[i as usize].point, nodes[(i as usize + 1) % nodes.len()].point) > min_chord
            };
            (!curve.is_line() && tm > t0 && tm < t1 && long).then_some((l, i, tm))
        };
        for c in &contacts {
            let (sa, sb) = (splittable(c.a), splittable(c.b));
            if sa.is_none() && sb.is_none() {
                return Err(Error::SelfIntersection {
                    loop_a: c.a.0 as usize,
                    loop_b: c.b.0 as usize,
                    at: c.at,
                });
            }
            splits.extend(sa);
            splits.extend(sb);
        }
        crate::sort::sort_by_u64_key(&mut splits, |x| crate::sort::pair_key(x.0, x.1));
        splits.dedup_by(|x, y| (x.0, x.1) == (y.0, y.1));
        *used += splits.len() as u64;
        if *used > limit {
            return Err(Error::TooLarge { requested: *used, limit, what: "boundary nodes" });
        }
        let mut it = splits.iter().peekable();
        for (l, nodes) in b.loops.iter_mut().enumerate() {
            if it.peek().map_or(true, |s| s.0 as usize != l) {
                continue;
            }
            let mut out = Vec::with_capacity(nodes.len() + 8);
            let n = nodes.len();
            for i in 0..n {
                out.push(nodes[i]);
                if let Some(&(_, _, tm)) = it.next_if(|s| s.0 as usize == l && s.1 as usize == i) {
                    let (a, nb) = (nodes[i], nodes[(i + 1) % n]);
                    let curve = b.curves[a.curve as usize];
                    out.push(BoundaryNode {
                        point: curve.point(tm),
                        curve: a.curve,
                        t: tm,
                        h: 0.5 * (a.h + nb.h),
                    });
                }
            }
            *nodes = out;
        }
    }
    let pts: Vec<Vec<Point>> = b.loops.iter().map(|l| l.iter().map(|n| n.point).collect()).collect();
    match find_contacts(&pts, 1).first() {
        None => Ok(()),
        Some(c) => Err(Error::SelfIntersection { loop_a: c.a.0 as usize, loop_b: c.b.0 as usize, at: c.at }),
    }
}
