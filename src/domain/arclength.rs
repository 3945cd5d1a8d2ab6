//! Arc length of the exact curves and its inverse.
//!
//! Lengths of lines and circular arcs are closed forms; elliptical arcs and Béziers use 10-point
//! Gauss–Legendre quadrature of the speed `|dp/dt|`, subdivided adaptively until the estimate
//! changes by less than 1e-13 of the total (a bounded number of intervals: no input can make it
//! loop). The inverse (parameter at a given length) is Newton's method kept inside a shrinking
//! bracket, falling back to bisection, with a fixed iteration cap.

use super::Curve;

/// Positive Gauss–Legendre nodes on [-1, 1] (10 points, symmetric) and their weights.
const GL_X: [f64; 5] =
    [0.14887433898163122, 0.4333953941292472, 0.6794095682990244, 0.8650633666889845, 0.9739065285171717];
const GL_W: [f64; 5] =
    [0.2955242247147528, 0.2692667193099965, 0.219086362515982, 0.1494513491505804, 0.06667134430868814];

/// Relative accuracy asked of the adaptive quadrature.
const REL_TOL: f64 = 1e-13;
/// Cap on the intervals one length evaluation may split into.
const MAX_INTERVALS: usize = 2048;

fn speed(c: &Curve, t: f64) -> f64 {
    let d = c.tangent(t);
    d[0].hypot(d[1])
}

fn gauss(c: &Curve, a: f64, b: f64) -> f64 {
    let m = 0.5 * (a + b);
    let r = 0.5 * (b - a);
    let mut s = 0.0;
    for i in 0..5 {
        s += GL_W[i] * (speed(c, m - r * GL_X[i]) + speed(c, m + r * GL_X[i]));
    }
    s * r
}

fn adaptive(c: &Curve, a: f64, b: f64) -> f64 {
    let whole = gauss(c, a, b);
    let tol = REL_TOL * whole.abs();
    let width = b - a;
    let mut stack = vec![(a, b, whole, 0u32)];
    let mut total = 0.0;
    let mut intervals = 1usize;
    while let Some((lo, hi, est, depth)) = stack.pop() {
        let mid = 0.5 * (lo + hi);
        let l = gauss(c, lo, mid);
        let r = gauss(c, mid, hi);
        let ok = (l + r - est).abs() <= tol * ((hi - lo) / width).max(1e-3);
        if ok || depth >= 40 || intervals >= MAX_INTERVALS || !(mid > lo && mid < hi) {
            total += l + r;
        } else {
            intervals += 1;
            stack.push((mid, hi, r, depth + 1));
            stack.push((lo, mid, l, depth + 1));
        }
    }
    total
}

impl Curve {
    /// Total arc length.
    pub fn length(&self) -> f64 {
        self.length_between(0.0, 1.0)
    }

    /// Arc length from parameter `t0` to `t1` (negative when `t1 < t0`).
    pub fn length_between(&self, t0: f64, t1: f64) -> f64 {
        if t1 < t0 {
            return -self.length_between(t1, t0);
        }
        if t1 == t0 {
            return 0.0;
        }
        match *self {
            Curve::Line { a, b } => (b[0] - a[0]).hypot(b[1] - a[1]) * (t1 - t0),
            Curve::Arc { rx, ry, dtheta, .. } if rx == ry => rx * dtheta.abs() * (t1 - t0),
            _ => adaptive(self, t0, t1),
        }
    }

    /// The parameter `t ≥ t0` where the arc length from `t0` reaches `ds` (clamped to `[t0, 1]`).
    pub fn param_at_length_from(&self, t0: f64, ds: f64) -> f64 {
        if !(ds > 0.0) {
            return t0;
        }
        match *self {
            Curve::Line { .. } => {
                let len = self.length();
                return if len > 0.0 { (t0 + ds / len).min(1.0) } else { t0 };
            }
            Curve::Arc { rx, ry, dtheta, .. } if rx == ry => {
                let len = rx * dtheta.abs();
                return if len > 0.0 { (t0 + ds / len).min(1.0) } else { t0 };
            }
            _ => {}
        }
        let rest = self.length_between(t0, 1.0);
        if !(ds < rest) {
            return 1.0;
        }
        let tol = 1e-14 * rest;
        let (mut lo, mut hi) = (t0, 1.0);
        let mut t = t0 + (1.0 - t0) * ds / rest;
        // Length from t0 to `at`, carried along so each step integrates only the increment.
        let mut at = t0;
        let mut s_at = 0.0;
        for _ in 0..100 {
            s_at += self.length_between(at, t);
            at = t;
            let f = s_at - ds;
            if f.abs() <= tol {
                return t;
            }
            if f < 0.0 {
                lo = t;
            } else {
                hi = t;
            }
            if !(hi - lo > 4.0 * f64::EPSILON * hi.abs().max(1e-300)) {
                return t;
            }
            let v = speed(self, t);
            let newton = t - f / v;
            t = if v > 0.0 && newton > lo && newton < hi { newton } else { 0.5 * (lo + hi) };
        }
        t
    }

    /// The parameter where the arc length from the start reaches `s` (clamped to `[0, 1]`).
    pub fn param_at_length(&self, s: f64) -> f64 {
        self.param_at_length_from(0.0, s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn line_and_circle_lengths_are_closed_forms() {
        let l = Curve::Line { a: [0.0, 0.0], b: [3.0, 4.0] };
        assert_eq!(l.length(), 5.0);
        assert_eq!(l.length_between(0.25, 0.75), 2.5);
        let c = Curve::Arc { center: [1.0, 2.0], rx: 2.0, ry: 2.0, phi: 0.3, theta0: 1.0, dtheta: -PI };
        assert!((c.length() - 2.0 * PI).abs() < 1e-15);
    }

    #[test]
    fn ellipse_perimeter_matches_series() {
        // Full ellipse a = 2, b = 1: perimeter 9.688448220547676 (8·E(3/4), complete elliptic integral).
        let e = Curve::Arc { center: [0.0, 0.0], rx: 2.0, ry: 1.0, phi: 0.7, theta0: 0.2, dtheta: 2.0 * PI };
        let p = 9.688448220547676_f64;
        assert!((e.length() - p).abs() < 1e-12 * p, "{}", e.length());
    }

    #[test]
    fn quadratic_length_matches_closed_form() {
        // y = x² from x = 0 to 1 as a Bézier: length = √5/2 + asinh(2)/4.
        let q = Curve::Quad { p: [[0.0, 0.0], [0.5, 0.0], [1.0, 1.0]] };
        let exact = 5f64.sqrt() / 2.0 + 2f64.asinh() / 4.0;
        assert!((q.length() - exact).abs() < 1e-13, "{} {}", q.length(), exact);
    }

    #[test]
    fn cubic_length_of_straight_cubic_with_uneven_speed() {
        // Control points on a line, non-uniform parametrisation: the length is still 3.
        let c = Curve::Cubic { p: [[0.0, 0.0], [2.5, 0.0], [2.9, 0.0], [3.0, 0.0]] };
        assert!((c.length() - 3.0).abs() < 1e-13);
    }

    #[test]
    fn param_at_length_inverts_length() {
        let curves = [
            Curve::Cubic { p: [[0.0, 0.0], [1.0, 3.0], [2.0, -3.0], [3.0, 0.0]] },
            Curve::Quad { p: [[0.0, 0.0], [10.0, 0.0], [0.0, 1e-3]] },
            Curve::Arc { center: [0.0, 0.0], rx: 5.0, ry: 0.1, phi: 0.0, theta0: 0.0, dtheta: 2.0 * PI },
            // A cusp: zero speed at t = 1/2.
            Curve::Cubic { p: [[0.0, 0.0], [1.0, 1.0], [0.0, 1.0], [1.0, 0.0]] },
        ];
        for c in curves {
            let len = c.length();
            for k in 1..20 {
                let s = len * k as f64 / 20.0;
                let t = c.param_at_length(s);
                assert!((c.length_between(0.0, t) - s).abs() < 1e-11 * len, "{c:?} {k}");
            }
            assert_eq!(c.param_at_length(2.0 * len), 1.0);
            assert_eq!(c.param_at_length(0.0), 0.0);
        }
    }
}
