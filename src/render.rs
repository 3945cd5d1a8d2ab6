//! Pixels of a mesh and of its stiffness-matrix pattern, drawn with tiny-skia.
//!
//! Conventions, stated once:
//! - output is `width · height · 4` bytes of **unpremultiplied** RGBA, rows top to bottom, ready
//!   for a canvas `ImageData`;
//! - the mesh is fitted to the image (node bounding box, `padding` margin), then the view transform
//!   applies: [`RenderStyle::center`] goes to the image centre and [`RenderStyle::zoom`] scales
//!   about it. World y is up, so larger y is higher on screen. [`view_transform`] gives the
//!   mapping so that overlays (numbers, markers, clicks) can use the same one;
//! - every length in the style is in CSS pixels and is multiplied by [`RenderStyle::pixel_ratio`];
//!   a HiDPI caller passes the device-pixel `width`/`height` and the ratio;
//! - 6-node sides are drawn as the quadratic Bézier through their mid-node `m`: control point
//!   `2 m − (a + b) / 2`, which is the curve of the element's isoparametric map along that side.

mod learn;

pub use learn::render_step;

use serde::{Deserialize, Deserializer};

use crate::error::{Error, Result};
use crate::mesh::{Mesh, NONE};
use crate::quality::triangle_quality;
use tiny_skia::{
    Color, FillRule, LineCap, LineJoin, Paint, PathBuilder, Pixmap, PremultipliedColorU8, Stroke, Transform,
};

/// Sides or elements per tiny-skia path: bounds the rasteriser's edge lists (one list of millions
/// of edges can pass 2 GiB in wasm32) at no cost in speed.
const BATCH: usize = 20_000;

/// Elements per fill path where they are not drawn as slabs (half of it for curved elements,
/// whose sides can split in two): at most 20 edges, which tiny-skia sorts by insertion.
const FILL_BATCH: usize = 6;

/// Largest image side accepted by [`render_rgba`] and [`render_sparsity`] (so at most 8192² pixels).
pub const MAX_SIDE: u32 = 8192;

/// The quality fill takes Q in steps of 1/`QUALITY_LEVELS` (65 colours from Q = 0 to 1), so that
/// all elements of one colour are one tiny-skia fill instead of one fill per distinct Q. A step
/// moves a channel by at most 6 of 255, below what the eye tells apart between neighbours.
pub const QUALITY_LEVELS: u32 = 64;

/// Up to this many visible interior sides are stroked anti-aliased; beyond it they are drawn
/// without anti-aliasing (sides that many are short, so the lost smoothing is barely visible; the
/// boundary and node dots keep it). Straight sides over an opaque fill are then the gaps between
/// the fills (the domain filled in the side colour, each element inset by half the side width:
/// about the pixels of a non-anti-aliased stroke of that width, written as the fills' spans); the
/// others are solid-span hairlines or stroke outlines. Either is several times faster than
/// running tiny-skia's blending pipeline for every pixel of every side.
pub const ANTI_ALIASED_SIDES: usize = 6_000;

/// An sRGB colour with alpha. In JSON / JS it is a CSS hex string: `"#rgb"`, `"#rrggbb"` or
/// `"#rrggbbaa"`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rgba(pub [u8; 4]);

impl Rgba {
    /// Parses `#rgb`, `#rrggbb` or `#rrggbbaa`.
    pub fn parse(s: &str) -> Option<Rgba> {
        let hex = s.strip_prefix('#')?;
        if !hex.bytes().all(|c| c.is_ascii_hexdigit()) {
            return None;
        }
        let byte = |i: usize| u8::from_str_radix(hex.get(i..i + 2)?, 16).ok();
        match hex.len() {
            3 => {
                let nib = |i: usize| u8::from_str_radix(hex.get(i..i + 1)?, 16).ok().map(|v| v * 17);
                Some(Rgba([nib(0)?, nib(1)?, nib(2)?, 255]))
            }
            6 => Some(Rgba([byte(0)?, byte(2)?, byte(4)?, 255])),
            8 => Some(Rgba([byte(0)?, byte(2)?, byte(4)?, byte(6)?])),
            _ => None,
        }
    }

    const fn rgb(r: u8, g: u8, b: u8) -> Rgba {
        Rgba([r, g, b, 255])
    }

    fn paint(self, anti_alias: bool) -> Paint<'static> {
        let mut p = Paint::default();
        p.set_color_rgba8(self.0[0], self.0[1], self.0[2], self.0[3]);
        p.anti_alias = anti_alias;
        p
    }
}

impl<'de> Deserialize<'de> for Rgba {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        Rgba::parse(&s).ok_or_else(|| {
            serde::de::Error::custom(format!("\"{s}\" is not a colour (use #rgb, #rrggbb or #rrggbbaa)"))
        })
    }
}

/// How elements are filled.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FillMode {
    /// No fill: background shows through.
    None,
    /// Every element in [`RenderStyle::fill_color`].
    Solid,
    /// Colour map of the shape quality `Q = (4/√3)·A/L²` (`L` the longest side, corners only; see
    /// [`crate::triangle_quality`]) through [`quality_color`]. The default.
    #[default]
    Quality,
    /// Elements with a boundary side take a pale tint of that side's marker colour; the others
    /// [`RenderStyle::fill_color`].
    Marker,
}

/// What to draw and how. Deserialised from JSON / JS objects with camelCase keys; every key is
/// optional and defaults as documented on the field.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(rename_all = "camelCase", default, deny_unknown_fields)]
pub struct RenderStyle {
    /// Background colour. Default `"#ffffff"`.
    pub background: Rgba,
    /// Colour of the element sides. Default `"#334155"`.
    pub edge_color: Rgba,
    /// Width of the element sides; 0 hides them. Default 1.
    pub edge_width: f32,
    /// Element fill. Default `"quality"` (`"none" | "solid" | "quality" | "marker"`).
    pub fill: FillMode,
    /// Colour of `"solid"` fill and of interior elements in `"marker"` fill. Default `"#dbe7f5"`.
    pub fill_color: Rgba,
    /// Draw the boundary edges thicker, coloured by marker. Default true.
    pub boundary: bool,
    /// Width of the boundary edges. Default 2.5.
    pub boundary_width: f32,
    /// Marker palette: marker `m` takes entry `m mod len` (Euclidean, so negative markers work).
    /// Empty means "use `edgeColor`". Default eight distinct colours starting with grey for 0.
    pub marker_colors: Vec<Rgba>,
    /// Draw a dot on every node. Default false.
    pub nodes: bool,
    /// Radius of the node dots. Default 2.
    pub node_radius: f32,
    /// Colour of the node dots. Default `"#0f172a"`.
    pub node_color: Rgba,
    /// Draw 6-node sides as the quadratic curve through the mid-node (true) or as chords. Default
    /// true.
    pub curved: bool,
    /// World point shown at the image centre; `null` centres the mesh's bounding box. Default
    /// `null`. (Also accepted as `centre`.)
    #[serde(alias = "centre")]
    pub center: Option<[f64; 2]>,
    /// Magnification relative to the fitted view (1 = whole mesh visible), in (0, 1e6]. Default 1.
    pub zoom: f64,
    /// Margin between the fitted mesh and the image border. Default 8.
    pub padding: f32,
    /// Device pixel ratio: multiplies every width, radius and the padding, in (0, 16]. Default 1.
    pub pixel_ratio: f32,
    /// Level of detail: interior sides shorter than this many image pixels are not stroked (where
    /// elements are that small, sides would only grey the fill out). 0 strokes every side.
    /// Default 0.
    pub min_side_pixels: f32,
}

impl RenderStyle {
    /// The accepted keys (for bindings that must reject misspelt keys themselves).
    pub const KEYS: &'static [&'static str] = &[
        "background",
        "edgeColor",
        "edgeWidth",
        "fill",
        "fillColor",
        "boundary",
        "boundaryWidth",
        "markerColors",
        "nodes",
        "nodeRadius",
        "nodeColor",
        "curved",
        "center",
        "centre",
        "zoom",
        "padding",
        "pixelRatio",
        "minSidePixels",
    ];

    /// Checks every numeric field's range.
    pub fn check(&self) -> Result<()> {
        let bad =
            |name: &str, message: &str| Err(Error::BadOption { name: name.into(), message: message.into() });
        let width_ok = |w: f32| w.is_finite() && (0.0..=1000.0).contains(&w);
        if !width_ok(self.edge_width) {
            return bad("edgeWidth", "must be between 0 and 1000");
        }
        if !width_ok(self.boundary_width) {
            return bad("boundaryWidth", "must be between 0 and 1000");
        }
        if !width_ok(self.node_radius) {
            return bad("nodeRadius", "must be between 0 and 1000");
        }
        if !width_ok(self.padding) {
            return bad("padding", "must be between 0 and 1000");
        }
        if !width_ok(self.min_side_pixels) {
            return bad("minSidePixels", "must be between 0 and 1000");
        }
        if !(self.zoom > 0.0 && self.zoom <= 1e6) {
            return bad("zoom", "must be a number in (0, 1e6]");
        }
        if !(self.pixel_ratio > 0.0 && self.pixel_ratio <= 16.0) {
            return bad("pixelRatio", "must be a number in (0, 16]");
        }
        if let Some(c) = self.center {
            if !(c[0].is_finite() && c[1].is_finite()) {
                return bad("center", "must be two finite numbers");
            }
        }
        Ok(())
    }

    fn marker_color(&self, marker: i32) -> Rgba {
        if self.marker_colors.is_empty() {
            return self.edge_color;
        }
        let n = self.marker_colors.len() as i64;
        let i = (marker as i64).rem_euclid(n) as usize;
        self.marker_colors.get(i).copied().unwrap_or(self.edge_color)
    }
}

impl Default for RenderStyle {
    fn default() -> Self {
        RenderStyle {
            background: Rgba::rgb(255, 255, 255),
            edge_color: Rgba::rgb(0x33, 0x41, 0x55),
            edge_width: 1.0,
            fill: FillMode::Quality,
            fill_color: Rgba::rgb(0xdb, 0xe7, 0xf5),
            boundary: true,
            boundary_width: 2.5,
            marker_colors: vec![
                Rgba::rgb(0x64, 0x74, 0x8b), // 0 grey
                Rgba::rgb(0x25, 0x63, 0xeb), // 1 blue
                Rgba::rgb(0xdc, 0x26, 0x26), // 2 red
                Rgba::rgb(0x16, 0xa3, 0x4a), // 3 green
                Rgba::rgb(0x93, 0x33, 0xea), // 4 purple
                Rgba::rgb(0xea, 0x58, 0x0c), // 5 orange
                Rgba::rgb(0x08, 0x91, 0xb2), // 6 cyan
                Rgba::rgb(0xdb, 0x27, 0x77), // 7 pink
            ],
            nodes: false,
            node_radius: 2.0,
            node_color: Rgba::rgb(0x0f, 0x17, 0x2a),
            curved: true,
            center: None,
            zoom: 1.0,
            padding: 8.0,
            pixel_ratio: 1.0,
            min_side_pixels: 0.0,
        }
    }
}

/// The stops of the quality colour map, `(Q, colour)`, linear in between (ColorBrewer RdYlGn):
/// red for slivers, yellow near 0.5, green for the equilateral triangle (Q = 1). The legend of
/// the demo page uses the same stops.
pub const QUALITY_STOPS: [(f64, [u8; 3]); 5] = [
    (0.0, [165, 0, 38]),
    (0.25, [244, 109, 67]),
    (0.5, [254, 224, 139]),
    (0.75, [166, 217, 106]),
    (1.0, [26, 152, 80]),
];

/// The colour of quality `q` (clamped to [0, 1]; NaN counts as 0).
pub fn quality_color(q: f64) -> Rgba {
    let q = if q.is_nan() { 0.0 } else { q.clamp(0.0, 1.0) };
    let mut lo = QUALITY_STOPS[0];
    for &hi in &QUALITY_STOPS[1..] {
        if q <= hi.0 {
            let t = (q - lo.0) / (hi.0 - lo.0);
            let mix = |i: usize| (lo.1[i] as f64 + t * (hi.1[i] as f64 - lo.1[i] as f64)).round() as u8;
            return Rgba([mix(0), mix(1), mix(2), 255]);
        }
        lo = hi;
    }
    let c = QUALITY_STOPS[QUALITY_STOPS.len() - 1].1;
    Rgba([c[0], c[1], c[2], 255])
}

/// The step of quality `q` in the quality fill, `0..=QUALITY_LEVELS` (the nearest; clamped, NaN
/// counts as 0): element colour `quality_color(step / QUALITY_LEVELS)`.
pub fn quality_step(q: f64) -> usize {
    let q = if q.is_nan() { 0.0 } else { q.clamp(0.0, 1.0) };
    (q * QUALITY_LEVELS as f64).round() as usize
}

/// The map from world to image pixels that [`render_rgba`] uses: `px = sx + s·x`,
/// `py = sy − s·y`, returned as `[s, sx, sy]`.
pub fn view_transform(mesh: &Mesh, width: u32, height: u32, style: &RenderStyle) -> Result<[f64; 3]> {
    check_size("width", width)?;
    check_size("height", height)?;
    style.check()?;
    check_mesh(mesh)?;
    Ok(fit(mesh, width, height, style))
}

fn fit(mesh: &Mesh, width: u32, height: u32, style: &RenderStyle) -> [f64; 3] {
    let (mut x0, mut y0, mut x1, mut y1) =
        (f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in mesh.coords.chunks_exact(2) {
        x0 = x0.min(p[0]);
        x1 = x1.max(p[0]);
        y0 = y0.min(p[1]);
        y1 = y1.max(p[1]);
    }
    let (w, h) = (width as f64, height as f64);
    let pad = (style.padding * style.pixel_ratio) as f64;
    let avail_w = (w - 2.0 * pad).max(1.0);
    let avail_h = (h - 2.0 * pad).max(1.0);
    let (bw, bh) = (x1 - x0, y1 - y0);
    let extent = bw.max(bh);
    // A collapsed box (one point, or nodes on a line) keeps scale 1 or fits its one extent.
    let fit_scale = if !extent.is_finite() || extent <= 0.0 {
        1.0
    } else if bw <= 0.0 {
        avail_h / bh
    } else if bh <= 0.0 {
        avail_w / bw
    } else {
        (avail_w / bw).min(avail_h / bh)
    };
    let s = fit_scale * style.zoom;
    let [cx, cy] = style.center.unwrap_or([0.5 * (x0 + x1), 0.5 * (y0 + y1)]);
    [s, 0.5 * w - s * cx, 0.5 * h + s * cy]
}

fn check_size(name: &str, v: u32) -> Result<()> {
    if v == 0 {
        return Err(Error::BadOption { name: name.into(), message: "must be at least 1 pixel".into() });
    }
    if v > MAX_SIDE {
        return Err(Error::TooLarge {
            requested: v as u64,
            limit: MAX_SIDE as u64,
            what: "image side in pixels",
        });
    }
    Ok(())
}

/// Structure the renderer relies on: order 1|2, whole elements, ids in range, finite coordinates,
/// at least one element.
fn check_mesh(mesh: &Mesh) -> Result<()> {
    let internal = |m: &str| Err(Error::Internal { message: format!("render: {m}") });
    if mesh.order != 1 && mesh.order != 2 {
        return internal("mesh order is not 1 or 2");
    }
    if mesh.coords.len() % 2 != 0 || mesh.coords.iter().any(|c| !c.is_finite()) {
        return internal("coordinates are not finite x,y pairs");
    }
    if mesh.elements.len() % mesh.nodes_per_element() != 0 {
        return internal("elements length is not a multiple of the nodes per element");
    }
    let n = mesh.node_count();
    if mesh.elements.iter().chain(mesh.boundary_edges.iter()).any(|&v| v as usize >= n) {
        return internal("a node id is out of range");
    }
    if mesh.element_count() == 0 {
        return Err(Error::BadOption { name: "mesh".into(), message: "has no elements to draw".into() });
    }
    Ok(())
}

/// Draws `mesh` into a `width × height` image; returns `width · height · 4` bytes of
/// unpremultiplied RGBA. Errors: a side of 0 or above [`MAX_SIDE`], a style value out of range, a
/// mesh without elements or with ids out of range.
pub fn render_rgba(mesh: &Mesh, width: u32, height: u32, style: &RenderStyle) -> Result<Vec<u8>> {
    let [s, sx, sy] = view_transform(mesh, width, height, style)?;
    let mut pixmap = Pixmap::new(width, height).ok_or(Error::TooLarge {
        requested: width as u64 * height as u64,
        limit: MAX_SIDE as u64 * MAX_SIDE as u64,
        what: "image pixels",
    })?;
    let bg = style.background.0;
    pixmap.fill(Color::from_rgba8(bg[0], bg[1], bg[2], bg[3]));
    let frame = Frame::new(mesh, [s, sx, sy], width, height, style);
    let width = style.edge_width * style.pixel_ratio;

    // Many straight sides over an opaque fill are drawn as the gaps between the fills: the domain
    // is first filled in the side colour, then every element inset by half the side width along
    // each side long enough to draw, so that tiny-skia writes the sides as parts of the fills'
    // spans (the non-anti-aliased stroke of that width, butt caps) instead of a hairline pixel by
    // pixel. It needs the boundary loops to enclose exactly the elements (`underlay`). Then only
    // the number of sides matters: the count stops past ANTI_ALIASED_SIDES.
    let opaque_fill = match style.fill {
        FillMode::None => false,
        FillMode::Quality => true,
        FillMode::Solid | FillMode::Marker => style.fill_color.0[3] == 255,
    };
    let gaps_possible = !frame.curved && opaque_fill && style.edge_color.0[3] == 255;
    let mut sides = collect_sides(&frame, style, if gaps_possible { ANTI_ALIASED_SIDES } else { usize::MAX });
    let gaps = sides.len() > ANTI_ALIASED_SIDES
        && gaps_possible
        && underlay(mesh, &mut pixmap, &|i| frame.to_px(i), style.edge_color);
    if !gaps && gaps_possible && sides.len() > ANTI_ALIASED_SIDES {
        sides = collect_sides(&frame, style, usize::MAX); // the count stopped early, but the sides are stroked
    }

    // Fills: the elements of one colour together, in colour order (fills without anti-aliasing,
    // so that neighbours tile exactly and no background shows along shared sides). Each element
    // takes a colour of `palette`; `rank` orders the palette by colour value, equal colours
    // sharing a rank (one fill).
    let (palette, colour_of) = element_colours(mesh, style);
    let rank = colour_ranks(&palette);
    let order = draw_order(&frame, &colour_of, &rank, height);
    // The colour of each rank.
    let mut colour_of_rank = vec![Rgba([0; 4]); order.start.len() - 1];
    for (i, &r) in rank.iter().enumerate() {
        colour_of_rank[r as usize] = palette[i];
    }
    if gaps {
        fill_slabs(&frame, &mut pixmap, &order, &colour_of_rank, width, height);
    } else {
        fill_elements(&frame, &mut pixmap, &order, &colour_of_rank);
        stroke_element_sides(&frame, &mut pixmap, &sides, style.edge_color, width);
    }
    if style.boundary && style.boundary_width > 0.0 {
        stroke_boundary(&frame, &mut pixmap, style);
    }
    if style.nodes && style.node_radius > 0.0 {
        draw_nodes(&frame, &mut pixmap, style);
    }

    // Source-over onto an opaque background leaves every pixel opaque, and opaque pixels are the
    // same premultiplied or not: only a translucent background needs the conversion.
    Ok(if bg[3] == 255 { pixmap.take() } else { unpremultiply(pixmap) })
}

/// The mesh in image pixels and what the drawing passes of [`render_rgba`] share. Those passes
/// are separate functions (not inlined into one): V8 compiles each wasm function on its own with
/// its optimising tier, in time that grows faster than the function's size, so smaller functions
/// are optimised sooner after the demo's warm-up (bench/PROFILE.md, demo step, sixth round).
struct Frame<'a> {
    mesh: &'a Mesh,
    /// Every node in image pixels, once (ids were checked against the node count).
    pixels: Vec<(f32, f32)>,
    curved: bool,
    /// Culling: a side's curve lies in the hull of its ends and control point; what cannot touch
    /// the image grown by `margin` (the widest stroke) is skipped.
    margin: f32,
    wf: f32,
    hf: f32,
    /// Every node is in the grown image: nothing can be culled, and `seen` is skipped.
    all_seen: bool,
    /// Sides shorter than `min_side_pixels` (squared) are not drawn.
    min_side2: f32,
}

impl<'a> Frame<'a> {
    fn new(mesh: &'a Mesh, [s, sx, sy]: [f64; 3], width: u32, height: u32, style: &RenderStyle) -> Self {
        let pixels: Vec<(f32, f32)> =
            mesh.coords.chunks_exact(2).map(|p| ((sx + s * p[0]) as f32, (sy - s * p[1]) as f32)).collect();
        let margin =
            style.edge_width.max(style.boundary_width).max(style.node_radius) * style.pixel_ratio + 2.0;
        let (wf, hf) = (width as f32, height as f32);
        let all_seen =
            pixels.iter().all(|&(x, y)| x >= -margin && y >= -margin && x <= wf + margin && y <= hf + margin);
        Frame {
            mesh,
            pixels,
            curved: mesh.order == 2 && style.curved,
            margin,
            wf,
            hf,
            all_seen,
            min_side2: style.min_side_pixels * style.min_side_pixels,
        }
    }

    #[inline]
    fn to_px(&self, i: u32) -> (f32, f32) {
        self.pixels.get(i as usize).copied().unwrap_or((0.0, 0.0))
    }

    #[inline]
    fn seen(&self, pts: &[(f32, f32)]) -> bool {
        let (mut x0, mut y0, mut x1, mut y1) =
            (f32::INFINITY, f32::INFINITY, f32::NEG_INFINITY, f32::NEG_INFINITY);
        for p in pts {
            x0 = x0.min(p.0);
            y0 = y0.min(p.1);
            x1 = x1.max(p.0);
            y1 = y1.max(p.1);
        }
        let m = self.margin;
        x1 >= -m && y1 >= -m && x0 <= self.wf + m && y0 <= self.hf + m
    }

    /// Start, control (the start again for straight sides) and end of side i of element `v`.
    #[inline]
    fn side_points(&self, v: &[u32], i: usize) -> [(f32, f32); 3] {
        let (a, b) = (self.to_px(v[i]), self.to_px(v[(i + 1) % 3]));
        let c = if self.curved { control(a, self.to_px(v[3 + i]), b) } else { a };
        [a, c, b]
    }

    #[inline]
    fn element_seen(&self, v: &[u32]) -> bool {
        let mut pts = [(0.0f32, 0.0f32); 6];
        for i in 0..3 {
            let sp = self.side_points(v, i);
            pts[2 * i] = sp[0];
            pts[2 * i + 1] = sp[1];
        }
        self.seen(&pts)
    }

    #[inline]
    fn long_enough(&self, a: (f32, f32), b: (f32, f32)) -> bool {
        (a.0 - b.0).powi(2) + (a.1 - b.1).powi(2) >= self.min_side2
    }

    /// Side i of element `v` from corner i to corner i+1, as a path segment (the move_to is the
    /// caller's).
    #[inline]
    fn push_side(&self, pb: &mut PathBuilder, v: &[u32], i: usize) {
        let b = self.to_px(v[(i + 1) % 3]);
        if self.curved {
            let c = control(self.to_px(v[i]), self.to_px(v[3 + i]), b);
            pb.quad_to(c.0, c.1, b.0, b.1);
        } else {
            pb.line_to(b.0, b.1);
        }
    }

    /// The element as a closed contour, started at the corner before the top one (smallest image
    /// y): its first two sides leave the top corner and the third starts lower, the order in which
    /// tiny-skia sorts edges (top scanline, then x), so a batch in top order is nearly sorted.
    #[inline]
    fn element_path(&self, pb: &mut PathBuilder, v: &[u32]) {
        let top = (0..3).fold(0, |t, i| if self.to_px(v[i]).1 < self.to_px(v[t]).1 { i } else { t });
        let start = (top + 2) % 3;
        let a = self.to_px(v[start]);
        pb.move_to(a.0, a.1);
        for i in 0..3 {
            self.push_side(pb, v, (start + i) % 3);
        }
        pb.close();
    }
}

/// The quadratic Bézier control point of the side a–b through mid-node m.
#[inline]
fn control(a: (f32, f32), m: (f32, f32), b: (f32, f32)) -> (f32, f32) {
    (2.0 * m.0 - 0.5 * (a.0 + b.0), 2.0 * m.1 - 0.5 * (a.1 + b.1))
}

/// The visible element sides, each shared side once (the element with the smaller id draws it),
/// as `3 e + i` for side i of element e, stopping after `limit + 1` of them; anti-aliased only
/// when there are few (ANTI_ALIASED_SIDES).
#[inline(never)]
fn collect_sides(frame: &Frame, style: &RenderStyle, limit: usize) -> Vec<u32> {
    let mesh = frame.mesh;
    let mut sides: Vec<u32> = Vec::new();
    if style.edge_width <= 0.0 {
        return sides;
    }
    let ne = mesh.element_count();
    let consistent = mesh.neighbors.len() == 3 * ne;
    for (e, v) in mesh.elements.chunks_exact(mesh.nodes_per_element()).enumerate() {
        for i in 0..3 {
            let nb = if consistent { mesh.neighbors[3 * e + i] } else { NONE };
            if nb != NONE && (nb as usize) < e {
                continue;
            }
            let pts = frame.side_points(v, i);
            if !frame.long_enough(pts[0], pts[2]) || !(frame.all_seen || frame.seen(&pts)) {
                continue;
            }
            sides.push((3 * e + i) as u32);
            if sides.len() > limit {
                return sides;
            }
        }
    }
    sides
}

/// The palette of the fill and each element's colour in it.
#[inline(never)]
fn element_colours(mesh: &Mesh, style: &RenderStyle) -> (Vec<Rgba>, Vec<u32>) {
    let ne = mesh.element_count();
    let k = mesh.nodes_per_element();
    match style.fill {
        FillMode::None => (Vec::new(), Vec::new()),
        FillMode::Solid => (vec![style.fill_color], vec![0; ne]),
        FillMode::Quality => {
            // The colours of the QUALITY_LEVELS + 1 steps, once.
            let steps: Vec<Rgba> =
                (0..=QUALITY_LEVELS).map(|i| quality_color(i as f64 / QUALITY_LEVELS as f64)).collect();
            let of = mesh
                .elements
                .chunks_exact(k)
                .map(|v| {
                    quality_step(triangle_quality(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2])))
                        as u32
                })
                .collect();
            (steps, of)
        }
        FillMode::Marker => {
            let mut color = vec![style.fill_color; ne];
            let mut tinted = vec![false; ne];
            let be = mesh.order as usize + 1;
            let sides = boundary_side_lookup(mesh);
            for (j, edge) in mesh.boundary_edges.chunks_exact(be).enumerate() {
                let marker = mesh.boundary_markers.get(j).copied().unwrap_or(0);
                if let Ok(pos) = sides.binary_search_by(|probe| (probe.0, probe.1).cmp(&(edge[0], edge[1]))) {
                    let e = sides[pos].2;
                    if !tinted[e] {
                        tinted[e] = true;
                        color[e] = pale(style.marker_color(marker), style.background);
                    }
                }
            }
            // The distinct colours, in colour order (only the rank below is used).
            let order = crate::sort::order_by_key(ne as u32, |e| colour_key(color[e as usize]));
            let mut palette: Vec<Rgba> = Vec::new();
            let mut of = vec![0u32; ne];
            for &e in &order {
                let c = color[e as usize];
                if palette.last() != Some(&c) {
                    palette.push(c);
                }
                of[e as usize] = palette.len() as u32 - 1;
            }
            (palette, of)
        }
    }
}

/// The rank of each palette colour in colour order, equal colours sharing one.
fn colour_ranks(palette: &[Rgba]) -> Vec<u32> {
    let mut by_colour: Vec<u32> = (0..palette.len() as u32).collect();
    crate::sort::sort_by_u64_key(&mut by_colour, |&i| colour_key(palette[i as usize]));
    let mut rank = vec![0u32; palette.len()];
    let mut r = 0;
    for (k, &i) in by_colour.iter().enumerate() {
        if k > 0 && palette[i as usize] != palette[by_colour[k - 1] as usize] {
            r += 1;
        }
        rank[i as usize] = r;
    }
    rank
}

/// The visible elements in drawing order: `elements[start[r]..start[r + 1]]` are those of colour
/// rank r, from the top of the image down.
struct DrawOrder {
    elements: Vec<u32>,
    start: Vec<u32>,
}

/// Each colour's visible elements from the top of the image down (a counting sort on the image
/// row of the top corner, then a stable one on the colour rank). tiny-skia sorts each path's
/// edges (by first row, then x) before it scans them: by insertion up to 20 edges, linear on this
/// nearly sorted order, and by a stable sort above, which was half of the fill cost at one path
/// per colour. So elements go FILL_BATCH per path, or, for the gaps, as slabs (`push_slabs`)
/// whose edges come in tiny-skia's own order: one path per colour, no sorting work, no per-path
/// setup (3 353 fills → 38 on the demo plate).
#[inline(never)]
fn draw_order(frame: &Frame, colour_of: &[u32], rank: &[u32], height: u32) -> DrawOrder {
    let mesh = frame.mesh;
    let mut row_of = vec![0u32; colour_of.len()];
    let mut in_view = Vec::with_capacity(colour_of.len());
    for (e, v) in mesh.elements.chunks_exact(mesh.nodes_per_element()).enumerate().take(colour_of.len()) {
        if frame.all_seen || frame.element_seen(v) {
            let top = frame.to_px(v[0]).1.min(frame.to_px(v[1]).1).min(frame.to_px(v[2]).1);
            // Rows above the image count as row 0 (a saturating cast), below as the last.
            row_of[e] = (top.max(0.0) as u32).min(height);
            in_view.push(e as u32);
        }
    }
    let (by_row, _) =
        crate::sort::counting_sort(&in_view, height as usize + 1, |e| row_of[e as usize] as usize);
    let ranks = rank.iter().max().map_or(0, |&r| r as usize + 1);
    let (elements, start) =
        crate::sort::counting_sort(&by_row, ranks, |e| rank[colour_of[e as usize] as usize] as usize);
    DrawOrder { elements, start }
}

/// The fills of the gaps: the inset elements as slabs (each split at its middle corner's
/// height), all of one colour in one path, ordered so that tiny-skia's edge sort finds them
/// sorted. `width`: of the sides, in image pixels.
#[inline(never)]
fn fill_slabs(
    frame: &Frame,
    pixmap: &mut Pixmap,
    order: &DrawOrder,
    colour_of_rank: &[Rgba],
    width: f32,
    height: u32,
) {
    let mesh = frame.mesh;
    let mut slabs = Vec::with_capacity(2 * order.elements.len());
    for (r, range) in order.start.windows(2).enumerate() {
        for &e in &order.elements[range[0] as usize..range[1] as usize] {
            let v = mesh.element(e as usize);
            let p = [frame.to_px(v[0]), frame.to_px(v[1]), frame.to_px(v[2])];
            let d = |i: usize| if frame.long_enough(p[i], p[(i + 1) % 3]) { 0.5 * width } else { 0.0 };
            if let Some(q) = inset(p, [d(0), d(1), d(2)]) {
                push_slabs(q, r as u32, height, &mut slabs);
            }
        }
    }
    let mut pb = PathBuilder::new();
    for (r, list) in slabs_by_colour(&slabs, height, colour_of_rank.len()).iter().enumerate() {
        for chunk in list.chunks(BATCH) {
            for &i in chunk {
                let p = slabs[i as usize].points;
                pb.move_to(p[0].0, p[0].1);
                pb.line_to(p[1].0, p[1].1);
                pb.line_to(p[2].0, p[2].1);
                pb.close();
            }
            pb = fill(pixmap, pb, colour_of_rank[r], false);
        }
    }
}

/// The element fills, FILL_BATCH elements per path (half for curved ones).
#[inline(never)]
fn fill_elements(frame: &Frame, pixmap: &mut Pixmap, order: &DrawOrder, colour_of_rank: &[Rgba]) {
    let batch = if frame.curved { FILL_BATCH / 2 } else { FILL_BATCH };
    let mut pb = PathBuilder::new();
    for (r, &c) in colour_of_rank.iter().enumerate() {
        let list = &order.elements[order.start[r] as usize..order.start[r + 1] as usize];
        for chunk in list.chunks(batch) {
            for &e in chunk {
                frame.element_path(&mut pb, frame.mesh.element(e as usize));
            }
            pb = fill(pixmap, pb, c, false);
        }
    }
}

/// The element sides (from [`collect_sides`]) as strokes of `width` image pixels, anti-aliased
/// when there are at most ANTI_ALIASED_SIDES.
#[inline(never)]
fn stroke_element_sides(frame: &Frame, pixmap: &mut Pixmap, sides: &[u32], color: Rgba, width: f32) {
    let anti_alias = sides.len() <= ANTI_ALIASED_SIDES;
    for chunk in sides.chunks(BATCH) {
        let mut pb = PathBuilder::new();
        for &side in chunk {
            let (e, i) = (side as usize / 3, side as usize % 3);
            let v = frame.mesh.element(e);
            let a = frame.to_px(v[i]);
            pb.move_to(a.0, a.1);
            frame.push_side(&mut pb, v, i);
        }
        stroke_sides(pixmap, pb, color, width, anti_alias);
    }
}

/// Boundary edges, one stroke per marker (in marker order, for determinism).
#[inline(never)]
fn stroke_boundary(frame: &Frame, pixmap: &mut Pixmap, style: &RenderStyle) {
    let mesh = frame.mesh;
    let be = mesh.order as usize + 1;
    let mut by_marker: Vec<(i32, usize)> = mesh
        .boundary_edges
        .chunks_exact(be)
        .enumerate()
        .map(|(j, _)| (mesh.boundary_markers.get(j).copied().unwrap_or(0), j))
        .collect();
    crate::sort::sort_by_u64_key(&mut by_marker, |&(m, _)| crate::sort::i32_key(m) as u64);
    for group in by_marker.chunk_by(|a, b| a.0 == b.0).flat_map(|g| g.chunks(BATCH)) {
        let mut pb = PathBuilder::new();
        // The first and the last node of the open contour: an edge that starts at its end
        // continues it (a round join, where separate edges put two round caps on every node),
        // and one that ends at its start closes it.
        let (mut start, mut end) = (NONE, NONE);
        for &(_, j) in group {
            let edge = &mesh.boundary_edges[be * j..be * j + be];
            let (a, b) = (frame.to_px(edge[0]), frame.to_px(edge[1]));
            let c = if frame.curved && be == 3 { Some(control(a, frame.to_px(edge[2]), b)) } else { None };
            if !frame.seen(&[a, c.unwrap_or(a), b]) {
                end = NONE;
                continue;
            }
            if edge[0] != end {
                pb.move_to(a.0, a.1);
                start = edge[0];
            }
            match c {
                Some(c) => pb.quad_to(c.0, c.1, b.0, b.1),
                None => pb.line_to(b.0, b.1),
            }
            end = edge[1];
            if end == start {
                pb.close();
                end = NONE;
            }
        }
        let color = style.marker_color(group[0].0);
        stroke(pixmap, pb, color, style.boundary_width * style.pixel_ratio, true);
    }
}

/// The nodes as dots inside the image (zoomed views skip the rest), BATCH per path.
#[inline(never)]
fn draw_nodes(frame: &Frame, pixmap: &mut Pixmap, style: &RenderStyle) {
    let r = style.node_radius * style.pixel_ratio;
    let (wf, hf) = (frame.wf, frame.hf);
    let inside: Vec<(f32, f32)> =
        frame.pixels.iter().copied().filter(|&(x, y)| x > -r && y > -r && x < wf + r && y < hf + r).collect();
    for chunk in inside.chunks(BATCH) {
        let mut pb = PathBuilder::new();
        for &(x, y) in chunk {
            pb.push_circle(x, y, r);
        }
        fill(pixmap, pb, style.node_color, true);
    }
}

/// A horizontal slab of a straight fill: a triangle with a horizontal side, as a contour whose
/// two other sides both start on its first pixel row (`row`, as tiny-skia rounds), the left one
/// first; `x` is the left side's x on that row. A colour's slabs in (row, x) order give tiny-skia
/// its edge list already in its own sort order (first row, then x), which its sort passes over in
/// linear time, so that one path can hold every element of the colour.
#[derive(Clone, Copy)]
struct Slab {
    rank: u32,
    row: u32,
    x: f32,
    points: [(f32, f32); 3],
}

/// The pixel row at which tiny-skia starts (or ends) an edge whose end is at image `y` (26.6
/// fixed point, rounded to the nearest row centre): an edge whose ends give the same row is
/// dropped.
fn edge_row(y: f32) -> i32 {
    (((y * 64.0) as i32) + 32) >> 6
}

/// Appends triangle `q` as up to two slabs of colour `rank`, cut at its middle corner's height
/// (the cut point on the long side at exactly that height); slabs that cover no pixel row (which
/// tiny-skia would drop) are left out.
fn push_slabs(q: [(f32, f32); 3], rank: u32, height: u32, out: &mut Vec<Slab>) {
    let mut s = q;
    if s[1].1 < s[0].1 {
        s.swap(0, 1);
    }
    if s[2].1 < s[1].1 {
        s.swap(1, 2);
    }
    if s[1].1 < s[0].1 {
        s.swap(0, 1);
    }
    let [a, b, c] = s;
    if !(c.1 > a.1) {
        return;
    }
    let t = (b.1 - a.1) / (c.1 - a.1);
    let cut = (a.0 + t * (c.0 - a.0), b.1);
    let (l, r) = if b.0 <= cut.0 { (b, cut) } else { (cut, b) };
    let last = height as i32 + 1;
    let mut push = |from: (f32, f32), to: (f32, f32), row: i32, points: [(f32, f32); 3]| {
        let y = row as f32 + 0.5;
        let x = from.0 + (to.0 - from.0) * ((y - from.1) / (to.1 - from.1));
        out.push(Slab { rank, row: row.clamp(0, last) as u32, x, points });
    };
    let (ra, rb, rc) = (edge_row(a.1), edge_row(b.1), edge_row(c.1));
    if ra != rb {
        push(a, l, ra, [a, l, r]);
    }
    if rb != rc {
        push(l, c, rb, [l, c, r]);
    }
}

/// The slab ids of each colour rank, each list in (row, x) order: stable counting sorts on the
/// row and then the rank, then insertion by x within a row (a row holds few slabs of a colour).
fn slabs_by_colour(slabs: &[Slab], height: u32, ranks: usize) -> Vec<Vec<u32>> {
    let ids: Vec<u32> = (0..slabs.len() as u32).collect();
    let (by_row, _) =
        crate::sort::counting_sort(&ids, height as usize + 2, |i| slabs[i as usize].row as usize);
    let mut lists: Vec<Vec<u32>> = vec![Vec::new(); ranks];
    for &i in &by_row {
        let s = &slabs[i as usize];
        let list = &mut lists[s.rank as usize];
        list.push(i);
        let mut k = list.len() - 1;
        while k > 0 {
            let prev = &slabs[list[k - 1] as usize];
            if prev.row != s.row || prev.x <= s.x {
                break;
            }
            list.swap(k - 1, k);
            k -= 1;
        }
    }
    lists
}

/// The triangle `p` with side i (from corner i to i+1) moved inwards by `d[i]` image pixels, or
/// None when nothing is left of it (or it is degenerate).
fn inset(p: [(f32, f32); 3], d: [f32; 3]) -> Option<[(f32, f32); 3]> {
    let cross =
        |a: (f32, f32), b: (f32, f32), c: (f32, f32)| (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
    let area2 = cross(p[0], p[1], p[2]);
    if d == [0.0; 3] {
        return Some(p);
    }
    if !(area2.abs() > 1e-6) {
        return None;
    }
    // Inward unit normal of side i.
    let normal = |i: usize| {
        let (a, b) = (p[i], p[(i + 1) % 3]);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = (dx * dx + dy * dy).sqrt();
        let n = (-dy / len, dx / len);
        if area2 > 0.0 {
            n
        } else {
            (-n.0, -n.1)
        }
    };
    let n = [normal(0), normal(1), normal(2)];
    let mut q = p;
    for (i, qi) in q.iter_mut().enumerate() {
        // Corner i lies on side i and on side i − 1: move it by x with x·n = d on both.
        let (s, t) = ((i + 2) % 3, i);
        let det = n[t].0 * n[s].1 - n[t].1 * n[s].0;
        if !(det.abs() > 1e-6) {
            return None;
        }
        let x = (d[t] * n[s].1 - d[s] * n[t].1) / det;
        let y = (n[t].0 * d[s] - n[s].0 * d[t]) / det;
        *qi = (qi.0 + x, qi.1 + y);
    }
    // Each corner must stay on the inner side of the moved opposite side; moved past each other,
    // the three lines enclose the triangle turned over (a homothety of negative ratio).
    let inside = (0..3).all(|i| {
        let o = (i + 1) % 3;
        (q[i].0 - p[o].0) * n[o].0 + (q[i].1 - p[o].1) * n[o].1 >= d[o]
    });
    inside.then_some(q)
}

/// Fills the domain, as the mesh's boundary loops enclose it (corner to corner), in `color`; for
/// the sides drawn as gaps. Only when those loops enclose exactly the elements' area (to 1e-9 of
/// it): otherwise returns false and draws nothing.
fn underlay(mesh: &Mesh, pixmap: &mut Pixmap, to_px: &dyn Fn(u32) -> (f32, f32), color: Rgba) -> bool {
    let be = mesh.order as usize + 1;
    if mesh.boundary_edges.is_empty() || mesh.boundary_edges.len() % be != 0 {
        return false;
    }
    // Twice the signed areas, about the first boundary node (so that a domain far from the
    // origin does not lose them to cancellation).
    let o = mesh.point(mesh.boundary_edges[0]);
    let cross = |a: [f64; 2], b: [f64; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let loops: f64 =
        mesh.boundary_edges.chunks_exact(be).map(|e| cross(mesh.point(e[0]), mesh.point(e[1]))).sum();
    let (mut elements, mut total) = (0.0, 0.0);
    for v in mesh.elements.chunks_exact(mesh.nodes_per_element()) {
        let (a, b, c) = (mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]));
        let twice = cross(a, b) + cross(b, c) + cross(c, a);
        elements += twice;
        total += twice.abs();
    }
    if !((loops - elements).abs() <= 1e-9 * total && total > 0.0) {
        return false;
    }
    // The loops in the order of their nodes: the edge leaving each node (one per node, or the
    // loops are not simple and nothing is drawn).
    let edge = |j: usize| &mesh.boundary_edges[be * j..be * j + 2];
    let count = mesh.boundary_edges.len() / be;
    let mut leaving = vec![NONE; mesh.node_count()];
    for j in 0..count {
        let a = edge(j)[0] as usize;
        if leaving[a] != NONE {
            return false;
        }
        leaving[a] = j as u32;
    }
    if (0..count).any(|j| leaving[edge(j)[1] as usize] == NONE) {
        return false; // an open chain
    }
    let mut done = vec![false; count];
    let mut pb = PathBuilder::new();
    for first in 0..count {
        if done[first] {
            continue;
        }
        let a = to_px(edge(first)[0]);
        pb.move_to(a.0, a.1);
        let mut j = first;
        while !done[j] {
            done[j] = true;
            let b = edge(j)[1];
            let p = to_px(b);
            pb.line_to(p.0, p.1);
            j = leaving[b as usize] as usize;
        }
        pb.close();
    }
    fill(pixmap, pb, color, false);
    true
}

/// Fills `pb` (non-zero winding). Every fill of the renderers goes through here, and every
/// stroke through [`stroke_path`], so that tiny-skia's drawing code is in the wasm file once
/// rather than inlined into each caller.
/// Returns the emptied builder, whose buffers the next path can reuse.
#[inline(never)]
pub(crate) fn fill(pixmap: &mut Pixmap, pb: PathBuilder, color: Rgba, anti_alias: bool) -> PathBuilder {
    match pb.finish() {
        Some(path) => {
            pixmap.fill_path(&path, &color.paint(anti_alias), FillRule::Winding, Transform::identity(), None);
            path.clear()
        }
        None => PathBuilder::new(),
    }
}

#[inline(never)]
fn stroke_path(pixmap: &mut Pixmap, pb: PathBuilder, color: Rgba, stroke: &Stroke, anti_alias: bool) {
    if let Some(path) = pb.finish() {
        pixmap.stroke_path(&path, &color.paint(anti_alias), stroke, Transform::identity(), None);
    }
}

/// Strokes `pb`, anti-aliased. Round caps join the separate boundary edges smoothly; the many
/// thin interior sides take butt caps, which stroke about twice as fast.
fn stroke(pixmap: &mut Pixmap, pb: PathBuilder, color: Rgba, width: f32, round: bool) {
    let (line_cap, line_join) =
        if round { (LineCap::Round, LineJoin::Round) } else { (LineCap::Butt, LineJoin::Bevel) };
    stroke_path(pixmap, pb, color, &Stroke { width, line_cap, line_join, ..Stroke::default() }, true);
}

/// Strokes interior sides (butt caps). Anti-aliased as [`stroke`]; otherwise a hairline
/// (`width` ≤ 1) or a stroke outline filled without anti-aliasing, both written as solid spans.
fn stroke_sides(pixmap: &mut Pixmap, pb: PathBuilder, color: Rgba, width: f32, anti_alias: bool) {
    if anti_alias {
        return stroke(pixmap, pb, color, width, false);
    }
    let width = if width <= 1.0 { 0.0 } else { width };
    let stroke = Stroke { width, line_cap: LineCap::Butt, line_join: LineJoin::Bevel, ..Stroke::default() };
    stroke_path(pixmap, pb, color, &stroke, false);
}

/// Sorted `(a, b, element)` for every directed element side, to find the element of a boundary
/// edge `[a, b]` (domain on the left, so the side runs the same way).
fn boundary_side_lookup(mesh: &Mesh) -> Vec<(u32, u32, usize)> {
    let k = mesh.nodes_per_element();
    let mut sides: Vec<(u32, u32, usize)> = mesh
        .elements
        .chunks_exact(k)
        .enumerate()
        .flat_map(|(e, v)| (0..3).map(move |i| (v[i], v[(i + 1) % 3], e)))
        .collect();
    crate::sort::sort_by_u64_key(&mut sides, |s| crate::sort::pair_key(s.0, s.1));
    sides
}

/// A key whose order is the colours' byte order (red, green, blue, alpha).
fn colour_key(c: Rgba) -> u64 {
    u64::from(u32::from_be_bytes(c.0))
}

/// `c` mixed 30 % over `bg`, opaque.
fn pale(c: Rgba, bg: Rgba) -> Rgba {
    let mix = |i: usize| ((c.0[i] as u32 * 3 + bg.0[i] as u32 * 7 + 5) / 10) as u8;
    Rgba([mix(0), mix(1), mix(2), 255])
}

/// The pixmap's bytes, unpremultiplied in place (opaque pixels, nearly all of a mesh view, are
/// already unpremultiplied).
fn unpremultiply(pixmap: Pixmap) -> Vec<u8> {
    let mut data = pixmap.take();
    for p in data.chunks_exact_mut(4) {
        if p[3] != 255 {
            if let Some(c) = PremultipliedColorU8::from_rgba(p[0], p[1], p[2], p[3]) {
                let c = c.demultiply();
                p.copy_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
            }
        }
    }
    data
}

/// Colours of [`render_sparsity`]: background and non-zero entries.
const SPARSITY_BG: [u8; 4] = [255, 255, 255, 255];
const SPARSITY_ON: [u8; 4] = [0x1e, 0x3a, 0x8a, 255];

/// The non-zero pattern of the stiffness matrix (entry `(i, j)` is non-zero when nodes `i` and `j`
/// share an element) as a `size × size` RGBA image: row `i` at the top for `i = 0`, column `j` at
/// the left for `j = 0`. With fewer nodes than pixels each entry is a block; with more, a pixel
/// is set when any entry of the rows and columns it covers is. Errors as [`render_rgba`].
pub fn render_sparsity(mesh: &Mesh, size: u32) -> Result<Vec<u8>> {
    check_size("size", size)?;
    check_mesh(mesh)?;
    let n = mesh.node_count() as u64;
    let sz = size as u64;
    let k = mesh.nodes_per_element();
    let cells = (sz * sz) as usize;
    let mut on = vec![false; cells];
    // The pixel range [lo, hi) that node i covers.
    let span = |i: u32| -> (usize, usize) {
        let lo = i as u64 * sz / n;
        let hi = ((i as u64 + 1) * sz / n).max(lo + 1).min(sz);
        (lo as usize, hi as usize)
    };
    let side = size as usize;
    for v in mesh.elements.chunks_exact(k) {
        for &a in v {
            let (r0, r1) = span(a);
            for &b in v {
                let (c0, c1) = span(b);
                for r in r0..r1 {
                    on[r * side + c0..r * side + c1].iter_mut().for_each(|x| *x = true);
                }
            }
        }
    }
    let mut out = Vec::new();
    out.try_reserve_exact(cells * 4).map_err(|_| Error::TooLarge {
        requested: cells as u64 * 4,
        limit: MAX_SIDE as u64 * MAX_SIDE as u64 * 4,
        what: "image bytes",
    })?;
    for &x in &on {
        out.extend_from_slice(if x { &SPARSITY_ON } else { &SPARSITY_BG });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Mesh {
        Mesh::two_triangle_square()
    }

    /// One equilateral triangle of side 1 with its base on the x axis.
    fn equilateral() -> Mesh {
        let h = 3f64.sqrt() / 2.0;
        Mesh {
            coords: vec![0.0, 0.0, 1.0, 0.0, 0.5, h],
            order: 1,
            elements: vec![0, 1, 2],
            neighbors: vec![NONE; 3],
            node_markers: vec![1; 3],
            boundary_edges: vec![0, 1, 1, 2, 2, 0],
            boundary_markers: vec![1; 3],
            ..Mesh::default()
        }
    }

    /// The unit square's left triangle (0,0),(1,0),(0,1) as one 6-node element whose hypotenuse
    /// mid-node is pushed out to (0.75, 0.75), so that side bulges.
    fn curved_triangle() -> Mesh {
        Mesh {
            coords: vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.75, 0.75, 0.0, 0.5],
            order: 2,
            elements: vec![0, 1, 2, 3, 4, 5],
            neighbors: vec![NONE; 3],
            node_markers: vec![1; 6],
            boundary_edges: vec![0, 1, 3, 1, 2, 4, 2, 0, 5],
            boundary_markers: vec![1; 3],
            ..Mesh::default()
        }
    }

    fn px(img: &[u8], w: u32, x: u32, y: u32) -> [u8; 4] {
        let i = 4 * (y * w + x) as usize;
        [img[i], img[i + 1], img[i + 2], img[i + 3]]
    }

    fn close(a: [u8; 4], b: [u8; 4], tol: u8) -> bool {
        a.iter().zip(b.iter()).all(|(x, y)| x.abs_diff(*y) <= tol)
    }

    fn plain() -> RenderStyle {
        RenderStyle { fill: FillMode::None, boundary: false, padding: 10.0, ..RenderStyle::default() }
    }

    #[test]
    fn exact_length_and_opaque() {
        for (w, h) in [(1, 1), (7, 3), (100, 60)] {
            let img = render_rgba(&square(), w, h, &RenderStyle::default()).unwrap();
            assert_eq!(img.len(), (w * h * 4) as usize);
            assert!(img.chunks_exact(4).all(|p| p[3] == 255));
        }
    }

    #[test]
    fn background_outside_the_mesh() {
        // 200×100 image, square fitted into 80×80 (padding 10) centred: x in [60, 140].
        let style = RenderStyle { background: Rgba([10, 20, 30, 255]), ..RenderStyle::default() };
        let img = render_rgba(&square(), 200, 100, &style).unwrap();
        for (x, y) in [(0, 0), (30, 50), (170, 50), (199, 99)] {
            assert_eq!(px(&img, 200, x, y), [10, 20, 30, 255], "pixel ({x}, {y})");
        }
    }

    #[test]
    fn edge_colour_along_the_diagonal() {
        // The shared side (0,0)–(1,1) maps to (10,90)–(90,10) in a 100×100 image: y up means the
        // image diagonal runs from bottom left to top right.
        let style = RenderStyle { edge_color: Rgba([200, 0, 0, 255]), edge_width: 3.0, ..plain() };
        let img = render_rgba(&square(), 100, 100, &style).unwrap();
        for t in [30, 50, 70] {
            assert!(close(px(&img, 100, t, 100 - t), [200, 0, 0, 255], 2), "at {t}");
        }
        // The other diagonal of the image is not a side: background at its interior points.
        assert_eq!(px(&img, 100, 30, 30), [255, 255, 255, 255]);
    }

    /// The unit square as an n × n grid of squares split into 2 n² triangles (no neighbours).
    fn grid(n: u32) -> Mesh {
        let mut coords = Vec::new();
        for j in 0..=n {
            for i in 0..=n {
                coords.extend_from_slice(&[i as f64 / n as f64, j as f64 / n as f64]);
            }
        }
        let id = |i: u32, j: u32| j * (n + 1) + i;
        let mut elements = Vec::new();
        for j in 0..n {
            for i in 0..n {
                elements.extend_from_slice(&[id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                elements.extend_from_slice(&[id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        let nodes = coords.len() / 2;
        Mesh { coords, order: 1, elements, node_markers: vec![0; nodes], ..Mesh::default() }
    }

    #[test]
    fn batches_cover_every_element() {
        // 24 200 elements: more than one BATCH per fill, stroke and dot path.
        let m = grid(110);
        assert!(m.element_count() > BATCH);
        let fill = Rgba([0, 128, 0, 255]);
        let style = RenderStyle { fill: FillMode::Solid, fill_color: fill, edge_width: 0.0, ..plain() };
        let img = render_rgba(&m, 120, 120, &style).unwrap();
        for y in 11..109 {
            for x in 11..109 {
                assert_eq!(px(&img, 120, x, y), fill.0, "pixel ({x}, {y})");
            }
        }
        // Every side and every dot drawn in a dark colour darkens the whole square.
        let style =
            RenderStyle { edge_color: Rgba([0, 0, 0, 255]), nodes: true, node_radius: 0.5, ..plain() };
        let img = render_rgba(&m, 120, 120, &style).unwrap();
        let dark = (11..109)
            .flat_map(|y| (11..109).map(move |x| (x, y)))
            .filter(|&(x, y)| px(&img, 120, x, y)[0] < 128);
        assert!(dark.count() > 98 * 98 * 9 / 10);
    }

    #[test]
    fn quality_fill_tiles_without_gaps() {
        // A 40 × 40 grid with every interior node moved by a fixed pseudo-random offset: 3 200
        // elements of many qualities, filled in small batches each in its own top-down order.
        // No pixel inside the square may show the background.
        let n = 40;
        let mut m = grid(n);
        let mut seed = 12345u32;
        let mut jitter = || {
            seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12_345);
            ((seed >> 8) as f64 / (1u32 << 24) as f64 - 0.5) * 0.6 / n as f64
        };
        for j in 1..n {
            for i in 1..n {
                let id = (j * (n + 1) + i) as usize;
                m.coords[2 * id] += jitter();
                m.coords[2 * id + 1] += jitter();
            }
        }
        let style = RenderStyle {
            fill: FillMode::Quality,
            edge_width: 0.0,
            background: Rgba([1, 2, 3, 255]),
            ..plain()
        };
        let img = render_rgba(&m, 220, 220, &style).unwrap();
        let colours: std::collections::BTreeSet<[u8; 4]> =
            img.chunks_exact(4).map(|p| [p[0], p[1], p[2], p[3]]).collect();
        assert!(colours.len() > 10, "{} colours", colours.len());
        for y in 12..208 {
            for x in 12..208 {
                assert_ne!(px(&img, 220, x, y), [1, 2, 3, 255], "background at ({x}, {y})");
            }
        }
    }

    /// `grid(n)` with its boundary: the outer square's edges, counterclockwise, markers 1 to 4.
    fn grid_with_boundary(n: u32) -> Mesh {
        let mut m = grid(n);
        let id = |i: u32, j: u32| j * (n + 1) + i;
        let ring: Vec<u32> = (0..n)
            .map(|i| id(i, 0))
            .chain((0..n).map(|j| id(n, j)))
            .chain((0..n).map(|i| id(n - i, n)))
            .chain((0..n).map(|j| id(0, n - j)))
            .collect();
        for (k, &a) in ring.iter().enumerate() {
            m.boundary_edges.extend_from_slice(&[a, ring[(k + 1) % ring.len()]]);
            m.boundary_markers.push(1 + (k as u32 / n) as i32);
        }
        m
    }

    #[test]
    fn many_sides_over_a_fill_are_the_gaps_between_inset_fills() {
        // 7 200 right isosceles elements (one quality colour), 10 920 sides of 9.5 px in a
        // 600 × 600 image: drawn as gaps over the domain filled in the side colour.
        let m = grid_with_boundary(60);
        let black = Rgba([0, 0, 0, 255]);
        let style = RenderStyle { fill: FillMode::Quality, edge_color: black, ..plain() };
        let img = render_rgba(&m, 600, 600, &style).unwrap();
        let q = quality_color(37.0 / QUALITY_LEVELS as f64).0;
        // Scale 580 / 60 per cell from (10, 590): the middle of cell (i, j)'s lower right element,
        // and the middle of a horizontal and of a vertical grid line.
        let cell = 580.0 / 60.0;
        let at = |x: f64, y: f64| px(&img, 600, (10.0 + cell * x) as u32, (590.0 - cell * y) as u32);
        assert_eq!(at(20.7, 30.3), q);
        assert_eq!(at(20.5, 30.0), black.0);
        assert_eq!(at(20.0, 30.5), black.0);
        // Only the fill, the sides and the background outside: no anti-aliased mixtures.
        assert!(img.chunks_exact(4).all(|p| p == q || p == black.0 || p == [255; 4]));
        // About as dark as the same sides as hairlines (the loops missing: no underlay).
        let hairlines = render_rgba(&grid(60), 600, 600, &style).unwrap();
        let dark = |img: &[u8]| img.chunks_exact(4).filter(|p| p[0] == 0).count() as f64;
        let ratio = dark(&img) / dark(&hairlines);
        assert!((0.8..1.6).contains(&ratio), "{ratio}");
        // Sides shorter than minSidePixels are not drawn: on a 100 × 100 grid (cells of 5.8 px,
        // diagonals of 8.2 px, 10 000 of them) at a threshold of 7 px, only the diagonals are
        // gaps and the legs' pixels are the fill's.
        let lod = RenderStyle { min_side_pixels: 7.0, ..style };
        let img = render_rgba(&grid_with_boundary(100), 600, 600, &lod).unwrap();
        let cell = 5.8;
        let at = |x: f64, y: f64| px(&img, 600, (10.0 + cell * x) as u32, (590.0 - cell * y) as u32);
        assert_eq!(at(40.5, 50.0), q);
        assert_eq!(at(40.0, 50.5), q);
        assert_eq!(at(40.5, 50.5), black.0);
        assert!(img.chunks_exact(4).all(|p| p == q || p == black.0 || p == [255; 4]));
    }

    /// Fills `paths` (each a closed straight contour of image points) one tiny-skia fill each.
    fn fill_each(pixmap: &mut Pixmap, paths: &[(Vec<(f32, f32)>, Rgba)]) {
        for (points, colour) in paths {
            let mut pb = PathBuilder::new();
            pb.move_to(points[0].0, points[0].1);
            points[1..].iter().for_each(|p| pb.line_to(p.0, p.1));
            pb.close();
            fill(pixmap, pb, *colour, false);
        }
    }

    #[test]
    fn slabs_cover_their_triangle() {
        // Triangles of every shape and orientation (a fixed pseudo-random sequence), 2 to 60 px:
        // the slabs' areas add up to the triangle's, each has its other two sides starting on one
        // pixel row, and tiny-skia fills the same pixels, but for pixel centres within rounding of
        // the cut long side.
        let mut seed = 12345u32;
        let mut next = |scale: f32| {
            seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12_345);
            (seed >> 8) as f32 / (1u32 << 24) as f32 * scale
        };
        let area = |p: [(f32, f32); 3]| {
            0.5 * ((p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[1].1 - p[0].1) * (p[2].0 - p[0].0)).abs()
        };
        let (mut covered, mut differ) = (0, 0);
        for k in 0..400 {
            let size = if k % 2 == 0 { 60.0 } else { 2.0 + next(10.0) };
            let o = (2.0 + next(30.0), 2.0 + next(30.0));
            let q = [o, (o.0 + next(size), o.1 + next(size)), (o.0 + next(size), o.1 + next(size))];
            let mut slabs = Vec::new();
            push_slabs(q, 0, 100, &mut slabs);
            let total: f32 = slabs.iter().map(|s| area(s.points)).sum();
            // Slabs cover whole rows only: what is left out is thinner than a row.
            assert!(total <= area(q) * 1.0001 + 1e-3, "{total} of {}", area(q));
            if area(q) > 40.0 && slabs.len() == 2 {
                assert!(total > area(q) * 0.5, "{total} of {}", area(q));
            }
            for s in &slabs {
                let [a, b, c] = s.points;
                let rows = [edge_row(a.1), edge_row(b.1), edge_row(c.1)];
                assert!(a.1 == c.1 || b.1 == c.1 || a.1 == b.1, "no horizontal side: {:?}", s.points);
                assert_eq!(s.row as i32, rows.into_iter().min().unwrap());
            }
            let mut whole = Pixmap::new(100, 100).unwrap();
            let mut cut = Pixmap::new(100, 100).unwrap();
            let red = Rgba([255, 0, 0, 255]);
            fill_each(&mut whole, &[(q.to_vec(), red)]);
            let pieces: Vec<_> = slabs.iter().map(|s| (s.points.to_vec(), red)).collect();
            fill_each(&mut cut, &pieces);
            covered += whole.data().chunks_exact(4).filter(|p| p[3] != 0).count();
            differ +=
                whole.data().chunks_exact(4).zip(cut.data().chunks_exact(4)).filter(|(a, b)| a != b).count();
        }
        assert!(covered > 50_000, "{covered}");
        assert!(differ * 200 < covered, "{differ} of {covered} pixels differ");
    }

    #[test]
    fn slab_fills_draw_what_a_fill_per_element_draws() {
        // A grid with its interior nodes moved (a fixed pseudo-random sequence), so that its
        // elements take many quality colours: the gaps drawn with slabs (one path per colour)
        // against the domain filled in the side colour and every inset element filled alone.
        let n = 60;
        let mut m = grid_with_boundary(n);
        let mut seed = 7u32;
        for j in 1..n {
            for i in 1..n {
                let v = (j * (n + 1) + i) as usize;
                for c in 0..2 {
                    seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12_345);
                    m.coords[2 * v + c] += ((seed >> 8) as f64 / (1u64 << 24) as f64 - 0.5) * 0.4 / n as f64;
                }
            }
        }
        let black = Rgba([0, 0, 0, 255]);
        let style = RenderStyle { fill: FillMode::Quality, edge_color: black, edge_width: 1.5, ..plain() };
        let img = render_rgba(&m, 600, 600, &style).unwrap();
        let colours: std::collections::BTreeSet<&[u8]> = img.chunks_exact(4).collect();
        assert!(colours.len() > 12, "{} colours", colours.len());

        let [s, sx, sy] = view_transform(&m, 600, 600, &style).unwrap();
        let to_px = |i: u32| {
            let p = m.point(i);
            ((sx + s * p[0]) as f32, (sy - s * p[1]) as f32)
        };
        let mut reference = Pixmap::new(600, 600).unwrap();
        reference.fill(Color::WHITE);
        assert!(underlay(&m, &mut reference, &to_px, black));
        let steps: Vec<Rgba> =
            (0..=QUALITY_LEVELS).map(|i| quality_color(i as f64 / QUALITY_LEVELS as f64)).collect();
        let elements: Vec<_> = m
            .elements
            .chunks_exact(3)
            .filter_map(|v| {
                let q = triangle_quality(m.point(v[0]), m.point(v[1]), m.point(v[2]));
                let p = inset([to_px(v[0]), to_px(v[1]), to_px(v[2])], [0.75; 3])?;
                Some((p.to_vec(), steps[quality_step(q)]))
            })
            .collect();
        fill_each(&mut reference, &elements);
        let differ =
            img.chunks_exact(4).zip(reference.data().chunks_exact(4)).filter(|(a, b)| a != b).count();
        // 7 200 elements of about 50 pixels each.
        assert!(differ < 1_500, "{differ} pixels differ");
        let dark = img.chunks_exact(4).filter(|p| p[0] == 0).count();
        assert!(dark > 60_000, "{dark} side pixels");
    }

    #[test]
    fn gaps_only_over_a_domain_the_loops_enclose() {
        let black = Rgba([0, 0, 0, 255]);
        let style = RenderStyle { fill: FillMode::Quality, edge_color: black, ..plain() };
        let q = quality_color(37.0 / QUALITY_LEVELS as f64).0;
        let solid = |img: &[u8]| img.chunks_exact(4).all(|p| p == q || p == black.0 || p == [255; 4]);
        // Far from the origin the areas still agree: the same gaps as at the origin (the test
        // above), not the hairlines.
        let mut far = grid_with_boundary(60);
        far.coords.iter_mut().for_each(|c| *c += 1e6);
        let img = render_rgba(&far, 600, 600, &style).unwrap();
        let near = render_rgba(&grid_with_boundary(60), 600, 600, &style).unwrap();
        let differ = img.chunks_exact(4).zip(near.chunks_exact(4)).filter(|(a, b)| a != b).count();
        assert!(differ < 600, "{differ} pixels differ");
        assert_ne!(near, render_rgba(&grid(60), 600, 600, &style).unwrap());
        // An open boundary chain: no underlay, the sides are hairlines, the picture still has them.
        let mut open = grid_with_boundary(60);
        open.boundary_edges.truncate(open.boundary_edges.len() - 2);
        open.boundary_markers.pop();
        let img = render_rgba(&open, 600, 600, &style).unwrap();
        assert!(solid(&img));
        let dark = img.chunks_exact(4).filter(|p| p[0] == 0).count();
        assert!(dark > 60 * 580 * 2, "{dark}");
    }

    #[test]
    fn inset_moves_each_side_by_its_own_distance() {
        // The right triangle (0,0), (10,0), (0,10) in image pixels with sides 0 and 2 moved in by
        // 1 and the hypotenuse kept: corner 0 goes to (1, 1).
        let q = inset([(0.0, 0.0), (10.0, 0.0), (0.0, 10.0)], [1.0, 0.0, 1.0]).unwrap();
        let near = |a: (f32, f32), b: (f32, f32)| (a.0 - b.0).abs() < 1e-5 && (a.1 - b.1).abs() < 1e-5;
        assert!(near(q[0], (1.0, 1.0)) && near(q[1], (9.0, 1.0)) && near(q[2], (1.0, 9.0)), "{q:?}");
        // Either orientation; too large an inset leaves nothing; no inset leaves it as it is.
        assert!(inset([(0.0, 0.0), (0.0, 10.0), (10.0, 0.0)], [1.0; 3]).is_some());
        // (Its inradius is 10 − 5√2 ≈ 2.93.)
        assert!(inset([(0.0, 0.0), (10.0, 0.0), (0.0, 10.0)], [2.9; 3]).is_some());
        assert!(inset([(0.0, 0.0), (10.0, 0.0), (0.0, 10.0)], [3.0; 3]).is_none());
        assert!(inset([(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)], [0.5; 3]).is_none());
        let p = [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)];
        assert_eq!(inset(p, [0.0; 3]), Some(p));
    }

    #[test]
    fn boundary_loop_is_one_closed_stroke() {
        // The square's four edges with one marker: chained into one closed contour with round
        // joins, so the corner nodes themselves are covered, as is the middle of every side.
        let mut m = square();
        m.boundary_markers = vec![1; 4];
        let blue = Rgba([0, 0, 255, 255]);
        let style = RenderStyle {
            boundary: true,
            boundary_width: 4.0,
            edge_width: 0.0,
            marker_colors: vec![blue, blue],
            ..plain()
        };
        let img = render_rgba(&m, 100, 100, &style).unwrap();
        for (x, y) in [(10, 10), (90, 10), (90, 90), (10, 90), (50, 10), (90, 50), (50, 90), (10, 50)] {
            assert!(close(px(&img, 100, x, y), blue.0, 2), "({x}, {y}): {:?}", px(&img, 100, x, y));
        }
        assert_eq!(px(&img, 100, 50, 50), [255, 255, 255, 255]);
    }

    #[test]
    fn many_sides_are_solid_spans_few_are_anti_aliased() {
        // Sides only, black on white: each pixel is exactly one of the two colours when the sides
        // are drawn without anti-aliasing, and some are grey when they are anti-aliased.
        let style = RenderStyle { edge_color: Rgba([0, 0, 0, 255]), ..plain() };
        let greys = |m: &Mesh| {
            let img = render_rgba(m, 120, 120, &style).unwrap();
            img.chunks_exact(4).filter(|p| p[0] != 0 && p[0] != 255).count()
        };
        let dense = grid(60); // 7 200 elements, 10 920 sides
        assert!(3 * dense.element_count() / 2 > ANTI_ALIASED_SIDES);
        assert_eq!(greys(&dense), 0);
        let coarse = grid(10); // 320 sides
        assert!(greys(&coarse) > 100);
        // Wider than one pixel (HiDPI) the dense sides are still solid, and thicker.
        let hidpi = RenderStyle { pixel_ratio: 2.0, ..style.clone() };
        let img = render_rgba(&dense, 600, 600, &hidpi).unwrap();
        assert!(img.chunks_exact(4).all(|p| p[0] == 0 || p[0] == 255));
        let dark = |img: &[u8]| img.chunks_exact(4).filter(|p| p[0] == 0).count();
        assert!(dark(&img) > dark(&render_rgba(&dense, 600, 600, &style).unwrap()) * 3 / 2);
    }

    #[test]
    fn quality_fill_in_steps() {
        assert_eq!(quality_step(0.0), 0);
        assert_eq!(quality_step(f64::NAN), 0);
        assert_eq!(quality_step(0.5), QUALITY_LEVELS as usize / 2);
        assert_eq!(quality_step(2.0), QUALITY_LEVELS as usize);
        // The right isosceles triangle (Q = 1/√3 = 0.577…) takes the colour of step 37 of 64.
        let m = Mesh {
            coords: vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
            order: 1,
            elements: vec![0, 1, 2],
            ..Mesh::default()
        };
        assert_eq!(quality_step(1.0 / 3f64.sqrt()), 37);
        let style = RenderStyle { fill: FillMode::Quality, edge_width: 0.0, ..plain() };
        let img = render_rgba(&m, 120, 120, &style).unwrap();
        assert_eq!(px(&img, 120, 30, 90), quality_color(37.0 / QUALITY_LEVELS as f64).0);
    }

    #[test]
    fn translucent_pixels_come_out_unpremultiplied() {
        let style = RenderStyle { background: Rgba([255, 0, 0, 128]), ..plain() };
        let img = render_rgba(&square(), 20, 20, &style).unwrap();
        assert_eq!(px(&img, 20, 0, 0), [255, 0, 0, 128]);
    }

    #[test]
    fn level_of_detail_hides_short_sides_only() {
        // The diagonal is 80·√2 ≈ 113 px long: hidden at 120 px, drawn at 100 px.
        let style = RenderStyle { edge_color: Rgba([200, 0, 0, 255]), edge_width: 3.0, ..plain() };
        let hidden =
            render_rgba(&square(), 100, 100, &RenderStyle { min_side_pixels: 120.0, ..style.clone() });
        assert_eq!(px(&hidden.unwrap(), 100, 50, 50), [255, 255, 255, 255]);
        let shown =
            render_rgba(&square(), 100, 100, &RenderStyle { min_side_pixels: 100.0, ..style }).unwrap();
        assert!(close(px(&shown, 100, 50, 50), [200, 0, 0, 255], 2));
    }

    #[test]
    fn culling_keeps_what_crosses_the_view() {
        // Zoomed 8× on the square's centre: no node is in the image, yet the diagonal through the
        // centre and both fills must be drawn.
        let style = RenderStyle {
            center: Some([0.5, 0.5]),
            zoom: 8.0,
            fill: FillMode::Solid,
            fill_color: Rgba([0, 0, 200, 255]),
            edge_color: Rgba([200, 0, 0, 255]),
            edge_width: 3.0,
            ..plain()
        };
        let img = render_rgba(&square(), 100, 100, &style).unwrap();
        assert!(close(px(&img, 100, 50, 49), [200, 0, 0, 255], 2));
        assert_eq!(px(&img, 100, 10, 10), [0, 0, 200, 255]);
        assert_eq!(px(&img, 100, 90, 90), [0, 0, 200, 255]);
        // Panned far away: only background.
        let away = RenderStyle { center: Some([50.0, 50.0]), ..style };
        let img = render_rgba(&square(), 100, 100, &away).unwrap();
        assert!(img.chunks_exact(4).all(|p| p == [255, 255, 255, 255]));
    }

    #[test]
    fn y_axis_points_up() {
        // Only the top boundary (marker 3) drawn, in a distinct colour: it must appear near the
        // top of the image, not the bottom.
        let mut style = plain();
        style.boundary = true;
        style.edge_width = 0.0;
        style.boundary_width = 3.0;
        style.marker_colors = vec![Rgba([0, 0, 0, 0]); 5];
        style.marker_colors[3] = Rgba([0, 0, 255, 255]);
        let img = render_rgba(&square(), 100, 100, &style).unwrap();
        assert!(close(px(&img, 100, 50, 10), [0, 0, 255, 255], 2));
        assert_eq!(px(&img, 100, 50, 90), [255, 255, 255, 255]);
    }

    #[test]
    fn equilateral_element_has_the_q1_colour() {
        let m = equilateral();
        let v = m.element(0);
        let q = triangle_quality(m.point(v[0]), m.point(v[1]), m.point(v[2]));
        assert!((q - 1.0).abs() < 1e-12, "Q = {q}");
        let style = RenderStyle { fill: FillMode::Quality, ..plain() };
        let img = render_rgba(&m, 120, 120, &style).unwrap();
        // Centroid (0.5, √3/6) in pixels: scale 100, x = 60, y = 60 + 100·(√3/4 − √3/6).
        let cy = (60.0 + 100.0 * (3f64.sqrt() / 4.0 - 3f64.sqrt() / 6.0)).round() as u32;
        let [r, g, b] = QUALITY_STOPS[4].1;
        assert!(close(px(&img, 120, 60, cy), [r, g, b, 255], 1));
    }

    #[test]
    fn quality_colour_map_ends_and_sliver() {
        let [r, g, b] = QUALITY_STOPS[0].1;
        assert_eq!(quality_color(0.0), Rgba([r, g, b, 255]));
        assert_eq!(quality_color(f64::NAN), Rgba([r, g, b, 255]));
        assert_eq!(quality_color(-3.0), quality_color(0.0));
        assert_eq!(quality_color(7.0), quality_color(1.0));
        // A right isosceles triangle: A = 1/2, L² = 2, Q = (4/√3)/4 = 1/√3.
        let q = triangle_quality([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]);
        assert!((q - 1.0 / 3f64.sqrt()).abs() < 1e-12);
        assert!(triangle_quality([0.0, 0.0], [1.0, 0.0], [0.5, 1e-6]) < 1e-5);
    }

    #[test]
    fn six_node_sides_are_curves() {
        // The hypotenuse bulges through (0.75, 0.75); the chord passes through (0.5, 0.5). In a
        // 120×120 image (padding 10, scale 100 on the node box [0,1]²) the curve's apex is at
        // (85, 35) and the chord's middle at (60, 60).
        let style = RenderStyle { edge_color: Rgba([0, 0, 0, 255]), edge_width: 3.0, ..plain() };
        let img = render_rgba(&curved_triangle(), 120, 120, &style).unwrap();
        assert!(close(px(&img, 120, 85, 35), [0, 0, 0, 255], 2));
        assert_eq!(px(&img, 120, 60, 60), [255, 255, 255, 255]);
        // With curves off, the chord is drawn instead.
        let img = render_rgba(&curved_triangle(), 120, 120, &RenderStyle { curved: false, ..style }).unwrap();
        assert!(close(px(&img, 120, 60, 60), [0, 0, 0, 255], 2));
        assert_eq!(px(&img, 120, 85, 35), [255, 255, 255, 255]);
    }

    #[test]
    fn curved_fill_covers_the_bulge() {
        let style = RenderStyle {
            fill: FillMode::Solid,
            fill_color: Rgba([0, 128, 0, 255]),
            edge_width: 0.0,
            ..plain()
        };
        let img = render_rgba(&curved_triangle(), 120, 120, &style).unwrap();
        // (0.7, 0.6) lies outside the straight triangle but inside the curved one.
        assert_eq!(px(&img, 120, 80, 50), [0, 128, 0, 255]);
    }

    #[test]
    fn view_transform_centre_and_zoom() {
        // Zoom 2 about node 2 (1,1): that node goes to the image centre.
        let style =
            RenderStyle { center: Some([1.0, 1.0]), zoom: 2.0, nodes: true, node_radius: 3.0, ..plain() };
        let [s, sx, sy] = view_transform(&square(), 100, 100, &style).unwrap();
        assert_eq!(s, 160.0);
        assert_eq!((sx + s * 1.0, sy - s * 1.0), (50.0, 50.0));
        let style = RenderStyle { node_color: Rgba([255, 0, 255, 255]), edge_width: 0.0, ..style };
        let img = render_rgba(&square(), 100, 100, &style).unwrap();
        assert_eq!(px(&img, 100, 50, 50), [255, 0, 255, 255]);
    }

    #[test]
    fn pixel_ratio_scales_widths() {
        let style = RenderStyle { edge_color: Rgba([0, 0, 0, 255]), edge_width: 1.0, ..plain() };
        let count_dark = |img: &[u8]| img.chunks_exact(4).filter(|p| p[0] < 128).count();
        let one = count_dark(&render_rgba(&square(), 200, 200, &style).unwrap());
        let hidpi = RenderStyle { pixel_ratio: 3.0, ..style };
        let three = count_dark(&render_rgba(&square(), 200, 200, &hidpi).unwrap());
        assert!(three > 2 * one, "{three} vs {one}");
    }

    #[test]
    fn marker_fill_tints_boundary_elements() {
        let style = RenderStyle { fill: FillMode::Marker, edge_width: 0.0, ..plain() };
        let img = render_rgba(&square(), 120, 120, &style).unwrap();
        // Lower right triangle has marker 1 (bottom) first in boundary order → pale blue.
        let expect = pale(style.marker_colors[1], style.background);
        assert_eq!(px(&img, 120, 90, 90), expect.0);
    }

    #[test]
    fn deterministic() {
        let style = RenderStyle { nodes: true, fill: FillMode::Quality, ..RenderStyle::default() };
        let a = render_rgba(&curved_triangle(), 257, 131, &style).unwrap();
        let b = render_rgba(&curved_triangle(), 257, 131, &style).unwrap();
        assert_eq!(a, b);
        assert_eq!(render_sparsity(&square(), 33).unwrap(), render_sparsity(&square(), 33).unwrap());
    }

    #[test]
    fn errors_instead_of_panics() {
        let s = RenderStyle::default();
        assert_eq!(render_rgba(&square(), 0, 10, &s).unwrap_err().code(), "BAD_OPTION");
        assert_eq!(render_rgba(&square(), 10, 8193, &s).unwrap_err().code(), "TOO_LARGE");
        assert_eq!(
            render_rgba(&Mesh { order: 1, ..Mesh::default() }, 10, 10, &s).unwrap_err().code(),
            "BAD_OPTION"
        );
        assert_eq!(render_rgba(&Mesh::default(), 10, 10, &s).unwrap_err().code(), "INTERNAL");
        let mut bad = square();
        bad.elements[4] = 99;
        assert_eq!(render_rgba(&bad, 10, 10, &s).unwrap_err().code(), "INTERNAL");
        assert_eq!(render_sparsity(&bad, 10).unwrap_err().code(), "INTERNAL");
        let mut bad = square();
        bad.coords[0] = f64::NAN;
        assert!(render_rgba(&bad, 10, 10, &s).is_err());
        for style in [
            RenderStyle { zoom: 0.0, ..RenderStyle::default() },
            RenderStyle { zoom: f64::INFINITY, ..RenderStyle::default() },
            RenderStyle { edge_width: -1.0, ..RenderStyle::default() },
            RenderStyle { pixel_ratio: f32::NAN, ..RenderStyle::default() },
            RenderStyle { center: Some([f64::NAN, 0.0]), ..RenderStyle::default() },
        ] {
            assert_eq!(render_rgba(&square(), 10, 10, &style).unwrap_err().code(), "BAD_OPTION");
        }
        assert_eq!(render_sparsity(&square(), 0).unwrap_err().code(), "BAD_OPTION");
        assert_eq!(render_sparsity(&square(), 9000).unwrap_err().code(), "TOO_LARGE");
        // Inconsistent neighbour arrays and degenerate (all-coincident) nodes still draw.
        let mut odd = square();
        odd.neighbors.clear();
        odd.coords = vec![0.5; 8];
        assert_eq!(render_rgba(&odd, 9, 9, &s).unwrap().len(), 9 * 9 * 4);
    }

    #[test]
    fn sparsity_pattern_of_the_square() {
        // Nodes 1 and 3 never share an element: entries (1,3) and (3,1) are zero, all others set.
        let img = render_sparsity(&square(), 4).unwrap();
        assert_eq!(img.len(), 4 * 4 * 4);
        for r in 0..4 {
            for c in 0..4 {
                let expect = if (r, c) == (1, 3) || (r, c) == (3, 1) { SPARSITY_BG } else { SPARSITY_ON };
                assert_eq!(px(&img, 4, c, r), expect, "entry ({r}, {c})");
            }
        }
        // Blocks when the image is larger than the matrix: 8 px per entry.
        let img = render_sparsity(&square(), 32).unwrap();
        assert_eq!(px(&img, 32, 8 * 3 + 4, 8 + 4), SPARSITY_BG);
        assert_eq!(px(&img, 32, 8 * 2 + 7, 8 * 3), SPARSITY_ON);
    }

    #[test]
    fn sparsity_diagonal_set_and_symmetric() {
        // A strip of 6-node elements: 2·m triangles along x with every node used.
        let m = 5u32;
        let mut coords = Vec::new();
        for i in 0..=2 * m {
            for j in 0..=2 {
                coords.extend_from_slice(&[i as f64 * 0.5, j as f64 * 0.5]);
            }
        }
        let id = |i: u32, j: u32| 3 * i + j;
        let mut elements = Vec::new();
        for c in 0..m {
            let (i, j) = (2 * c, 0);
            elements.extend_from_slice(&[id(i, j), id(i + 2, j), id(i + 2, j + 2)]);
            elements.extend_from_slice(&[id(i + 1, j), id(i + 2, j + 1), id(i + 1, j + 1)]);
            elements.extend_from_slice(&[id(i, j), id(i + 2, j + 2), id(i, j + 2)]);
            elements.extend_from_slice(&[id(i + 1, j + 1), id(i + 1, j + 2), id(i, j + 1)]);
        }
        let mesh = Mesh { coords, order: 2, elements, ..Mesh::default() };
        let n = mesh.node_count() as u32;
        for size in [n, 50, 7] {
            let img = render_sparsity(&mesh, size).unwrap();
            for r in 0..size {
                assert_eq!(px(&img, size, r, r), SPARSITY_ON, "diagonal {r} of {size}");
                for c in 0..size {
                    assert_eq!(px(&img, size, c, r), px(&img, size, r, c));
                }
            }
        }
        // Nodes of far-apart columns share no element: entry (0, n-1) is zero at full size.
        assert_eq!(px(&render_sparsity(&mesh, n).unwrap(), n, n - 1, 0), SPARSITY_BG);
    }

    #[test]
    fn keys_list_every_field() {
        // Each listed key is accepted on its own (the list a binding checks keys against).
        let value = |k: &str| match k {
            "background" | "edgeColor" | "fillColor" | "nodeColor" => "\"#123456\"",
            "fill" => "\"solid\"",
            "boundary" | "curved" => "false",
            "nodes" => "true",
            "markerColors" => "[\"#fff\"]",
            "center" | "centre" => "[1, 2]",
            _ => "3",
        };
        for k in RenderStyle::KEYS {
            let json = format!("{{\"{k}\": {}}}", value(k));
            let s: RenderStyle = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{json}: {e}"));
            assert_ne!(s, RenderStyle::default(), "{json} changed nothing");
        }
        // 17 fields, plus the `centre` alias.
        assert_eq!(RenderStyle::KEYS.len(), 18);
    }

    #[test]
    fn style_from_json() {
        let s: RenderStyle = serde_json::from_str(
            r##"{"background":"#000","edgeColor":"#ff000080","fill":"marker","centre":[1,2],"zoom":3,"pixelRatio":2}"##,
        )
        .unwrap();
        assert_eq!(s.background, Rgba([0, 0, 0, 255]));
        assert_eq!(s.edge_color, Rgba([255, 0, 0, 128]));
        assert_eq!(s.fill, FillMode::Marker);
        assert_eq!(s.center, Some([1.0, 2.0]));
        assert_eq!((s.zoom, s.pixel_ratio, s.edge_width), (3.0, 2.0, 1.0));
        assert!(serde_json::from_str::<RenderStyle>(r##"{"edgeColour":"#000"}"##).is_err());
        assert!(serde_json::from_str::<RenderStyle>(r#"{"background":"red"}"#).is_err());
        assert!(serde_json::from_str::<RenderStyle>(r#"{"fill":"rainbow"}"#).is_err());
        assert_eq!(serde_json::from_str::<RenderStyle>("{}").unwrap(), RenderStyle::default());
    }
}
