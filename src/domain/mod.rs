//! The domain to mesh: closed boundary loops of exact curves, spacings and density points.
//!
//! A loop is a cycle of [`Segment`]s; segment `i` ends exactly (same coordinates) where segment
//! `i + 1` starts. An arc's evaluated end points are only within rounding of the path vertices,
//! so the exact vertices ("corners") are kept in [`Domain::corners`] by the readers
//! ([`Domain::loop_corners`] falls back to the curves' end points). Nesting alone decides what is
//! material: a point is inside the domain when it is enclosed by an odd number of loops
//! (even–odd), whatever the loops' orientation. Loops keep the orientation they were given in.
//!
//! Errors from [`Domain::validate`] and [`discretize`] number loops by their index in
//! [`Domain::loops`]; errors from the JSON reader number them by their entry in `boundary`
//! (the same unless one path string holds several subpaths).

mod arclength;
mod containment;
mod crossings;
mod curve;
mod discretize;
mod gaps;
mod json;
mod path;

pub use curve::Curve;
pub use discretize::{discretize, Boundary, BoundaryNode};
/// For the wasm binding, which reads a JS object into [`JsonValue`] itself.
#[cfg(target_arch = "wasm32")]
pub(crate) use json::{domain_from_value as from_json_value, JsonValue};

use crate::error::{Error, Result};
use crate::geometry::{orient, Orientation, Point};

/// Largest coordinate magnitude accepted (the exact predicates stay exact well beyond it).
pub const MAX_COORD: f64 = 1e60;

/// One boundary piece with its marker and the target spacing at its two ends.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    pub curve: Curve,
    /// Boundary marker inherited by the nodes and edges on this segment.
    pub marker: i32,
    /// Target spacing at the start and end; graded linearly in arc length between them.
    pub h_start: f64,
    pub h_end: f64,
}

impl Segment {
    /// A segment with its marker and end spacings.
    pub fn new(curve: Curve, marker: i32, h_start: f64, h_end: f64) -> Segment {
        Segment { curve, marker, h_start, h_end }
    }
}

/// A closed loop of segments.
#[derive(Clone, Debug, PartialEq)]
pub struct Loop {
    pub segments: Vec<Segment>,
}

impl Loop {
    /// Signed area enclosed (positive when counter-clockwise), exact from the curves.
    pub fn signed_area(&self) -> f64 {
        let o = self.segments.first().map_or([0.0, 0.0], |s| s.curve.start());
        self.segments.iter().map(|s| s.curve.area_term_about(o)).sum()
    }

    /// The start vertex of each segment from the curves alone: exact for lines, Béziers and an
    /// arc that follows one of them; an arc after an arc gives its evaluated start point.
    pub fn corners(&self) -> Vec<Point> {
        let n = self.segments.len();
        let arc = |c: &Curve| matches!(c, Curve::Arc { .. });
        (0..n)
            .map(|i| {
                let (s, prev) = (&self.segments[i].curve, &self.segments[(i + n - 1) % n].curve);
                if arc(s) && !arc(prev) {
                    prev.end()
                } else {
                    s.start()
                }
            })
            .collect()
    }

    /// `[xmin, ymin, xmax, ymax]` of the loop (Bézier control points included), `None` if empty.
    pub fn bbox(&self) -> Option<[f64; 4]> {
        let mut it = self.segments.iter().map(|s| s.curve.bounds());
        let first = it.next()?;
        Some(it.fold(first, union))
    }
}

fn union(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [a[0].min(b[0]), a[1].min(b[1]), a[2].max(b[2]), a[3].max(b[3])]
}

/// An interior density point (the paper's density node): spacing `h` wanted at `at`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SizePoint {
    pub at: Point,
    pub h: f64,
}

/// A spacing field sampled on a regular grid: `h[j * nx + i]` is the spacing at
/// `origin + (i · step[0], j · step[1])` (row-major, rows along x). Interpolated bilinearly.
#[derive(Clone, Debug, PartialEq)]
pub struct SizeGrid {
    pub origin: Point,
    pub step: [f64; 2],
    pub nx: u32,
    pub ny: u32,
    pub h: Vec<f64>,
}

impl SizeGrid {
    /// The interpolated spacing at `p`, or `None` outside the grid.
    pub fn h_at(&self, p: Point) -> Option<f64> {
        if self.nx < 2 || self.ny < 2 {
            return None;
        }
        let fx = (p[0] - self.origin[0]) / self.step[0];
        let fy = (p[1] - self.origin[1]) / self.step[1];
        let (mx, my) = ((self.nx - 1) as f64, (self.ny - 1) as f64);
        if !(fx >= 0.0 && fx <= mx && fy >= 0.0 && fy <= my) {
            return None;
        }
        let i = (fx.floor() as u32).min(self.nx - 2) as usize;
        let j = (fy.floor() as u32).min(self.ny - 2) as usize;
        let (u, v) = (fx - i as f64, fy - j as f64);
        let nx = self.nx as usize;
        let at = |i: usize, j: usize| self.h.get(j * nx + i).copied();
        let (h00, h10, h01, h11) = (at(i, j)?, at(i + 1, j)?, at(i, j + 1)?, at(i + 1, j + 1)?);
        Some((1.0 - v) * ((1.0 - u) * h00 + u * h10) + v * ((1.0 - u) * h01 + u * h11))
    }

    /// Checks the grid's shape and values.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: &str| Err(Error::InvalidDomain { message: format!("sizeField: {m}") });
        if self.nx < 2 || self.ny < 2 {
            return bad("nx and ny must be at least 2");
        }
        if !(self.origin.iter().all(|v| v.is_finite()) && self.step.iter().all(|&v| v > 0.0 && v.is_finite()))
        {
            return bad("origin must be finite and step positive");
        }
        let count = self.nx as u64 * self.ny as u64;
        if count != self.h.len() as u64 {
            return Err(Error::BadSpacing {
                message: format!("sizeField.h has {} values, nx * ny = {count}", self.h.len()),
            });
        }
        if let Some(k) = self.h.iter().position(|&h| !(h > 0.0 && h.is_finite())) {
            return Err(Error::BadSpacing { message: format!("sizeField.h[{k}] must be a positive number") });
        }
        Ok(())
    }
}

/// Smallest extent of a domain's bounding box the exact predicates can mesh.
pub const MIN_EXTENT: f64 = 1e-40;

/// A domain: loops, interior density points and an optional size field.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Domain {
    pub loops: Vec<Loop>,
    pub sizes: Vec<SizePoint>,
    /// Spacing field; where it is defined, boundary and interior spacings are at most its value.
    pub size_field: Option<SizeGrid>,
    /// The exact start vertex of every segment, `corners[l][i]` for segment `i` of loop `l`, as
    /// written in the input (the readers fill it). May be left empty: see [`Domain::loop_corners`].
    pub corners: Vec<Vec<Point>>,
}

impl Domain {
    /// Parses and validates a JSON domain (format: see the `json` module docs).
    pub fn from_json(text: &str) -> Result<Domain> {
        json::domain_from_json(text)
    }

    /// Same as [`Domain::from_json`], from an already parsed value.
    pub fn from_value(v: &serde_json::Value) -> Result<Domain> {
        json::domain_from_value(&json::JsonValue::from_serde(v))
    }

    /// The exact start vertices of the segments of loop `l`: `corners[l]` when it holds one point
    /// per segment, else [`Loop::corners`].
    pub fn loop_corners(&self, l: usize) -> Vec<Point> {
        let Some(lp) = self.loops.get(l) else { return Vec::new() };
        match self.corners.get(l) {
            Some(c) if c.len() == lp.segments.len() => c.clone(),
            _ => lp.corners(),
        }
    }

    /// `[xmin, ymin, xmax, ymax]` over all loops (Bézier control points included).
    pub fn bbox(&self) -> Option<[f64; 4]> {
        self.loops.iter().filter_map(Loop::bbox).reduce(union)
    }

    /// The exact area of the material region: loop areas by Green's theorem on the exact curves,
    /// added or subtracted by nesting depth (even–odd).
    pub fn area(&self) -> f64 {
        let Some(b) = self.bbox() else { return 0.0 };
        let o = [0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])];
        let boxes: Vec<Option<[f64; 4]>> = self.loops.iter().map(Loop::bbox).collect();
        let mut total = 0.0;
        for (i, lp) in self.loops.iter().enumerate() {
            let corners = self.loop_corners(i);
            let Some(&p) = corners.first() else { continue };
            let a: f64 = lp.segments.iter().map(|s| s.curve.area_term_about(o)).sum();
            let depth = self
                .loops
                .iter()
                .enumerate()
                .filter(|&(j, other)| {
                    j != i
                        && boxes[j]
                            .is_some_and(|q| p[0] >= q[0] && p[0] <= q[2] && p[1] >= q[1] && p[1] <= q[3])
                        && containment::loop_contains(other, &self.loop_corners(j), p)
                })
                .count();
            total += if depth % 2 == 0 { a.abs() } else { -a.abs() };
        }
        total
    }

    /// Checks what the mesher relies on: finite coordinates within ±1e60, spacings
    /// positive and finite, no zero-length segment, every loop closed and enclosing area, valid
    /// size points and size field. (Crossings are found by [`discretize`].)
    pub fn validate(&self) -> Result<()> {
        if self.loops.is_empty() {
            return Err(Error::InvalidDomain { message: "the domain has no boundary loop".into() });
        }
        // Finite coordinates first (their own error), then the extent: below MIN_EXTENT the exact
        // predicates' products underflow, so a tiny domain is out of range, not degenerate.
        if let Some([x0, y0, x1, y1]) = self.bbox() {
            let extent = (x1 - x0).max(y1 - y0);
            if extent.is_finite() && extent > 0.0 && extent < MIN_EXTENT {
                return Err(Error::OutOfRange { value: extent });
            }
        }
        for (li, lp) in self.loops.iter().enumerate() {
            validate_loop(lp, li, &self.loop_corners(li))?;
        }
        for (k, s) in self.sizes.iter().enumerate() {
            if !(s.at[0].is_finite() && s.at[1].is_finite()) {
                return Err(Error::InvalidDomain { message: format!("sizes[{k}].at is not a finite point") });
            }
            if let Some(&v) = s.at.iter().find(|v| v.abs() > MAX_COORD) {
                return Err(Error::OutOfRange { value: v });
            }
            if !(s.h > 0.0 && s.h.is_finite()) {
                return Err(Error::BadSpacing { message: format!("sizes[{k}].h must be a positive number") });
            }
        }
        if let Some(g) = &self.size_field {
            g.validate()?;
        }
        Ok(())
    }
}

/// All numbers that define a curve.
fn curve_numbers(c: &Curve) -> Vec<f64> {
    match *c {
        Curve::Line { a, b } => vec![a[0], a[1], b[0], b[1]],
        Curve::Quad { p } => p.iter().flatten().copied().collect(),
        Curve::Cubic { p } => p.iter().flatten().copied().collect(),
        Curve::Arc { center, rx, ry, phi, theta0, dtheta } => {
            vec![center[0], center[1], rx, ry, phi, theta0, dtheta]
        }
    }
}

/// Tolerance for an arc's evaluated end points against the exact vertices.
fn arc_tolerance(c: &Curve) -> f64 {
    match *c {
        Curve::Arc { center, rx, ry, .. } => 1e-9 * (center[0].abs() + center[1].abs() + rx + ry),
        _ => 0.0,
    }
}

fn validate_loop(lp: &Loop, li: usize, corners: &[Point]) -> Result<()> {
    let n = lp.segments.len();
    if n == 0 {
        return Err(Error::DegenerateLoop { loop_index: li });
    }
    for (si, s) in lp.segments.iter().enumerate() {
        let nums = curve_numbers(&s.curve);
        let start = corners.get(si).copied().unwrap_or([f64::NAN; 2]);
        if nums.iter().chain(&start).any(|v| !v.is_finite()) {
            return Err(Error::NonFinite { loop_index: li, segment: si });
        }
        let coords = match s.curve {
            Curve::Arc { center, rx, ry, .. } => vec![center[0], center[1], rx, ry],
            _ => nums.clone(),
        };
        if let Some(&v) = coords.iter().chain(&start).find(|v| v.abs() > MAX_COORD) {
            return Err(Error::OutOfRange { value: v });
        }
        let zero = match s.curve {
            Curve::Line { a, b } => a == b,
            Curve::Quad { p } => p[0] == p[1] && p[1] == p[2],
            Curve::Cubic { p } => p[0] == p[1] && p[1] == p[2] && p[2] == p[3],
            Curve::Arc { rx, ry, dtheta, .. } => rx <= 0.0 || ry <= 0.0 || dtheta == 0.0,
        };
        if zero {
            return Err(Error::ZeroLength { loop_index: li, segment: si });
        }
        if let Curve::Arc { dtheta, .. } = s.curve {
            if dtheta.abs() > 2.0 * std::f64::consts::PI * (1.0 + 1e-12) {
                return Err(Error::InvalidDomain {
                    message: format!("boundary {li}, segment {si}: an arc may sweep at most one full turn"),
                });
            }
        }
        if !(s.h_start > 0.0 && s.h_start.is_finite() && s.h_end > 0.0 && s.h_end.is_finite()) {
            return Err(Error::BadSpacing {
                message: format!("boundary {li}, segment {si}: h must be a positive number"),
            });
        }
        let tol = arc_tolerance(&s.curve);
        if crate::geometry::dist(s.curve.start(), start) > tol {
            return Err(Error::InvalidDomain {
                message: format!(
                    "boundary {li}, segment {si}: the curve does not begin at the segment's start"
                ),
            });
        }
        let next = corners.get((si + 1) % n).copied().unwrap_or(start);
        if crate::geometry::dist(s.curve.end(), next) > tol {
            return Err(Error::InvalidDomain {
                message: format!("boundary {li}: segment {si} does not end where the next segment starts"),
            });
        }
    }
    if loop_is_degenerate(lp, corners) {
        return Err(Error::DegenerateLoop { loop_index: li });
    }
    Ok(())
}

/// True when the loop encloses no area: exactly collinear for polygons, relatively tiny area
/// otherwise.
fn loop_is_degenerate(lp: &Loop, pts: &[Point]) -> bool {
    if lp.segments.iter().all(|s| s.curve.is_line()) {
        let Some(&a) = pts.first() else { return true };
        let Some(&b) = pts.iter().find(|&&p| p != a) else { return true };
        return pts.iter().all(|&p| orient(a, b, p) == Orientation::Collinear);
    }
    let Some(b) = lp.bbox() else { return true };
    let (w, h) = (b[2] - b[0], b[3] - b[1]);
    !(lp.signed_area().abs() > 1e-14 * (w * w + h * h))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn size_grid_is_bilinear_inside_and_none_outside() {
        let g = SizeGrid {
            origin: [1.0, 2.0],
            step: [2.0, 1.0],
            nx: 3,
            ny: 2,
            h: vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
        };
        g.validate().unwrap();
        assert_eq!(g.h_at([1.0, 2.0]), Some(1.0));
        assert_eq!(g.h_at([5.0, 3.0]), Some(6.0));
        assert_eq!(g.h_at([2.0, 2.5]), Some(0.25 * (1.0 + 2.0 + 4.0 + 5.0)));
        assert_eq!(g.h_at([4.0, 2.0]), Some(2.5));
        assert_eq!(g.h_at([0.9, 2.0]), None);
        assert_eq!(g.h_at([5.1, 2.0]), None);
        assert_eq!(g.h_at([2.0, f64::NAN]), None);
        let bad = SizeGrid { h: vec![1.0; 5], ..g.clone() };
        assert!(matches!(bad.validate(), Err(Error::BadSpacing { .. })));
    }
}
