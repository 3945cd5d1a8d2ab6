//! Exact orientation and in-circle tests (adaptive-precision, exact for all finite inputs
//! whose magnitudes stay in 2^-142 … 2^201).

use super::Point;
use robust::Coord;

/// On which side of a directed line a point lies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Orientation {
    /// To the left: a, b, c turn counter-clockwise.
    Ccw,
    /// To the right: a, b, c turn clockwise.
    Cw,
    /// Exactly on the line.
    Collinear,
}

#[inline]
fn c(p: Point) -> Coord<f64> {
    Coord { x: p[0], y: p[1] }
}

/// ε = 2^-53 and Shewchuk's first-stage error bounds for orient2d and incircle ("Adaptive
/// Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates", 1997).
const EPS: f64 = 1.0 / 9_007_199_254_740_992.0;
const CCW_BOUND_A: f64 = (3.0 + 16.0 * EPS) * EPS;
const ICC_BOUND_A: f64 = (10.0 + 96.0 * EPS) * EPS;

/// The exact sign of twice the area of abc, as a float whose sign is right (magnitude approximate).
/// The float determinant when it clears the first-stage error bound (the same test `robust`
/// starts with, inlined here because the mesher and the Delaunay builder call it millions of
/// times and nearly always decide there), else the adaptive exact predicate.
#[inline(always)]
pub fn orient_value(a: Point, b: Point, p: Point) -> f64 {
    let l = (a[0] - p[0]) * (b[1] - p[1]);
    let r = (a[1] - p[1]) * (b[0] - p[0]);
    let det = l - r;
    let bound = CCW_BOUND_A * (l.abs() + r.abs());
    if det > bound || -det > bound {
        det
    } else {
        robust::orient2d(c(a), c(b), c(p))
    }
}

/// Where `p` lies relative to the directed line a→b.
#[inline]
pub fn orient(a: Point, b: Point, p: Point) -> Orientation {
    let v = orient_value(a, b, p);
    if v > 0.0 {
        Orientation::Ccw
    } else if v < 0.0 {
        Orientation::Cw
    } else {
        Orientation::Collinear
    }
}

/// True when `d` lies strictly inside the circle through the CCW triangle abc: the first stage
/// inline, the adaptive exact predicate when it cannot decide.
#[inline(always)]
pub fn in_circle(a: Point, b: Point, c_: Point, d: Point) -> bool {
    let (adx, ady) = (a[0] - d[0], a[1] - d[1]);
    let (bdx, bdy) = (b[0] - d[0], b[1] - d[1]);
    let (cdx, cdy) = (c_[0] - d[0], c_[1] - d[1]);
    let (bc, cb) = (bdx * cdy, cdx * bdy);
    let (ca, ac) = (cdx * ady, adx * cdy);
    let (ab, ba) = (adx * bdy, bdx * ady);
    let alift = adx * adx + ady * ady;
    let blift = bdx * bdx + bdy * bdy;
    let clift = cdx * cdx + cdy * cdy;
    let det = alift * (bc - cb) + blift * (ca - ac) + clift * (ab - ba);
    let permanent =
        (bc.abs() + cb.abs()) * alift + (ca.abs() + ac.abs()) * blift + (ab.abs() + ba.abs()) * clift;
    let bound = ICC_BOUND_A * permanent;
    if det > bound {
        true
    } else if -det > bound {
        false
    } else {
        robust::incircle(c(a), c(b), c(c_), c(d)) > 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orientation_is_exact_near_degeneracy() {
        // Points on the line y = x, perturbed by one ulp: a float determinant gets these wrong.
        let a = [0.5, 0.5];
        let b = [12.0, 12.0];
        let p = [24.0, 24.0];
        assert_eq!(orient(a, b, p), Orientation::Collinear);
        let q = [24.0, f64::from_bits(24.0f64.to_bits() + 1)];
        assert_eq!(orient(a, b, q), Orientation::Ccw);
    }

    #[test]
    fn incircle_detects_cocircular_as_outside() {
        let (a, b, c_) = ([1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]);
        assert!(!in_circle(a, b, c_, [0.0, -1.0]));
        assert!(in_circle(a, b, c_, [0.0, -0.999]));
    }
}
