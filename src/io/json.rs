//! The mesh JSON: the [`Mesh`] arrays under camelCase keys, `-1` for [`NONE`] neighbours, plus
//! the per-element quality and the [`QualityStats`]:
//!
//! ```text
//! { "coords": [x0, y0, …], "elements": […], "order": 1|2, "neighbors": [… -1 …],
//!   "nodeMarkers": […], "boundaryEdges": […], "boundaryMarkers": […],
//!   "quality": […], "stats": { "elements", "nodes", "qMin", "qMean", "minAngle", "maxAngle",
//!   "histogram", "angleHistogram", "worst" } }
//! ```
//!
//! Written by [`Json`], the few lines of JSON text p2mesh needs, byte for byte as `serde_json`
//! writes the same data (compact; floats by zmij, serde_json's own formatter; a test compares the
//! two): the wasm file then carries no serde serializer, and the JS binding builds its plain
//! objects (stats, report, trace steps) with the same writer and `JSON.parse`.

use crate::error::Result;
use crate::mesh::{Mesh, NONE};
use crate::quality::{element_quality, quality_stats, QualityStats};
use std::fmt::Write as _;

/// JSON text built value by value; commas are placed from the text already written. The
/// methods stay out of line: the JS binding calls them from ~150 places, each call a few bytes.
pub(crate) struct Json {
    out: String,
}

impl Json {
    pub(crate) fn new() -> Json {
        Json { out: String::new() }
    }

    pub(crate) fn into_string(self) -> String {
        self.out
    }

    /// A comma unless a value is the first of its object or array, or follows its key.
    fn comma(&mut self) {
        if !matches!(self.out.as_bytes().last(), None | Some(b'{' | b'[' | b':')) {
            self.out.push(',');
        }
    }

    /// `"key":` (keys are p2mesh's own names: no character needs escaping).
    #[inline(never)]
    pub(crate) fn key(&mut self, key: &str) -> &mut Json {
        self.comma();
        self.out.push('"');
        self.out.push_str(key);
        self.out.push_str("\":");
        self
    }

    #[inline(never)]
    pub(crate) fn begin_object(&mut self) -> &mut Json {
        self.comma();
        self.out.push('{');
        self
    }

    pub(crate) fn end_object(&mut self) -> &mut Json {
        self.out.push('}');
        self
    }

    #[inline(never)]
    pub(crate) fn begin_array(&mut self) -> &mut Json {
        self.comma();
        self.out.push('[');
        self
    }

    pub(crate) fn end_array(&mut self) -> &mut Json {
        self.out.push(']');
        self
    }

    /// A float as serde_json writes it: zmij's shortest digits, `null` when not finite.
    #[inline(never)]
    pub(crate) fn f64(&mut self, x: f64) -> &mut Json {
        self.comma();
        if x.is_finite() {
            self.out.push_str(zmij::Buffer::new().format_finite(x));
        } else {
            self.out.push_str("null");
        }
        self
    }

    #[inline(never)]
    pub(crate) fn int(&mut self, x: i64) -> &mut Json {
        self.comma();
        let _ = write!(self.out, "{x}");
        self
    }

    #[inline(never)]
    pub(crate) fn uint(&mut self, x: u64) -> &mut Json {
        self.comma();
        let _ = write!(self.out, "{x}");
        self
    }

    #[inline(never)]
    #[cfg_attr(not(target_arch = "wasm32"), allow(dead_code))] // the JS binding's
    pub(crate) fn bool(&mut self, b: bool) -> &mut Json {
        self.comma();
        self.out.push_str(if b { "true" } else { "false" });
        self
    }

    #[inline(never)]
    #[cfg_attr(not(target_arch = "wasm32"), allow(dead_code))] // the JS binding's
    pub(crate) fn null(&mut self) -> &mut Json {
        self.comma();
        self.out.push_str("null");
        self
    }

    /// A string, with `"`, `\` and control characters escaped.
    #[inline(never)]
    #[cfg_attr(not(target_arch = "wasm32"), allow(dead_code))] // the JS binding's
    pub(crate) fn str(&mut self, s: &str) -> &mut Json {
        self.comma();
        self.out.push('"');
        for c in s.chars() {
            match c {
                '"' => self.out.push_str("\\\""),
                '\\' => self.out.push_str("\\\\"),
                c if (c as u32) < 0x20 => {
                    let _ = write!(self.out, "\\u{:04x}", c as u32);
                }
                c => self.out.push(c),
            }
        }
        self.out.push('"');
        self
    }

    pub(crate) fn f64s(&mut self, xs: &[f64]) -> &mut Json {
        self.begin_array();
        xs.iter().for_each(|&x| {
            self.f64(x);
        });
        self.end_array()
    }

    pub(crate) fn u32s(&mut self, xs: &[u32]) -> &mut Json {
        self.begin_array();
        xs.iter().for_each(|&x| {
            self.uint(x.into());
        });
        self.end_array()
    }

    pub(crate) fn i32s(&mut self, xs: &[i32]) -> &mut Json {
        self.begin_array();
        xs.iter().for_each(|&x| {
            self.int(x.into());
        });
        self.end_array()
    }
}

/// Writes the fields of `s` (without braces) in their declaration order.
pub(crate) fn stats_fields(j: &mut Json, s: &QualityStats) {
    j.key("elements").uint(s.elements.into());
    j.key("nodes").uint(s.nodes.into());
    j.key("qMin").f64(s.q_min);
    j.key("qMean").f64(s.q_mean);
    j.key("minAngle").f64(s.min_angle);
    j.key("maxAngle").f64(s.max_angle);
    j.key("histogram").u32s(&s.histogram);
    j.key("angleHistogram").u32s(&s.angle_histogram);
    j.key("worst").u32s(&s.worst);
}

/// The mesh JSON of `mesh` (arrays already checked by the caller).
pub(super) fn write_json(mesh: &Mesh) -> Result<String> {
    let mut j = Json::new();
    // About 20 bytes per coordinate and per quality value, 8 per id.
    j.out.reserve(
        20 * (mesh.coords.len() + mesh.element_count()) + 8 * (mesh.elements.len() + mesh.neighbors.len()),
    );
    j.begin_object();
    j.key("coords").f64s(&mesh.coords);
    j.key("elements").u32s(&mesh.elements);
    j.key("order").uint(mesh.order.into());
    j.key("neighbors").begin_array();
    for &e in &mesh.neighbors {
        j.int(if e == NONE { -1 } else { e.into() });
    }
    j.end_array();
    j.key("nodeMarkers").i32s(&mesh.node_markers);
    j.key("boundaryEdges").u32s(&mesh.boundary_edges);
    j.key("boundaryMarkers").i32s(&mesh.boundary_markers);
    j.key("quality").f64s(&element_quality(mesh));
    j.key("stats").begin_object();
    stats_fields(&mut j, &quality_stats(mesh));
    j.end_object().end_object();
    Ok(j.into_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Serialize;

    /// The mesh JSON as serde_json wrote it before [`Json`]: the reference for the bytes.
    #[derive(Serialize)]
    #[serde(rename_all = "camelCase")]
    struct MeshJson<'a> {
        coords: &'a [f64],
        elements: &'a [u32],
        order: u8,
        neighbors: Vec<i64>,
        node_markers: &'a [i32],
        boundary_edges: &'a [u32],
        boundary_markers: &'a [i32],
        quality: Vec<f64>,
        stats: QualityStats,
    }

    fn by_serde_json(mesh: &Mesh) -> String {
        serde_json::to_string(&MeshJson {
            coords: &mesh.coords,
            elements: &mesh.elements,
            order: mesh.order,
            neighbors: mesh.neighbors.iter().map(|&e| if e == NONE { -1 } else { e as i64 }).collect(),
            node_markers: &mesh.node_markers,
            boundary_edges: &mesh.boundary_edges,
            boundary_markers: &mesh.boundary_markers,
            quality: element_quality(mesh),
            stats: quality_stats(mesh),
        })
        .unwrap()
    }

    #[test]
    fn mesh_json_is_serde_jsons_byte_for_byte() {
        let domain = crate::Domain::from_json(
            r#"{ "boundary": ["M0 0 H4 V4 H0 Z", { "path": "M3 2 A1 1 0 1 0 1 2 A1 1 0 1 0 3 2 Z", "marker": 7 }],
                 "h": 0.37 }"#,
        )
        .unwrap();
        for order in [1, 2] {
            let mut mesh = crate::mesh(&domain, &crate::Options::default().with_order(order)).unwrap();
            assert_eq!(write_json(&mesh).unwrap(), by_serde_json(&mesh), "order {order}");
            // Coordinates of every magnitude (exponent forms, negative zero, subnormals), and a
            // non-finite quality value written as null.
            let xs = [0.0, -0.0, 1e-7, 1.5e16, 1e300, -2.5e-310, 5e-324, 123456.789, f64::MAX];
            for (c, x) in mesh.coords.iter_mut().zip(xs.iter().cycle()) {
                *c *= x;
            }
            assert_eq!(write_json(&mesh).unwrap(), by_serde_json(&mesh), "order {order}, scaled");
        }
        let empty = Mesh { order: 1, ..Mesh::default() };
        assert_eq!(write_json(&empty).unwrap(), by_serde_json(&empty));
    }

    #[test]
    fn strings_and_nesting() {
        let mut j = Json::new();
        j.begin_object().key("a").str("q\"b\\\n\u{1}é").key("b").begin_array().null().bool(true).bool(false);
        j.begin_object()
            .end_object()
            .begin_array()
            .end_array()
            .end_array()
            .key("c")
            .f64(f64::NAN)
            .end_object();
        let text = j.into_string();
        assert_eq!(text, r#"{"a":"q\"b\\\u000a\u0001é","b":[null,true,false,{},[]],"c":null}"#);
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["a"], "q\"b\\\n\u{1}é");
    }
}
