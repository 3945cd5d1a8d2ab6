//! Domain builders shared by the integration tests.
#![allow(dead_code)]

use p2mesh::{Curve, Loop, Segment};

/// A closed polygon with uniform spacing `h`.
pub fn polygon(pts: &[[f64; 2]], h: f64, marker: i32) -> Loop {
    let n = pts.len();
    Loop {
        segments: (0..n)
            .map(|i| Segment {
                curve: Curve::Line { a: pts[i], b: pts[(i + 1) % n] },
                marker,
                h_start: h,
                h_end: h,
            })
            .collect(),
    }
}

pub fn circle(c: [f64; 2], r: f64, h: f64, marker: i32) -> Loop {
    let half = |th0: f64| Segment {
        curve: Curve::Arc { center: c, rx: r, ry: r, phi: 0.0, theta0: th0, dtheta: std::f64::consts::PI },
        marker,
        h_start: h,
        h_end: h,
    };
    Loop { segments: vec![half(0.0), half(std::f64::consts::PI)] }
}
