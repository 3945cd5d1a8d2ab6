//! The JSON domain format.
//!
//! ```json
//! {
//!   "boundary": [
//!     "M 0 0 L 4 0 L 4 4 L 0 4 Z",
//!     { "path": "M 1 1 L 1 2 L 2 2 Z", "h": 0.05, "marker": 7 },
//!     { "points": [[3, 3], [3.5, 3], [3.5, 3.5]], "h": [0.1, 0.1, 0.2], "marker": [1, 2, 3] }
//!   ],
//!   "h": 0.2,
//!   "sizes": [ { "at": [2, 3.5], "h": 0.02 } ],
//!   "sizeField": { "origin": [0, 0], "step": [0.5, 0.5], "nx": 9, "ny": 9, "h": [ 81 numbers ] }
//! }
//! ```
//!
//! - `boundary` (required, non-empty): loops, each an SVG path string, `{ "path", "h", "marker" }`
//!   or `{ "points", "h", "marker" }` (a closed polygon; repeating the first point is allowed).
//!   A path may hold several subpaths, each a loop. Nesting decides holes (even–odd).
//! - `h` of a loop: a number, or one spacing per vertex as written (vertex `i` starts segment
//!   `i`; `Z`'s closing line counts as a segment when it has length). Default: the domain's `h`.
//! - `marker` of a loop: an integer, or one per segment as written. Default: entry index + 1.
//! - `h` (domain): default spacing; default the bounding-box diagonal / 20.
//! - `sizes`: interior density points; `sizeField`: a bilinear spacing grid, `h[j * nx + i]` at
//!   `origin + (i · step[0], j · step[1])`.
//!
//! Zero-length segments (repeated points) are dropped; where they merge vertices with different
//! spacings the smallest wins. Unknown keys are errors (`UnknownOption` with a dotted key such as
//! `boundary[1].hh`), so a misspelling never passes silently.

use super::path::{parse_path, PathSegment, Subpath};
use super::{Curve, Domain, Loop, Segment, SizeGrid, SizePoint};
use crate::error::{Error, Result};
use crate::geometry::{math, Point};
use serde_json::{Map, Value};

pub(crate) fn domain_from_json(text: &str) -> Result<Domain> {
    let v: Value = serde_json::from_str(text).map_err(|e| Error::InvalidDomain {
        message: format!("not valid JSON (line {}, column {}): {e}", e.line(), e.column()),
    })?;
    domain_from_value(&v)
}

fn invalid(message: String) -> Error {
    Error::InvalidDomain { message }
}

fn check_keys(obj: &Map<String, Value>, allowed: &[&str], prefix: &str) -> Result<()> {
    for k in obj.keys() {
        if !allowed.contains(&k.as_str()) {
            return Err(Error::UnknownOption { key: format!("{prefix}{k}") });
        }
    }
    Ok(())
}

fn number(v: &Value, what: &str) -> Result<f64> {
    v.as_f64().ok_or_else(|| invalid(format!("{what} must be a number")))
}

fn spacing(v: &Value, what: &str) -> Result<f64> {
    match v.as_f64() {
        Some(h) if h > 0.0 && h.is_finite() => Ok(h),
        _ => Err(Error::BadSpacing { message: format!("{what} must be a positive number") }),
    }
}

fn point(v: &Value, what: &str) -> Result<Point> {
    match v.as_array().map(Vec::as_slice) {
        Some([x, y]) => match (x.as_f64(), y.as_f64()) {
            (Some(x), Some(y)) => Ok([x, y]),
            _ => Err(invalid(format!("{what} must be [x, y] with two numbers"))),
        },
        _ => Err(invalid(format!("{what} must be [x, y] with two numbers"))),
    }
}

fn marker(v: &Value, what: &str) -> Result<i32> {
    let m =
        v.as_i64().or_else(|| v.as_f64().filter(|f| f.fract() == 0.0 && f.abs() < 1e10).map(|f| f as i64));
    m.and_then(|m| i32::try_from(m).ok())
        .ok_or_else(|| invalid(format!("{what} must be an integer within ±2147483647")))
}

/// A spacing or marker given once for the loop, or once per written vertex / segment.
enum PerLoop<T> {
    Default,
    One(T),
    Each(Vec<T>),
}

fn per_loop<T>(v: Option<&Value>, what: &str, one: impl Fn(&Value, &str) -> Result<T>) -> Result<PerLoop<T>> {
    match v {
        None => Ok(PerLoop::Default),
        Some(Value::Array(a)) => a
            .iter()
            .enumerate()
            .map(|(i, x)| one(x, &format!("{what}[{i}]")))
            .collect::<Result<_>>()
            .map(PerLoop::Each),
        Some(x) => one(x, what).map(PerLoop::One),
    }
}

/// A loop read from one boundary entry, before spacings are assigned.
struct RawEntry {
    subpaths: Vec<Subpath>,
    written: usize,
    h: PerLoop<f64>,
    marker: PerLoop<i32>,
}

fn polygon(points: &[Point]) -> (Vec<Subpath>, usize) {
    let n = points.len();
    let mut segments = Vec::new();
    for i in 0..n {
        let (a, b) = (points[i], points[(i + 1) % n]);
        if a != b {
            segments.push(PathSegment { curve: Curve::Line { a, b }, start: a, index: i });
        }
    }
    (vec![Subpath { segments, first: 0, count: n }], n)
}

fn read_entry(v: &Value, k: usize) -> Result<RawEntry> {
    let at = format!("boundary[{k}]");
    match v {
        Value::String(d) => {
            let p = parse_path(d, k)?;
            Ok(RawEntry {
                subpaths: p.subpaths,
                written: p.written,
                h: PerLoop::Default,
                marker: PerLoop::Default,
            })
        }
        Value::Object(obj) => {
            check_keys(obj, &["path", "points", "h", "marker"], &format!("{at}."))?;
            let (subpaths, written) = match (obj.get("path"), obj.get("points")) {
                (Some(Value::String(d)), None) => {
                    let p = parse_path(d, k)?;
                    (p.subpaths, p.written)
                }
                (Some(_), None) => {
                    return Err(invalid(format!("{at}.path must be a string of SVG path data")))
                }
                (None, Some(Value::Array(a))) => {
                    let pts = a
                        .iter()
                        .enumerate()
                        .map(|(i, p)| point(p, &format!("{at}.points[{i}]")))
                        .collect::<Result<Vec<_>>>()?;
                    polygon(&pts)
                }
                (None, Some(_)) => return Err(invalid(format!("{at}.points must be an array of [x, y]"))),
                (Some(_), Some(_)) => return Err(invalid(format!("{at} has both \"path\" and \"points\""))),
                (None, None) => return Err(invalid(format!("{at} needs \"path\" or \"points\""))),
            };
            let h = per_loop(obj.get("h"), &format!("{at}.h"), spacing)?;
            let marker = per_loop(obj.get("marker"), &format!("{at}.marker"), marker)?;
            Ok(RawEntry { subpaths, written, h, marker })
        }
        _ => Err(invalid(format!("{at} must be a path string or an object"))),
    }
}

/// Builds the loops of one entry with its spacings and markers, and their exact corners.
fn entry_loops(
    e: &RawEntry,
    k: usize,
    default_h: f64,
    out: &mut Vec<Loop>,
    corners: &mut Vec<Vec<Point>>,
    origin: &mut Vec<(usize, Vec<usize>)>,
) -> Result<()> {
    let at = format!("boundary[{k}]");
    if let PerLoop::Each(h) = &e.h {
        if h.len() != e.written {
            return Err(Error::BadSpacing {
                message: format!("{at}.h has {} values but the loop has {} vertices", h.len(), e.written),
            });
        }
    }
    if let PerLoop::Each(m) = &e.marker {
        if m.len() != e.written {
            return Err(invalid(format!(
                "{at}.marker has {} values but the loop has {} segments",
                m.len(),
                e.written
            )));
        }
    }
    if e.subpaths.is_empty() {
        return Err(Error::DegenerateLoop { loop_index: k });
    }
    let default_marker = i32::try_from(k + 1).unwrap_or(i32::MAX);
    for sp in &e.subpaths {
        let n = sp.segments.len();
        if n == 0 {
            return Err(Error::DegenerateLoop { loop_index: k });
        }
        // Vertex spacing at the start of each kept segment: the smallest over the written
        // vertices merged into it (those of dropped zero-length segments before it).
        let start_h: Vec<f64> = (0..n)
            .map(|i| match &e.h {
                PerLoop::Default => default_h,
                PerLoop::One(h) => *h,
                PerLoop::Each(h) => {
                    let w = sp.segments[i].index;
                    let prev = sp.segments[(i + n - 1) % n].index;
                    // Written vertices prev+1 ..= w, cyclic within first .. first + count.
                    let mut v = (prev + 1 - sp.first) % sp.count;
                    let last = w - sp.first;
                    let mut m = f64::INFINITY;
                    for _ in 0..sp.count {
                        m = m.min(h.get(sp.first + v).copied().unwrap_or(f64::INFINITY));
                        if v == last {
                            break;
                        }
                        v = (v + 1) % sp.count;
                    }
                    m
                }
            })
            .collect();
        let segments = sp
            .segments
            .iter()
            .enumerate()
            .map(|(i, g)| Segment {
                curve: g.curve,
                marker: match &e.marker {
                    PerLoop::Default => default_marker,
                    PerLoop::One(m) => *m,
                    PerLoop::Each(m) => m.get(g.index).copied().unwrap_or(default_marker),
                },
                h_start: start_h[i],
                h_end: start_h[(i + 1) % n],
            })
            .collect();
        out.push(Loop { segments });
        corners.push(sp.segments.iter().map(|g| g.start).collect());
        origin.push((k, sp.segments.iter().map(|g| g.index).collect()));
    }
    Ok(())
}

pub(crate) fn domain_from_value(v: &Value) -> Result<Domain> {
    let obj = v.as_object().ok_or_else(|| invalid("the domain must be a JSON object".into()))?;
    check_keys(obj, &["boundary", "h", "sizes", "sizeField"], "")?;
    let domain_h = obj.get("h").map(|h| spacing(h, "h")).transpose()?;
    let entries = match obj.get("boundary") {
        Some(Value::Array(a)) if !a.is_empty() => a,
        Some(Value::Array(_)) => return Err(invalid("\"boundary\" is empty".into())),
        Some(_) => return Err(invalid("\"boundary\" must be an array of loops".into())),
        None => return Err(invalid("the domain needs a \"boundary\" array".into())),
    };
    let raw = entries.iter().enumerate().map(|(k, e)| read_entry(e, k)).collect::<Result<Vec<_>>>()?;

    // The default spacing needs the bounding box of all kept segments.
    let mut bb = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
    for e in &raw {
        for g in e.subpaths.iter().flat_map(|s| &s.segments) {
            let b = g.curve.bounds();
            bb = [bb[0].min(b[0]), bb[1].min(b[1]), bb[2].max(b[2]), bb[3].max(b[3])];
        }
    }
    let default_h = match domain_h {
        Some(h) => h,
        None => {
            let d = math::hypot(bb[2] - bb[0], bb[3] - bb[1]) / 20.0;
            if d > 0.0 && d.is_finite() {
                d
            } else {
                1.0 // only reached by domains that validation rejects anyway
            }
        }
    };
    let mut loops = Vec::new();
    let mut corners = Vec::new();
    // Per domain loop: its boundary entry and the written index of each kept segment.
    let mut origin = Vec::new();
    for (k, e) in raw.iter().enumerate() {
        entry_loops(e, k, default_h, &mut loops, &mut corners, &mut origin)?;
    }

    let sizes = match obj.get("sizes") {
        None => Vec::new(),
        Some(Value::Array(a)) => a
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let at = format!("sizes[{i}]");
                let o = s
                    .as_object()
                    .ok_or_else(|| invalid(format!("{at} must be {{ \"at\": [x, y], \"h\": h }}")))?;
                check_keys(o, &["at", "h"], &format!("{at}."))?;
                let p = point(o.get("at").unwrap_or(&Value::Null), &format!("{at}.at"))?;
                let h = spacing(o.get("h").unwrap_or(&Value::Null), &format!("{at}.h"))?;
                Ok(SizePoint { at: p, h })
            })
            .collect::<Result<_>>()?,
        Some(_) => return Err(invalid("\"sizes\" must be an array".into())),
    };

    let size_field = match obj.get("sizeField") {
        None => None,
        Some(Value::Object(o)) => {
            check_keys(o, &["origin", "step", "nx", "ny", "h"], "sizeField.")?;
            let get = |k: &str| o.get(k).ok_or_else(|| invalid(format!("sizeField needs \"{k}\"")));
            let origin = point(get("origin")?, "sizeField.origin")?;
            let step = point(get("step")?, "sizeField.step")?;
            let count = |k: &str| -> Result<u32> {
                get(k)?
                    .as_u64()
                    .and_then(|n| u32::try_from(n).ok())
                    .ok_or_else(|| invalid(format!("sizeField.{k} must be a whole number")))
            };
            let (nx, ny) = (count("nx")?, count("ny")?);
            let h = match get("h")? {
                Value::Array(a) => a
                    .iter()
                    .enumerate()
                    .map(|(i, x)| number(x, &format!("sizeField.h[{i}]")))
                    .collect::<Result<Vec<_>>>()?,
                _ => return Err(invalid("sizeField.h must be an array of numbers".into())),
            };
            Some(SizeGrid { origin, step, nx, ny, h })
        }
        Some(_) => return Err(invalid("\"sizeField\" must be an object".into())),
    };

    let d = Domain { loops, sizes, size_field, corners };
    d.validate().map_err(|e| to_entry_numbering(e, &origin))?;
    Ok(d)
}

/// Renumbers a validation error from domain loops and kept segments to boundary entries and
/// segments as written.
fn to_entry_numbering(e: Error, origin: &[(usize, Vec<usize>)]) -> Error {
    let entry = |l: usize| origin.get(l).map_or(l, |o| o.0);
    let written = |l: usize, s: usize| origin.get(l).and_then(|o| o.1.get(s)).copied().unwrap_or(s);
    match e {
        Error::NonFinite { loop_index, segment } => {
            Error::NonFinite { loop_index: entry(loop_index), segment: written(loop_index, segment) }
        }
        Error::ZeroLength { loop_index, segment } => {
            Error::ZeroLength { loop_index: entry(loop_index), segment: written(loop_index, segment) }
        }
        Error::DegenerateLoop { loop_index } => Error::DegenerateLoop { loop_index: entry(loop_index) },
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_for_h_and_marker() {
        let d = Domain::from_json(
            r#"{ "boundary": ["M0 0 L3 0 L3 4 L0 4 Z", {"points": [[1,1],[2,1],[2,2]]}] }"#,
        )
        .unwrap();
        assert_eq!(d.loops.len(), 2);
        for s in &d.loops[0].segments {
            assert_eq!((s.marker, s.h_start, s.h_end), (1, 0.25, 0.25));
        }
        assert!(d.loops[1].segments.iter().all(|s| s.marker == 2));
    }

    #[test]
    fn per_vertex_spacing_and_per_segment_markers() {
        let d = Domain::from_json(
            r#"{ "h": 1, "boundary": [{ "path": "M0 0 L2 0 L2 2 L0 2 Z", "h": [0.1, 0.2, 0.3, 0.4], "marker": [5, 6, 7, 8] }] }"#,
        )
        .unwrap();
        let s = &d.loops[0].segments;
        let got: Vec<(f64, f64, i32)> = s.iter().map(|s| (s.h_start, s.h_end, s.marker)).collect();
        assert_eq!(got, vec![(0.1, 0.2, 5), (0.2, 0.3, 6), (0.3, 0.4, 7), (0.4, 0.1, 8)]);
    }

    #[test]
    fn dropped_repeats_merge_vertices_with_the_smaller_spacing() {
        // Written vertices: (0,0) (1,0) (1,0) (1,1) (0,1); the repeat of (1,0) is dropped.
        let d = Domain::from_json(
            r#"{ "boundary": [{ "points": [[0,0],[1,0],[1,0],[1,1],[0,1]], "h": [0.1, 0.5, 0.2, 0.3, 0.4], "marker": [1,2,3,4,5] }] }"#,
        )
        .unwrap();
        let s = &d.loops[0].segments;
        assert_eq!(s.len(), 4);
        assert_eq!((s[0].h_end, s[1].h_start, s[1].marker), (0.2, 0.2, 3));
        assert_eq!(s[3].h_end, 0.1);
    }

    #[test]
    fn unknown_keys_name_their_place() {
        for (text, key) in [
            (r#"{ "boundary": ["M0 0 L1 0 L0 1 Z"], "hh": 1 }"#, "hh"),
            (
                r#"{ "boundary": ["M0 0 L1 0 L0 1 Z", { "path": "M0 0 L1 0 L0 1 Z", "hh": 1 }] }"#,
                "boundary[1].hh",
            ),
            (
                r#"{ "boundary": ["M0 0 L1 0 L0 1 Z"], "sizes": [{ "at": [0, 0], "h": 1, "x": 0 }] }"#,
                "sizes[0].x",
            ),
            (r#"{ "boundary": ["M0 0 L1 0 L0 1 Z"], "sizeField": { "nx": 2, "dx": 1 } }"#, "sizeField.dx"),
        ] {
            assert_eq!(Domain::from_json(text), Err(Error::UnknownOption { key: key.into() }));
        }
    }

    #[test]
    fn wrong_shapes_are_typed_errors() {
        let tri = r#""M0 0 L1 0 L0 1 Z""#;
        let cases: Vec<(String, &str)> = vec![
            ("[1, 2]".into(), "INVALID_DOMAIN"),
            ("{ }".into(), "INVALID_DOMAIN"),
            (r#"{ "boundary": [] }"#.into(), "INVALID_DOMAIN"),
            (r#"{ "boundary": [3] }"#.into(), "INVALID_DOMAIN"),
            (format!(r#"{{ "boundary": [{tri}], "h": -1 }}"#), "BAD_SPACING"),
            (format!(r#"{{ "boundary": [{tri}], "h": "x" }}"#), "BAD_SPACING"),
            (r#"{ "boundary": [{ "path": "M0 0 L1 0 L0 1 Z", "h": [1, 2] }] }"#.into(), "BAD_SPACING"),
            (
                r#"{ "boundary": [{ "path": "M0 0 L1 0 L0 1 Z", "marker": [1, 2] }] }"#.into(),
                "INVALID_DOMAIN",
            ),
            (r#"{ "boundary": [{ "path": "M0 0 L1 0 L0 1 Z", "marker": 1.5 }] }"#.into(), "INVALID_DOMAIN"),
            (r#"{ "boundary": [{ "points": [[0, 0], [1], [0, 1]] }] }"#.into(), "INVALID_DOMAIN"),
            (r#"{ "boundary": [{ "h": 1 }] }"#.into(), "INVALID_DOMAIN"),
            (format!(r#"{{ "boundary": [{tri}], "sizes": [{{ "at": [0, 0], "h": 0 }}] }}"#), "BAD_SPACING"),
            (
                format!(
                    r#"{{ "boundary": [{tri}], "sizeField": {{ "origin": [0,0], "step": [1,1], "nx": 2, "ny": 2, "h": [1,1,1] }} }}"#
                ),
                "BAD_SPACING",
            ),
            (
                format!(
                    r#"{{ "boundary": [{tri}], "sizeField": {{ "origin": [0,0], "step": [1,1], "nx": 1, "ny": 2, "h": [1,1] }} }}"#
                ),
                "INVALID_DOMAIN",
            ),
            ("{ \"boundary\": ".into(), "INVALID_DOMAIN"),
        ];
        for (text, code) in cases {
            match Domain::from_json(&text) {
                Err(e) => assert_eq!(e.code(), code, "{text}: {e}"),
                Ok(_) => panic!("{text} was accepted"),
            }
        }
    }
}
