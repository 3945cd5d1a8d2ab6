// p2mesh Web Worker: runs mesh() off the main thread for createMesher() (./mesher.js).
// Protocol: main → { id, op: "mesh", domain, options, want } ; worker → { id, type: "progress",
// stage } … then { id, type: "done", result } or { id, type: "error", error }.
import init, * as p2mesh from "./index.js";

let ready = null;

/** Everything of a Mesh that a page may want, as structured-clonable data. */
const ARRAYS = ["coords", "elements", "neighbors", "nodeMarkers", "boundaryEdges", "boundaryMarkers", "quality"];
const VALUES = ["order", "nodeCount", "elementCount", "nodesPerElement", "stats", "report"];
const EXPORTS = { msh: "toMsh", vtu: "toVtu", svg: "toSvg", json: "toJSON" };

function collect(m, want) {
  const result = {};
  const transfer = [];
  for (const k of VALUES) if (k in m) result[k] = m[k];
  for (const k of ARRAYS) {
    if (k in m) {
      result[k] = m[k];
      transfer.push(result[k].buffer);
    }
  }
  const exports = {};
  for (const f of want.formats || []) {
    const method = EXPORTS[f];
    if (!method || typeof m[method] !== "function") {
      throw Object.assign(new Error(`unknown export format "${f}"`), { code: "BAD_OPTION", option: "formats" });
    }
    exports[f] = m[method]();
  }
  result.exports = exports;
  if (want.render) {
    const { width, height, style } = want.render;
    result.pixels = m.render(width, height, style);
    result.width = width;
    result.height = height;
    transfer.push(result.pixels.buffer);
  }
  return { result, transfer };
}

function errorData(e) {
  const data = { message: String(e && e.message !== undefined ? e.message : e), code: (e && e.code) || "INTERNAL" };
  if (e && typeof e === "object") for (const k of Object.keys(e)) data[k] = e[k];
  return data;
}

self.onmessage = async (event) => {
  const { id, op, domain, options, want = {}, wasmUrl } = event.data || {};
  try {
    if (!ready) ready = init(wasmUrl || undefined);
    await ready;
    const t0 = performance.now();
    const progress = (p) => self.postMessage({ id, type: "progress", stage: p.stage });
    let m;
    if (op === "mesh") m = p2mesh.mesh(domain, options, progress);
    else if (op === "fromMsh") m = p2mesh.fromMsh(domain);
    else throw Object.assign(new Error(`unknown operation "${op}"`), { code: "INTERNAL" });
    try {
      const { result, transfer } = collect(m, want);
      result.elapsedMs = performance.now() - t0;
      self.postMessage({ id, type: "done", result }, transfer);
    } finally {
      m.free();
    }
  } catch (e) {
    self.postMessage({ id, type: "error", error: errorData(e) });
  }
};
