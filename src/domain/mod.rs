//! The domain to mesh: closed boundary loops of exact curves, spacings and density points.
//!
//! A loop is a cycle of [`Segment`]s; segment `i` ends exactly (same coordinates) where segment
//! `i + 1` starts. Nesting alone decides what is material: a point is inside the domain when it is
//! enclosed by an odd number of loops (even–odd), whatever the loops' orientation.

mod curve;

pub use curve::Curve;

use crate::geometry::Point;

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

/// A closed loop of segments.
#[derive(Clone, Debug, PartialEq)]
pub struct Loop {
    pub segments: Vec<Segment>,
}

/// An interior density point (the paper's density node): spacing `h` wanted at `at`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SizePoint {
    pub at: Point,
    pub h: f64,
}

/// A domain: loops, interior density points and an optional size field.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Domain {
    pub loops: Vec<Loop>,
    pub sizes: Vec<SizePoint>,
    pub size_field: Option<SizeGrid>,
}

/// TEMPORARY (domain work replaces it).
#[derive(Clone, Debug, PartialEq)]
pub struct SizeGrid {
    pub origin: Point,
    pub step: [f64; 2],
    pub nx: u32,
    pub ny: u32,
    pub h: Vec<f64>,
}

impl SizeGrid {
    pub fn h_at(&self, _p: Point) -> Option<f64> {
        None
    }
}

mod discretize;
pub use discretize::{discretize, Boundary, BoundaryNode};
