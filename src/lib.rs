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

mod delaunay;
mod domain;
mod error;
mod geometry;
mod mesh;
mod mesher;
mod quadratic;
pub mod renumber;
pub mod solver;
mod triangulation;

pub use delaunay::{delaunay, Delaunay};
pub use domain::{Curve, Domain, Loop, Segment, SizePoint};
pub use error::{Error, Result};
pub use geometry::Point;
pub use mesh::{CurveSpan, Mesh, Report, NONE};
pub use mesher::{mesh, Options};
pub use quadratic::{
    curved_element_ok, jacobian_bezier_coeffs, linearize, to_quadratic, to_quadratic_with_repairs,
    MIN_JACOBIAN_RATIO,
};
pub use renumber::{renumber, Method, Metrics, Renumbering};
