// The mesh view's picture style as the page sends it with a render request (www/app.js), shared
// with the worker's warm-up (www/worker.js) and the page benchmark (bench/page/index.html), so that
// all three ask the renderer for the same picture.

export const MARKER_COLORS = ["#64748b", "#2563eb", "#dc2626", "#16a34a", "#9333ea", "#ea580c", "#0891b2", "#db2777"];
export const PADDING = 8; // CSS px, the renderer's default

/** The render style of a view; the defaults are the page's default view at device pixel ratio 1. */
export function viewStyle({ fill = "quality", nodes = false, boundary = true, pixelRatio = 1, zoom = 1, center = null } = {}) {
  return {
    fill,
    nodes,
    boundary,
    markerColors: MARKER_COLORS,
    pixelRatio,
    zoom,
    center,
    padding: PADDING,
    // Where elements are only a few pixels wide their sides would just grey the colours out.
    minSidePixels: 3 * pixelRatio,
  };
}
