//! JS binding of [`crate::delaunay`], shaped like delaunator: `delaunay(coords: Float64Array)` →
//! `{ triangles: Uint32Array, halfedges: Int32Array, hull: Uint32Array }`, halfedges `-1` on the
//! hull. Included by `src/wasm.rs` (wasm32 only); errors are thrown as JS `Error`s with a `code`
//! through [`super::js_error`].

use js_sys::{Int32Array, Object, Reflect, Uint32Array};
use wasm_bindgen::prelude::*;

use crate::NONE;

/// Delaunay triangulation of `coords = [x0, y0, x1, y1, …]`: the conventions of
/// [`crate::delaunay`] (CCW triangles, duplicates skipped, collinear input → no triangles and a
/// hull). Throws `NON_FINITE` (with `segment` = the point index), `INVALID_DOMAIN` (odd length),
/// `OUT_OF_RANGE` or `TOO_LARGE`.
#[wasm_bindgen(js_name = delaunay)]
pub fn delaunay_js(coords: &[f64]) -> Result<Object, JsValue> {
    let d = crate::delaunay(coords).map_err(|e| super::js_error(&e))?;
    // NONE = u32::MAX reads as -1 through an Int32Array view of the copied buffer.
    const _: () = assert!(NONE as i32 == -1);
    let half = Int32Array::new(&Uint32Array::from(&d.halfedges[..]).buffer());
    let o = Object::new();
    Reflect::set(&o, &"triangles".into(), &Uint32Array::from(&d.triangles[..]))?;
    Reflect::set(&o, &"halfedges".into(), &half)?;
    Reflect::set(&o, &"hull".into(), &Uint32Array::from(&d.hull[..]))?;
    Ok(o)
}
