//! # p2mesh
//!
//! Graded, quality meshes of 3-node and curved 6-node triangles for 2D domains bounded by lines,
//! arcs and Bézier curves, following "Higher Order Elements by Delaunay Triangulation".
//!
//! ```text
//! Domain (SVG paths / JSON)                                  domain
//!   │ boundary nodes on the exact curves, graded by h        mesher::boundary
//!   ▼
//! constrained Delaunay triangulation of the boundary nodes   triangulation
//!   │ interior nodes: location, space (α = √2), shape tests  mesher::density
//!   │ Bowyer–Watson cavities over the adjacency array
//!   │ Delaunay refinement to the angle bound                 mesher::refine
//!   │ area-weighted barycentric smoothing + flips            mesher::smooth
//!   ▼
//! Mesh (3-node)  ──► 6-node, mid-nodes on the curves         quadratic
//!   │ node / element renumbering, profile metrics            renumber
//!   ▼
//! MSH · VTK · VTU · Triangle · JSON · SVG · pixels           io, render
//!
//! FE check: skyline LDLᵀ, P1 / P2 Poisson, torsion J           solver
//! ```
//!
//! Conventions: y up; elements counter-clockwise; zero-based `u32` ids with [`NONE`] as the
//! "none" sentinel; side `i` of an element joins corners `i` and `i + 1`.

#![forbid(unsafe_code)]

mod domain;
mod error;
mod geometry;
mod io;
mod mesh;
mod mesher;
mod options;
mod pipeline;
mod quadratic;
mod quality;
pub mod renumber;
pub mod solver;
mod triangulation;

pub use domain::{discretize, Boundary, BoundaryNode, Curve, Domain, Loop, Segment, SizeGrid, SizePoint};
pub use error::{Error, Result};
pub use geometry::Point;
pub use io::{read_msh, write, write_triangle, Format};
pub use mesh::{CurveSpan, Mesh, Report, NONE};
pub use mesher::generate;
pub use options::Options;
pub use pipeline::mesh;
pub use quadratic::{
    curved_element_ok, jacobian_bezier_coeffs, linearize, to_quadratic, to_quadratic_with_repairs,
    MIN_JACOBIAN_RATIO,
};
pub use quality::{
    element_angle_range, element_quality, quality_stats, triangle_angles, triangle_quality, QualityStats,
};
pub use renumber::{renumber, Method, Metrics, Renumbering};
