//! The mesh JSON: the [`Mesh`] arrays under camelCase keys, `-1` for [`NONE`] neighbours, plus
//! the per-element quality and the [`QualityStats`]:
//!
//! ```text
//! { "coords": [x0, y0, …], "elements": […], "order": 1|2, "neighbors": [… -1 …],
//!   "nodeMarkers": […], "boundaryEdges": […], "boundaryMarkers": […],
//!   "quality": […], "stats": { "elements", "nodes", "qMin", "qMean", "minAngle", "maxAngle",
//!   "histogram", "angleHistogram", "worst" } }
//! ```
//!
//! Numbers are written by `serde_json` (shortest round-trip digits, deterministic).

use crate::error::{Error, Result};
use crate::mesh::{Mesh, NONE};
use crate::quality::{element_quality, quality_stats, QualityStats};
use serde::Serialize;

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct MeshJson<'a> {
    coords: &'a [f64],
    elements: &'a [u32],
    order: u8,
    neighbors: Vec<i64>,
    node_markers: &'a [i32],
    boundary_edges: &'a [u32],
    boundary_markers: &'a [i32],
    quality: Vec<f64>,
    stats: QualityStats,
}

/// The mesh JSON of `mesh` (arrays already checked by the caller).
pub(super) fn write_json(mesh: &Mesh) -> Result<String> {
    let doc = MeshJson {
        coords: &mesh.coords,
        elements: &mesh.elements,
        order: mesh.order,
        neighbors: mesh.neighbors.iter().map(|&e| if e == NONE { -1 } else { e as i64 }).collect(),
        node_markers: &mesh.node_markers,
        boundary_edges: &mesh.boundary_edges,
        boundary_markers: &mesh.boundary_markers,
        quality: element_quality(mesh),
        stats: quality_stats(mesh),
    };
    serde_json::to_string(&doc).map_err(|e| Error::Internal { message: format!("JSON output: {e}") })
}
