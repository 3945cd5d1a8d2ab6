//! The exact boundary curves. Every curve is parametrised by `t ∈ [0, 1]` from its start to its
//! end point; boundary nodes, refinement splits and 6-node mid-nodes are all evaluated here, never
//! on a flattened copy.

use crate::geometry::{math, Point};

/// One piece of a boundary loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Curve {
    /// Straight segment from `a` to `b`.
    Line { a: Point, b: Point },
    /// Elliptical arc in centre form: `center + R(phi)·(rx·cos θ, ry·sin θ)` with
    /// `θ = theta0 + t·dtheta` (`dtheta > 0` runs counter-clockwise). Circular when `rx == ry`.
    Arc { center: Point, rx: f64, ry: f64, phi: f64, theta0: f64, dtheta: f64 },
    /// Quadratic Bézier with control points `p`.
    Quad { p: [Point; 3] },
    /// Cubic Bézier with control points `p`.
    Cubic { p: [Point; 4] },
}

impl Curve {
    /// The point at parameter `t` (0 = start, 1 = end).
    pub fn point(&self, t: f64) -> Point {
        match *self {
            Curve::Line { a, b } => {
                if t == 1.0 {
                    b
                } else {
                    [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
                }
            }
            Curve::Arc { center, rx, ry, phi, theta0, dtheta } => {
                let th = theta0 + t * dtheta;
                let (s, c) = math::sin_cos(th);
                let (sp, cp) = math::sin_cos(phi);
                let x = rx * c;
                let y = ry * s;
                [center[0] + cp * x - sp * y, center[1] + sp * x + cp * y]
            }
            Curve::Quad { p } => {
                let u = 1.0 - t;
                let (b0, b1, b2) = (u * u, 2.0 * u * t, t * t);
                [b0 * p[0][0] + b1 * p[1][0] + b2 * p[2][0], b0 * p[0][1] + b1 * p[1][1] + b2 * p[2][1]]
            }
            Curve::Cubic { p } => {
                let u = 1.0 - t;
                let (b0, b1, b2, b3) = (u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t);
                [
                    b0 * p[0][0] + b1 * p[1][0] + b2 * p[2][0] + b3 * p[3][0],
                    b0 * p[0][1] + b1 * p[1][1] + b2 * p[2][1] + b3 * p[3][1],
                ]
            }
        }
    }

    /// The derivative d point / dt at `t`.
    pub fn tangent(&self, t: f64) -> Point {
        match *self {
            Curve::Line { a, b } => [b[0] - a[0], b[1] - a[1]],
            Curve::Arc { rx, ry, phi, theta0, dtheta, .. } => {
                let th = theta0 + t * dtheta;
                let (s, c) = math::sin_cos(th);
                let (sp, cp) = math::sin_cos(phi);
                let x = -rx * s * dtheta;
                let y = ry * c * dtheta;
                [cp * x - sp * y, sp * x + cp * y]
            }
            Curve::Quad { p } => {
                let u = 1.0 - t;
                [
                    2.0 * (u * (p[1][0] - p[0][0]) + t * (p[2][0] - p[1][0])),
                    2.0 * (u * (p[1][1] - p[0][1]) + t * (p[2][1] - p[1][1])),
                ]
            }
            Curve::Cubic { p } => {
                let u = 1.0 - t;
                let d = |i: usize| -> f64 {
                    3.0 * (u * u * (p[1][i] - p[0][i])
                        + 2.0 * u * t * (p[2][i] - p[1][i])
                        + t * t * (p[3][i] - p[2][i]))
                };
                [d(0), d(1)]
            }
        }
    }

    /// The start point.
    pub fn start(&self) -> Point {
        match *self {
            Curve::Line { a, .. } => a,
            Curve::Quad { p } => p[0],
            Curve::Cubic { p } => p[0],
            Curve::Arc { .. } => self.point(0.0),
        }
    }

    /// The end point.
    pub fn end(&self) -> Point {
        match *self {
            Curve::Line { b, .. } => b,
            Curve::Quad { p } => p[2],
            Curve::Cubic { p } => p[3],
            Curve::Arc { .. } => self.point(1.0),
        }
    }

    /// True for a straight segment.
    pub fn is_line(&self) -> bool {
        matches!(self, Curve::Line { .. })
    }

    /// This curve's contribution `½ ∫ (x dy − y dx)` to the signed area of a closed loop (positive
    /// for counter-clockwise loops), in closed form.
    pub fn area_term(&self) -> f64 {
        self.area_term_about([0.0, 0.0])
    }

    /// [`Curve::area_term`] with coordinates taken relative to `o`. A closed loop's sum does not
    /// depend on `o`; choosing `o` near the loop avoids cancellation far from the origin.
    pub fn area_term_about(&self, o: Point) -> f64 {
        let r = |p: Point| [p[0] - o[0], p[1] - o[1]];
        let cr = |a: Point, b: Point| a[0] * b[1] - a[1] * b[0];
        match *self {
            Curve::Line { a, b } => 0.5 * cr(r(a), r(b)),
            Curve::Quad { p } => {
                let q = p.map(r);
                (2.0 * cr(q[0], q[1]) + 2.0 * cr(q[1], q[2]) + cr(q[0], q[2])) / 6.0
            }
            Curve::Cubic { p } => {
                let q = p.map(r);
                (6.0 * cr(q[0], q[1])
                    + 3.0 * cr(q[0], q[2])
                    + cr(q[0], q[3])
                    + 3.0 * cr(q[1], q[2])
                    + 3.0 * cr(q[1], q[3])
                    + 6.0 * cr(q[2], q[3]))
                    / 20.0
            }
            Curve::Arc { center, rx, ry, dtheta, .. } => {
                // position = c + R(rx cos θ, ry sin θ): the rotation keeps cross products, so
                // ∫ x dy − y dx = rx ry Δθ + c × (end − start).
                let c = r(center);
                let (p0, p1) = (self.point(0.0), self.point(1.0));
                0.5 * (rx * ry * dtheta + cr(c, [p1[0] - p0[0], p1[1] - p0[1]]))
            }
        }
    }

    /// `[xmin, ymin, xmax, ymax]` of a region containing the curve: the control polygon for
    /// Béziers, the tight box for lines and arcs.
    pub fn bounds(&self) -> [f64; 4] {
        let mut b = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
        let mut add = |p: Point| {
            b[0] = b[0].min(p[0]);
            b[1] = b[1].min(p[1]);
            b[2] = b[2].max(p[0]);
            b[3] = b[3].max(p[1]);
        };
        match *self {
            Curve::Line { a, b } => {
                add(a);
                add(b);
            }
            Curve::Quad { p } => p.iter().for_each(|&q| add(q)),
            Curve::Cubic { p } => p.iter().for_each(|&q| add(q)),
            Curve::Arc { .. } => {
                add(self.point(0.0));
                add(self.point(1.0));
                for t in self.arc_extremes() {
                    add(self.point(t));
                }
            }
        }
        b
    }

    /// For an arc, the parameters in (0, 1) where x or y is extreme (at most 8); empty otherwise.
    pub(crate) fn arc_extremes(&self) -> Vec<f64> {
        let Curve::Arc { rx, ry, phi, theta0, dtheta, .. } = *self else { return Vec::new() };
        let (sp, cp) = math::sin_cos(phi);
        // dx/dθ = 0 at θ = atan2(−sinφ ry, cosφ rx) + kπ; dy/dθ = 0 at atan2(cosφ ry, sinφ rx) + kπ.
        let bases = [math::atan2(-sp * ry, cp * rx), math::atan2(cp * ry, sp * rx)];
        let mut out = Vec::new();
        if !(dtheta != 0.0 && dtheta.is_finite() && theta0.is_finite()) {
            return out;
        }
        let (lo, hi) = (theta0.min(theta0 + dtheta), theta0.max(theta0 + dtheta));
        let pi = std::f64::consts::PI;
        for base in bases {
            let k0 = ((lo - base) / pi).ceil();
            for k in 0..6 {
                let th = base + (k0 + k as f64) * pi;
                if th > hi {
                    break;
                }
                let t = (th - theta0) / dtheta;
                if t > 0.0 && t < 1.0 {
                    out.push(t);
                }
            }
        }
        out
    }

    /// For a Bézier or an arc, parameters in (0, 1) where `dy/dt = 0`, sorted: the curve is
    /// monotone in y between them.
    pub(crate) fn y_turns(&self) -> Vec<f64> {
        let mut out: Vec<f64> = match *self {
            Curve::Line { .. } => Vec::new(),
            Curve::Quad { p } => {
                let d = p[0][1] - 2.0 * p[1][1] + p[2][1];
                if d != 0.0 {
                    vec![(p[0][1] - p[1][1]) / d]
                } else {
                    Vec::new()
                }
            }
            Curve::Cubic { p } => {
                let (y0, y1, y2, y3) = (p[0][1], p[1][1], p[2][1], p[3][1]);
                let a = -y0 + 3.0 * y1 - 3.0 * y2 + y3;
                let b = 2.0 * (y0 - 2.0 * y1 + y2);
                let c = y1 - y0;
                quadratic_roots(a, b, c)
            }
            Curve::Arc { rx, ry, phi, theta0, dtheta, .. } => {
                let (sp, cp) = math::sin_cos(phi);
                let base = math::atan2(cp * ry, sp * rx);
                let mut v = Vec::new();
                if dtheta != 0.0 && dtheta.is_finite() {
                    let (lo, hi) = (theta0.min(theta0 + dtheta), theta0.max(theta0 + dtheta));
                    let pi = std::f64::consts::PI;
                    let k0 = ((lo - base) / pi).ceil();
                    for k in 0..6 {
                        let th = base + (k0 + k as f64) * pi;
                        if th > hi {
                            break;
                        }
                        v.push((th - theta0) / dtheta);
                    }
                }
                v
            }
        };
        out.retain(|&t| t > 0.0 && t < 1.0);
        crate::sort::sort_f64(&mut out);
        out.dedup();
        out
    }
}

/// Real roots of `a t² + b t + c` (any of the coefficients may vanish).
fn quadratic_roots(a: f64, b: f64, c: f64) -> Vec<f64> {
    let scale = a.abs().max(b.abs()).max(c.abs());
    if scale == 0.0 || !scale.is_finite() {
        return Vec::new();
    }
    let (a, b, c) = (a / scale, b / scale, c / scale);
    if a.abs() < 1e-14 {
        return if b != 0.0 { vec![-c / b] } else { Vec::new() };
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return Vec::new();
    }
    // Numerically stable pair.
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    let mut v = Vec::new();
    if q != 0.0 {
        v.push(q / a);
        v.push(c / q);
    } else {
        v.push(0.0);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn samples() -> Vec<Curve> {
        vec![
            Curve::Line { a: [1.0, -2.0], b: [3.5, 4.0] },
            Curve::Quad { p: [[0.0, 0.0], [2.0, 5.0], [4.0, -1.0]] },
            Curve::Cubic { p: [[0.0, 0.0], [1.0, 3.0], [3.0, -3.0], [4.0, 1.0]] },
            Curve::Cubic { p: [[1.0, 1.0], [5.0, 2.0], [-2.0, 2.0], [1.0, 1.5]] },
            Curve::Arc { center: [2.0, 1.0], rx: 3.0, ry: 1.0, phi: 0.4, theta0: -1.0, dtheta: 4.0 },
            Curve::Arc { center: [-1.0, 0.5], rx: 1.0, ry: 2.0, phi: -2.0, theta0: 2.0, dtheta: -5.5 },
        ]
    }

    /// ½ ∫ (x y' − y x') dt by composite Simpson with many panels (independent of the closed forms).
    fn area_numeric(c: &Curve) -> f64 {
        let n = 20000;
        let f = |t: f64| {
            let (p, d) = (c.point(t), c.tangent(t));
            0.5 * (p[0] * d[1] - p[1] * d[0])
        };
        let h = 1.0 / n as f64;
        let mut s = f(0.0) + f(1.0);
        for k in 1..n {
            s += if k % 2 == 1 { 4.0 } else { 2.0 } * f(k as f64 * h);
        }
        s * h / 3.0
    }

    #[test]
    fn area_terms_match_quadrature() {
        for c in samples() {
            let (a, n) = (c.area_term(), area_numeric(&c));
            assert!((a - n).abs() < 1e-10 * (1.0 + n.abs()), "{c:?}: {a} vs {n}");
            // Moving the origin changes a single term by o × (end − start) / 2.
            let o = [10.0, -7.0];
            let (p0, p1) = (c.point(0.0), c.point(1.0));
            let shift = 0.5 * (o[0] * (p1[1] - p0[1]) - o[1] * (p1[0] - p0[0]));
            assert!((c.area_term_about(o) + shift - a).abs() < 1e-10 * (1.0 + a.abs()));
        }
        // A full circle of radius r encloses πr².
        let c = Curve::Arc { center: [5.0, 5.0], rx: 2.0, ry: 2.0, phi: 0.0, theta0: 0.3, dtheta: 2.0 * PI };
        assert!((c.area_term() - 4.0 * PI).abs() < 1e-13);
    }

    #[test]
    fn bounds_contain_the_curve_and_arcs_are_tight() {
        for c in samples() {
            let b = c.bounds();
            let mut seen = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
            for k in 0..=4000 {
                let p = c.point(k as f64 / 4000.0);
                assert!(
                    p[0] >= b[0] - 1e-12
                        && p[0] <= b[2] + 1e-12
                        && p[1] >= b[1] - 1e-12
                        && p[1] <= b[3] + 1e-12
                );
                seen = [seen[0].min(p[0]), seen[1].min(p[1]), seen[2].max(p[0]), seen[3].max(p[1])];
            }
            if !matches!(c, Curve::Quad { .. } | Curve::Cubic { .. }) {
                for i in 0..4 {
                    assert!((seen[i] - b[i]).abs() < 1e-5, "{c:?} {i}");
                }
            }
        }
    }

    #[test]
    fn y_turns_split_into_monotone_pieces() {
        for c in samples() {
            let mut cuts = vec![0.0];
            cuts.extend(c.y_turns());
            cuts.push(1.0);
            for w in cuts.windows(2) {
                let ys: Vec<f64> =
                    (0..=200).map(|k| c.point(w[0] + (w[1] - w[0]) * k as f64 / 200.0)[1]).collect();
                let up = ys.windows(2).all(|v| v[1] >= v[0] - 1e-12);
                let down = ys.windows(2).all(|v| v[1] <= v[0] + 1e-12);
                assert!(up || down, "{c:?} on {w:?}");
            }
        }
    }
}
