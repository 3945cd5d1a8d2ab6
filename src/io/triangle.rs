//! Triangle's text formats (`.node`, `.ele`, `.poly`), numbered from 1 as Triangle does by default.
//!
//! - `.node`: `n 2 0 1`, then `i x y marker` (the node markers as Triangle's boundary-marker
//!   column, 0 for interior nodes).
//! - `.ele`: `ne 3|6 0`, then `i n1 n2 n3 [n4 n5 n6]`. Triangle's `-o2` order puts the corners
//!   first (counter-clockwise) and then the mid-nodes of the sides *opposite* corners 1, 2, 3, i.e.
//!   `[v0, v1, v2, m12, m20, m01]`; ours is `[v0, v1, v2, m01, m12, m20]`, so the mid-nodes are
//!   rotated on output.
//! - `.poly`: `0 2 0 1` (the nodes are in the `.node` file), then the boundary edges as segments
//!   `i a b marker` between their corner nodes, then `0` holes (a mesh carries no hole points).

use super::{check, push_f64};
use crate::error::Result;
use crate::mesh::Mesh;
use std::fmt::Write as _;

/// The `.node` file.
pub(super) fn node_file(mesh: &Mesh) -> String {
    let n = mesh.node_count();
    let mut out = String::new();
    let _ = writeln!(out, "{n} 2 0 1");
    for i in 0..n {
        let _ = write!(out, "{} ", i + 1);
        push_f64(&mut out, mesh.coords[2 * i]);
        out.push(' ');
        push_f64(&mut out, mesh.coords[2 * i + 1]);
        let _ = writeln!(out, " {}", mesh.node_markers[i]);
    }
    out
}

/// Our 6-node slots in Triangle's `-o2` order: corners, then mid-nodes opposite v0, v1, v2.
const O2_ORDER: [usize; 6] = [0, 1, 2, 4, 5, 3];

/// The `.ele` file.
fn ele_file(mesh: &Mesh) -> String {
    let ne = mesh.element_count();
    let k = mesh.nodes_per_element();
    let mut out = String::new();
    let _ = writeln!(out, "{ne} {k} 0");
    for e in 0..ne {
        let v = mesh.element(e);
        let _ = write!(out, "{}", e + 1);
        for &slot in &O2_ORDER[..k] {
            let _ = write!(out, " {}", v[slot] as u64 + 1);
        }
        out.push('\n');
    }
    out
}

/// The `.poly` file.
fn poly_file(mesh: &Mesh) -> String {
    let be = mesh.order as usize + 1;
    let mut out = String::new();
    let _ = writeln!(out, "0 2 0 1\n{} 1", mesh.boundary_markers.len());
    for (i, (c, m)) in mesh.boundary_edges.chunks_exact(be).zip(&mesh.boundary_markers).enumerate() {
        let _ = writeln!(out, "{} {} {} {m}", i + 1, c[0] as u64 + 1, c[1] as u64 + 1);
    }
    out.push_str("0\n");
    out
}

/// Triangle's `.node`, `.ele` and `.poly` files for `mesh`.
pub fn write_triangle(mesh: &Mesh) -> Result<(String, String, String)> {
    check(mesh)?;
    Ok((node_file(mesh), ele_file(mesh), poly_file(mesh)))
}
