//! Even–odd point-in-loop test on the exact curves (used to find how loops nest).
//!
//! A horizontal ray from the point towards +x is crossed by y-monotone pieces of the curves; the
//! half-open rule (a piece counts when exactly one of its ends lies strictly above the point)
//! keeps shared vertices from being counted twice. Straight pieces use the exact orientation
//! predicate; curved pieces locate the crossing by bisection.

use super::Loop;
use crate::geometry::{orient, Orientation, Point};

/// True when `p` is inside `lp`, whose exact segment start vertices are `corners` (undefined for
/// points on the loop itself).
pub(crate) fn loop_contains(lp: &Loop, corners: &[Point], p: Point) -> bool {
    let n = lp.segments.len();
    let mut inside = false;
    for (i, s) in lp.segments.iter().enumerate() {
        let start = corners.get(i).copied().unwrap_or(s.curve.start());
        let end = corners.get((i + 1) % n).copied().unwrap_or(s.curve.end());
        let c = &s.curve;
        let turns = c.y_turns();
        let (mut t0, mut p0) = (0.0, start);
        for k in 0..=turns.len() {
            let (t1, p1) = match turns.get(k) {
                Some(&t) => (t, c.point(t)),
                None => (1.0, end),
            };
            if (p0[1] > p[1]) != (p1[1] > p[1]) {
                let right = if c.is_line() {
                    let (lo, hi) = if p0[1] < p1[1] { (p0, p1) } else { (p1, p0) };
                    orient(lo, hi, p) == Orientation::Ccw
                } else {
                    crossing_x(c, t0, t1, p0[1] < p1[1], p[1]) > p[0]
                };
                if right {
                    inside = !inside;
                }
            }
            t0 = t1;
            p0 = p1;
        }
    }
    inside
}

/// The x where the y-monotone piece `[t0, t1]` of `c` reaches height `y` (bisection).
fn crossing_x(c: &super::Curve, mut t0: f64, mut t1: f64, increasing: bool, y: f64) -> f64 {
    for _ in 0..80 {
        let m = 0.5 * (t0 + t1);
        if !(m > t0 && m < t1) {
            break;
        }
        if (c.point(m)[1] > y) == increasing {
            t1 = m;
        } else {
            t0 = m;
        }
    }
    c.point(0.5 * (t0 + t1))[0]
}
