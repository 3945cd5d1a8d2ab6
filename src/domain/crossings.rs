//! Contacts between boundary chords, with exact predicates, in near-linear time.
//!
//! Chord `i` of a loop joins node `i` to node `i + 1` (cyclically). Consecutive chords of a loop
//! may share their common node and nothing else (no fold-back along a line); every other pair
//! must be disjoint, endpoints included. Chords are registered in the cells of a uniform grid
//! that their bounding boxes overlap (cell size about the mean chord length, coarsened until the
//! registrations stay within a small multiple of the chord count); a pair is tested only in the
//! one cell holding the lower-left corner of the overlap of the two boxes, so it is tested once.

use crate::geometry::{orient, Orientation, Point};

/// A chord: `(loop, index in the loop)`.
pub(crate) type ChordId = (u32, u32);

/// Two chords that cross or touch, and roughly where.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Contact {
    pub a: ChordId,
    pub b: ChordId,
    pub at: Point,
}

struct Chords<'a> {
    loops: &'a [Vec<Point>],
    /// Flat chord id → (loop, index).
    ids: Vec<ChordId>,
}

impl Chords<'_> {
    fn ends(&self, c: ChordId) -> (Point, Point) {
        let l = &self.loops[c.0 as usize];
        let i = c.1 as usize;
        (l[i], l[(i + 1) % l.len()])
    }
}

fn bbox(a: Point, b: Point) -> [f64; 4] {
    [a[0].min(b[0]), a[1].min(b[1]), a[0].max(b[0]), a[1].max(b[1])]
}

fn on_segment(a: Point, b: Point, p: Point) -> bool {
    p[0] >= a[0].min(b[0]) && p[0] <= a[0].max(b[0]) && p[1] >= a[1].min(b[1]) && p[1] <= a[1].max(b[1])
}

/// Where closed segments ab and cd meet, if they do (exact decision, approximate point).
pub(crate) fn segment_contact(a: Point, b: Point, c: Point, d: Point) -> Option<Point> {
    use Orientation::Collinear as C;
    let (o1, o2, o3, o4) = (orient(a, b, c), orient(a, b, d), orient(c, d, a), orient(c, d, b));
    if o1 != o2 && o3 != o4 {
        return Some(if o1 == C {
            c
        } else if o2 == C {
            d
        } else if o3 == C {
            a
        } else if o4 == C {
            b
        } else {
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            let (fx, fy) = (d[0] - c[0], d[1] - c[1]);
            let t = ((c[0] - a[0]) * fy - (c[1] - a[1]) * fx) / (ex * fy - ey * fx);
            [a[0] + t * ex, a[1] + t * ey]
        });
    }
    if o1 == C && on_segment(a, b, c) {
        return Some(c);
    }
    if o2 == C && on_segment(a, b, d) {
        return Some(d);
    }
    if o3 == C && on_segment(c, d, a) {
        return Some(a);
    }
    if o4 == C && on_segment(c, d, b) {
        return Some(b);
    }
    None
}

/// Consecutive chords pq and qr fold back onto each other.
fn folds(p: Point, q: Point, r: Point) -> bool {
    orient(p, q, r) == Orientation::Collinear
        && (p[0] - q[0]) * (r[0] - q[0]) + (p[1] - q[1]) * (r[1] - q[1]) > 0.0
}

fn pair_contact(ch: &Chords, x: ChordId, y: ChordId) -> Option<Point> {
    let (a, b) = ch.ends(x);
    let (c, d) = ch.ends(y);
    if x.0 == y.0 {
        let n = ch.loops[x.0 as usize].len() as u32;
        let next = |i: u32| (i + 1) % n;
        let (fwd, back) = (next(x.1) == y.1, next(y.1) == x.1);
        if fwd || back {
            // fwd: x = (a, b), y = (b, d); back: y = (c, d), x = (d, b).
            let mut hit = None;
            if fwd && folds(a, b, d) {
                hit = Some(b);
            }
            if back && folds(c, d, b) {
                hit = Some(d);
            }
            return hit;
        }
    }
    segment_contact(a, b, c, d)
}

/// All contacts (at most `limit`), in a deterministic order.
pub(crate) fn find_contacts(loops: &[Vec<Point>], limit: usize) -> Vec<Contact> {
    let mut ids = Vec::new();
    for (l, pts) in loops.iter().enumerate() {
        for i in 0..pts.len() {
            ids.push((l as u32, i as u32));
        }
    }
    let ch = Chords { loops, ids };
    let mut out = Vec::new();
    // Zero-length chords touch everything around them.
    for &c in &ch.ids {
        let (a, b) = ch.ends(c);
        if a == b {
            out.push(Contact { a: c, b: c, at: a });
            if out.len() >= limit {
                return out;
            }
        }
    }
    let boxes: Vec<[f64; 4]> = ch
        .ids
        .iter()
        .map(|&c| {
            let (a, b) = ch.ends(c);
            bbox(a, b)
        })
        .collect();
    overlapping_boxes(&boxes, |i, j| {
        if let Some(at) = pair_contact(&ch, ch.ids[i], ch.ids[j]) {
            out.push(Contact { a: ch.ids[i], b: ch.ids[j], at });
        }
        out.len() < limit
    });
    out
}

/// Calls `visit(i, j)` (`i < j` in registration order, each pair once, in a deterministic order)
/// for every pair of closed boxes `[x0, y0, x1, y1]` that overlap, until it returns false.
pub(crate) fn overlapping_boxes(boxes: &[[f64; 4]], mut visit: impl FnMut(usize, usize) -> bool) {
    let m = boxes.len();
    if m == 0 {
        return;
    }
    let all =
        boxes.iter().fold([f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY], |u, b| {
            [u[0].min(b[0]), u[1].min(b[1]), u[2].max(b[2]), u[3].max(b[3])]
        });
    let (w, h) = (all[2] - all[0], all[3] - all[1]);
    let mean = boxes.iter().map(|b| (b[2] - b[0]) + (b[3] - b[1])).sum::<f64>() / m as f64;
    let mut cs = mean.max(w.max(h) / (1u64 << 20) as f64).max(f64::MIN_POSITIVE);
    let (mut gx, mut cells_of);
    loop {
        gx = ((w / cs) as u64).saturating_add(1);
        let cell = |v: f64, o: f64, g: u64| (((v - o) / cs) as u64).min(g - 1);
        let gy = ((h / cs) as u64).saturating_add(1);
        let regs: u64 = boxes
            .iter()
            .map(|b| {
                (cell(b[2], all[0], gx) - cell(b[0], all[0], gx) + 1)
                    * (cell(b[3], all[1], gy) - cell(b[1], all[1], gy) + 1)
            })
            .fold(0u64, |s, r| s.saturating_add(r));
        cells_of = (gx, gy);
        if regs <= 16 * m as u64 + 1024 {
            break;
        }
        cs *= 2.0;
    }
    let (gxx, gy) = cells_of;
    let cell = |v: f64, o: f64, g: u64| (((v - o) / cs) as u64).min(g - 1);
    let mut regs: Vec<(u64, u32)> = Vec::new();
    for (k, b) in boxes.iter().enumerate() {
        for iy in cell(b[1], all[1], gy)..=cell(b[3], all[1], gy) {
            for ix in cell(b[0], all[0], gxx)..=cell(b[2], all[0], gxx) {
                regs.push((iy * gx + ix, k as u32));
            }
        }
    }
    crate::sort::sort_keyed(&mut regs);
    let mut s = 0;
    while s < regs.len() {
        let key = regs[s].0;
        let mut e = s;
        while e < regs.len() && regs[e].0 == key {
            e += 1;
        }
        let (ix, iy) = (key % gx, key / gx);
        for p in s..e {
            let i = regs[p].1 as usize;
            for r in &regs[p + 1..e] {
                let j = r.1 as usize;
                let (bi, bj) = (boxes[i], boxes[j]);
                if bi[0] > bj[2] || bj[0] > bi[2] || bi[1] > bj[3] || bj[1] > bi[3] {
                    continue;
                }
                if cell(bi[0].max(bj[0]), all[0], gxx) != ix || cell(bi[1].max(bj[1]), all[1], gy) != iy {
                    continue;
                }
                if !visit(i, j) {
                    return;
                }
            }
        }
        s = e;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_contacts_exact() {
        assert!(segment_contact([0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]).is_some());
        assert_eq!(segment_contact([0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [1.0, 5.0]), Some([1.0, 0.0]));
        assert_eq!(segment_contact([0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [2.0, 0.0]), Some([1.0, 0.0]));
        assert_eq!(segment_contact([0.0, 0.0], [1.0, 0.0], [1.5, 0.0], [2.0, 0.0]), None);
        assert_eq!(segment_contact([0.0, 0.0], [1.0, 1.0], [0.0, 1e-300], [1.0, 1.0 + f64::EPSILON]), None);
        // One ulp above the line y = x: no contact; on it: contact.
        let y = f64::from_bits(0.5f64.to_bits() + 1);
        assert_eq!(segment_contact([0.0, 0.0], [1.0, 1.0], [0.5, y], [0.5, 2.0]), None);
        assert!(segment_contact([0.0, 0.0], [1.0, 1.0], [0.5, 0.5], [0.5, 2.0]).is_some());
    }

    #[test]
    fn simple_polygon_has_no_contacts_bowtie_has_one() {
        let sq = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert!(find_contacts(std::slice::from_ref(&sq), 10).is_empty());
        let bow = vec![[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]];
        let c = find_contacts(&[bow], 10);
        assert_eq!(c.len(), 1);
        assert_eq!(c[0].at, [1.0, 1.0]);
        // A hole touching the outer square at a corner, and a fold-back spike.
        let hole = vec![[1.0, 1.0], [0.5, 0.8], [0.5, 0.5]];
        assert_eq!(find_contacts(&[sq.clone(), hole], 10).len(), 4);
        let spike = vec![[0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [1.0, 1.0]];
        assert!(!find_contacts(&[spike], 10).is_empty());
    }

    #[test]
    fn many_chords_on_a_fine_circle() {
        let n = 20000;
        let circle: Vec<Point> = (0..n)
            .map(|k| {
                let a = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
                [a.cos(), a.sin()]
            })
            .collect();
        let inner: Vec<Point> = circle.iter().map(|p| [0.999 * p[0], 0.999 * p[1]]).collect();
        assert!(find_contacts(&[circle.clone(), inner], 10).is_empty());
        let shifted: Vec<Point> = circle.iter().map(|p| [p[0] + 1.5, p[1]]).collect();
        let c = find_contacts(&[circle, shifted], 100);
        assert!(!c.is_empty() && c.len() <= 8);
        assert!(c.iter().all(|c| c.a.0 != c.b.0
            && (c.at[0] - 0.75).abs() < 1e-3
            && (c.at[1].abs() - 0.661).abs() < 1e-3));
    }
}
