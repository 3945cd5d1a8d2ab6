//! Pixels of one learning-mode step (see [`crate::trace`]), drawn with tiny-skia.
//!
//! The view is fitted to the boundary nodes and stays put from step to step. Triangulation
//! steps show the domain's triangles as they are after the step, and over them what the step
//! did: the Bowyer–Watson cavity (orange), the new fan (blue outline) and the new node (red);
//! the nodes a smoothing sweep moved (green, with their path); the triangles flips made. The
//! mid-node step draws the curved 6-node mesh; the renumbering step the sparsity patterns before
//! (left) and after (right).

use tiny_skia::{Color, PathBuilder, Pixmap};

use super::{
    check_size, fill, render_rgba, render_sparsity, stroke, unpremultiply, FillMode, RenderStyle, Rgba,
};
use crate::error::{Error, Result};
use crate::geometry::Point;
use crate::mesh::Mesh;
use crate::sort::{pair_key, sort_keyed};
use crate::trace::{Replay, Step, Trace, Tri};

const BACKGROUND: Rgba = Rgba([255, 255, 255, 255]);
const DOMAIN: Rgba = Rgba([0xe8, 0xee, 0xf6, 255]);
const EDGE: Rgba = Rgba([0x64, 0x74, 0x8b, 255]);
const BOUNDARY: Rgba = Rgba([0x0f, 0x17, 0x2a, 255]);
const CAVITY: Rgba = Rgba([0xf9, 0x73, 0x16, 0x70]);
const CAVITY_EDGE: Rgba = Rgba([0xea, 0x58, 0x0c, 255]);
const FAN: Rgba = Rgba([0x25, 0x63, 0xeb, 255]);
const NEW_NODE: Rgba = Rgba([0xdc, 0x26, 0x26, 255]);
const MOVED: Rgba = Rgba([0x16, 0xa3, 0x4a, 255]);
const DENSITY_POINT: Rgba = Rgba([0x7c, 0x3a, 0xed, 255]);
const CURRENT_LOOP: Rgba = Rgba([0x25, 0x63, 0xeb, 255]);

/// Draws step `index` of `trace` into a `width × height` image (unpremultiplied RGBA, rows from
/// the top); lengths scale with `pixel_ratio`. With `focus`, an insertion is shown zoomed in on
/// its cavity instead of the whole domain. Errors: a step index out of range, a side of 0 or
/// above [`super::MAX_SIDE`].
pub fn render_step(
    trace: &Trace,
    index: usize,
    width: u32,
    height: u32,
    pixel_ratio: f32,
    focus: bool,
) -> Result<Vec<u8>> {
    check_size("width", width)?;
    check_size("height", height)?;
    if !(pixel_ratio > 0.0 && pixel_ratio <= 8.0) {
        return Err(Error::BadOption {
            name: "pixelRatio".into(),
            message: "must be above 0 and at most 8".into(),
        });
    }
    let step = trace.steps.get(index).ok_or_else(|| Error::BadOption {
        name: "step".into(),
        message: format!("must be below the step count {}", trace.steps.len()),
    })?;
    let replay = trace.replay(index + 1)?;
    match step {
        Step::MidNodes { mesh, .. } => {
            let style = RenderStyle {
                fill: FillMode::Solid,
                fill_color: DOMAIN,
                nodes: true,
                node_radius: 2.5,
                node_color: NEW_NODE,
                pixel_ratio,
                padding: 12.0,
                ..RenderStyle::default()
            };
            return render_rgba(mesh, width, height, &style);
        }
        Step::Renumbering { .. } => {
            let mut before = trace.replay(index)?;
            let before = before.mesh.take().unwrap_or_else(|| before.output(trace.shift));
            let after = replay.mesh.unwrap_or_default();
            return side_by_side(&before, &after, width, height, pixel_ratio);
        }
        _ => {}
    }
    let mut pixmap = Pixmap::new(width, height).ok_or(Error::TooLarge {
        requested: u64::from(width) * u64::from(height),
        limit: 0,
        what: "image pixels",
    })?;
    let b = BACKGROUND.0;
    pixmap.fill(Color::from_rgba8(b[0], b[1], b[2], b[3]));
    let mut view = View::fit(trace, width, height, pixel_ratio);
    if let (true, Step::Insertion { cavity, fan, .. }) = (focus, step) {
        view.focus(&replay, cavity.iter().chain(fan.iter()), width, height);
    }
    let r = pixel_ratio;

    if let Step::BoundaryNodes { loop_index, .. } = step {
        for s in &trace.steps[..=index] {
            if let Step::BoundaryNodes { loop_index: li, points, .. } = s {
                let mut pb = PathBuilder::new();
                for (k, &p) in points.iter().enumerate() {
                    let (x, y) = view.px(p);
                    if k == 0 {
                        pb.move_to(x, y);
                    } else {
                        pb.line_to(x, y);
                    }
                }
                pb.close();
                stroke(&mut pixmap, pb, EDGE, 1.0 * r, true);
                let color = if li == loop_index { CURRENT_LOOP } else { BOUNDARY };
                dots(&mut pixmap, points.iter().map(|&p| view.px(p)), 3.0 * r, color);
            }
        }
        return Ok(unpremultiply(pixmap));
    }

    draw_domain(&mut pixmap, &replay, &view, r);
    match step {
        Step::BoundaryTriangulation { density_points, .. } => {
            let boundary = trace.steps[..index].iter().flat_map(|s| match s {
                Step::BoundaryNodes { points, .. } => points.clone(),
                _ => Vec::new(),
            });
            dots(&mut pixmap, boundary.map(|p| view.px(p)), 2.5 * r, BOUNDARY);
            dots(
                &mut pixmap,
                density_points.iter().map(|&v| view.px(replay.points[v as usize])),
                4.5 * r,
                DENSITY_POINT,
            );
        }
        Step::Insertion { cavity, fan, point, .. } => {
            // The cavity as it was: filled, then outlined.
            let shown: Vec<&Tri> = cavity.iter().filter(|t| t.nodes.iter().all(|&v| v >= 3)).collect();
            let mut pb = PathBuilder::new();
            for t in &shown {
                triangle(&mut pb, &view, &replay, t);
            }
            fill(&mut pixmap, pb, CAVITY, false);
            let mut pb = PathBuilder::new();
            for t in &shown {
                triangle(&mut pb, &view, &replay, t);
            }
            stroke(&mut pixmap, pb, CAVITY_EDGE, 1.0 * r, true);
            let mut pb = PathBuilder::new();
            for t in fan.iter().filter(|t| t.nodes.iter().all(|&v| v >= 3)) {
                triangle(&mut pb, &view, &replay, t);
            }
            stroke(&mut pixmap, pb, FAN, 2.0 * r, true);
            dots(&mut pixmap, std::iter::once(view.px(*point)), 4.5 * r, NEW_NODE);
        }
        Step::Smoothing { moved, .. } => {
            let before = trace.replay(index)?;
            let mut pb = PathBuilder::new();
            for &(v, p) in moved {
                let (a, b) = (view.px(before.points[v as usize]), view.px(p));
                pb.move_to(a.0, a.1);
                pb.line_to(b.0, b.1);
            }
            stroke(&mut pixmap, pb, MOVED, 2.0 * r, true);
            dots(&mut pixmap, moved.iter().map(|&(_, p)| view.px(p)), 3.0 * r, MOVED);
        }
        Step::Flips { added, .. } => {
            let mut pb = PathBuilder::new();
            for t in added.iter().filter(|t| t.inside) {
                triangle(&mut pb, &view, &replay, t);
            }
            stroke(&mut pixmap, pb, FAN, 2.0 * r, true);
        }
        _ => {}
    }
    Ok(unpremultiply(pixmap))
}

/// World (meshing coordinates) to pixels, fitted to the boundary nodes.
struct View {
    s: f64,
    sx: f64,
    sy: f64,
}

impl View {
    fn fit(trace: &Trace, width: u32, height: u32, pixel_ratio: f32) -> View {
        let (mut x0, mut y0, mut x1, mut y1) =
            (f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
        for s in &trace.steps {
            if let Step::BoundaryNodes { points, .. } = s {
                for p in points {
                    x0 = x0.min(p[0]);
                    x1 = x1.max(p[0]);
                    y0 = y0.min(p[1]);
                    y1 = y1.max(p[1]);
                }
            }
        }
        let pad = 12.0 * f64::from(pixel_ratio);
        let (w, h) = (f64::from(width), f64::from(height));
        let (bw, bh) = ((x1 - x0).max(f64::MIN_POSITIVE), (y1 - y0).max(f64::MIN_POSITIVE));
        let mut s = ((w - 2.0 * pad).max(1.0) / bw).min((h - 2.0 * pad).max(1.0) / bh);
        if !s.is_finite() {
            s = 1.0;
        }
        let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        View { s, sx: 0.5 * w - s * cx, sy: 0.5 * h + s * cy }
    }

    /// Zooms in on the given triangles (enclosing corners ignored) so that their box spans about
    /// a sixth of the view, never zooming out.
    fn focus<'a>(&mut self, replay: &Replay, tris: impl Iterator<Item = &'a Tri>, width: u32, height: u32) {
        let (mut x0, mut y0, mut x1, mut y1) =
            (f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
        for &v in tris.flat_map(|t| t.nodes.iter()).filter(|&&v| v >= 3) {
            let p = replay.points[v as usize];
            x0 = x0.min(p[0]);
            x1 = x1.max(p[0]);
            y0 = y0.min(p[1]);
            y1 = y1.max(p[1]);
        }
        let extent = (x1 - x0).max(y1 - y0);
        if !(extent > 0.0 && extent.is_finite()) {
            return;
        }
        let (w, h) = (f64::from(width), f64::from(height));
        let s = (w.min(h) / (2.5 * extent)).max(self.s);
        let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        *self = View { s, sx: 0.5 * w - s * cx, sy: 0.5 * h + s * cy };
    }

    fn px(&self, p: Point) -> (f32, f32) {
        ((self.sx + self.s * p[0]) as f32, (self.sy - self.s * p[1]) as f32)
    }
}

fn triangle(pb: &mut PathBuilder, view: &View, replay: &Replay, t: &Tri) {
    let [a, b, c] = t.nodes.map(|v| view.px(replay.points[v as usize]));
    pb.move_to(a.0, a.1);
    pb.line_to(b.0, b.1);
    pb.line_to(c.0, c.1);
    pb.close();
}

fn dots(pixmap: &mut Pixmap, centres: impl Iterator<Item = (f32, f32)>, radius: f32, color: Rgba) {
    let mut pb = PathBuilder::new();
    for (x, y) in centres {
        pb.push_circle(x, y, radius);
    }
    fill(pixmap, pb, color, true);
}

/// The domain's triangles of a replayed state: filled, sides, and the boundary (sides whose
/// other side is not domain) drawn thicker.
fn draw_domain(pixmap: &mut Pixmap, replay: &Replay, view: &View, r: f32) {
    let inside: Vec<&Tri> = replay.slots.iter().flatten().filter(|t| t.inside).collect();
    let mut pb = PathBuilder::new();
    for t in &inside {
        triangle(&mut pb, view, replay, t);
    }
    fill(pixmap, pb, DOMAIN, false);
    let mut pb = PathBuilder::new();
    for t in &inside {
        triangle(&mut pb, view, replay, t);
    }
    stroke(pixmap, pb, EDGE, 0.8 * r, false);
    // The directed sides as sorted keys (the crate's shared sort rather than a hash set, whose
    // hasher would be code of its own in the wasm file); a side without its reverse is boundary.
    let mut sides: Vec<(u64, u32)> = inside
        .iter()
        .flat_map(|t| (0..3).map(move |k| (pair_key(t.nodes[k], t.nodes[(k + 1) % 3]), 0)))
        .collect();
    sort_keyed(&mut sides);
    sides.dedup();
    let mut pb = PathBuilder::new();
    for &(key, _) in &sides {
        let (a, b) = ((key >> 32) as u32, key as u32);
        if sides.binary_search(&(pair_key(b, a), 0)).is_err() {
            let (pa, pb_) = (view.px(replay.points[a as usize]), view.px(replay.points[b as usize]));
            pb.move_to(pa.0, pa.1);
            pb.line_to(pb_.0, pb_.1);
        }
    }
    stroke(pixmap, pb, BOUNDARY, 2.0 * r, true);
}

/// Sparsity patterns of `before` (left) and `after` (right), as large as fits, on white.
fn side_by_side(before: &Mesh, after: &Mesh, width: u32, height: u32, pixel_ratio: f32) -> Result<Vec<u8>> {
    let gap = (12.0 * pixel_ratio) as u32;
    let side = ((width.saturating_sub(3 * gap)) / 2).min(height.saturating_sub(2 * gap)).max(1);
    let mut out = vec![255u8; width as usize * height as usize * 4];
    let top = (height.saturating_sub(side)) / 2;
    let left = width.saturating_sub(2 * side + gap) / 2;
    for (k, m) in [before, after].into_iter().enumerate() {
        let img = render_sparsity(m, side)?;
        let x0 = left + k as u32 * (side + gap);
        for y in 0..side.min(height - top) {
            for x in 0..side.min(width.saturating_sub(x0)) {
                let src = 4 * (y * side + x) as usize;
                let dst = 4 * ((top + y) * width + x0 + x) as usize;
                out[dst..dst + 4].copy_from_slice(&img[src..src + 4]);
            }
        }
    }
    Ok(out)
}
