//! Element shape quality: the paper's index (eq. 5) and corner angles.
//!
//! `Q = (4/√3)·A / L²` with `A` the signed area of the corner triangle and `L` its longest side:
//! 1 for an equilateral triangle, 0 for a degenerate one, negative for a clockwise (inverted) one.
//! A 6-node element is measured by its corner triangle. Angles are in degrees.

use crate::geometry::{area2, dist2, math, max, Pair, Point};
use crate::mesh::Mesh;
use serde::Serialize;

/// The paper's normaliser `f = 4/√3`.
const F: f64 = 2.309_401_076_758_503; // 4 / sqrt(3)

/// Summary of a mesh's element quality. Empty meshes give zeros everywhere.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct QualityStats {
    pub elements: u32,
    pub nodes: u32,
    /// Smallest and mean `Q` over the elements.
    pub q_min: f64,
    pub q_mean: f64,
    /// Smallest and largest corner angle of any element, degrees.
    pub min_angle: f64,
    pub max_angle: f64,
    /// Elements per `Q` bin: `[0, 0.1), [0.1, 0.2), …, [0.9, 1]` (Q < 0 counts in the first bin).
    pub histogram: [u32; 10],
    /// Corner angles (three per element) per 10° bin: `[0, 10), …, [170, 180]`.
    pub angle_histogram: [u32; 18],
    /// Up to 10 element ids, worst `Q` first, ties by id.
    pub worst: Vec<u32>,
}

/// The quality index of triangle abc (eq. 5): 1 when equilateral, ≤ 0 when degenerate or clockwise.
pub fn triangle_quality(a: Point, b: Point, c: Point) -> f64 {
    quality_of(area2(a, b, c), max(max(dist2(a, b), dist2(b, c)), dist2(c, a)))
}

/// [`triangle_quality`] from twice the signed area and the squared longest side (for callers that
/// already have the sides).
#[inline]
pub(crate) fn quality_of(area2: f64, l2: f64) -> f64 {
    if l2.is_nan() || l2 <= 0.0 {
        return 0.0;
    }
    let q = F * 0.5 * area2 / l2;
    if q.is_finite() {
        q
    } else {
        0.0
    }
}

/// [`quality_of`] in each lane of a pair, for squared longest sides that are `+0`, positive or
/// `+∞` (never NaN or negative): the same bits per lane.
#[inline(always)]
pub(crate) fn quality_of_pair(area2: Pair, l2: Pair) -> Pair {
    // A zero l2 gives an infinite or NaN quotient, which becomes 0 as in `quality_of`.
    (Pair::splat(F * 0.5) * area2 / l2).finite_or_zero()
}

/// The interior angles of triangle abc at a, b and c, in degrees (each in [0, 180]; they sum to
/// 180 up to rounding for any non-degenerate triangle, whatever its orientation).
pub fn triangle_angles(a: Point, b: Point, c: Point) -> [f64; 3] {
    let angle = |p: Point, q: Point, r: Point| {
        // Angle at p between pq and pr, from atan2(|cross|, dot): accurate even when tiny.
        let u = [q[0] - p[0], q[1] - p[1]];
        let v = [r[0] - p[0], r[1] - p[1]];
        let cross = (u[0] * v[1] - u[1] * v[0]).abs();
        let dot = u[0] * v[0] + u[1] * v[1];
        let t = math::atan2(cross, dot).to_degrees();
        if t.is_finite() {
            t
        } else {
            0.0
        }
    };
    [angle(a, b, c), angle(b, c, a), angle(c, a, b)]
}

/// The three corners of element `e`, or `None` when an id is out of range.
fn corners(mesh: &Mesh, e: usize) -> Option<[Point; 3]> {
    let k = mesh.nodes_per_element();
    let v = mesh.elements.get(k * e..k * e + 3)?;
    let p = |i: u32| -> Option<Point> {
        let i = i as usize;
        Some([*mesh.coords.get(2 * i)?, *mesh.coords.get(2 * i + 1)?])
    };
    Some([p(v[0])?, p(v[1])?, p(v[2])?])
}

/// `Q` per element (eq. 5; the corner triangle of a 6-node element). Elements with node ids out
/// of range get 0.
pub fn element_quality(mesh: &Mesh) -> Vec<f64> {
    (0..mesh.element_count())
        .map(|e| corners(mesh, e).map_or(0.0, |[a, b, c]| triangle_quality(a, b, c)))
        .collect()
}

/// `[min, max]` corner angle per element, degrees.
pub fn element_angle_range(mesh: &Mesh) -> Vec<[f64; 2]> {
    (0..mesh.element_count())
        .map(|e| {
            corners(mesh, e).map_or([0.0, 0.0], |[a, b, c]| {
                let t = triangle_angles(a, b, c);
                [t[0].min(t[1]).min(t[2]), t[0].max(t[1]).max(t[2])]
            })
        })
        .collect()
}

/// The histogram bin of `x` for `bins` bins of width `width` starting at 0 (clamped to the ends).
fn bin(x: f64, width: f64, bins: usize) -> usize {
    let i = (x / width).floor();
    if i >= bins as f64 {
        bins - 1
    } else if i >= 0.0 {
        i as usize
    } else {
        0
    }
}

/// Counts, `Q` and angle extremes, histograms and the worst elements of `mesh`.
pub fn quality_stats(mesh: &Mesh) -> QualityStats {
    let q = element_quality(mesh);
    let ne = q.len();
    let mut s = QualityStats {
        elements: u32::try_from(ne).unwrap_or(u32::MAX),
        nodes: u32::try_from(mesh.node_count()).unwrap_or(u32::MAX),
        ..QualityStats::default()
    };
    if ne == 0 {
        return s;
    }
    s.q_min = f64::INFINITY;
    s.min_angle = f64::INFINITY;
    s.max_angle = f64::NEG_INFINITY;
    let mut sum = 0.0;
    for (e, &qe) in q.iter().enumerate() {
        s.q_min = s.q_min.min(qe);
        sum += qe;
        s.histogram[bin(qe, 0.1, 10)] += 1;
        let angles = corners(mesh, e).map_or([0.0; 3], |[a, b, c]| triangle_angles(a, b, c));
        for t in angles {
            s.min_angle = s.min_angle.min(t);
            s.max_angle = s.max_angle.max(t);
            s.angle_histogram[bin(t, 10.0, 18)] += 1;
        }
    }
    s.q_mean = sum / ne as f64;
    let mut order = crate::sort::order_by_key(s.elements, |e| crate::sort::f64_key(q[e as usize]));
    order.truncate(10);
    s.worst = order;
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::NONE;

    fn mesh(coords: Vec<f64>, elements: Vec<u32>) -> Mesh {
        let n = coords.len() / 2;
        let ne = elements.len() / 3;
        Mesh {
            coords,
            order: 1,
            elements,
            neighbors: vec![NONE; 3 * ne],
            node_markers: vec![0; n],
            ..Mesh::default()
        }
    }

    #[test]
    fn equilateral_is_one() {
        let h = 3f64.sqrt() / 2.0;
        let q = triangle_quality([0.0, 0.0], [1.0, 0.0], [0.5, h]);
        assert!((q - 1.0).abs() < 1e-15, "{q}");
        let t = triangle_angles([0.0, 0.0], [1.0, 0.0], [0.5, h]);
        for a in t {
            assert!((a - 60.0).abs() < 1e-12, "{a}");
        }
    }

    #[test]
    fn right_isosceles_closed_form() {
        // A = 1/2, L² = 2: Q = (4/√3)(1/4) = 1/√3.
        let q = triangle_quality([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]);
        assert!((q - 1.0 / 3f64.sqrt()).abs() < 1e-15, "{q}");
        let t = triangle_angles([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]);
        assert!((t[0] - 90.0).abs() < 1e-12 && (t[1] - 45.0).abs() < 1e-12 && (t[2] - 45.0).abs() < 1e-12);
    }

    #[test]
    fn orientation_and_degeneracy() {
        assert!(triangle_quality([0.0, 0.0], [0.0, 1.0], [1.0, 0.0]) < 0.0);
        assert_eq!(triangle_quality([0.0, 0.0], [1.0, 0.0], [2.0, 0.0]), 0.0);
        assert_eq!(triangle_quality([1.0, 1.0], [1.0, 1.0], [1.0, 1.0]), 0.0);
        assert_eq!(triangle_angles([0.0, 0.0], [1.0, 0.0], [2.0, 0.0]), [0.0, 180.0, 0.0]);
    }

    #[test]
    fn angles_sum_to_180() {
        let pts = [
            [[0.0, 0.0], [1.0, 0.0], [0.3, 0.01]],
            [[-5.0, 2.0], [7.0, 3.5], [1.0, 40.0]],
            [[1e-9, 0.0], [2e-9, 1e-9], [0.0, 3e-9]],
            [[0.0, 0.0], [1e6, 1.0], [0.5e6, 0.2]],
        ];
        for [a, b, c] in pts {
            let t = triangle_angles(a, b, c);
            assert!((t.iter().sum::<f64>() - 180.0).abs() < 1e-9, "{t:?}");
        }
    }

    #[test]
    fn stats_of_two_triangles() {
        // Unit square split along its diagonal: two right isosceles triangles.
        let m = mesh(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], vec![0, 1, 2, 0, 2, 3]);
        let s = quality_stats(&m);
        let r = 1.0 / 3f64.sqrt();
        assert_eq!((s.elements, s.nodes), (2, 4));
        assert!((s.q_min - r).abs() < 1e-15 && (s.q_mean - r).abs() < 1e-15);
        assert!((s.min_angle - 45.0).abs() < 1e-12 && (s.max_angle - 90.0).abs() < 1e-12);
        let mut h = [0; 10];
        h[5] = 2; // 0.577…
        assert_eq!(s.histogram, h);
        let mut a = [0; 18];
        a[4] = 4; // four 45° angles
        a[9] = 2; // two 90° angles
        assert_eq!(s.angle_histogram, a);
        assert_eq!(s.worst, vec![0, 1]);
    }

    #[test]
    fn worst_sorted_and_capped() {
        // 12 triangles of decreasing height: element i has apex height 1/(i+1), so Q falls with i.
        let mut coords = Vec::new();
        let mut elements = Vec::new();
        for i in 0..12u32 {
            let x = 3.0 * i as f64;
            coords.extend_from_slice(&[x, 0.0, x + 1.0, 0.0, x + 0.5, 1.0 / (i as f64 + 1.0)]);
            elements.extend_from_slice(&[3 * i, 3 * i + 1, 3 * i + 2]);
        }
        let s = quality_stats(&mesh(coords, elements));
        assert_eq!(s.worst, vec![11, 10, 9, 8, 7, 6, 5, 4, 3, 2]);
        assert_eq!(s.histogram.iter().sum::<u32>(), 12);
        assert_eq!(s.angle_histogram.iter().sum::<u32>(), 36);
    }

    #[test]
    fn six_node_uses_corners_and_bad_ids_do_not_panic() {
        let h = 3f64.sqrt() / 2.0;
        let mut m = mesh(vec![0.0, 0.0, 1.0, 0.0, 0.5, h, 0.5, 0.0, 0.75, h / 2.0, 0.25, h / 2.0], vec![]);
        m.order = 2;
        m.elements = vec![0, 1, 2, 3, 4, 5];
        m.neighbors = vec![NONE; 3];
        assert!((element_quality(&m)[0] - 1.0).abs() < 1e-15);
        m.elements = vec![0, 1, 99, 3, 4, 5];
        assert_eq!(element_quality(&m), vec![0.0]);
        assert_eq!(quality_stats(&Mesh::default()).elements, 0);
    }
}
