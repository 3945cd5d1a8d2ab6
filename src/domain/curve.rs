//! The exact boundary curves. Every curve is parametrised by `t ∈ [0, 1]` from its start to its
//! end point; boundary nodes, refinement splits and 6-node mid-nodes are all evaluated here, never
//! on a flattened copy.

use crate::geometry::Point;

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
                let (s, c) = th.sin_cos();
                let (sp, cp) = phi.sin_cos();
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
                let (s, c) = th.sin_cos();
                let (sp, cp) = phi.sin_cos();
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
}
