//! VTK writers: legacy ASCII (`.vtk`, DataFile version 4.2) and XML unstructured grid (`.vtu`,
//! ASCII). Cells are the elements only: linear triangles (type 5) or quadratic triangles (type 22,
//! whose node order `[v0, v1, v2, m01, m12, m20]` is ours). Cell data `quality` is the paper's Q;
//! point data `marker` holds the node markers. Points have `z = 0`; ids are zero-based.

use super::push_f64;
use crate::mesh::Mesh;
use crate::quality::element_quality;
use std::fmt::Write as _;

fn cell_type(mesh: &Mesh) -> u8 {
    if mesh.order == 2 {
        22
    } else {
        5
    }
}

/// Appends the values of `xs` separated by spaces, `per_line` per line.
fn push_floats(out: &mut String, xs: impl Iterator<Item = f64>, per_line: usize) {
    for (i, x) in xs.enumerate() {
        if i > 0 {
            out.push(if i % per_line == 0 { '\n' } else { ' ' });
        }
        push_f64(out, x);
    }
    out.push('\n');
}

fn push_points(out: &mut String, mesh: &Mesh) {
    let xyz = mesh.coords.chunks_exact(2).flat_map(|p| [p[0], p[1], 0.0]);
    push_floats(out, xyz, 3);
}

/// VTK legacy ASCII.
pub(super) fn write_vtk(mesh: &Mesh) -> String {
    let n = mesh.node_count();
    let ne = mesh.element_count();
    let k = mesh.nodes_per_element();
    let mut out = String::new();
    out.push_str("# vtk DataFile Version 4.2\np2mesh mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n");
    let _ = writeln!(out, "POINTS {n} double");
    if n > 0 {
        push_points(&mut out, mesh);
    }
    let _ = writeln!(out, "CELLS {ne} {}", ne * (k + 1));
    for c in mesh.elements.chunks_exact(k) {
        let _ = write!(out, "{k}");
        for v in c {
            let _ = write!(out, " {v}");
        }
        out.push('\n');
    }
    let _ = writeln!(out, "CELL_TYPES {ne}");
    let t = cell_type(mesh);
    for _ in 0..ne {
        let _ = writeln!(out, "{t}");
    }
    if ne > 0 {
        let _ = writeln!(out, "CELL_DATA {ne}\nSCALARS quality double 1\nLOOKUP_TABLE default");
        push_floats(&mut out, element_quality(mesh).into_iter(), 1);
    }
    if n > 0 {
        let _ = writeln!(out, "POINT_DATA {n}\nSCALARS marker int 1\nLOOKUP_TABLE default");
        for m in &mesh.node_markers {
            let _ = writeln!(out, "{m}");
        }
    }
    out
}

/// VTK XML unstructured grid, ASCII.
pub(super) fn write_vtu(mesh: &Mesh) -> String {
    let n = mesh.node_count();
    let ne = mesh.element_count();
    let k = mesh.nodes_per_element();
    let mut out = String::new();
    out.push_str("<?xml version=\"1.0\"?>\n");
    out.push_str("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n");
    out.push_str("  <UnstructuredGrid>\n");
    let _ = writeln!(out, "    <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{ne}\">");
    out.push_str("      <PointData Scalars=\"marker\">\n");
    out.push_str("        <DataArray type=\"Int32\" Name=\"marker\" format=\"ascii\">\n");
    for m in &mesh.node_markers {
        let _ = writeln!(out, "{m}");
    }
    out.push_str("        </DataArray>\n      </PointData>\n");
    out.push_str("      <CellData Scalars=\"quality\">\n");
    out.push_str("        <DataArray type=\"Float64\" Name=\"quality\" format=\"ascii\">\n");
    if ne > 0 {
        push_floats(&mut out, element_quality(mesh).into_iter(), 1);
    }
    out.push_str("        </DataArray>\n      </CellData>\n");
    out.push_str("      <Points>\n");
    out.push_str("        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    if n > 0 {
        push_points(&mut out, mesh);
    }
    out.push_str("        </DataArray>\n      </Points>\n");
    out.push_str("      <Cells>\n");
    out.push_str("        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for c in mesh.elements.chunks_exact(k) {
        let ids: Vec<String> = c.iter().map(|v| v.to_string()).collect();
        let _ = writeln!(out, "{}", ids.join(" "));
    }
    out.push_str("        </DataArray>\n");
    out.push_str("        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for e in 1..=ne {
        let _ = writeln!(out, "{}", e * k);
    }
    out.push_str("        </DataArray>\n");
    out.push_str("        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    let t = cell_type(mesh);
    for _ in 0..ne {
        let _ = writeln!(out, "{t}");
    }
    out.push_str("        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
    out
}
