//! Shared pieces of the p2mesh fuzz targets: a decoder from fuzz bytes to a small hostile
//! [`Domain`] plus bounded [`Options`], and the checks every successful mesh must pass.
//!
//! Byte layout (every byte optional; missing bytes read as 0):
//! - byte 0: options. bits 0–2 pick `min_angle` from [`ANGLES`], bits 3–4 the smoothing sweeps,
//!   bit 5 `smooth_boundary`.
//! - byte 1: placement. bits 0–2 pick the grid unit from [`SCALES`], bits 3–4 an offset from
//!   [`OFFSETS`] (in units), so the same shape is tried tiny, huge and far from the origin.
//! - then up to [`MAX_LOOPS`] loops, each: a count byte (3 + count % 10 vertices), a spacing
//!   byte (h = 16 units / 2^(bits 0–2), the end spacing scaled by 2^(high nibble − 8)), then per
//!   vertex a position byte (x = low nibble, y = high nibble on a 16 × 16 grid: exact duplicates,
//!   collinear runs and touching loops are common) and a kind byte (bits 0–2: line, quadratic,
//!   cubic or half-circle arc to the next vertex; bit 3: nudge the vertex by 1e-9 units, a near
//!   duplicate; quadratic and cubic curves take their control points from the next bytes).

use p2mesh::{Curve, Domain, Loop, Mesh, Options, Segment};

pub const ANGLES: [f64; 8] = [0.0, 10.0, 20.0, 25.0, 25.0, 28.0, 30.0, 34.0];
pub const SCALES: [f64; 8] = [1.0, 1.0, 1.0, 1e-3, 1e3, 1e-25, 1e25, 0.1];
pub const OFFSETS: [f64; 4] = [0.0, 0.0, 1e12, -3e6];
pub const MAX_LOOPS: usize = 4;
/// Node cap of the fuzzed options: small enough that each run takes milliseconds.
pub const MAX_NODES: u32 = 20_000;

/// A segment with the given curve.
pub fn seg(curve: Curve, marker: i32, h_start: f64, h_end: f64) -> Segment {
    Segment::new(curve, marker, h_start, h_end)
}

struct Bytes<'a> {
    data: &'a [u8],
    at: usize,
}

impl Bytes<'_> {
    fn next(&mut self) -> u8 {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }
    fn done(&self) -> bool {
        self.at >= self.data.len()
    }
}

/// What the decoder made, and whether the domain is straight-sided (so its area is exact).
pub struct Case {
    pub domain: Domain,
    pub options: Options,
    pub straight: bool,
}

/// Decodes fuzz bytes into a case (see the module docs).
pub fn decode(data: &[u8]) -> Case {
    let mut b = Bytes { data, at: 0 };
    let o = b.next();
    let options = Options::default()
        .with_min_angle(ANGLES[(o & 7) as usize])
        .with_smooth(((o >> 3) & 3) as u32)
        .with_max_nodes(MAX_NODES);
    let options = Options { smooth_boundary: o & 32 != 0, ..options };
    let p = b.next();
    let unit = SCALES[(p & 7) as usize];
    let offset = OFFSETS[((p >> 3) & 3) as usize] * unit;
    let grid =
        |byte: u8| -> [f64; 2] { [(byte & 15) as f64 * unit + offset, (byte >> 4) as f64 * unit + offset] };
    let mut loops = Vec::new();
    let mut straight = true;
    while !b.done() && loops.len() < MAX_LOOPS {
        let n = 3 + (b.next() % 10) as usize;
        let hb = b.next();
        let h0 = 16.0 * unit / (1u32 << (hb & 7)) as f64;
        let h1 = h0 * 2f64.powi((hb >> 4) as i32 - 8);
        let mut verts = Vec::with_capacity(n);
        for _ in 0..n {
            let mut v = grid(b.next());
            let kind = b.next();
            if kind & 8 != 0 {
                v[0] += 1e-9 * unit;
            }
            let ctrl = match kind & 7 {
                5 => {
                    let c = grid(b.next());
                    [c, c]
                }
                6 => [grid(b.next()), grid(b.next())],
                _ => [v, v],
            };
            verts.push((v, kind & 7, ctrl));
        }
        let marker = loops.len() as i32 + 1;
        let segments = (0..n)
            .map(|i| {
                let (a, kind, ctrl) = verts[i];
                let e = verts[(i + 1) % n].0;
                let curve = match kind {
                    5 => Curve::Quad { p: [a, ctrl[0], e] },
                    6 => Curve::Cubic { p: [a, ctrl[0], ctrl[1], e] },
                    7 => {
                        let c = [0.5 * (a[0] + e[0]), 0.5 * (a[1] + e[1])];
                        let r = 0.5 * ((e[0] - a[0]).hypot(e[1] - a[1]));
                        let th = (a[1] - c[1]).atan2(a[0] - c[0]);
                        Curve::Arc {
                            center: c,
                            rx: r,
                            ry: r,
                            phi: 0.0,
                            theta0: th,
                            dtheta: std::f64::consts::PI,
                        }
                    }
                    _ => Curve::Line { a, b: e },
                };
                if !curve.is_line() {
                    straight = false;
                }
                seg(curve, marker, h0, h1)
            })
            .collect();
        loops.push(Loop { segments });
    }
    Case { domain: Domain { loops, ..Default::default() }, options, straight }
}

/// Even–odd area of straight-sided loops (shoelace per loop, sign by nesting depth of the loop's
/// first vertex), or `None` when a loop is not straight.
pub fn polygon_area(domain: &Domain) -> Option<f64> {
    let polys: Vec<Vec<[f64; 2]>> = domain
        .loops
        .iter()
        .map(|l| {
            l.segments
                .iter()
                .map(|s| match s.curve {
                    Curve::Line { a, .. } => Some(a),
                    _ => None,
                })
                .collect::<Option<Vec<_>>>()
        })
        .collect::<Option<Vec<_>>>()?;
    let mut total = 0.0;
    for (i, p) in polys.iter().enumerate() {
        let Some(&first) = p.first() else { continue };
        let a = shoelace(p).abs();
        let depth = polys.iter().enumerate().filter(|&(j, q)| j != i && contains(q, first)).count();
        total += if depth % 2 == 0 { a } else { -a };
    }
    Some(total)
}

/// Twice-signed shoelace area / 2, about the first vertex (keeps precision far from the origin).
pub fn shoelace(p: &[[f64; 2]]) -> f64 {
    let o = p[0];
    (0..p.len())
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % p.len()]);
            0.5 * ((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))
        })
        .sum()
}

/// Even–odd point in polygon (crossing count of a rightward ray).
pub fn contains(poly: &[[f64; 2]], q: [f64; 2]) -> bool {
    let mut inside = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a[1] > q[1]) != (b[1] > q[1]) {
            let x = a[0] + (q[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if q[0] < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// Checks a mesh that the generator returned: invariants, node cap, area conservation on
/// straight-sided domains (relative 1e-9 of the bounding-box area) and the 6-node conversion.
/// Returns the first violation as text.
pub fn check_mesh(domain: &Domain, options: &Options, m: &Mesh) -> Result<(), String> {
    m.validate().map_err(|e| format!("validate: {e}"))?;
    if m.node_count() > options.max_nodes as usize {
        return Err(format!("{} nodes, cap {}", m.node_count(), options.max_nodes));
    }
    if m.element_count() == 0 {
        return Err("no elements".into());
    }
    if let Some(exact) = polygon_area(domain) {
        let tol = area_tolerance(domain);
        let got = m.linear_area();
        if !((got - exact).abs() <= tol) {
            return Err(format!("area {got:e}, the polygons enclose {exact:e} (tolerance {tol:e})"));
        }
    }
    match p2mesh::to_quadratic(m) {
        Ok(q) => q.validate().map_err(|e| format!("to_quadratic result: {e}"))?,
        Err(p2mesh::Error::Internal { message }) => return Err(format!("to_quadratic internal: {message}")),
        Err(_) => {}
    }
    Ok(())
}

/// How far a correct mesh's area may be from the polygons': 1e-9 of the bounding box area, plus
/// the rounding of boundary nodes placed on slanted sides (half an ulp of the largest coordinate,
/// times the perimeter, a few times over). Far from the origin the second term dominates: at 1e12
/// a node on a slanted side is up to 1e-4 off it.
pub fn area_tolerance(domain: &Domain) -> f64 {
    let (lo, hi) = bbox(domain);
    let big = lo.iter().chain(&hi).fold(0.0f64, |m, v| m.max(v.abs()));
    let perimeter: f64 = domain
        .loops
        .iter()
        .flat_map(|l| &l.segments)
        .map(|s| {
            let (a, b) = (s.curve.start(), s.curve.end());
            (b[0] - a[0]).hypot(b[1] - a[1])
        })
        .sum();
    1e-9 * (hi[0] - lo[0]) * (hi[1] - lo[1]) + 4.0 * f64::EPSILON * big * perimeter
}

/// Bounding box of the curves' end points.
pub fn bbox(domain: &Domain) -> ([f64; 2], [f64; 2]) {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for s in domain.loops.iter().flat_map(|l| &l.segments) {
        for p in [s.curve.start(), s.curve.end()] {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
    }
    (lo, hi)
}

/// The checks after a domain reader: an `Internal` error is a bug; a domain is meshed with the
/// fuzz node cap (spacings as read) and must give a mesh passing [`check_mesh`] or a typed error.
pub fn check_domain_result(r: p2mesh::Result<Domain>) {
    let domain = match r {
        Ok(d) => d,
        Err(p2mesh::Error::Internal { message }) => panic!("internal error from the reader: {message}"),
        Err(_) => return,
    };
    let options = Options::default().with_max_nodes(MAX_NODES);
    match p2mesh::mesh(&domain, &options) {
        Ok(m) => {
            if let Err(why) = check_mesh(&domain, &options, &m) {
                panic!("bad mesh: {why}");
            }
        }
        Err(p2mesh::Error::Internal { message }) => panic!("internal error: {message}"),
        Err(_) => {}
    }
}
