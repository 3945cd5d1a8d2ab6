// The meshing worker: owns the wasm instance and the current mesh, so that the page never
// freezes. The page cancels a long run by terminating this worker and starting a new one.
//
// Messages in:  { id, type: "mesh", domain, options, sparsitySize, withBefore, deferRenumber, view }
//                 → mesh + analysis (with `deferRenumber`, of the mesh in the generator's order:
//                 its renumbering waits for the next request, so the page can draw first); with
//                 `view` ({ width, height, style } as for "render") the mesh is drawn first and
//                 its pixels posted as { id, type: "picture", pixels, width, height, ms } before
//                 the analysis (one message, no round trip between mesh and picture)
//               { id, type: "renumber" }                          → the analysis once renumbered
//               { id, type: "before", sparsitySize, withAfter, withBefore } → Sparsity tab data
//               { id, type: "render", width, height, style }   → RGBA pixels of the mesh view
//               { id, type: "export", format }                  → file text
//               { id, type: "torsion", domain, options, hs }    → J for each h (if available)
//               { id, type: "learn", domain, options }          → the generator's steps (trace())
//               { id, type: "learn-render", step, width, height, pixelRatio, focus } → RGBA of one step
// Messages out: { id, type: "progress", stage } … then { id, type: "result", … } or
//               { id, type: "error", error: { code, message, at } }.

import { viewStyle } from "./view.js";

const params = new URL(self.location.href).searchParams;
const pkgUrl = params.get("pkg") || "./pkg/p2mesh.js";

let lib = null; // the wasm module's exports
let current = null; // { m, before, pending } : the current mesh, when renumbered the generator order,
// and the renumbering method still to apply to `m` (a deferred renumbering, see settle())
let currentTrace = null; // learning mode: the last trace()
const ready = import(pkgUrl)
  .then(async (mod) => {
    await mod.default();
    lib = mod;
    const warmupMs = params.get("warmup") === "0" ? 0 : warmUp();
    postMessage({ type: "ready", features: features(), version: typeof mod.version === "function" ? mod.version() : "", warmupMs });
  })
  .catch((e) => {
    postMessage({ type: "fatal", error: { code: "LOAD", message: `the p2mesh WebAssembly module did not load: ${e && e.message ? e.message : e}` } });
  });

// Slider steps of the plate with a hole, made as the page's requests make them (mesh with the
// demo's defaults and a progress callback, picture at the demo's canvas size in its default style,
// analysis, the deferred renumbering by the default method and its analysis; the other
// renumbering methods once), before the worker reports ready, while the page loads. V8 compiles
// wasm functions on first call with its baseline compiler (Liftoff) and optimises one (TurboFan)
// only after it has run a while (a budget per function), on a background thread, and a call
// already running stays on the baseline code, so the user's first step would otherwise run on
// slow code (2–4× the later steps). First three runs of about 7 000 elements (more than 6 000
// sides, so that the picture takes the path of a real step: the sides as gaps between slab
// fills): one leaves the functions that run once per step with loops over the elements short of
// their budget, the second reaches it for most, the third for the rest (bench/PROFILE.md, demo
// step, sixth round). Then two runs of about 22 000 elements, a little more than the demo
// benchmark's 20 000-element step: the wasm memory such a step needs is grown (4 → 8 MB), and the
// code whose work grows with the mesh uses more of its budget (the second run took ~6 ms more off
// the first real step in A/B runs, bench/page/cold-ab.mjs). Then 7 000-element runs until one is no more than
// 10 % faster than the one before (at most six, usually two or three): the optimising compiles
// that the earlier runs started have then finished, instead of running in the background through
// the first real step and taking the core it needs on a busy two-core machine.
// `?warmup=0` on the worker's URL skips it. Returns its duration in ms.
function warmUp() {
  const t0 = performance.now();
  const boundary = ["M0 0 H4 V4 H0 Z", "M3 2 A1 1 0 1 0 1 2 A1 1 0 1 0 3 2 Z"];
  const methods = features().methods.filter((method) => method !== "none");
  // One step at spacing h; with `allMethods` every renumbering method once (each has its own code,
  // compiled on its first call), else the demo's default ("paper", the first of the list). Its ms.
  const step = (h, allMethods) => {
    const t = performance.now();
    const m = lib.mesh({ boundary, h }, { order: 1, minAngle: 25, smooth: 3, alpha: Math.SQRT2, renumber: "none" }, () => {});
    try {
      if (typeof m.render === "function") m.render(800, 600, viewStyle());
      analyse(m, 0);
      for (const method of allMethods ? methods : methods.slice(0, 1)) {
        const r = lib.renumber(m, method);
        if (method === methods[0]) analyse(r, 0);
        r.free?.();
      }
    } finally {
      m.free?.();
    }
    return performance.now() - t;
  };
  try {
    for (let run = 0; run < 3; run++) step(0.07, run === 0);
    for (let run = 0; run < 2; run++) step(0.04, false);
    for (let run = 0, last = Infinity; run < 6; run++) {
      const ms = step(0.07, false);
      if (ms > 0.9 * last) break;
      last = ms;
    }
  } catch (e) {
    // A build without some of these still works; the first request then runs cold.
  }
  return performance.now() - t0;
}

// What this build of the binding offers; the page hides or labels what is missing.
function features() {
  const proto = lib.Mesh && lib.Mesh.prototype ? lib.Mesh.prototype : {};
  const has = (name) => typeof proto[name] === "function";
  return {
    render: has("render"),
    sparsity: has("sparsity") || typeof lib.sparsity === "function",
    exports: { msh: has("toMsh"), vtu: has("toVtu"), svg: has("toSvg"), json: has("toJSON") || has("toJson") },
    torsion: typeof lib.torsion === "function" || has("torsion"),
    learn: typeof lib.trace === "function" && !!(lib.Trace && lib.Trace.prototype && lib.Trace.prototype.render),
    methods: Array.isArray(lib.RENUMBER_METHODS) ? lib.RENUMBER_METHODS : ["paper", "rcm", "sloan", "none"],
  };
}

function errorObject(e) {
  if (e && typeof e === "object") {
    return { code: e.code || "ERROR", message: e.message || String(e), at: e.at ? Array.from(e.at) : null, loopIndex: e.loopIndex };
  }
  return { code: "ERROR", message: String(e), at: null };
}

function freeCurrent() {
  if (!current) return;
  current.before?.free?.();
  current.m?.free?.();
  current = null;
}

function callMesh(domain, options, progress) {
  return lib.mesh(domain, options, progress);
}

// Bandwidth B = max(i − f_i), envelope E = Σ(i − f_i), profile = E + n, wavefront wf_i =
// 1 + |neighbours of {0..i} outside it| (max and RMS), for the symmetric pattern with diagonal.
// Nodes are adjacent when they share an element, so f_i (the first column of row i) is the
// smallest id among the elements that hold i: O(elements), no adjacency lists.
function profileFigures(elements, k, n) {
  const first = new Int32Array(n);
  for (let i = 0; i < n; i++) first[i] = i;
  for (let e = 0; e + k <= elements.length; e += k) {
    let lo = elements[e];
    for (let a = 1; a < k; a++) lo = Math.min(lo, elements[e + a]);
    for (let a = 0; a < k; a++) {
      const v = elements[e + a];
      if (lo < first[v]) first[v] = lo;
    }
  }
  let bandwidth = 0;
  let envelope = 0;
  for (let i = 0; i < n; i++) {
    bandwidth = Math.max(bandwidth, i - first[i]);
    envelope += i - first[i];
  }
  // Node j > i is in the front at step i when f_j ≤ i: it contributes to steps f_j … j − 1.
  const diff = new Int32Array(n + 1);
  for (let j = 0; j < n; j++) {
    if (first[j] < j) {
      diff[first[j]] += 1;
      diff[j] -= 1;
    }
  }
  let run = 0;
  let maxWf = 0;
  let sumSq = 0;
  for (let i = 0; i < n; i++) {
    run += diff[i];
    const wf = 1 + run;
    maxWf = Math.max(maxWf, wf);
    sumSq += wf * wf;
  }
  return { bandwidth, envelope, profile: envelope + n, maxWavefront: maxWf, rmsWavefront: n ? Math.sqrt(sumSq / n) : 0 };
}

// Sparsity image: tiny-skia's when the binding has it, else drawn here with the same rule.
function sparsityImage(m, elements, k, n, size) {
  try {
    if (typeof m.sparsity === "function") return new Uint8ClampedArray(m.sparsity(size));
    if (typeof lib.sparsity === "function") return new Uint8ClampedArray(lib.sparsity(m, size));
  } catch (e) {
    // fall through to the JS drawing
  }
  const img = new Uint8ClampedArray(size * size * 4).fill(255);
  const span = (i) => {
    const lo = Math.floor((i * size) / n);
    return [lo, Math.min(size, Math.max(lo + 1, Math.floor(((i + 1) * size) / n)))];
  };
  for (let e = 0; e + k <= elements.length; e += k) {
    for (let a = 0; a < k; a++) {
      const [r0, r1] = span(elements[e + a]);
      for (let b = 0; b < k; b++) {
        const [c0, c1] = span(elements[e + b]);
        for (let r = r0; r < r1; r++) {
          for (let c = c0; c < c1; c++) {
            const p = 4 * (r * size + c);
            img[p] = 0x1e;
            img[p + 1] = 0x3a;
            img[p + 2] = 0x8a;
          }
        }
      }
    }
  }
  return img;
}

// Quality Q = (4/√3)·A/L² (longest side) and the three angles of every element (corners).
function qualityAndAngles(coords, elements, k) {
  const ne = Math.floor(elements.length / k);
  const q = new Float64Array(ne);
  const angles = new Float64Array(3 * ne);
  const f = 4 / Math.sqrt(3);
  for (let e = 0; e < ne; e++) {
    const i = elements[k * e], j = elements[k * e + 1], l = elements[k * e + 2];
    const ax = coords[2 * i], ay = coords[2 * i + 1];
    const bx = coords[2 * j], by = coords[2 * j + 1];
    const cx = coords[2 * l], cy = coords[2 * l + 1];
    const area = 0.5 * ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
    const ab = (bx - ax) ** 2 + (by - ay) ** 2;
    const bc = (cx - bx) ** 2 + (cy - by) ** 2;
    const ca = (ax - cx) ** 2 + (ay - cy) ** 2;
    const l2 = Math.max(ab, bc, ca);
    q[e] = l2 > 0 ? (f * area) / l2 : 0;
    const ang = (u, v, w) => Math.acos(Math.max(-1, Math.min(1, (u + v - w) / (2 * Math.sqrt(u * v))))) * (180 / Math.PI);
    angles[3 * e] = ang(ab, ca, bc);
    angles[3 * e + 1] = ang(ab, bc, ca);
    angles[3 * e + 2] = ang(bc, ca, ab);
  }
  return { q, angles };
}

function boundaryOf(m, elements, k) {
  if (m.boundaryEdges) {
    return { edges: Uint32Array.from(m.boundaryEdges), markers: Int32Array.from(m.boundaryMarkers || []) };
  }
  // Sides used once, in element order.
  const count = new Map();
  for (let e = 0; e + k <= elements.length; e += k) {
    for (let s = 0; s < 3; s++) {
      const a = elements[e + s], b = elements[e + ((s + 1) % 3)];
      const key = Math.min(a, b) * 4294967296 + Math.max(a, b);
      count.set(key, (count.get(key) || 0) + 1);
    }
  }
  const edges = [];
  for (let e = 0; e + k <= elements.length; e += k) {
    for (let s = 0; s < 3; s++) {
      const a = elements[e + s], b = elements[e + ((s + 1) % 3)];
      if (count.get(Math.min(a, b) * 4294967296 + Math.max(a, b)) === 1) edges.push(a, b);
    }
  }
  return { edges: Uint32Array.from(edges), markers: new Int32Array(edges.length / 2) };
}

// The binding's getters return fresh typed arrays (owned by JS, safe to transfer): no second copy.
const own = (x, Type) => (x instanceof Type ? x : Type.from(x));

// What the page shows of a mesh. The sparsity image (`sparsitySize` > 0) only when the page asks,
// that is while the Sparsity tab is visible; it asks again with a "before" request when shown.
function analyse(m, sparsitySize) {
  const coords = own(m.coords, Float64Array);
  const elements = own(m.elements, Uint32Array);
  const order = m.order;
  const k = order === 2 ? 6 : 3;
  const n = coords.length / 2;
  const { q, angles } = qualityAndAngles(coords, elements, k);
  // The report only: the binding's `stats` (histograms, renumbering metrics) is not shown and cost
  // more than the rest of the analysis together.
  const report = m.report ?? null;
  return {
    order,
    coords,
    elements,
    nodeCount: n,
    elementCount: elements.length / k,
    boundary: boundaryOf(m, elements, k),
    nodeMarkers: m.nodeMarkers ? Int32Array.from(m.nodeMarkers) : null,
    report: report && typeof report === "object" ? JSON.parse(JSON.stringify(report)) : report,
    quality: q,
    angles,
    figures: profileFigures(elements, k, n),
    sparsity: sparsitySize > 0 ? sparsityImage(m, elements, k, n, Math.min(sparsitySize, 1024)) : null,
  };
}

// Applies a deferred renumbering to the current mesh (the same mesh `mesh()` gives with that
// method; tests/js/api.test.mjs checks it). Returns whether there was one.
function settle() {
  if (!current || !current.pending) return false;
  const m = lib.renumber(current.m, current.pending);
  current.m.free?.();
  current.m = m;
  current.pending = null;
  return true;
}

// Draws the current mesh ({ width, height, style } as the page asks) and posts the pixels.
function postPicture(id, type, { width, height, style }) {
  const t0 = performance.now();
  const bytes = current.m.render(width, height, style);
  // The binding returns a JS-owned copy (never a view of wasm memory): viewed, not copied again,
  // and transferred.
  const pixels = bytes instanceof Uint8ClampedArray ? bytes : new Uint8ClampedArray(bytes.buffer, bytes.byteOffset, bytes.length);
  const ms = performance.now() - t0;
  postMessage({ id, type, pixels, width, height, ms }, [pixels.buffer]);
}

async function handle(msg) {
  const { id, type } = msg;
  const progress = (p) => postMessage({ id, type: "progress", stage: p && p.stage ? p.stage : String(p) });
  await ready;
  if (!lib) throw { code: "LOAD", message: "the p2mesh WebAssembly module is not available" };
  if (type === "mesh") {
    // The previous mesh stays current (renderable) until the new one exists. The mesh is made in
    // the generator's order and then renumbered: the same mesh as `mesh()` with the method gives
    // (tests/js/api.test.mjs checks it), and the generator's order is the "before" of the
    // Sparsity tab without a second meshing run; the renumbering can also wait (deferRenumber).
    const method = msg.options.renumber || "none";
    const t0 = performance.now();
    const generated = callMesh(msg.domain, method === "none" ? msg.options : { ...msg.options, renumber: "none" }, progress);
    let m = generated;
    let before = null;
    let pending = null;
    if (method !== "none" && msg.deferRenumber && !msg.withBefore) {
      pending = method;
    } else if (method !== "none") {
      progress({ stage: "renumber" });
      try {
        m = lib.renumber(generated, method);
      } catch (e) {
        generated.free?.();
        throw e;
      }
      if (msg.withBefore) before = generated;
      else generated.free?.();
    }
    const seconds = (performance.now() - t0) / 1000;
    freeCurrent();
    current = { m, before, pending, domain: msg.domain, options: msg.options };
    if (msg.view) {
      // The picture first: its pixels do not depend on the analysis or the numbering.
      try {
        postPicture(id, "picture", msg.view);
      } catch (e) {
        postMessage({ id, type: "picture", error: errorObject(e) });
      }
    }
    progress({ stage: "analysis" });
    const after = analyse(m, msg.sparsitySize || 0);
    const beforeData = before ? analyse(before, msg.sparsitySize || 0) : null;
    const transfer = [after.coords.buffer, after.elements.buffer, after.quality.buffer, after.angles.buffer];
    if (after.sparsity) transfer.push(after.sparsity.buffer);
    if (beforeData && beforeData.sparsity) transfer.push(beforeData.sparsity.buffer);
    postMessage(
      {
        id,
        type: "result",
        mesh: after,
        before: beforeData ? { figures: beforeData.figures, sparsity: beforeData.sparsity } : null,
        seconds,
        renumberPending: !!pending,
      },
      transfer,
    );
    return;
  }
  if (type === "renumber") {
    if (!current) throw { code: "NO_MESH", message: "there is no mesh yet" };
    const t0 = performance.now();
    const done = settle();
    const seconds = (performance.now() - t0) / 1000;
    if (!done) {
      postMessage({ id, type: "result", mesh: null, seconds });
      return;
    }
    const after = analyse(current.m, 0);
    const transfer = [after.coords.buffer, after.elements.buffer, after.quality.buffer, after.angles.buffer];
    postMessage({ id, type: "result", mesh: after, seconds }, transfer);
    return;
  }
  // Every other request but drawing (whose pixels do not depend on the numbering) sees the mesh
  // as asked for: a deferred renumbering is done first.
  if (current && type !== "render") settle();
  if (type === "before") {
    // What the Sparsity tab needs when it is shown: the current mesh's pattern (`withAfter`) and,
    // unless `withBefore` is false, the same mesh in the generator's own numbering.
    if (!current) throw { code: "NO_MESH", message: "there is no mesh yet" };
    const size = Math.min(msg.sparsitySize || 0, 1024);
    const transfer = [];
    let after = null;
    if (msg.withAfter && size > 0) {
      const m = current.m;
      const elements = own(m.elements, Uint32Array);
      const k = m.order === 2 ? 6 : 3;
      after = sparsityImage(m, elements, k, m.nodeCount ?? m.coords.length / 2, size);
      transfer.push(after.buffer);
    }
    let before = null;
    if (msg.withBefore !== false) {
      if (!current.before) {
        progress({ stage: "generator order" });
        current.before = callMesh(current.domain, { ...current.options, renumber: "none" }, null);
      }
      const b = analyse(current.before, size);
      before = { figures: b.figures, sparsity: b.sparsity };
      if (b.sparsity) transfer.push(b.sparsity.buffer);
    }
    postMessage({ id, type: "result", before, after }, transfer);
    return;
  }
  if (type === "render") {
    if (!current) throw { code: "NO_MESH", message: "there is no mesh to draw yet" };
    postPicture(id, "result", msg);
    return;
  }
  if (type === "export") {
    if (!current) throw { code: "NO_MESH", message: "there is no mesh to export yet" };
    const m = current.m;
    const call = { msh: "toMsh", vtu: "toVtu", svg: "toSvg", json: typeof m.toJSON === "function" ? "toJSON" : "toJson" }[msg.format];
    if (!call || typeof m[call] !== "function") throw { code: "UNSUPPORTED", message: `export to ${msg.format} is not available in this build` };
    let text = m[call](...(msg.args || []));
    if (typeof text !== "string") text = text instanceof Uint8Array ? new TextDecoder().decode(text) : JSON.stringify(text);
    postMessage({ id, type: "result", text });
    return;
  }
  if (type === "torsion") {
    const results = [];
    for (const h of msg.hs) {
      progress({ stage: `torsion, h = ${h}` });
      const domain = { ...msg.domain, h };
      const m = callMesh(domain, msg.options, null);
      let r;
      const nodes = m.nodeCount;
      const coords = Float64Array.from(m.coords);
      const elements = Uint32Array.from(m.elements);
      const order = m.order;
      try {
        r = typeof lib.torsion === "function" ? lib.torsion(m) : m.torsion();
      } finally {
        m.free?.();
      }
      const j = typeof r === "number" ? r : r && (r.j ?? r.J ?? r.torsionConstant);
      const phi = r && r.phi ? Float64Array.from(r.phi) : null;
      const maxStress = r && typeof r.maxStress === "number" ? r.maxStress : null;
      results.push({ h, j, nodes, maxStress, field: phi ? { coords, elements, order, phi } : null });
    }
    postMessage({ id, type: "result", results });
    return;
  }
  if (type === "learn") {
    const t = lib.trace(msg.domain, msg.options);
    currentTrace?.free?.();
    currentTrace = t;
    postMessage({ id, type: "result", steps: t.steps });
    return;
  }
  if (type === "learn-render") {
    if (!currentTrace) throw { code: "NO_TRACE", message: "there is no recorded run yet" };
    const pixels = new Uint8ClampedArray(currentTrace.render(msg.step, msg.width, msg.height, msg.pixelRatio, !!msg.focus));
    postMessage({ id, type: "result", pixels, width: msg.width, height: msg.height }, [pixels.buffer]);
    return;
  }
  throw { code: "INTERNAL", message: `unknown request ${type}` };
}

onmessage = (ev) => {
  handle(ev.data).catch((e) => postMessage({ id: ev.data.id, type: "error", error: errorObject(e) }));
};
