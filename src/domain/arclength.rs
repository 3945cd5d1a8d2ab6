//! Arc length of the exact curves and its inverse.
//!
//! Lengths of lines and circular arcs are closed forms; elliptical arcs and Béziers use 10-point
//! Gauss–Legendre quadrature of the speed `|dp/dt|`, subdivided adaptively until the estimate
//! changes by less than 1e-13 of the total (a bounded number of intervals: no input can make it
//! loop). The inverse (parameter at a given length) is Newton's method kept inside a shrinking
//! bracket, falling back to bisection, with a fixed iteration cap.

use super::Curve;
use crate::geometry::math;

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
    math::hypot(d[0], d[1])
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

/// Parameters in (0, 1) where `|dp/dt|²` is stationary, for Béziers (sorted).
fn speed_minima(c: &Curve) -> Vec<f64> {
    let dot = |u: [f64; 2], v: [f64; 2]| u[0] * v[0] + u[1] * v[1];
    let sub = |u: [f64; 2], v: [f64; 2]| [u[0] - v[0], u[1] - v[1]];
    match *c {
        Curve::Quad { p } => {
            // dp/dt = A + B t.
            let a = sub(p[1], p[0]);
            let b = sub(sub(p[2], p[1]), a);
            let bb = dot(b, b);
            let t = if bb > 0.0 { -dot(a, b) / bb } else { -1.0 };
            if t > 0.0 && t < 1.0 {
                vec![t]
            } else {
                Vec::new()
            }
        }
        Curve::Cubic { p } => {
            // dp/dt / 3 = a t² + b t + c; d|dp/dt|²/dt ∝ 2|a|² t³ + 3 a·b t² + (|b|² + 2 a·c) t + b·c.
            let d0 = sub(p[1], p[0]);
            let d1 = sub(p[2], p[1]);
            let d2 = sub(p[3], p[2]);
            let a = [d0[0] - 2.0 * d1[0] + d2[0], d0[1] - 2.0 * d1[1] + d2[1]];
            let b = [2.0 * (d1[0] - d0[0]), 2.0 * (d1[1] - d0[1])];
            let k = [2.0 * dot(a, a), 3.0 * dot(a, b), dot(b, b) + 2.0 * dot(a, d0), dot(b, d0)];
            let g = |t: f64| ((k[0] * t + k[1]) * t + k[2]) * t + k[3];
            let mut out = Vec::new();
            const N: usize = 32;
            let mut t_prev = 0.0;
            let mut g_prev = g(0.0);
            for j in 1..=N {
                let t = j as f64 / N as f64;
                let gt = g(t);
                if g_prev < 0.0 && gt >= 0.0 {
                    // A minimum of the speed: refine by bisection.
                    let (mut lo, mut hi) = (t_prev, t);
                    for _ in 0..60 {
                        let m = 0.5 * (lo + hi);
                        if g(m) < 0.0 {
                            lo = m;
                        } else {
                            hi = m;
                        }
                    }
                    let r = 0.5 * (lo + hi);
                    if r > 0.0 && r < 1.0 {
                        out.push(r);
                    }
                }
                t_prev = t;
                g_prev = gt;
            }
            out
        }
        _ => Vec::new(),
    }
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
            Curve::Line { a, b } => math::hypot(b[0] - a[0], b[1] - a[1]) * (t1 - t0),
            Curve::Arc { rx, ry, dtheta, .. } if rx == ry => rx * dtheta.abs() * (t1 - t0),
            _ => {
                // Split where the speed is smallest: a cusp's kink in |dp/dt| can hide between
                // the outermost Gauss node and the end of an interval at every level.
                let mut total = 0.0;
                let mut a = t0;
                for b in speed_minima(self).into_iter().filter(|&b| b > t0 && b < t1).chain([t1]) {
                    total += adaptive(self, a, b);
                    a = b;
                }
                total
            }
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
        // Newton on f(t) = length(t0, t) − ds inside a shrinking bracket [lo, hi]; the length is
        // carried along so each step integrates only the increment. The bracket starts at
        // [t0, 1] without knowing f(1): if ds is beyond the end, t runs up to 1 and stays there.
        let (mut lo, mut hi) = (t0, 1.0);
        let v0 = speed(self, t0);
        let mut t = if v0 > 0.0 { (t0 + ds / v0).min(1.0) } else { 0.5 * (t0 + 1.0) };
        let mut at = t0;
        let mut s_at = 0.0;
        let tol = 1e-13 * ds;
        let mut end_tried = t == 1.0;
        for _ in 0..100 {
            s_at += self.length_between(at, t);
            at = t;
            let f = s_at - ds;
            if f.abs() <= tol {
                return t;
            }
            if f < 0.0 {
                if t == 1.0 {
                    return 1.0;
                }
                lo = t;
            } else {
                hi = t;
            }
            if !(hi - lo > 4.0 * f64::EPSILON * hi.abs().max(1e-300)) {
                return t;
            }
            let v = speed(self, t);
            let newton = t - f / v;
            if v > 0.0 && (newton - t).abs() <= 4.0 * f64::EPSILON * t.abs() {
                return t; // converged to the resolution of t
            }
            t = if v > 0.0 && newton > lo && newton < hi {
                newton
            } else if !end_tried && f < 0.0 {
                // Nothing is known above t yet: try the end before bisecting towards it.
                end_tried = true;
                1.0
            } else {
                0.5 * (lo + hi)
            };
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

    #[test]
    fn cusp_kink_near_an_interval_end_is_integrated() {
        // This cubic has a cusp at t = 1/2 and total length 2√2 − 1 (each half is √2 − 1/2).
        // From a = 0.36632 the first bisections put the kink just inside an interval end, where
        // no Gauss node sees it at any level unless the integral is split at the cusp.
        let c = Curve::Cubic { p: [[0.0, 0.0], [1.0, 1.0], [0.0, 1.0], [1.0, 0.0]] };
        let total = 2.0 * 2f64.sqrt() - 1.0;
        assert!((c.length() - total).abs() < 1e-14);
        for a in [0.3663197453304782, 0.1, 0.25, 0.49, 0.4999999] {
            let sum = c.length_between(0.0, a) + c.length_between(a, 1.0);
            assert!((sum - total).abs() < 1e-13, "{a}: {}", sum - total);
        }
    }
}
