//! An SVG picture of the mesh, y flipped so that it looks y-up (the SVG `y` is `-y`, exact).
//!
//! Element sides are drawn once each, thin; boundary edges thick. The curved sides of 6-node
//! elements are quadratic Béziers through their mid-node `m`: the control point is
//! `2 m − (a + b) / 2`, so the curve passes through `m` at its parameter 1/2. Stroke widths are in
//! screen pixels (`vector-effect: non-scaling-stroke`), whatever the mesh's scale.

use super::push_f64;
use crate::geometry::Point;
use crate::mesh::{Mesh, NONE};
use std::fmt::Write as _;

fn push_xy(out: &mut String, p: Point) {
    push_f64(out, p[0]);
    out.push(' ');
    push_f64(out, -p[1]);
}

/// Appends `M a L b` or `M a Q c b` for side a→b (mid-node `mid` or `NONE`).
fn push_side(out: &mut String, mesh: &Mesh, a: u32, b: u32, mid: u32) {
    let (pa, pb) = (mesh.point(a), mesh.point(b));
    out.push('M');
    push_xy(out, pa);
    if mid == NONE {
        out.push('L');
    } else {
        let m = mesh.point(mid);
        let c = [2.0 * m[0] - 0.5 * (pa[0] + pb[0]), 2.0 * m[1] - 0.5 * (pa[1] + pb[1])];
        out.push('Q');
        push_xy(out, c);
        out.push(' ');
    }
    push_xy(out, pb);
}

/// The SVG document.
pub(super) fn write_svg(mesh: &Mesh) -> String {
    let mut b = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
    for p in mesh.coords.chunks_exact(2) {
        b = [b[0].min(p[0]), b[1].min(p[1]), b[2].max(p[0]), b[3].max(p[1])];
    }
    if b[0] > b[2] {
        b = [0.0, 0.0, 1.0, 1.0];
    }
    let (w, h) = (b[2] - b[0], b[3] - b[1]);
    let size = w.max(h);
    let size = if size > 0.0 && size.is_finite() { size } else { 1.0 };
    let margin = 0.02 * size;
    let (vw, vh) = (w + 2.0 * margin, h + 2.0 * margin);
    // Pixel size: 800 on the longer side.
    let (pw, ph) =
        if vw >= vh { (800.0, (800.0 * vh / vw).max(1.0)) } else { ((800.0 * vw / vh).max(1.0), 800.0) };
    let mut out = String::new();
    // `{:.0}` of a number in [1, 800]: rounded half to even, exactly (no float formatter).
    let _ = write!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"",
        pw.round_ties_even() as u32,
        ph.round_ties_even() as u32
    );
    push_f64(&mut out, b[0] - margin);
    out.push(' ');
    push_f64(&mut out, -(b[3] + margin));
    out.push(' ');
    push_f64(&mut out, vw);
    out.push(' ');
    push_f64(&mut out, vh);
    out.push_str("\">\n");
    out.push_str("<rect x=\"");
    push_f64(&mut out, b[0] - margin);
    out.push_str("\" y=\"");
    push_f64(&mut out, -(b[3] + margin));
    out.push_str("\" width=\"");
    push_f64(&mut out, vw);
    out.push_str("\" height=\"");
    push_f64(&mut out, vh);
    out.push_str("\" fill=\"white\"/>\n");

    let k = mesh.nodes_per_element();
    let mut inner = String::new();
    for e in 0..mesh.element_count() {
        let v = mesh.element(e);
        for i in 0..3 {
            let nb = mesh.neighbors[3 * e + i];
            // Interior sides once (from the lower-numbered element); boundary sides separately.
            if nb != NONE && (nb as usize) > e {
                let mid = if k == 6 { v[3 + i] } else { NONE };
                push_side(&mut inner, mesh, v[i], v[(i + 1) % 3], mid);
            }
        }
    }
    let be = mesh.order as usize + 1;
    let mut outer = String::new();
    for c in mesh.boundary_edges.chunks_exact(be) {
        push_side(&mut outer, mesh, c[0], c[1], if be == 3 { c[2] } else { NONE });
    }
    let style = "fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\" vector-effect=\"non-scaling-stroke\"";
    let _ = writeln!(out, "<path d=\"{inner}\" stroke=\"#4a5a6a\" stroke-width=\"0.75\" {style}/>");
    let _ = writeln!(out, "<path d=\"{outer}\" stroke=\"#111111\" stroke-width=\"2\" {style}/>");
    out.push_str("</svg>\n");
    out
}
