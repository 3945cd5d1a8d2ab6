//! Mesh files: writers for Gmsh MSH 4.1 / 2.2, VTK legacy and VTU, Triangle's `.node/.ele/.poly`,
//! the mesh JSON and SVG, and a reader for MSH (both versions, 3- and 6-node triangles).
//!
//! Every writer is text, deterministic (same mesh → same bytes) and writes coordinates so that
//! they parse back to the same `f64` bit for bit (shortest round-trip digits). Node and element
//! ids are written one-based where the format says so (MSH tags, Triangle numbering) and
//! zero-based otherwise (VTK, JSON). Writers check the mesh arrays first and return
//! [`Error::Internal`] for a mesh whose ids or lengths are inconsistent, instead of panicking.

pub(crate) mod json;
mod msh;
mod msh_read;
mod svg;
mod topology;
mod triangle;
mod vtk;

use crate::error::{Error, Result};
use crate::float_text::{Plain, Sci};
use crate::mesh::{Mesh, NONE};
use std::fmt::Write as _;
use std::str::FromStr;

pub use msh_read::read_msh;
pub use triangle::write_triangle;

/// An output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Gmsh MSH 4.1, ASCII (`"msh"`).
    Msh41,
    /// Gmsh MSH 2.2, ASCII (`"msh2"`).
    Msh22,
    /// VTK legacy unstructured grid, ASCII (`"vtk"`).
    Vtk,
    /// VTK XML unstructured grid, ASCII (`"vtu"`).
    Vtu,
    /// Triangle's `.node` file (`"node"`; see [`write_triangle`] for `.ele` and `.poly`).
    TriangleNode,
    /// The mesh JSON (`"json"`).
    Json,
    /// An SVG picture (`"svg"`).
    Svg,
}

impl Format {
    /// The usual file extension (without the dot).
    pub fn extension(self) -> &'static str {
        match self {
            Format::Msh41 | Format::Msh22 => "msh",
            Format::Vtk => "vtk",
            Format::Vtu => "vtu",
            Format::TriangleNode => "node",
            Format::Json => "json",
            Format::Svg => "svg",
        }
    }
}

impl FromStr for Format {
    type Err = Error;
    /// `"msh"`, `"msh2"`, `"vtk"`, `"vtu"`, `"node"`, `"json"` or `"svg"`.
    fn from_str(s: &str) -> Result<Format> {
        Ok(match s {
            "msh" => Format::Msh41,
            "msh2" => Format::Msh22,
            "vtk" => Format::Vtk,
            "vtu" => Format::Vtu,
            "node" => Format::TriangleNode,
            "json" => Format::Json,
            "svg" => Format::Svg,
            _ => {
                return Err(Error::BadOption {
                    name: "format".into(),
                    message: format!("\"{s}\" is not one of msh, msh2, vtk, vtu, node, json, svg"),
                })
            }
        })
    }
}

/// Writes `mesh` in `format`.
pub fn write(mesh: &Mesh, format: Format) -> Result<String> {
    check(mesh)?;
    Ok(match format {
        Format::Msh41 => msh::write_msh41(mesh),
        Format::Msh22 => msh::write_msh22(mesh),
        Format::Vtk => vtk::write_vtk(mesh),
        Format::Vtu => vtk::write_vtu(mesh),
        Format::TriangleNode => triangle::node_file(mesh),
        Format::Json => json::write_json(mesh)?,
        Format::Svg => svg::write_svg(mesh),
    })
}

/// Checks what the writers index with: order, array lengths, ids in range, finite coordinates.
pub(crate) fn check(mesh: &Mesh) -> Result<()> {
    let fail = |m: &str| Err(Error::Internal { message: format!("cannot write the mesh: {m}") });
    if mesh.order != 1 && mesh.order != 2 {
        return fail("order is not 1 or 2");
    }
    if mesh.coords.len() % 2 != 0 || mesh.coords.iter().any(|c| !c.is_finite()) {
        return fail("coords must be finite x, y pairs");
    }
    let n = mesh.node_count();
    if n >= NONE as usize {
        return fail("too many nodes for u32 ids");
    }
    let k = mesh.nodes_per_element();
    if mesh.elements.len() % k != 0 || mesh.elements.iter().any(|&v| v as usize >= n) {
        return fail("element node ids out of range or a partial element");
    }
    let ne = mesh.element_count();
    if mesh.neighbors.len() != 3 * ne || mesh.neighbors.iter().any(|&e| e != NONE && e as usize >= ne) {
        return fail("neighbors has the wrong length or ids out of range");
    }
    if mesh.node_markers.len() != n {
        return fail("node_markers length differs from the node count");
    }
    let be = mesh.order as usize + 1;
    if mesh.boundary_edges.len() % be != 0
        || mesh.boundary_edges.iter().any(|&v| v as usize >= n)
        || mesh.boundary_markers.len() != mesh.boundary_edges.len() / be
    {
        return fail("boundary_edges / boundary_markers inconsistent");
    }
    Ok(())
}

/// Appends `x` with the shortest digits that parse back to the same `f64`: plain decimal for
/// magnitudes in [1e-5, 1e16), scientific (`1.5e-7`) otherwise.
pub(crate) fn push_f64(out: &mut String, x: f64) {
    let a = x.abs();
    if a == 0.0 || (1e-5..1e16).contains(&a) {
        let _ = write!(out, "{}", Plain(x));
    } else {
        let _ = write!(out, "{}", Sci(x));
    }
}

/// `x` formatted by [`push_f64`].
#[cfg(test)]
pub(crate) fn fmt_f64(x: f64) -> String {
    let mut s = String::new();
    push_f64(&mut s, x);
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_round_trip() {
        let xs = [
            0.0,
            -0.0,
            1.0,
            -2.5,
            0.1,
            1.0 / 3.0,
            1e-5,
            9.99e-6,
            1e16,
            123456789012345.67,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            -1e300,
            std::f64::consts::PI * 1e-9,
        ];
        for x in xs {
            let s = fmt_f64(x);
            let y: f64 = s.parse().unwrap();
            assert_eq!(x.to_bits(), y.to_bits(), "{x} → {s}");
            assert!(s.len() <= 24, "{s}");
        }
        assert_eq!(fmt_f64(0.5), "0.5");
        assert_eq!(fmt_f64(2.0), "2");
        assert_eq!(fmt_f64(1.5e-7), "1.5e-7");
    }

    #[test]
    fn format_names() {
        for (s, f) in [
            ("msh", Format::Msh41),
            ("msh2", Format::Msh22),
            ("vtk", Format::Vtk),
            ("vtu", Format::Vtu),
            ("node", Format::TriangleNode),
            ("json", Format::Json),
            ("svg", Format::Svg),
        ] {
            assert_eq!(s.parse::<Format>().unwrap(), f);
        }
        assert_eq!("stl".parse::<Format>().unwrap_err().code(), "BAD_OPTION");
    }

    #[test]
    fn writers_reject_bad_arrays() {
        let m = Mesh { coords: vec![0.0, 0.0], order: 1, elements: vec![0, 1, 2], ..Mesh::default() };
        assert_eq!(write(&m, Format::Json).unwrap_err().code(), "INTERNAL");
    }
}
