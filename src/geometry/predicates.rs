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

/// The exact sign of twice the area of abc, as a float whose sign is right (magnitude approximate).
#[inline]
pub fn orient_value(a: Point, b: Point, p: Point) -> f64 {
    robust::orient2d(c(a), c(b), c(p))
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

/// True when `d` lies strictly inside the circle through the CCW triangle abc.
#[inline]
pub fn in_circle(a: Point, b: Point, c_: Point, d: Point) -> bool {
    robust::incircle(c(a), c(b), c(c_), c(d)) > 0.0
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
