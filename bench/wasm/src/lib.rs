//! Thin wasm exports for the Node benchmarks: p2mesh's calls (shaped like its JS API) and spade's
//! equivalents, in one module so both run under the same V8 and memory.

use wasm_bindgen::prelude::*;

/// p2mesh's Delaunay with the JS API's output: typed arrays copied out of wasm memory.
#[wasm_bindgen]
pub fn p2mesh_delaunay(coords: &[f64]) -> Result<js_sys::Object, JsError> {
    let d = p2mesh::delaunay(coords).map_err(|e| JsError::new(&e.to_string()))?;
    let o = js_sys::Object::new();
    let set = |k: &str, v: &JsValue| js_sys::Reflect::set(&o, &k.into(), v).map(|_| ());
    set("triangles", &js_sys::Uint32Array::from(&d.triangles[..]).into()).map_err(|_| JsError::new("set"))?;
    set("halfedges", &js_sys::Int32Array::new(&js_sys::Uint32Array::from(&d.halfedges[..]).buffer()).into())
        .map_err(|_| JsError::new("set"))?;
    set("hull", &js_sys::Uint32Array::from(&d.hull[..]).into()).map_err(|_| JsError::new("set"))?;
    Ok(o)
}

/// Spade's bulk load of the same points; returns the triangle count (spade keeps its DCEL).
#[wasm_bindgen]
pub fn spade_delaunay(coords: &[f64]) -> u32 {
    use spade::{DelaunayTriangulation, Point2, Triangulation};
    let p: Vec<Point2<f64>> = coords.chunks(2).map(|q| Point2::new(q[0], q[1])).collect();
    DelaunayTriangulation::<Point2<f64>>::bulk_load(p).map_or(0, |t| t.num_inner_faces() as u32)
}

/// The unit square's quality mesh at spacing `h` (25°, one smoothing sweep, no renumbering).
fn square_mesh(h: f64) -> Result<p2mesh::Mesh, p2mesh::Error> {
    use p2mesh::{Curve, Domain, Loop, Options, Segment};
    let pts = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let segments = (0..4)
        .map(|i| Segment {
            curve: Curve::Line { a: pts[i], b: pts[(i + 1) % 4] },
            marker: 1,
            h_start: h,
            h_end: h,
        })
        .collect();
    let d = Domain { loops: vec![Loop { segments }], ..Default::default() };
    p2mesh::mesh(&d, &Options { smooth: 1, renumber: p2mesh::Method::None, ..Options::default() })
}

/// p2mesh's quality mesh of the unit square at spacing `h` ([`square_mesh`]); its element count.
#[wasm_bindgen]
pub fn p2mesh_mesh_square(h: f64) -> u32 {
    square_mesh(h).map_or(0, |m| m.element_count() as u32)
}

/// Spade's CDT refinement of the unit square at 20° with the given maximum triangle area.
#[wasm_bindgen]
pub fn spade_refine_square(max_area: f64) -> u32 {
    use spade::{AngleLimit, ConstrainedDelaunayTriangulation, Point2, RefinementParameters, Triangulation};
    let v = vec![Point2::new(0.0, 0.0), Point2::new(1.0, 0.0), Point2::new(1.0, 1.0), Point2::new(0.0, 1.0)];
    let Ok(mut cdt) = ConstrainedDelaunayTriangulation::<Point2<f64>>::bulk_load_cdt(
        v,
        vec![[0, 1], [1, 2], [2, 3], [3, 0]],
    ) else {
        return 0;
    };
    let r = cdt.refine(
        RefinementParameters::new()
            .with_angle_limit(AngleLimit::from_deg(20.0))
            .with_max_allowed_area(max_area)
            .with_max_additional_vertices((20.0 / max_area) as usize + 1000)
            .exclude_outer_faces(true),
    );
    (cdt.num_inner_faces() - r.excluded_faces.len()) as u32
}

/// A mesh held in wasm memory for the post-processing cases: made once (untimed), then converted,
/// checked or renumbered as often as the harness asks, as the native cases do.
#[wasm_bindgen]
pub struct BenchMesh(p2mesh::Mesh);

#[wasm_bindgen]
impl BenchMesh {
    /// The unit square's quality mesh at spacing `h` ([`square_mesh`]).
    pub fn square(h: f64) -> Result<BenchMesh, JsError> {
        square_mesh(h).map(BenchMesh).map_err(|e| JsError::new(&e.to_string()))
    }

    /// Elements.
    pub fn elements(&self) -> u32 {
        self.0.element_count() as u32
    }

    /// `to_quadratic` (input check included); the 6-node mesh's node count.
    pub fn quadratic(&self) -> Result<u32, JsError> {
        p2mesh::to_quadratic(&self.0).map(|q| q.node_count() as u32).map_err(|e| JsError::new(&e.to_string()))
    }

    /// The input check `to_quadratic` runs; the element count.
    pub fn validate(&self) -> Result<u32, JsError> {
        self.0.validate().map(|_| self.0.element_count() as u32).map_err(|e| JsError::new(&e.to_string()))
    }

    /// `renumber` with "rcm" or "sloan"; the node count.
    pub fn renumber(&self, method: &str) -> Result<u32, JsError> {
        let method = match method {
            "rcm" => p2mesh::Method::Rcm,
            "sloan" => p2mesh::Method::Sloan,
            _ => return Err(JsError::new("method: rcm or sloan")),
        };
        p2mesh::renumber(&self.0, method).map(|(m, _)| m.node_count() as u32).map_err(|e| JsError::new(&e.to_string()))
    }
}
