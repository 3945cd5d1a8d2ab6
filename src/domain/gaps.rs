//! Contacts of the exact curves between boundary nodes.
//!
//! The chord check ([`super::crossings`]) is exact for the straight-line boundary, but a curve
//! can touch or cross another piece of boundary where no node falls: a circle tangent to a side,
//! an arc dipping across a line, two Béziers touching. Here every pair of boundary pieces (a
//! piece is the exact curve between two consecutive nodes) that are not neighbours in their loop
//! and whose boxes overlap is measured: the gap between them is found by sampling both pieces
//! and zooming into the sample pairs that may be closest, with a bound on how far each piece
//! strays from its samples. Pieces closer than what the coordinates can resolve are taken to
//! meet.

use super::crossings::{overlapping_boxes, segment_contact};
use super::discretize::Boundary;
use super::Curve;
use crate::geometry::{dist, math, Point};

/// Samples per piece and zoom level.
const K: usize = 8;
/// Most sample pairs examined per pair of pieces (the zoom is depth-first).
const MAX_VISITS: usize = 512;

/// One boundary piece: the curve between two consecutive nodes of a loop.
struct Piece {
    curve: Curve,
    t0: f64,
    t1: f64,
    /// The chord's ends (the nodes, exact corners included).
    a: Point,
    b: Point,
    /// How far the curve strays from its chord (0 for lines).
    bulge: f64,
}

impl Piece {
    fn point(&self, t: f64) -> Point {
        if t == self.t0 {
            self.a
        } else if t == self.t1 {
            self.b
        } else {
            self.curve.point(t)
        }
    }
}

/// Distance from `p` to the line through `a` and `b` (to `a` when they coincide).
fn line_distance(a: Point, b: Point, p: Point) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len = math::hypot(dx, dy);
    if len > 0.0 {
        ((p[0] - a[0]) * dy - (p[1] - a[1]) * dx).abs() / len
    } else {
        dist(a, p)
    }
}

fn point_segment(p: Point, a: Point, b: Point) -> (f64, Point) {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let s = if l2 > 0.0 { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0) } else { 0.0 };
    let q = [a[0] + s * dx, a[1] + s * dy];
    (dist(p, q), q)
}

/// Distance between segments ab and cd (0 when they cross), and a point where it is reached.
fn segment_distance(a: Point, b: Point, c: Point, d: Point) -> (f64, Point) {
    if let Some(at) = segment_contact(a, b, c, d) {
        return (0.0, at);
    }
    let cands =
        [point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b), point_segment(d, a, b)];
    cands.into_iter().fold((f64::INFINITY, a), |m, x| if x.0 < m.0 { x } else { m })
}

/// Points of `p` over `[s0, s1]` (`K + 1` on a curve, the two ends on a line), how many
/// sub-pieces they make, and how far the curve may stray from the polyline through them: a
/// quarter of the samples' distance from the window's chord (each of the `K` sub-pieces bends
/// about `1/K²` as much as the whole; the tangent turns by at most 45° along a piece).
fn sample(p: &Piece, s0: f64, s1: f64) -> ([Point; K + 1], usize, f64) {
    let mut pts = [[0.0; 2]; K + 1];
    if p.curve.is_line() {
        pts[0] = p.point(s0);
        pts[1] = p.point(s1);
        return (pts, 1, 0.0);
    }
    for (k, q) in pts.iter_mut().enumerate() {
        let t = if k == K { s1 } else { s0 + (s1 - s0) * k as f64 / K as f64 };
        *q = p.point(t);
    }
    let bulge = pts[1..K].iter().map(|&q| line_distance(pts[0], pts[K], q)).fold(0.0, f64::max);
    (pts, K, 0.25 * bulge)
}

/// Sub-window `k` of `n` of `[s0, s1]`, widened by a quarter on each side so that a closest
/// point on a sample is not lost between windows.
fn window(s0: f64, s1: f64, n: usize, k: usize) -> (f64, f64) {
    if n == 1 {
        return (s0, s1);
    }
    let w = (s1 - s0) / n as f64;
    ((s0 + (k as f64 - 0.25) * w).max(s0), (s0 + (k as f64 + 1.25) * w).min(s1))
}

/// Where pieces `x` and `y` come within `tol` of each other, if they do: depth-first over
/// parameter windows, keeping the sample pairs whose distance, give or take how far the curves
/// stray from their samples, may be below `tol`.
fn meet(x: &Piece, y: &Piece, tol: f64) -> Option<Point> {
    let mut stack = vec![(x.t0, x.t1, y.t0, y.t1)];
    let mut visits = 0;
    while let Some((a0, a1, b0, b1)) = stack.pop() {
        let (pa, na, ea) = sample(x, a0, a1);
        let (pb, nb, eb) = sample(y, b0, b1);
        for i in 0..na {
            for j in 0..nb {
                let (d, at) = segment_distance(pa[i], pa[i + 1], pb[j], pb[j + 1]);
                if d - ea - eb > tol {
                    continue; // these sub-pieces are apart
                }
                if d + ea + eb <= tol {
                    return Some(at);
                }
                let (c0, c1) = window(a0, a1, na, i);
                let (e0, e1) = window(b0, b1, nb, j);
                // Windows that no longer shrink in floating point: decide on the samples.
                if ((c0, c1) == (a0, a1) && (e0, e1) == (b0, b1)) || visits >= MAX_VISITS {
                    if d <= tol {
                        return Some(at);
                    }
                    continue;
                }
                visits += 1;
                stack.push((c0, c1, e0, e1));
            }
        }
    }
    None
}

/// The first pair of boundary pieces (deterministic order) that come within `tol` of each other
/// between nodes, as `(loop_a, loop_b, where)`. Neighbouring pieces of a loop (which share a
/// node) are not compared, nor two straight pieces (the chord check decides those exactly).
pub(crate) fn curve_contact(b: &Boundary, tol: f64) -> Option<(usize, usize, Point)> {
    if b.curves.iter().all(Curve::is_line) {
        return None;
    }
    let mut pieces = Vec::new();
    let mut ids = Vec::new();
    for (l, nodes) in b.loops.iter().enumerate() {
        for i in 0..nodes.len() {
            let Some((c, t0, t1)) = b.edge_span(l, i) else { continue };
            let Some(&curve) = b.curves.get(c as usize) else { continue };
            let (a, e) = (nodes[i].point, nodes[(i + 1) % nodes.len()].point);
            let mut piece = Piece { curve, t0, t1, a, b: e, bulge: 0.0 };
            if !curve.is_line() {
                let (pts, _, _) = sample(&piece, t0, t1);
                // Generous: the samples' distance from the chord, plus what lies between them.
                let sampled = pts.iter().map(|&q| line_distance(a, e, q)).fold(0.0, f64::max);
                piece.bulge = 1.5 * sampled;
            }
            pieces.push(piece);
            ids.push((l, i, nodes.len()));
        }
    }
    let boxes: Vec<[f64; 4]> = pieces
        .iter()
        .map(|p| {
            let g = p.bulge + tol;
            [p.a[0].min(p.b[0]) - g, p.a[1].min(p.b[1]) - g, p.a[0].max(p.b[0]) + g, p.a[1].max(p.b[1]) + g]
        })
        .collect();
    let mut found = None;
    overlapping_boxes(&boxes, |i, j| {
        let (x, y) = (&pieces[i], &pieces[j]);
        let ((la, ia, n), (lb, ib, _)) = (ids[i], ids[j]);
        let neighbours = la == lb && ((ia + 1) % n == ib || (ib + 1) % n == ia);
        if neighbours || (x.curve.is_line() && y.curve.is_line()) {
            return true;
        }
        if segment_distance(x.a, x.b, y.a, y.b).0 > x.bulge + y.bulge + tol {
            return true;
        }
        match meet(x, y, tol) {
            Some(at) => {
                found = Some((la, lb, at));
                false
            }
            None => true,
        }
    });
    found
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A quarter of the unit circle around its bottom point (-138.6° … -48.6°: no sample at -90°).
    fn bottom_arc() -> Piece {
        let curve = Curve::Arc {
            center: [0.0, 0.0],
            rx: 1.0,
            ry: 1.0,
            phi: 0.0,
            theta0: -0.77 * PI,
            dtheta: 0.5 * PI,
        };
        Piece { curve, t0: 0.0, t1: 1.0, a: curve.point(0.0), b: curve.point(1.0), bulge: 0.0 }
    }

    fn line(a: Point, b: Point) -> Piece {
        Piece { curve: Curve::Line { a, b }, t0: 0.0, t1: 1.0, a, b, bulge: 0.0 }
    }

    #[test]
    fn tangent_line_meets_at_the_tangent_point_and_a_gap_of_twice_tol_does_not() {
        let tol = 1e-9;
        // The line y = -1 - g, from x = -0.3 to 0.2 (the tangent point (0, -1) lies between the
        // arc's samples, which fall every 11.25° from -138.6°).
        for (g, meets) in [(0.0, true), (0.5 * tol, true), (2.0 * tol, false), (1e-3, false)] {
            let y = -1.0 - g;
            let at = meet(&bottom_arc(), &line([-0.3, y], [0.2, y]), tol);
            assert_eq!(at.is_some(), meets, "gap {g:e}: {at:?}");
            if let Some(p) = at {
                assert!(p[0].abs() < 1e-4 && (p[1] + 1.0).abs() < 1e-6, "gap {g:e}: at {p:?}");
            }
        }
    }

    #[test]
    fn crossing_and_separate_arcs() {
        // The unit circle's bottom against the top of a circle of radius 1 about (0, -2 + d).
        let top = |d: f64| {
            let curve = Curve::Arc {
                center: [0.0, -2.0 + d],
                rx: 1.0,
                ry: 1.0,
                phi: 0.0,
                theta0: 0.27 * PI,
                dtheta: 0.4 * PI,
            };
            Piece { curve, t0: 0.0, t1: 1.0, a: curve.point(0.0), b: curve.point(1.0), bulge: 0.0 }
        };
        assert!(meet(&bottom_arc(), &top(0.01), 1e-9).is_some(), "overlapping by 0.01");
        assert!(meet(&bottom_arc(), &top(0.0), 1e-9).is_some(), "tangent");
        assert!(meet(&bottom_arc(), &top(-1e-6), 1e-9).is_none(), "1e-6 apart");
    }
}
