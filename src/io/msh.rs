//! Gmsh MSH 4.1 and 2.2 ASCII writers.
//!
//! Triangles are elements of type 2 (3-node) or 9 (6-node, same node order as ours), tags
//! `1..=ne` in element order; boundary edges are lines of type 1 or 8 (`[a, b, mid]`), tags
//! `ne + 1 + i` for boundary edge `i`. Physical groups: one physical surface, tag 1, named
//! `"domain"`, and one physical curve per distinct boundary marker, named `"marker M"`, with tag
//! `M` when `M > 0` and tags above the largest positive marker for markers `≤ 0` (Gmsh tags are
//! positive; the name carries the marker back, see `msh_read`). Each physical curve is one curve
//! entity; all nodes are written on the surface entity, `z = 0`.

use super::push_f64;
use crate::mesh::Mesh;
use crate::sort::{i32_key, sort_by_u64_key};
use std::fmt::Write as _;

/// The curve groups: (marker, (physical tag, curve entity tag)), one per distinct marker, in
/// ascending marker order (a sorted list rather than a map: one sort fewer in the wasm file).
type Groups = Vec<(i32, (i64, i64))>;

/// The curve groups of `mesh` (see [`Groups`]).
pub(super) fn marker_groups(mesh: &Mesh) -> Groups {
    let mut markers = mesh.boundary_markers.clone();
    sort_by_u64_key(&mut markers, |&m| i32_key(m) as u64);
    markers.dedup();
    let mut groups: Groups = markers.into_iter().map(|m| (m, (0, 0))).collect();
    let mut next = groups.iter().map(|g| g.0).filter(|&m| m > 0).max().unwrap_or(0) as i64 + 1;
    for (entity, (marker, g)) in groups.iter_mut().enumerate() {
        let phys = if *marker > 0 {
            *marker as i64
        } else {
            next += 1;
            next - 1
        };
        *g = (phys, entity as i64 + 1);
    }
    groups
}

/// The physical name of the curve group of `marker`.
pub(super) fn marker_name(marker: i32) -> String {
    format!("marker {marker}")
}

fn header(out: &mut String, version: &str, groups: &Groups) {
    let _ = write!(out, "$MeshFormat\n{version} 0 8\n$EndMeshFormat\n$PhysicalNames\n{}\n", groups.len() + 1);
    for &(m, (phys, _)) in groups {
        let _ = writeln!(out, "1 {phys} \"{}\"", marker_name(m));
    }
    out.push_str("2 1 \"domain\"\n$EndPhysicalNames\n");
}

fn push_xyz(out: &mut String, mesh: &Mesh, i: usize) {
    push_f64(out, mesh.coords[2 * i]);
    out.push(' ');
    push_f64(out, mesh.coords[2 * i + 1]);
    out.push_str(" 0\n");
}

fn push_ids(out: &mut String, ids: &[u32]) {
    for &v in ids {
        let _ = write!(out, " {}", v as u64 + 1);
    }
    out.push('\n');
}

/// Bounding box `[min x, min y, max x, max y]` of the given nodes (zeros when empty).
fn bbox(mesh: &Mesh, nodes: impl Iterator<Item = u32>) -> [f64; 4] {
    let mut b = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
    for v in nodes {
        let p = mesh.point(v);
        b = [b[0].min(p[0]), b[1].min(p[1]), b[2].max(p[0]), b[3].max(p[1])];
    }
    if b[0] > b[2] {
        [0.0; 4]
    } else {
        b
    }
}

fn push_bbox(out: &mut String, b: [f64; 4]) {
    for (i, x) in [b[0], b[1], 0.0, b[2], b[3], 0.0].into_iter().enumerate() {
        if i > 0 {
            out.push(' ');
        }
        push_f64(out, x);
    }
}

/// Element types: (triangle, line) for the mesh order.
fn types(mesh: &Mesh) -> (u32, u32) {
    if mesh.order == 2 {
        (9, 8)
    } else {
        (2, 1)
    }
}

/// MSH 4.1 ASCII.
pub(super) fn write_msh41(mesh: &Mesh) -> String {
    let groups = marker_groups(mesh);
    let n = mesh.node_count();
    let ne = mesh.element_count();
    let k = mesh.nodes_per_element();
    let be = mesh.order as usize + 1;
    let nb = mesh.boundary_markers.len();
    let (tri, lin) = types(mesh);
    let mut out = String::new();
    header(&mut out, "4.1", &groups);

    out.push_str("$Entities\n");
    let _ = writeln!(out, "0 {} 1 0", groups.len());
    for &(m, (phys, entity)) in &groups {
        let nodes = mesh
            .boundary_edges
            .chunks_exact(be)
            .zip(&mesh.boundary_markers)
            .filter(|(_, &bm)| bm == m)
            .flat_map(|(c, _)| c.iter().copied());
        let _ = write!(out, "{entity} ");
        push_bbox(&mut out, bbox(mesh, nodes));
        let _ = writeln!(out, " 1 {phys} 0");
    }
    out.push_str("1 ");
    push_bbox(&mut out, bbox(mesh, 0..n as u32));
    out.push_str(" 1 1 0\n$EndEntities\n");

    out.push_str("$Nodes\n");
    if n == 0 {
        out.push_str("0 0 0 0\n");
    } else {
        let _ = write!(out, "1 {n} 1 {n}\n2 1 0 {n}\n");
        for i in 1..=n {
            let _ = writeln!(out, "{i}");
        }
        for i in 0..n {
            push_xyz(&mut out, mesh, i);
        }
    }
    out.push_str("$EndNodes\n");

    out.push_str("$Elements\n");
    let blocks = (ne > 0) as usize + groups.len();
    let total = ne + nb;
    let _ = writeln!(out, "{blocks} {total} {} {total}", if total > 0 { 1 } else { 0 });
    if ne > 0 {
        let _ = writeln!(out, "2 1 {tri} {ne}");
        for e in 0..ne {
            let _ = write!(out, "{}", e + 1);
            push_ids(&mut out, &mesh.elements[k * e..k * e + k]);
        }
    }
    for &(m, (_, entity)) in &groups {
        let count = mesh.boundary_markers.iter().filter(|&&bm| bm == m).count();
        let _ = writeln!(out, "1 {entity} {lin} {count}");
        for (i, (c, _)) in mesh.boundary_edges.chunks_exact(be).zip(&mesh.boundary_markers).enumerate() {
            if mesh.boundary_markers[i] == m {
                let _ = write!(out, "{}", ne + 1 + i);
                push_ids(&mut out, c);
            }
        }
    }
    out.push_str("$EndElements\n");
    out
}

/// MSH 2.2 ASCII.
pub(super) fn write_msh22(mesh: &Mesh) -> String {
    let groups = marker_groups(mesh);
    let n = mesh.node_count();
    let ne = mesh.element_count();
    let k = mesh.nodes_per_element();
    let be = mesh.order as usize + 1;
    let nb = mesh.boundary_markers.len();
    let (tri, lin) = types(mesh);
    let mut out = String::new();
    header(&mut out, "2.2", &groups);
    let _ = writeln!(out, "$Nodes\n{n}");
    for i in 0..n {
        let _ = write!(out, "{} ", i + 1);
        push_xyz(&mut out, mesh, i);
    }
    let _ = writeln!(out, "$EndNodes\n$Elements\n{}", ne + nb);
    for e in 0..ne {
        let _ = write!(out, "{} {tri} 2 1 1", e + 1);
        push_ids(&mut out, &mesh.elements[k * e..k * e + k]);
    }
    for (i, (c, m)) in mesh.boundary_edges.chunks_exact(be).zip(&mesh.boundary_markers).enumerate() {
        let (phys, entity) = groups.binary_search_by_key(m, |g| g.0).map_or((0, 0), |g| groups[g].1);
        let _ = write!(out, "{} {lin} 2 {phys} {entity}", ne + 1 + i);
        push_ids(&mut out, c);
    }
    out.push_str("$EndElements\n");
    out
}
