//! The JavaScript binding: one thin layer of wasm-bindgen wrappers over the core, and the only
//! place in the crate with `#[wasm_bindgen]`.
//!
//! Conventions on the JS side, stated once:
//! - names are camelCase; every typed array a getter returns is a fresh copy (safe across memory
//!   growth and after [`JsMesh::free`]);
//! - ids are zero-based; `neighbors` is an `Int32Array` with `-1` on the boundary (the core's
//!   `NONE` = `u32::MAX` seen as signed);
//! - every failure throws a JS `Error` whose `code` is [`Error::code`] and whose `message` is the
//!   core's `Display` sentence; extra fields (`loopIndex`, `segment`, `offset`, `at`, `key`,
//!   `option`, `line`) say where, when the error knows it. Nothing here panics on user input, so
//!   the module keeps working after any error.
//! - option objects are checked key by key: a misspelt key is an `UNKNOWN_OPTION` error, never
//!   silently ignored.

use crate::io::json::Json;
#[cfg(feature = "render")]
use js_sys::Uint8ClampedArray;
use js_sys::{Array, Float64Array, Function, Int32Array, Object, Reflect, Uint32Array};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use std::cell::OnceCell;

use crate::domain::JsonValue;
#[cfg(feature = "render")]
use crate::RenderStyle;
use crate::{Domain, Error, Format, Mesh, Method, Options, Renumbering};

#[path = "wasm_delaunay.rs"]
mod wasm_delaunay;

/// Routes a Rust panic (always a bug: the core never panics on input) to `console.error`
/// before the instance traps, so that it can be reported. Installed by the first call in.
fn panic_hook() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            web_sys::console::error_1(&format!("p2mesh panicked (please report): {info}").into());
        }));
    });
}

/// The crate version, e.g. `"0.1.0"`.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

// ---------------------------------------------------------------------------------------------
// Errors

/// Turns a core error into a JS `Error` carrying `code` and the fields that say where.
pub fn js_error(e: &Error) -> JsValue {
    let err = js_sys::Error::new(&e.to_string());
    let set = |k: &str, v: JsValue| {
        let _ = Reflect::set(&err, &JsValue::from_str(k), &v);
    };
    set("code", e.code().into());
    let point = |p: [f64; 2]| -> JsValue { Array::of2(&p[0].into(), &p[1].into()).into() };
    match e {
        Error::InvalidPath { loop_index, offset, .. } => {
            set("loopIndex", (*loop_index as f64).into());
            set("offset", (*offset as f64).into());
        }
        Error::UnknownOption { key } => set("key", key.into()),
        Error::BadOption { name, .. } => set("option", name.into()),
        Error::NonFinite { loop_index, segment } | Error::ZeroLength { loop_index, segment } => {
            set("loopIndex", (*loop_index as f64).into());
            set("segment", (*segment as f64).into());
        }
        Error::DegenerateLoop { loop_index } => set("loopIndex", (*loop_index as f64).into()),
        Error::SelfIntersection { loop_a, loop_b, at } => {
            set("loops", Array::of2(&(*loop_a as f64).into(), &(*loop_b as f64).into()).into());
            set("at", point(*at));
        }
        Error::InvalidMesh { line, .. } => set("line", (*line as f64).into()),
        Error::PrecisionLoss { at } => set("at", point(*at)),
        Error::WorkBudget { used, limit } => {
            set("used", (*used as f64).into());
            set("limit", (*limit as f64).into());
        }
        _ => {}
    }
    err.into()
}

/// Out of line: the binding builds this error in ~40 places.
#[inline(never)]
fn bad_option(name: &str, message: &str) -> Error {
    Error::BadOption { name: name.into(), message: message.into() }
}

// ---------------------------------------------------------------------------------------------
// JS values → JSON data (for the domain)

/// Deepest nesting accepted in a domain object (also stops cyclic objects).
const MAX_DEPTH: usize = 32;

/// Converts a JS value into JSON data. Unlike `serde-wasm-bindgen` this stops cycles and deep
/// nesting, names the place of a non-finite number, and accepts typed arrays as number lists.
fn js_to_json(v: &JsValue, path: &mut Vec<String>) -> Result<JsonValue, Error> {
    let here = |path: &[String]| if path.is_empty() { "the domain".to_string() } else { path.join("") };
    if path.len() > MAX_DEPTH {
        return Err(Error::InvalidDomain { message: format!("{} is nested too deeply", here(path)) });
    }
    if v.is_null() || v.is_undefined() {
        return Ok(JsonValue::Null);
    }
    if let Some(b) = v.as_bool() {
        return Ok(JsonValue::Bool(b));
    }
    if let Some(x) = v.as_f64() {
        return number(x, path);
    }
    if let Some(s) = v.as_string() {
        return Ok(JsonValue::String(s));
    }
    if Array::is_array(v) {
        let a: &Array = v.unchecked_ref();
        let mut out = Vec::new();
        for (i, item) in a.iter().enumerate() {
            path.push(format!("[{i}]"));
            out.push(js_to_json(&item, path)?);
            path.pop();
        }
        return Ok(JsonValue::Array(out));
    }
    if js_sys::ArrayBuffer::is_view(v) && !v.is_instance_of::<js_sys::DataView>() {
        // Any typed array: read it as numbers through a Float64Array copy.
        let xs = Float64Array::from(v.clone()).to_vec();
        let mut out = Vec::with_capacity(xs.len());
        for (i, x) in xs.into_iter().enumerate() {
            path.push(format!("[{i}]"));
            out.push(number(x, path)?);
            path.pop();
        }
        return Ok(JsonValue::Array(out));
    }
    if v.is_object() && !v.is_function() {
        let mut map = Vec::new();
        for entry in Object::entries(v.unchecked_ref()).iter() {
            let pair: Array = entry.unchecked_into();
            let key = pair.get(0).as_string().unwrap_or_default();
            path.push(if path.is_empty() { key.clone() } else { format!(".{key}") });
            let value = js_to_json(&pair.get(1), path)?;
            path.pop();
            map.push((key, value));
        }
        return Ok(JsonValue::Object(map));
    }
    Err(Error::InvalidDomain {
        message: format!(
            "{} is a {}, not JSON data",
            here(path),
            v.js_typeof().as_string().unwrap_or_default()
        ),
    })
}

fn number(x: f64, path: &[String]) -> Result<JsonValue, Error> {
    match x.is_finite() {
        true => Ok(JsonValue::Number(x)),
        false => {
            let at = path.join("");
            let message = format!("{at} is {}, not a finite number", crate::float_text::Plain(x));
            // Spacings have their own code; other numbers are coordinates or markers. (Bytes, not
            // `str::contains`: that links core's char-boundary panic and its Unicode tables.)
            if path.last().is_some_and(|k| k == ".h" || k == "h")
                || at.as_bytes().windows(3).any(|w| w == b".h[")
                || at.starts_with("h[")
            {
                Err(Error::BadSpacing { message })
            } else {
                Err(Error::InvalidDomain { message })
            }
        }
    }
}

/// Reads the domain argument: a plain object (or typed arrays inside it) or its JSON text.
///
/// The text is parsed by the JS engine's `JSON.parse` (correctly rounded numbers, as
/// `serde_json`'s `float_roundtrip` parser natively, so the domain is the same), which keeps a
/// second JSON text parser out of the wasm file. Every error of the text is `INVALID_DOMAIN`, as
/// natively: a syntax error, or a number too large for an `f64` (`Infinity` after parsing).
fn read_domain(domain: &JsValue) -> Result<Domain, Error> {
    let Some(text) = domain.as_string() else {
        return crate::domain::from_json_value(&js_to_json(domain, &mut Vec::new())?);
    };
    let not_json = |message: String| Error::InvalidDomain { message: format!("not valid JSON: {message}") };
    let parsed = js_sys::JSON::parse(&text).map_err(|e| {
        not_json(
            e.dyn_ref::<js_sys::Error>()
                .map_or_else(|| "syntax error".to_string(), |e| String::from(e.message())),
        )
    })?;
    let value = js_to_json(&parsed, &mut Vec::new()).map_err(|e| match e {
        Error::BadSpacing { message } | Error::InvalidDomain { message } => not_json(message),
        e => e,
    })?;
    crate::domain::from_json_value(&value)
}

// ---------------------------------------------------------------------------------------------
// Options

/// The option keys [`mesh`] accepts, in the order the docs list them.
const OPTION_KEYS: [&str; 9] =
    ["minAngle", "maxArea", "alpha", "smooth", "smoothBoundary", "maxNodes", "maxWork", "order", "renumber"];

/// Iterates the own enumerable string keys of a plain options object; `undefined`/`null` is `{}`.
fn option_entries(v: &JsValue, what: &str) -> Result<Vec<(String, JsValue)>, Error> {
    if v.is_undefined() || v.is_null() {
        return Ok(Vec::new());
    }
    if !v.is_object() || Array::is_array(v) || v.is_function() {
        return Err(bad_option(what, "must be an object"));
    }
    Ok(Object::entries(v.unchecked_ref())
        .iter()
        .map(|entry| {
            let pair: Array = entry.unchecked_into();
            (pair.get(0).as_string().unwrap_or_default(), pair.get(1))
        })
        .collect())
}

fn get_f64(name: &str, v: &JsValue) -> Result<f64, Error> {
    v.as_f64().ok_or_else(|| bad_option(name, "must be a number"))
}

/// A whole number in `lo..=hi`.
fn get_int(name: &str, v: &JsValue, lo: u32, hi: u32) -> Result<u32, Error> {
    let x = get_f64(name, v)?;
    if x.fract() != 0.0 || x < lo as f64 || x > hi as f64 {
        return Err(bad_option(name, &format!("must be a whole number from {lo} to {hi}")));
    }
    Ok(x as u32)
}

/// A whole number from 0 to 2^53 (the largest a JS number holds exactly).
fn get_whole(name: &str, v: &JsValue) -> Result<u64, Error> {
    let x = get_f64(name, v)?;
    if x.fract() != 0.0 || !(0.0..=9_007_199_254_740_992.0).contains(&x) {
        return Err(bad_option(name, "must be a whole number from 0 to 2^53"));
    }
    Ok(x as u64)
}

fn get_bool(name: &str, v: &JsValue) -> Result<bool, Error> {
    v.as_bool().ok_or_else(|| bad_option(name, "must be true or false"))
}

use crate::options::{WASM_DEFAULT_MAX_NODES, WASM_DEFAULT_MAX_NODES_ORDER2};

fn read_options(v: &JsValue) -> Result<Options, Error> {
    let mut o = Options { max_nodes: WASM_DEFAULT_MAX_NODES, ..Options::default() };
    let mut cap_given = false;
    for (key, value) in option_entries(v, "options")? {
        if value.is_undefined() {
            if OPTION_KEYS.contains(&key.as_str()) {
                continue; // `{ maxArea: undefined }` means the default
            }
            return Err(Error::UnknownOption { key });
        }
        match key.as_str() {
            "minAngle" => o.min_angle = get_f64(&key, &value)?,
            "maxArea" => o.max_area = if value.is_null() { None } else { Some(get_f64(&key, &value)?) },
            "alpha" => o.alpha = get_f64(&key, &value)?,
            "smooth" => o.smooth = get_int(&key, &value, 0, 1000)?,
            "smoothBoundary" => o.smooth_boundary = get_bool(&key, &value)?,
            "maxNodes" => {
                o.max_nodes = get_int(&key, &value, 3, u32::MAX)?;
                cap_given = true;
            }
            "maxWork" => o.max_work = get_whole(&key, &value)?,
            "order" => o.order = get_int(&key, &value, 1, 2)? as u8,
            "renumber" => {
                o.renumber = if value.is_null() { Method::None } else { read_method("renumber", &value)? }
            }
            _ => return Err(Error::UnknownOption { key }),
        }
    }
    if !cap_given && o.order == 2 {
        o.max_nodes = WASM_DEFAULT_MAX_NODES_ORDER2;
    }
    o.check()?;
    Ok(o)
}

fn read_method(name: &str, v: &JsValue) -> Result<Method, Error> {
    let bad = || bad_option(name, "must be one of \"paper\", \"rcm\", \"sloan\", \"best\", \"none\"");
    v.as_string().ok_or_else(bad)?.parse::<Method>().map_err(|_| bad())
}

// ---------------------------------------------------------------------------------------------
// The mesh

/// A triangle mesh of 3-node or 6-node elements (see the package README for the layout).
/// Release its memory with `free()`, or let the garbage collector do it.
#[wasm_bindgen(js_name = Mesh)]
pub struct JsMesh {
    mesh: Mesh,
    /// What the renumbering that produced this mesh measured (None: not renumbered).
    renumbering: Option<Renumbering>,
    /// Metrics of the current numbering, computed on first use by `stats`.
    current: OnceCell<Option<Renumbering>>,
}

impl From<Mesh> for JsMesh {
    fn from(mesh: Mesh) -> Self {
        JsMesh { mesh, renumbering: None, current: OnceCell::new() }
    }
}

impl JsMesh {
    /// The core mesh inside.
    pub fn inner(&self) -> &Mesh {
        &self.mesh
    }

    /// The core mesh, taken out.
    pub fn into_inner(self) -> Mesh {
        self.mesh
    }

    /// The `stats` object as JSON text, keys in sorted order (as the `serde_json::Value` it was
    /// built as before gave them).
    fn stats_json(&self) -> String {
        let q = crate::quality_stats(&self.mesh);
        let current = match &self.renumbering {
            Some(r) => Some(r.after),
            None => self
                .current
                .get_or_init(|| crate::renumber(&self.mesh, Method::None).ok().map(|(_, r)| r))
                .as_ref()
                .map(|r| r.after),
        };
        let mut j = Json::new();
        j.begin_object();
        j.key("angleHistogram").u32s(&q.angle_histogram);
        if let Some(m) = &current {
            j.key("averageProfile").f64(m.average_profile);
        }
        j.key("boundaryEdges").uint(self.mesh.boundary_markers.len() as u64);
        j.key("elements").uint(q.elements.into());
        if let Some(m) = &current {
            j.key("envelope").uint(m.envelope);
            j.key("halfBandwidth").uint(m.half_bandwidth);
        }
        j.key("histogram").u32s(&q.histogram);
        j.key("maxAngle").f64(q.max_angle);
        if let Some(m) = &current {
            j.key("maxWavefront").uint(m.max_wavefront);
        }
        j.key("minAngle").f64(q.min_angle);
        j.key("nodes").uint(q.nodes.into());
        j.key("order").uint(self.mesh.order.into());
        j.key("qMean").f64(q.q_mean);
        j.key("qMin").f64(q.q_min);
        j.key("renumbering");
        match &self.renumbering {
            Some(r) => {
                j.begin_object();
                metrics_json(j.key("after"), &r.after);
                metrics_json(j.key("before"), &r.before);
                j.key("maxFront").uint(r.max_front);
                j.key("method").str(r.method.as_str());
                j.key("rmsFront").f64(r.rms_front);
                j.end_object();
            }
            None => {
                j.null();
            }
        }
        if let Some(m) = &current {
            j.key("rmsWavefront").f64(m.rms_wavefront);
            j.key("totalProfile").uint(m.total_profile);
        }
        j.key("worst").u32s(&q.worst);
        j.end_object();
        j.into_string()
    }

    fn export(&self, format: Format) -> Result<String, JsValue> {
        crate::write(&self.mesh, format).map_err(|e| js_error(&e))
    }
}

/// Profile metrics as a JSON object, keys sorted.
fn metrics_json(j: &mut Json, m: &crate::Metrics) {
    j.begin_object();
    j.key("averageProfile").f64(m.average_profile);
    j.key("envelope").uint(m.envelope);
    j.key("halfBandwidth").uint(m.half_bandwidth);
    j.key("maxWavefront").uint(m.max_wavefront);
    j.key("rmsWavefront").f64(m.rms_wavefront);
    j.key("totalProfile").uint(m.total_profile);
    j.end_object();
}

#[wasm_bindgen(js_class = Mesh)]
impl JsMesh {
    /// 1 for 3-node elements, 2 for 6-node elements.
    #[wasm_bindgen(getter)]
    pub fn order(&self) -> u8 {
        self.mesh.order
    }

    /// Number of nodes (corner and mid-side).
    #[wasm_bindgen(getter, js_name = nodeCount)]
    pub fn node_count(&self) -> u32 {
        self.mesh.node_count() as u32
    }

    /// Number of elements.
    #[wasm_bindgen(getter, js_name = elementCount)]
    pub fn element_count(&self) -> u32 {
        self.mesh.element_count() as u32
    }

    /// Nodes per element: 3 or 6.
    #[wasm_bindgen(getter, js_name = nodesPerElement)]
    pub fn nodes_per_element(&self) -> u32 {
        self.mesh.nodes_per_element() as u32
    }

    /// Node coordinates `x0, y0, x1, y1, …` (y up). A copy.
    #[wasm_bindgen(getter)]
    pub fn coords(&self) -> Float64Array {
        Float64Array::from(&self.mesh.coords[..])
    }

    /// Node ids, 3 or 6 per element, corners counter-clockwise, 6-node order
    /// `[v0, v1, v2, m01, m12, m20]`. A copy.
    #[wasm_bindgen(getter)]
    pub fn elements(&self) -> Uint32Array {
        Uint32Array::from(&self.mesh.elements[..])
    }

    /// Element across each side, 3 per element; side `i` joins corners `i` and `i + 1`;
    /// `-1` on the boundary. A copy.
    #[wasm_bindgen(getter)]
    pub fn neighbors(&self) -> Int32Array {
        let signed: Vec<i32> = self.mesh.neighbors.iter().map(|&n| n as i32).collect();
        Int32Array::from(&signed[..])
    }

    /// Per node: 0 inside, else the marker of the boundary segment it lies on. A copy.
    #[wasm_bindgen(getter, js_name = nodeMarkers)]
    pub fn node_markers(&self) -> Int32Array {
        Int32Array::from(&self.mesh.node_markers[..])
    }

    /// Boundary edges, `order + 1` ids each (`[a, b]` or `[a, b, mid]`), domain on the left.
    /// A copy.
    #[wasm_bindgen(getter, js_name = boundaryEdges)]
    pub fn boundary_edges(&self) -> Uint32Array {
        Uint32Array::from(&self.mesh.boundary_edges[..])
    }

    /// Per boundary edge, the marker of its segment. A copy.
    #[wasm_bindgen(getter, js_name = boundaryMarkers)]
    pub fn boundary_markers(&self) -> Int32Array {
        Int32Array::from(&self.mesh.boundary_markers[..])
    }

    /// Quality `Q = (4/√3)·A/L²` per element (the paper's eq. 5; 1 for equilateral). A copy.
    #[wasm_bindgen(getter)]
    pub fn quality(&self) -> Float64Array {
        Float64Array::from(&crate::element_quality(&self.mesh)[..])
    }

    /// Summary figures as a plain object: counts, `qMin`, `qMean`, `minAngle`, `maxAngle`,
    /// histograms of Q and of angles, the worst elements, the profile metrics of the current
    /// numbering (`halfBandwidth`, `envelope`, `totalProfile`, `averageProfile`, `maxWavefront`,
    /// `rmsWavefront`) and, for a renumbered mesh, `renumbering` with the metrics before and after.
    #[wasm_bindgen(getter, unchecked_return_type = "MeshStats")]
    pub fn stats(&self) -> JsValue {
        to_js(&self.stats_json())
    }

    /// What the generator did, as a plain object (node counts per stage, whether refinement
    /// completed, the centroids of unresolved elements, smoothing figures).
    #[wasm_bindgen(getter, unchecked_return_type = "MeshReport")]
    pub fn report(&self) -> JsValue {
        to_js(&report_json(&self.mesh))
    }

    /// Gmsh MSH text: version `"4.1"` (default) or `"2.2"`, ASCII, physical groups from the
    /// markers.
    #[wasm_bindgen(js_name = toMsh)]
    pub fn to_msh(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "\"4.1\" | \"2.2\"")] version: JsValue,
    ) -> Result<String, JsValue> {
        let format = match version.as_string().as_deref() {
            _ if version.is_undefined() || version.is_null() => Format::Msh41,
            Some("4.1") | Some("4") => Format::Msh41,
            Some("2.2") | Some("2") => Format::Msh22,
            _ => return Err(js_error(&bad_option("version", "must be \"4.1\" or \"2.2\""))),
        };
        self.export(format)
    }

    /// VTK legacy unstructured grid text (linear or quadratic triangles, Q as cell data).
    #[wasm_bindgen(js_name = toVtk)]
    pub fn to_vtk(&self) -> Result<String, JsValue> {
        self.export(Format::Vtk)
    }

    /// VTK XML unstructured grid (`.vtu`) text.
    #[wasm_bindgen(js_name = toVtu)]
    pub fn to_vtu(&self) -> Result<String, JsValue> {
        self.export(Format::Vtu)
    }

    /// An SVG picture of the mesh (6-node sides drawn as curves).
    #[wasm_bindgen(js_name = toSvg)]
    pub fn to_svg(&self) -> Result<String, JsValue> {
        self.export(Format::Svg)
    }

    /// The mesh JSON export as a plain object (`coords`, `elements`, `order`, `neighbors`,
    /// `nodeMarkers`, `boundaryEdges`, `quality`, `stats`), so `JSON.stringify(mesh)` writes it.
    #[wasm_bindgen(js_name = toJSON)]
    pub fn to_json(&self) -> Result<JsValue, JsValue> {
        let text = self.export(Format::Json)?;
        js_sys::JSON::parse(&text)
    }

    /// Triangle's files as `{ node, ele, poly }` texts (6-node elements in its `-o2` order).
    #[wasm_bindgen(js_name = toTriangle, unchecked_return_type = "{ node: string; ele: string; poly: string }")]
    pub fn to_triangle(&self) -> Result<JsValue, JsValue> {
        let (node, ele, poly) = crate::write_triangle(&self.mesh).map_err(|e| js_error(&e))?;
        let o = Object::new();
        for (k, v) in [("ele", ele), ("node", node), ("poly", poly)] {
            let _ = Reflect::set(&o, &k.into(), &v.into());
        }
        Ok(o.into())
    }

    /// Saint-Venant torsion on this mesh (−Δφ = 2, φ = 0 on the boundary):
    /// `{ j, phi, maxStress, profileStorage }` with `J = 2∫φ` and `phi` per node.
    #[wasm_bindgen(
        unchecked_return_type = "{ j: number; phi: Float64Array; maxStress: number; profileStorage: number }"
    )]
    pub fn torsion(&self) -> Result<JsValue, JsValue> {
        let t = crate::solver::torsion(&self.mesh).map_err(|e| js_error(&e))?;
        let o = Object::new();
        let set = |k: &str, v: JsValue| {
            let _ = Reflect::set(&o, &k.into(), &v);
        };
        set("j", t.j.into());
        set("phi", Float64Array::from(&t.phi[..]).into());
        set("maxStress", t.max_stress.into());
        set("profileStorage", (t.profile_storage as f64).into());
        Ok(o.into())
    }

    /// Checks every structural invariant of the mesh; throws an `INTERNAL` error on the first
    /// violation.
    pub fn validate(&self) -> Result<(), JsValue> {
        self.mesh.validate().map_err(|e| js_error(&e))
    }
}

/// The renderer's methods (cargo feature `render`, on by default): without it the package
/// has no `Mesh.render` / `Mesh.sparsity` and no tiny-skia, and the demo page says so.
#[cfg(feature = "render")]
#[wasm_bindgen(js_class = Mesh)]
impl JsMesh {
    /// RGBA pixels (`width × height × 4`, rows from the top, unpremultiplied) of the mesh drawn
    /// by tiny-skia, a JS-owned copy ready for `new ImageData(pixels, width)`.
    /// `style` keys (all optional): `background`, `edgeColor`, `edgeWidth`, `fill` (`"none"`,
    /// `"solid"`, `"quality"`, `"marker"`), `fillColor`, `boundary`, `boundaryWidth`,
    /// `markerColors`, `nodes`, `nodeRadius`, `nodeColor`, `curved`, `center`, `zoom`,
    /// `padding`, `pixelRatio`; colours as `"#rrggbb"` strings.
    pub fn render(
        &self,
        width: f64,
        height: f64,
        #[wasm_bindgen(unchecked_optional_param_type = "RenderStyle")] style: JsValue,
    ) -> Result<Uint8ClampedArray, JsValue> {
        (|| {
            let w = pixels("width", width)?;
            let h = pixels("height", height)?;
            let style = read_style(&style)?;
            crate::render_rgba(&self.mesh, w, h, &style)
        })()
        .map(|rgba| Uint8ClampedArray::from(&rgba[..]))
        .map_err(|e| js_error(&e))
    }

    /// The non-zero pattern of the stiffness matrix as a `size × size` RGBA image (row 0 at the
    /// top): compare it before and after `renumber()`.
    pub fn sparsity(&self, size: f64) -> Result<Uint8ClampedArray, JsValue> {
        pixels("size", size)
            .and_then(|n| crate::render_sparsity(&self.mesh, n))
            .map(|rgba| Uint8ClampedArray::from(&rgba[..]))
            .map_err(|e| js_error(&e))
    }
}

#[cfg(feature = "render")]
/// Largest image side accepted by `render` and `sparsity`.
const MAX_PIXELS: u32 = 16_384;

#[cfg(feature = "render")]
fn pixels(name: &str, v: f64) -> Result<u32, Error> {
    if v.fract() != 0.0 || !(1.0..=MAX_PIXELS as f64).contains(&v) {
        return Err(bad_option(name, &format!("must be a whole number of pixels from 1 to {MAX_PIXELS}")));
    }
    Ok(v as u32)
}

/// A render style from JS: every key optional; unknown keys are `UNKNOWN_OPTION`.
///
/// Read key by key from the object (a serde `Deserialize` through `serde_json::Value` did this
/// before, 9 KB of wasm). Which error a style with several wrong keys gives is kept from then:
/// that of the first wrong key in sorted order (serde visited the keys of a sorted map).
#[cfg(feature = "render")]
fn read_style(v: &JsValue) -> Result<RenderStyle, Error> {
    if v.is_undefined() || v.is_null() {
        return Ok(RenderStyle::default());
    }
    if !v.is_object() || Array::is_array(v) || v.is_function() {
        return Err(bad_option("style", "must be an object"));
    }
    // Only JSON data, as for a domain: no functions, cycles or non-finite numbers, at any key.
    js_to_json(v, &mut vec!["style".to_string()]).map_err(|e| match e {
        Error::InvalidDomain { message } | Error::BadSpacing { message } => bad_option("style", &message),
        other => other,
    })?;
    let entries = option_entries(v, "style")?;
    let has_center = entries.iter().any(|(k, _)| k == "center");
    let mut style = RenderStyle::default();
    let mut first: Option<(&str, Error)> = None;
    for (key, value) in &entries {
        let read = if key == "centre" && has_center {
            Err(bad_option("style", "has both center and centre"))
        } else {
            set_style_key(&mut style, key, value)
        };
        if let Err(e) = read {
            if first.as_ref().map_or(true, |(k, _)| key.as_str() < *k) {
                first = Some((key, e));
            }
        }
    }
    match first {
        Some((_, e)) => Err(e),
        None => Ok(style),
    }
}

/// `option style: KEY must be WHAT`.
#[cfg(feature = "render")]
#[inline(never)]
fn style_error(key: &str, what: &str) -> Error {
    bad_option("style", &format!("{key} must be {what}"))
}

/// Sets the style field named `key` (camelCase, `centre` for `center`) from `value`.
#[cfg(feature = "render")]
fn set_style_key(style: &mut RenderStyle, key: &str, value: &JsValue) -> Result<(), Error> {
    use crate::render::{FillMode, Rgba};
    let bad = |what: &str| style_error(key, what);
    let number = || value.as_f64().ok_or_else(|| bad("a number"));
    let flag = || value.as_bool().ok_or_else(|| bad("true or false"));
    let colour = |v: &JsValue| {
        let s = v.as_string().ok_or_else(|| bad("a colour string"))?;
        Rgba::parse(&s).ok_or_else(|| {
            bad_option("style", &format!("\"{s}\" is not a colour (use #rgb, #rrggbb or #rrggbbaa)"))
        })
    };
    match key {
        "background" => style.background = colour(value)?,
        "edgeColor" => style.edge_color = colour(value)?,
        "edgeWidth" => style.edge_width = number()? as f32,
        "fill" => {
            style.fill = match value.as_string().as_deref() {
                Some("none") => FillMode::None,
                Some("solid") => FillMode::Solid,
                Some("quality") => FillMode::Quality,
                Some("marker") => FillMode::Marker,
                _ => return Err(bad("one of \"none\", \"solid\", \"quality\", \"marker\"")),
            }
        }
        "fillColor" => style.fill_color = colour(value)?,
        "boundary" => style.boundary = flag()?,
        "boundaryWidth" => style.boundary_width = number()? as f32,
        "markerColors" => {
            if !Array::is_array(value) {
                return Err(bad("an array of colours"));
            }
            let a: &Array = value.unchecked_ref();
            style.marker_colors = a.iter().map(|c| colour(&c)).collect::<Result<_, _>>()?;
        }
        "nodes" => style.nodes = flag()?,
        "nodeRadius" => style.node_radius = number()? as f32,
        "nodeColor" => style.node_color = colour(value)?,
        "curved" => style.curved = flag()?,
        "center" | "centre" => {
            style.center = if value.is_null() || value.is_undefined() {
                None
            } else {
                let xy: Vec<Option<f64>> = if Array::is_array(value) {
                    value.unchecked_ref::<Array>().iter().map(|x| x.as_f64()).collect()
                } else if js_sys::ArrayBuffer::is_view(value) {
                    Float64Array::from(value.clone()).to_vec().into_iter().map(Some).collect()
                } else {
                    Vec::new()
                };
                match xy[..] {
                    [Some(x), Some(y)] => Some([x, y]),
                    _ => return Err(bad("[x, y] or null")),
                }
            }
        }
        "zoom" => style.zoom = number()?,
        "padding" => style.padding = number()? as f32,
        "pixelRatio" => style.pixel_ratio = number()? as f32,
        "minSidePixels" => style.min_side_pixels = number()? as f32,
        _ => return Err(Error::UnknownOption { key: key.to_string() }),
    }
    Ok(())
}

/// The `report` object as JSON text, keys sorted.
fn report_json(m: &Mesh) -> String {
    let r = &m.report;
    let mut j = Json::new();
    j.begin_object();
    j.key("boundaryNodes").uint(r.boundary_nodes.into());
    j.key("curvedRepairs").uint(r.curved_repairs.into());
    j.key("densityNodes").uint(r.density_nodes.into());
    j.key("densityTiles").uint(r.density_tiles.into());
    j.key("refinementComplete").bool(r.refinement_complete);
    j.key("refinementNodes").uint(r.refinement_nodes.into());
    j.key("smoothingFlips").uint(r.smoothing_flips.into());
    j.key("smoothingMoves").uint(r.smoothing_moves.into());
    j.key("smoothingSweeps").uint(r.smoothing_sweeps.into());
    j.key("spaceRejections").uint(r.space_rejections.into());
    j.key("unresolved").begin_array();
    for p in &r.unresolved {
        j.f64s(p);
    }
    j.end_array();
    j.key("work").uint(r.work);
    j.end_object();
    j.into_string()
}

/// JSON text → a plain JS object (through `JSON.parse`, so objects are plain and arrays real).
fn to_js(text: &str) -> JsValue {
    js_sys::JSON::parse(text).unwrap_or(JsValue::NULL)
}

/// Calls `progress({ stage })` when a callback was given; its exceptions are ignored.
fn report_stage(progress: &Option<Function>, stage: &str) {
    if let Some(f) = progress {
        let o = Object::new();
        let _ = Reflect::set(&o, &"stage".into(), &stage.into());
        let _ = f.call1(&JsValue::NULL, &o);
    }
}

/// Meshes a domain.
///
/// `domain` is the JSON domain object (or its JSON text): `{ boundary: [path | { path, h,
/// marker } | { points, h, marker }], h, sizes: [{ at: [x, y], h }], sizeField }`. `options`
/// may set `minAngle` (degrees, default 25, 0–34), `maxArea`, `alpha` (space test, default √2),
/// `smooth` (sweeps, default 3), `smoothBoundary` (default false), `maxNodes` (default
/// 4 000 000 in wasm), `order` (1 or 2, default 1) and `renumber` (`"paper"`, `"rcm"`, `"sloan"`,
/// `"best"` (default: the smallest profile) or `"none"`). `progress`, if given, is called with
/// `{ stage }` as each stage starts: `"domain"`, `"mesh"` (generation and 6-node elements),
/// `"renumber"`, `"done"`.
#[wasm_bindgen]
pub fn mesh(
    #[wasm_bindgen(unchecked_param_type = "Domain | string")] domain: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "MeshOptions")] options: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "(p: { stage: string }) => void")] progress: Option<
        Function,
    >,
) -> Result<JsMesh, JsValue> {
    panic_hook();
    mesh_impl(&domain, &options, &progress).map_err(|e| js_error(&e))
}

fn mesh_impl(domain: &JsValue, options: &JsValue, progress: &Option<Function>) -> Result<JsMesh, Error> {
    let mut options = read_options(options)?;
    // Renumbered here rather than inside the pipeline, to keep what the renumbering measured.
    let method = std::mem::replace(&mut options.renumber, Method::None);
    report_stage(progress, "domain");
    let domain = read_domain(domain)?;
    report_stage(progress, "mesh");
    let mut out = JsMesh::from(crate::mesh(&domain, &options)?);
    if method != Method::None {
        report_stage(progress, "renumber");
        let (mesh, r) = crate::renumber(&out.mesh, method)?;
        out = JsMesh { mesh, renumbering: Some(r), current: OnceCell::new() };
    }
    report_stage(progress, "done");
    Ok(out)
}

/// Renumbers the nodes (by `method`: `"paper"`, `"rcm"`, `"sloan"`, `"best"` or `"none"`) and
/// the elements (the paper's §5.2) of a copy of `mesh`; its `stats.renumbering` holds the
/// profile metrics before and after. `mesh` itself is unchanged.
#[wasm_bindgen(js_name = renumber)]
pub fn renumber_mesh(
    mesh: &JsMesh,
    #[wasm_bindgen(unchecked_param_type = "RenumberMethod")] method: JsValue,
) -> Result<JsMesh, JsValue> {
    (|| {
        let method = read_method("method", &method)?;
        let (m, r) = crate::renumber(&mesh.mesh, method)?;
        Ok(JsMesh { mesh: m, renumbering: Some(r), current: OnceCell::new() })
    })()
    .map_err(|e: Error| js_error(&e))
}

/// Reads a Gmsh MSH 2.2 or 4.1 ASCII file (3-node or 6-node triangles) into a `Mesh`.
#[wasm_bindgen(js_name = fromMsh)]
pub fn from_msh(text: &str) -> Result<JsMesh, JsValue> {
    panic_hook();
    crate::read_msh(text).map(JsMesh::from).map_err(|e| js_error(&e))
}

// ---------------------------------------------------------------------------------------------
// Learning mode

/// The record of one run of the generator, step by step (see `trace()`). Release its memory with
/// `free()`, or let the garbage collector do it.
#[wasm_bindgen(js_name = Trace)]
pub struct JsTrace {
    trace: crate::Trace,
}

/// Drawing a step needs the renderer (cargo feature `render`).
#[cfg(feature = "render")]
#[wasm_bindgen(js_class = Trace)]
impl JsTrace {
    /// RGBA pixels (`width × height × 4`, rows from the top) of step `step` drawn by tiny-skia:
    /// the cavity, the fan and the new node of an insertion, the moves of a smoothing sweep, the
    /// curved mid-node mesh, the sparsity patterns before and after renumbering. `pixelRatio`
    /// (default 1) scales line widths; `focus` (default false) zooms an insertion in on its cavity.
    pub fn render(
        &self,
        step: f64,
        width: f64,
        height: f64,
        #[wasm_bindgen(js_name = pixelRatio)] pixel_ratio: Option<f64>,
        focus: Option<bool>,
    ) -> Result<Uint8ClampedArray, JsValue> {
        (|| {
            if step.fract() != 0.0 || !(0.0..self.trace.steps.len() as f64).contains(&step) {
                return Err(bad_option(
                    "step",
                    &format!("must be a whole number below {}", self.trace.steps.len()),
                ));
            }
            let (w, h) = (pixels("width", width)?, pixels("height", height)?);
            let ratio = pixel_ratio.unwrap_or(1.0);
            if !(ratio > 0.0 && ratio <= 8.0) {
                return Err(bad_option("pixelRatio", "must be above 0 and at most 8"));
            }
            crate::render_step(&self.trace, step as usize, w, h, ratio as f32, focus.unwrap_or(false))
        })()
        .map(|rgba| Uint8ClampedArray::from(&rgba[..]))
        .map_err(|e| js_error(&e))
    }
}

#[wasm_bindgen(js_class = Trace)]
impl JsTrace {
    /// Number of steps.
    #[wasm_bindgen(getter, js_name = stepCount)]
    pub fn step_count(&self) -> u32 {
        self.trace.steps.len() as u32
    }

    /// One plain object per step (see `TraceStep`), points in user coordinates.
    #[wasm_bindgen(getter, unchecked_return_type = "TraceStep[]")]
    pub fn steps(&self) -> JsValue {
        to_js(&steps_json(&self.trace))
    }

    /// The mesh the traced run produced (the same as `mesh()` gives for the same input).
    #[wasm_bindgen(getter)]
    pub fn mesh(&self) -> JsMesh {
        JsMesh::from(self.trace.mesh.clone())
    }
}

/// The steps as a JSON array of objects, each object's keys sorted (the common `caption`,
/// `section`, `stage`, `title` among the step's own).
fn steps_json(trace: &crate::Trace) -> String {
    use crate::Step;
    let inside = |ts: &[crate::Tri]| ts.iter().filter(|t| t.inside).count() as u64;
    let mut j = Json::new();
    j.begin_array();
    for step in &trace.steps {
        let stage = step.stage();
        let caption = |j: &mut Json| {
            j.key("caption").str(stage.caption());
        };
        let rest = |j: &mut Json| {
            j.key("section").str(stage.section());
            j.key("stage").str(stage.as_str());
        };
        let title = |j: &mut Json| {
            j.key("title").str(stage.title());
        };
        j.begin_object();
        match step {
            Step::BoundaryNodes { loop_index, nodes, .. } => {
                caption(&mut j);
                j.key("kind").str("boundaryNodes");
                j.key("loop").uint(*loop_index as u64);
                j.key("nodes").uint(nodes.len() as u64);
                rest(&mut j);
                title(&mut j);
            }
            Step::BoundaryTriangulation { points, triangles, density_points } => {
                caption(&mut j);
                j.key("densityPoints").uint(density_points.len() as u64);
                j.key("elements").uint(inside(triangles));
                j.key("kind").str("boundaryTriangulation");
                j.key("nodes").uint(points.len() as u64 - 3);
                rest(&mut j);
                title(&mut j);
            }
            Step::Insertion { reason, node, point, cavity, fan, .. } => {
                caption(&mut j);
                j.key("cavity").uint(cavity.len() as u64);
                j.key("cavityInside").uint(inside(cavity));
                j.key("fan").uint(fan.len() as u64);
                j.key("fanInside").uint(inside(fan));
                j.key("kind").str("insertion");
                j.key("node").uint(u64::from(*node) - 3);
                j.key("point").f64s(&[point[0] + trace.shift[0], point[1] + trace.shift[1]]);
                j.key("reason").str(reason.as_str());
                rest(&mut j);
                title(&mut j);
            }
            Step::Smoothing { sweep, moved } => {
                caption(&mut j);
                j.key("kind").str("smoothing");
                j.key("moved").uint(moved.len() as u64);
                rest(&mut j);
                j.key("sweep").uint(u64::from(*sweep));
                title(&mut j);
            }
            Step::Flips { removed, .. } => {
                caption(&mut j);
                j.key("flips").uint(removed.len() as u64 / 2);
                j.key("kind").str("flips");
                rest(&mut j);
                title(&mut j);
            }
            Step::MidNodes { mesh, boundary_mid_nodes } => {
                j.key("boundaryMidNodes").uint(boundary_mid_nodes.len() as u64);
                caption(&mut j);
                j.key("elements").uint(mesh.element_count() as u64);
                j.key("kind").str("midNodes");
                j.key("nodes").uint(mesh.node_count() as u64);
                rest(&mut j);
                title(&mut j);
            }
            Step::Renumbering { method, node_old_to_new, before, after, .. } => {
                metrics_json(j.key("after"), after);
                metrics_json(j.key("before"), before);
                caption(&mut j);
                j.key("kind").str("renumbering");
                j.key("method").str(method.as_str());
                j.key("nodeOldToNew").u32s(node_old_to_new);
                rest(&mut j);
                title(&mut j);
            }
        }
        j.end_object();
    }
    j.end_array();
    j.into_string()
}

/// Meshes `domain` exactly like `mesh()` while recording every step of the generator, for
/// learning mode: boundary nodes per loop, the boundary triangulation, each interior insertion
/// with its Bowyer–Watson cavity and fan, smoothing sweeps, flips, mid-nodes, renumbering.
/// Same arguments and errors as `mesh()`; past 4000 nodes it throws `TOO_LARGE` (traces are for
/// small meshes).
#[wasm_bindgen]
pub fn trace(
    #[wasm_bindgen(unchecked_param_type = "Domain | string")] domain: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "MeshOptions")] options: JsValue,
) -> Result<JsTrace, JsValue> {
    panic_hook();
    (|| {
        let options = read_options(&options)?;
        let domain = read_domain(&domain)?;
        Ok(JsTrace { trace: crate::trace(&domain, &options)? })
    })()
    .map_err(|e: Error| js_error(&e))
}

/// The steps of `trace(domain, options)` as plain objects (without the pictures).
#[wasm_bindgen(unchecked_return_type = "TraceStep[]")]
pub fn steps(
    #[wasm_bindgen(unchecked_param_type = "Domain | string")] domain: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "MeshOptions")] options: JsValue,
) -> Result<JsValue, JsValue> {
    trace(domain, options).map(|t| t.steps())
}

#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r##"
/** One boundary loop: SVG path data, or an object with its own spacing and markers. */
export type BoundaryLoop =
  | string
  | {
      /** SVG path data (M L H V A Q T C S Z, absolute and relative), one closed loop. */
      path: string;
      /** Spacing on this loop: one number, or one per path vertex. */
      h?: number | number[];
      /** Boundary marker: one number, or one per segment. */
      marker?: number | number[];
    };

/** The domain to mesh. Nesting decides what is a hole (even–odd), whatever the orientation. */
export interface Domain {
  boundary: BoundaryLoop[];
  /** Default spacing for loops that set none. */
  h?: number;
  /** Interior density points (the paper's density nodes). */
  sizes?: { at: [number, number] | Float64Array; h: number }[];
}

/** Options of `mesh()`. Unknown keys are an `UNKNOWN_OPTION` error. */
export interface MeshOptions {
  /** Minimum angle bound in degrees, 0–34 (0 disables refinement). Default 25. */
  minAngle?: number;
  /** Upper bound on element area. Default none. */
  maxArea?: number | null;
  /** Space-test factor α of the paper's eq. (3), 1–4. Default √2. */
  alpha?: number;
  /** Smoothing sweeps, 0–1000. Default 3. */
  smooth?: number;
  /** Let boundary nodes slide along their curve while smoothing. Default false. */
  smoothBoundary?: boolean;
  /** Cap on the number of nodes; a request that would pass it throws `TOO_LARGE`. Default 4e6 for 3-node, 3e6 corner nodes for 6-node meshes (wasm32 memory). */
  maxNodes?: number;
  /** Cap on the generator's work in operations (walk steps, cavity triangles, flips), not time; passing it throws `WORK_BUDGET`. Default 1e10. */
  maxWork?: number;
  /** 1: 3-node elements; 2: curved 6-node elements. Default 1. */
  order?: 1 | 2;
  /** Node renumbering applied to the result. Default "best" (the smallest profile). */
  renumber?: RenumberMethod | null;
}

/** Node renumbering methods. */
export type RenumberMethod = "paper" | "rcm" | "sloan" | "best" | "none";

/** What the generator did (see `Mesh.report`). */
export interface MeshReport {
  boundaryNodes: number;
  densityNodes: number;
  /** Tiles density insertion refined one after the other (0: the whole domain at once). */
  densityTiles: number;
  refinementNodes: number;
  spaceRejections: number;
  refinementComplete: boolean;
  unresolved: [number, number][];
  smoothingSweeps: number;
  smoothingMoves: number;
  smoothingFlips: number;
  curvedRepairs: number;
  /** Operations counted against `maxWork`. */
  work: number;
}

/** Profile metrics of a node numbering (definitions in the README). */
export interface ProfileMetrics {
  halfBandwidth: number;
  envelope: number;
  totalProfile: number;
  averageProfile: number;
  maxWavefront: number;
  rmsWavefront: number;
}

/** `Mesh.stats`: counts, quality, and the profile metrics of the current numbering. */
export interface MeshStats extends ProfileMetrics {
  nodes: number;
  elements: number;
  order: 1 | 2;
  boundaryEdges: number;
  /** Smallest and mean quality Q (eq. 5; 1 for equilateral). */
  qMin: number;
  qMean: number;
  /** Smallest and largest corner angle, degrees. */
  minAngle: number;
  maxAngle: number;
  /** Elements per Q bin [0, 0.1), …, [0.9, 1]. */
  histogram: number[];
  /** Corner angles per 10° bin [0, 10), …, [170, 180]. */
  angleHistogram: number[];
  /** Up to 10 element ids, worst Q first. */
  worst: number[];
  /** For a renumbered mesh: the method used and the metrics before and after. */
  renumbering: null | {
    method: Exclude<RenumberMethod, "best">;
    before: ProfileMetrics;
    after: ProfileMetrics;
    maxFront: number;
    rmsFront: number;
  };
}

/** A colour: "#rgb", "#rrggbb" or "#rrggbbaa". */
export type Color = string;

/** `Mesh.render` style; every key optional. Unknown keys are an `UNKNOWN_OPTION` error. */
export interface RenderStyle {
  /** Default "#ffffff". */
  background?: Color;
  /** Colour of the element sides. Default "#334155". */
  edgeColor?: Color;
  /** Width of the element sides; 0 hides them. Default 1. */
  edgeWidth?: number;
  /** Element fill. Default "quality". */
  fill?: "none" | "solid" | "quality" | "marker";
  /** Colour of "solid" fill (and interior elements in "marker" fill). Default "#dbe7f5". */
  fillColor?: Color;
  /** Draw the boundary edges thicker, coloured by marker. Default true. */
  boundary?: boolean;
  /** Default 2.5. */
  boundaryWidth?: number;
  /** Marker palette: marker m takes entry m mod length. */
  markerColors?: Color[];
  /** Draw a dot on every node. Default false. */
  nodes?: boolean;
  nodeRadius?: number;
  nodeColor?: Color;
  /** Draw 6-node sides as curves through the mid-node. Default true. */
  curved?: boolean;
  /** World point at the image centre; null fits the mesh. */
  center?: [number, number] | null;
  /** Magnification relative to the fitted view. Default 1. */
  zoom?: number;
  /** Margin in pixels between the fitted mesh and the border. Default 8. */
  padding?: number;
  /** Device pixel ratio: scales widths, radii and padding. Default 1. */
  pixelRatio?: number;
}

/** Generator stages in the paper's order (see `Trace.steps`). */
export type TraceStage =
  | "boundary-nodes" | "boundary-triangulation" | "density" | "refinement" | "smoothing"
  | "curve-repair" | "mid-nodes" | "renumbering";

/** One step of a `Trace`; which fields are present depends on `kind`. */
export interface TraceStep {
  stage: TraceStage;
  /** Stage title, the paper's section, and one sentence on the stage. */
  title: string;
  section: string;
  caption: string;
  kind: "boundaryNodes" | "boundaryTriangulation" | "insertion" | "smoothing" | "flips" | "midNodes" | "renumbering";
  /** boundaryNodes: the loop and its node count; boundaryTriangulation / midNodes: counts. */
  loop?: number;
  nodes?: number;
  elements?: number;
  densityPoints?: number;
  /** insertion: why, the node (creation order, boundary nodes first), where, and the triangles of
   * its Bowyer–Watson cavity and new fan (all, and those inside the domain). */
  reason?: "density" | "circumcentre" | "boundary-split";
  node?: number;
  point?: [number, number];
  cavity?: number;
  fan?: number;
  cavityInside?: number;
  fanInside?: number;
  /** smoothing: the sweep (from 0) and how many nodes it moved; flips: how many edges flipped. */
  sweep?: number;
  moved?: number;
  flips?: number;
  boundaryMidNodes?: number;
  /** renumbering: the method, node v's new number `nodeOldToNew[v]`, metrics before and after. */
  method?: Exclude<RenumberMethod, "best">;
  nodeOldToNew?: number[];
  before?: ProfileMetrics;
  after?: ProfileMetrics;
}

/** Error codes carried by every `Error` p2mesh throws (`err.code`). */
export type ErrorCode =
  | "INVALID_PATH" | "INVALID_DOMAIN" | "UNKNOWN_OPTION" | "BAD_OPTION" | "NON_FINITE"
  | "OUT_OF_RANGE" | "DEGENERATE_LOOP" | "ZERO_LENGTH" | "SELF_INTERSECTION" | "BAD_SPACING"
  | "TOO_LARGE" | "WORK_BUDGET" | "PRECISION_LOSS" | "INVALID_MESH" | "INTERNAL";

/** The `Error` p2mesh throws: `message` is a sentence a user can read. */
export interface P2meshError extends Error {
  code: ErrorCode;
  loopIndex?: number;
  segment?: number;
  offset?: number;
  /** WORK_BUDGET: operations counted and the limit. */
  used?: number;
  limit?: number;
  loops?: [number, number];
  at?: [number, number];
  key?: string;
  option?: string;
  line?: number;
}
"##;
