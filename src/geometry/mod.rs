//! Geometric primitives: exact predicates, the small float helpers built on points, and
//! [`Pair`], two `f64` lanes for arithmetic done twice (one SIMD instruction each in wasm).
//!
//! Points are `[f64; 2]`, y up. The rest of the crate asks "which side?" through
//! [`orient`] and [`in_circle`] and gets an answer that is exact (Shewchuk's adaptive
//! arithmetic, via the `robust` crate), never a float sign that rounding could flip.

mod hilbert;
pub mod math;
mod pair;
mod predicates;

pub use hilbert::hilbert_index;
pub use pair::Pair;
pub use predicates::{in_circle, orient, orient_value, Orientation};

/// A point or vector in the plane, `[x, y]`.
pub type Point = [f64; 2];

/// `a.min(b)` for an `a` that is not NaN (a NaN `b` is ignored, as `f64::min` does), as one
/// comparison. `f64::min` becomes a call to libm's `fmin` in WebAssembly (whose own `f64.min`
/// propagates NaN): ~3 % of the wasm mesh time. Every caller passes an accumulator or a value
/// that cannot be NaN first.
#[inline(always)]
pub fn min(a: f64, b: f64) -> f64 {
    if b < a {
        b
    } else {
        a
    }
}

/// `a.max(b)` for an `a` that is not NaN (a NaN `b` is ignored), as one comparison; see [`min`].
#[inline(always)]
pub fn max(a: f64, b: f64) -> f64 {
    if b > a {
        b
    } else {
        a
    }
}

/// [`min`] for lengths: `a` and `b` are `+0`, positive or `+∞` (squared distances of finite
/// points are; never NaN or `−0`), so the result is the same bits on every target. In
/// WebAssembly it compares the values' bits as integers, which order like the values for these
/// inputs: V8 compiles a float `select` into a branch, which mispredicts about every other
/// time when unrelated lengths are compared, and an integer one into a conditional move.
#[inline(always)]
pub fn min_length(a: f64, b: f64) -> f64 {
    debug_assert!(a.is_sign_positive() && b.is_sign_positive() && !a.is_nan() && !b.is_nan());
    if cfg!(target_arch = "wasm32") {
        f64::from_bits(a.to_bits().min(b.to_bits()))
    } else {
        min(a, b)
    }
}

/// Squared distance.
#[inline]
pub fn dist2(a: Point, b: Point) -> f64 {
    let dx = a[0] - b[0];
    let dy = a[1] - b[1];
    dx * dx + dy * dy
}

/// The squared sides of triangle abc as `(shortest, other, other)`: the smallest angle lies
/// opposite the shortest side, and by the law of cosines its cosine is
/// `(o1 + o2 − s) / (2 √(o1 o2))`, a numerator that suffers no cancellation.
#[inline]
pub fn sides_shortest_first(a: Point, b: Point, c: Point) -> (f64, f64, f64) {
    shortest_first(dist2(b, c), dist2(c, a), dist2(a, b))
}

/// The squared sides `la, lb, lc` (opposite corners a, b, c) as `(shortest, other, other)`, in
/// the order [`sides_shortest_first`] gives.
#[inline]
pub fn shortest_first(la: f64, lb: f64, lc: f64) -> (f64, f64, f64) {
    if la <= lb && la <= lc {
        (la, lb, lc)
    } else if lb <= lc {
        (lb, lc, la)
    } else {
        (lc, la, lb)
    }
}

/// Distance.
#[inline]
pub fn dist(a: Point, b: Point) -> f64 {
    dist2(a, b).sqrt()
}

/// Twice the signed area of triangle abc in plain floats (positive when CCW). For
/// decisions use [`orient`]; this is for measuring.
#[inline]
pub fn area2(a: Point, b: Point, c: Point) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Circumcentre of triangle abc, or `None` when it is degenerate in floats.
#[inline]
pub fn circumcenter(a: Point, b: Point, c: Point) -> Option<Point> {
    let bx = b[0] - a[0];
    let by = b[1] - a[1];
    let cx = c[0] - a[0];
    let cy = c[1] - a[1];
    let d = 2.0 * (bx * cy - by * cx);
    if d == 0.0 {
        return None;
    }
    let b2 = bx * bx + by * by;
    let c2 = cx * cx + cy * cy;
    let ux = (cy * b2 - by * c2) / d;
    let uy = (bx * c2 - cx * b2) / d;
    let p = [a[0] + ux, a[1] + uy];
    (p[0].is_finite() && p[1].is_finite()).then_some(p)
}

/// Midpoint of ab.
#[inline]
pub fn midpoint(a: Point, b: Point) -> Point {
    [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_max_agree_with_f64_for_a_first_operand_that_is_not_nan() {
        let values = [f64::NEG_INFINITY, -2.5, -0.0, 0.0, 1e-300, 1.0, 3.0, f64::INFINITY];
        for &a in &values {
            for &b in values.iter().chain(&[f64::NAN]) {
                assert_eq!(min(a, b), a.min(b), "min({a}, {b})");
                assert_eq!(max(a, b), a.max(b), "max({a}, {b})");
            }
        }
        // Folds from an infinite start skip NaN entries, as f64::min / f64::max folds do.
        let xs = [2.0, f64::NAN, -1.0];
        assert_eq!(xs.iter().fold(f64::INFINITY, |m, &x| min(m, x)), -1.0);
        assert_eq!(xs.iter().fold(f64::NEG_INFINITY, |m, &x| max(m, x)), 2.0);
    }

    #[test]
    fn shortest_first_matches_the_point_form() {
        let (a, b, c) = ([0.0, 0.0], [3.0, 0.0], [0.0, 1.0]);
        let sides = (dist2(b, c), dist2(c, a), dist2(a, b));
        assert_eq!(shortest_first(sides.0, sides.1, sides.2), sides_shortest_first(a, b, c));
        assert_eq!(sides_shortest_first(a, b, c), (1.0, 9.0, 10.0));
    }
}
