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

/// JSON data as the reader walks it: what `serde_json` parses natively and what the wasm binding
/// reads off a JS object, without serde in the wasm file. Numbers are `f64` (a JS number, and
/// every number serde_json parses, is read as one anyway); an object keeps its keys once each, in
/// any order ([`check_keys`] names the first unknown one in sorted order, whatever the order).
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum JsonValue {
    Null,
    Bool(bool),
    Number(f64),
    String(String),
    Array(Vec<JsonValue>),
    Object(Vec<(String, JsonValue)>),
}

/// The entries of an object.
type Map = [(String, JsonValue)];

impl JsonValue {
    fn as_f64(&self) -> Option<f64> {
        match self {
            JsonValue::Number(x) => Some(*x),
            _ => None,
        }
    }

    fn as_array(&self) -> Option<&[JsonValue]> {
        match self {
            JsonValue::Array(a) => Some(a),
            _ => None,
        }
    }

    fn as_object(&self) -> Option<&Map> {
        match self {
            JsonValue::Object(o) => Some(o),
            _ => None,
        }
    }

    /// Deeper than this, serde_json data is read as `null`: no domain value is nested half as
    /// deep, so the reader fails (or ignores the part) the same way, and the copy cannot overflow
    /// the stack on a value built in code.
    const MAX_DEPTH: usize = 64;

    /// The same data, from serde_json.
    pub(crate) fn from_serde(v: &serde_json::Value) -> JsonValue {
        Self::from_serde_at(v, 0)
    }

    fn from_serde_at(v: &serde_json::Value, depth: usize) -> JsonValue {
        use serde_json::Value;
        if depth > Self::MAX_DEPTH {
            return JsonValue::Null;
        }
        match v {
            Value::Null => JsonValue::Null,
            Value::Bool(b) => JsonValue::Bool(*b),
            Value::Number(n) => n.as_f64().map_or(JsonValue::Null, JsonValue::Number),
            Value::String(s) => JsonValue::String(s.clone()),
            Value::Array(a) => {
                JsonValue::Array(a.iter().map(|x| Self::from_serde_at(x, depth + 1)).collect())
            }
            Value::Object(o) => JsonValue::Object(
                o.iter().map(|(k, x)| (k.clone(), Self::from_serde_at(x, depth + 1))).collect(),
            ),
        }
    }
}

fn get<'v>(obj: &'v Map, key: &str) -> Option<&'v JsonValue> {
    obj.iter().find(|(k, _)| k == key).map(|(_, v)| v)
}

pub(crate) fn domain_from_json(text: &str) -> Result<Domain> {
    let v: serde_json::Value = serde_json::from_str(text).map_err(|e| Error::InvalidDomain {
        message: format!("not valid JSON (line {}, column {}): {e}", e.line(), e.column()),
    })?;
    domain_from_value(&JsonValue::from_serde(&v))
}

fn invalid(message: String) -> Error {
    Error::InvalidDomain { message }
}

/// Rejects keys outside `allowed`, naming the first unknown one in sorted order.
fn check_keys(obj: &Map, allowed: &[&str], prefix: &str) -> Result<()> {
    let unknown = obj.iter().map(|(k, _)| k.as_str()).filter(|k| !allowed.contains(k)).min();
    match unknown {
        Some(k) => Err(Error::UnknownOption { key: format!("{prefix}{k}") }),
        None => Ok(()),
    }
}

fn number(v: &JsonValue, what: &str) -> Result<f64> {
    v.as_f64().ok_or_else(|| invalid(format!("{what} must be a number")))
}

fn spacing(v: &JsonValue, what: &str) -> Result<f64> {
    match v.as_f64() {
        Some(h) if h > 0.0 && h.is_finite() => Ok(h),
        _ => Err(Error::BadSpacing { message: format!("{what} must be a positive number") }),
    }
}

fn point(v: &JsonValue, what: &str) -> Result<Point> {
    match v.as_array() {
        Some([x, y]) => match (x.as_f64(), y.as_f64()) {
            (Some(x), Some(y)) => Ok([x, y]),
            _ => Err(invalid(format!("{what} must be [x, y] with two numbers"))),
        },
        _ => Err(invalid(format!("{what} must be [x, y] with two numbers"))),
    }
}

/// A whole number (written `7`, `7.0` or `7e0`) within ±2147483647.
fn marker(v: &JsonValue, what: &str) -> Result<i32> {
    v.as_f64()
        .filter(|f| f.fract() == 0.0 && f.abs() < 1e10)
        .and_then(|f| i32::try_from(f as i64).ok())
        .ok_or_else(|| invalid(format!("{what} must be an integer within ±2147483647")))
}

/// A spacing or marker given once for the loop, or once per written vertex / segment.
enum PerLoop<T> {
    Default,
    One(T),
    Each(Vec<T>),
}

fn per_loop<T>(
    v: Option<&JsonValue>,
    what: &str,
    one: impl Fn(&JsonValue, &str) -> Result<T>,
) -> Result<PerLoop<T>> {
    match v {
        None => Ok(PerLoop::Default),
        Some(JsonValue::Array(a)) => a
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

fn read_entry(v: &JsonValue, k: usize) -> Result<RawEntry> {
    let at = format!("boundary[{k}]");
    match v {
        JsonValue::String(d) => {
            let p = parse_path(d, k)?;
            Ok(RawEntry {
                subpaths: p.subpaths,
                written: p.written,
                h: PerLoop::Default,
                marker: PerLoop::Default,
            })
        }
        JsonValue::Object(obj) => {
            check_keys(obj, &["path", "points", "h", "marker"], &format!("{at}."))?;
            let (subpaths, written) = match (get(obj, "path"), get(obj, "points")) {
                (Some(JsonValue::String(d)), None) => {
                    let p = parse_path(d, k)?;
                    (p.subpaths, p.written)
                }
                (Some(_), None) => {
                    return Err(invalid(format!("{at}.path must be a string of SVG path data")))
                }
                (None, Some(JsonValue::Array(a))) => {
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
            let h = per_loop(get(obj, "h"), &format!("{at}.h"), spacing)?;
            let marker = per_loop(get(obj, "marker"), &format!("{at}.marker"), marker)?;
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

pub(crate) fn domain_from_value(v: &JsonValue) -> Result<Domain> {
    let obj = v.as_object().ok_or_else(|| invalid("the domain must be a JSON object".into()))?;
    check_keys(obj, &["boundary", "h", "sizes", "sizeField"], "")?;
    let domain_h = get(obj, "h").map(|h| spacing(h, "h")).transpose()?;
    let entries = match get(obj, "boundary") {
        Some(JsonValue::Array(a)) if !a.is_empty() => a,
        Some(JsonValue::Array(_)) => return Err(invalid("\"boundary\" is empty".into())),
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

    let sizes = match get(obj, "sizes") {
        None => Vec::new(),
        Some(JsonValue::Array(a)) => a
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let at = format!("sizes[{i}]");
                let o = s
                    .as_object()
                    .ok_or_else(|| invalid(format!("{at} must be {{ \"at\": [x, y], \"h\": h }}")))?;
                check_keys(o, &["at", "h"], &format!("{at}."))?;
                let p = point(get(o, "at").unwrap_or(&JsonValue::Null), &format!("{at}.at"))?;
                let h = spacing(get(o, "h").unwrap_or(&JsonValue::Null), &format!("{at}.h"))?;
                Ok(SizePoint { at: p, h })
            })
            .collect::<Result<_>>()?,
        Some(_) => return Err(invalid("\"sizes\" must be an array".into())),
    };

    let size_field = match get(obj, "sizeField") {
        None => None,
        Some(JsonValue::Object(o)) => {
            check_keys(o, &["origin", "step", "nx", "ny", "h"], "sizeField.")?;
            let get = |k: &str| get(o, k).ok_or_else(|| invalid(format!("sizeField needs \"{k}\"")));
            let origin = point(get("origin")?, "sizeField.origin")?;
            let step = point(get("step")?, "sizeField.step")?;
            let count = |k: &str| -> Result<u32> {
                get(k)?
                    .as_f64()
                    .filter(|n| n.fract() == 0.0 && (0.0..=u32::MAX as f64).contains(n))
                    .map(|n| n as u32)
                    .ok_or_else(|| invalid(format!("sizeField.{k} must be a whole number")))
            };
            let (nx, ny) = (count("nx")?, count("ny")?);
            let h = match get("h")? {
                JsonValue::Array(a) => a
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
    fn keys_in_any_order_name_the_first_unknown_in_sorted_order() {
        let tri = || JsonValue::Array(vec![JsonValue::String("M0 0 L1 0 L0 1 Z".into())]);
        let obj = |keys: &[&str]| {
            JsonValue::Object(
                keys.iter()
                    .map(|&k| (k.to_string(), if k == "boundary" { tri() } else { JsonValue::Number(1.0) }))
                    .collect(),
            )
        };
        for keys in [["zz", "boundary", "hh"], ["hh", "zz", "boundary"], ["boundary", "zz", "hh"]] {
            assert_eq!(domain_from_value(&obj(&keys)), Err(Error::UnknownOption { key: "hh".into() }));
        }
        assert!(domain_from_value(&obj(&["h", "boundary"])).is_ok());
    }

    #[test]
    fn size_field_counts_are_whole_numbers_however_written() {
        let field = |nx: &str| {
            format!(
                r#"{{ "boundary": ["M0 0 L1 0 L0 1 Z"], "sizeField": {{ "origin": [0, 0], "step": [1, 1], "nx": {nx}, "ny": 2, "h": [1, 1, 1, 1] }} }}"#
            )
        };
        let a = Domain::from_json(&field("2")).unwrap();
        assert_eq!(Domain::from_json(&field("2.0")).unwrap(), a);
        assert_eq!(Domain::from_json(&field("2e0")).unwrap(), a);
        for bad in ["2.5", "-2", "4294967296", "\"2\""] {
            assert_eq!(Domain::from_json(&field(bad)).unwrap_err().code(), "INVALID_DOMAIN", "{bad}");
        }
    }

    #[test]
    fn deep_serde_values_are_cut_off_not_walked() {
        let mut deep = serde_json::json!(1);
        for _ in 0..500 {
            deep = serde_json::json!([deep]);
        }
        let v = serde_json::json!({ "boundary": ["M0 0 L1 0 L0 1 Z"], "zz": deep });
        assert_eq!(Domain::from_value(&v), Err(Error::UnknownOption { key: "zz".into() }));
        let v = serde_json::json!({ "boundary": [deep] });
        assert_eq!(Domain::from_value(&v).unwrap_err().code(), "INVALID_DOMAIN");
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
