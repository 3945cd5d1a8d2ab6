// The p2mesh demo page. All meshing, rendering and exporting happens in worker.js (wasm); this
// module owns the controls, the view state, the overlays (numbers, density points, errors) drawn
// with canvas 2D on top of the tiny-skia pixels, the charts and the downloads.

import { PRESETS, exactTorsion } from "./presets.js";
import { MARKER_COLORS, PADDING, viewStyle } from "./view.js";

const $ = (id) => document.getElementById(id);

// Must match src/render.rs: QUALITY_STOPS and the default marker palette (passed explicitly).
const QUALITY_STOPS = [
  [0.0, [165, 0, 38]],
  [0.25, [244, 109, 67]],
  [0.5, [254, 224, 139]],
  [0.75, [166, 217, 106]],
  [1.0, [26, 152, 80]],
];
const markerColor = (m) => MARKER_COLORS[((m % MARKER_COLORS.length) + MARKER_COLORS.length) % MARKER_COLORS.length];

const state = {
  presetKey: "cylinder",
  base: null, // the shape's domain as given (spacings at hBase)
  hBase: 0.2,
  h: 0.2,
  grading: 0.1,
  sizes: [], // [{ at: [x, y], ratio }] : density points, h = ratio · h
  order: 1,
  minAngle: 25,
  smooth: 3,
  alpha: Math.SQRT2,
  renumber: "paper",
  view: { center: null, zoom: 1 },
  mode: "pan",
  fill: "quality",
  overlays: { nodes: false, nodeNumbers: false, elementNumbers: false, markers: true },
  mesh: null, // analysis from the worker
  before: null,
  features: null,
  error: null,
  drawing: [], // polygon being drawn, world points
  busy: false,
  lastGood: null,
};

// ---------------------------------------------------------------------------------------------
// Worker plumbing

const pkgParam = new URLSearchParams(location.search).get("pkg");
let worker = null;
let workerReady = null;
let nextId = 1;
const pending = new Map();

function startWorker() {
  const url = new URL("./worker.js", import.meta.url);
  if (pkgParam) url.searchParams.set("pkg", pkgParam);
  worker = new Worker(url, { type: "module" });
  workerReady = new Promise((resolve, reject) => {
    const w = worker;
    w.addEventListener("message", function first(ev) {
      if (ev.data.type === "ready") {
        w.removeEventListener("message", first);
        resolve(ev.data);
      } else if (ev.data.type === "fatal") {
        w.removeEventListener("message", first);
        reject(ev.data.error);
      }
    });
    w.addEventListener("error", (ev) => reject({ code: "LOAD", message: `the meshing worker failed to start: ${ev.message || "script error"}` }));
  });
  worker.addEventListener("message", (ev) => {
    const { id, type } = ev.data;
    const p = pending.get(id);
    if (!p) return;
    if (type === "progress") p.onProgress?.(ev.data.stage);
    else if (type === "picture") p.onPicture?.(ev.data);
    else {
      pending.delete(id);
      if (type === "result") p.resolve(ev.data);
      else p.reject(ev.data.error);
    }
  });
  return workerReady;
}

function request(msg, onProgress, transfer, onPicture) {
  const id = nextId++;
  return new Promise((resolve, reject) => {
    pending.set(id, { resolve, reject, onProgress, onPicture });
    worker.postMessage({ ...msg, id }, transfer || []);
  });
}

function restartWorker(reason) {
  worker.terminate();
  for (const [, p] of pending) p.reject({ code: "CANCELLED", message: reason });
  pending.clear();
  return startWorker();
}

// ---------------------------------------------------------------------------------------------
// Domain from the controls

function scaledDomain() {
  const k = state.h / state.hBase;
  const scaleH = (h) => (Array.isArray(h) ? h.map((x) => x * k) : typeof h === "number" ? h * k : h);
  const boundary = state.base.boundary.map((loop) =>
    typeof loop === "string" ? loop : loop.h === undefined ? { ...loop } : { ...loop, h: scaleH(loop.h) },
  );
  const d = { boundary, h: state.h };
  if (state.sizes.length) d.sizes = state.sizes.map((s) => ({ at: s.at.slice(), h: s.ratio * state.h }));
  return d;
}

function meshOptions() {
  return { order: state.order, minAngle: state.minAngle, smooth: state.smooth, alpha: state.alpha, renumber: state.renumber };
}

function setShape(domain, key) {
  state.presetKey = key;
  state.base = domain;
  state.hBase = typeof domain.h === "number" && domain.h > 0 ? domain.h : guessH(domain);
  state.h = state.hBase;
  const sizes = Array.isArray(domain.sizes) ? domain.sizes : [];
  state.grading = sizes.length ? Math.min(1, Math.max(0.02, sizes[0].h / state.hBase)) : 0.1;
  state.sizes = sizes.map((s) => ({ at: [Number(s.at[0]), Number(s.at[1])], ratio: s.h / state.hBase }));
  state.view = { center: null, zoom: 1 };
  syncControls();
  scheduleMesh(0);
}

function guessH(domain) {
  const b = domainBBox(domain);
  return b ? Math.max(b[2] - b[0], b[3] - b[1]) / 12 : 0.1;
}

// ---------------------------------------------------------------------------------------------
// Meshing

let meshTimer = 0;
let meshSeq = 0;
function scheduleMesh(delay = 250) {
  clearTimeout(meshTimer);
  meshTimer = setTimeout(runMesh, delay);
}

async function runMesh() {
  const seq = ++meshSeq;
  if (state.busy) {
    // A newer request replaces a running one: stop it (terminating is the only way).
    await restartWorker("superseded by a newer request").catch(() => {});
  }
  const domain = scaledDomain();
  const options = meshOptions();
  setBusy(true, "meshing…");
  const t0 = performance.now();
  try {
    await workerReady;
    // The sparsity images only while their tab shows (ensureBefore fetches them when it is).
    // Otherwise the renumbering waits until the mesh is drawn (its pixels do not depend on the
    // numbering); the figures that do follow right after.
    const withBefore = !$("panel-sparsity").hidden;
    // The mesh view's pixels come with the mesh, before its analysis (one request, no round trip).
    const view = viewRequest();
    let drawn = null;
    const onPicture = (p) => {
      if (seq !== meshSeq || p.error) return; // a failed picture is asked for again below
      showPicture(p);
      $("overlay-canvas").getContext("2d").clearRect(0, 0, $("overlay-canvas").width, $("overlay-canvas").height);
      drawn = p;
    };
    const r = await request({ type: "mesh", domain, options, sparsitySize: withBefore ? 320 : 0, withBefore, deferRenumber: true, view }, (stage) => {
      if (seq === meshSeq) setBusy(true, `${stage}… ${((performance.now() - t0) / 1000).toFixed(1)} s`);
    }, undefined, onPicture);
    if (seq !== meshSeq) return;
    state.mesh = r.mesh;
    state.before = r.before;
    state.mesh.seconds = r.seconds;
    state.mesh.renumberPending = r.renumberPending;
    state.lastGood = { domain, options };
    clearError();
    if (!$("panel-learn").hidden && state.features && state.features.learn) loadLearn();
    showStats();
    drawCharts();
    drawSparsity();
    updateLegend();
    setBusy(false);
    if (drawn) pictureShown(drawn);
    else if (!(await renderView())) return;
    if (r.renumberPending) {
      const n = await request({ type: "renumber" });
      if (seq !== meshSeq) return;
      if (n.mesh) {
        n.mesh.seconds = r.seconds + n.seconds;
        state.mesh = n.mesh;
        showStats(true);
        drawSparsity();
        drawOverlay();
        if (!$("panel-sparsity").hidden) ensureBefore(); // the tab was opened meanwhile
      }
    }
    document.body.dataset.status = "meshed";
    document.body.dataset.meshes = String((Number(document.body.dataset.meshes) || 0) + 1);
  } catch (e) {
    if (seq !== meshSeq) return;
    setBusy(false);
    if (e && e.code === "CANCELLED") return;
    state.mesh = null;
    // No stale figures of the previous shape under the error.
    $("stats").replaceChildren();
    updateLegend();
    showError(e, domain);
  }
}

function cancelMesh() {
  meshSeq++;
  clearTimeout(meshTimer);
  setBusy(false);
  const keep = state.lastGood;
  restartWorker("cancelled").then(async () => {
    setProgress("Cancelled.");
    if (keep && state.mesh) {
      // The new worker starts empty: mesh the last good shape again so the view keeps working.
      try {
        await request({ type: "mesh", domain: keep.domain, options: keep.options, sparsitySize: 0 });
        renderView();
      } catch (e) {
        /* the old mesh stays on screen */
      }
    }
  });
}

function setBusy(on, text) {
  state.busy = on;
  $("busy").hidden = !on;
  $("cancel").disabled = !on;
  if (on) {
    $("busy-text").textContent = text;
    setProgress(text);
    document.body.dataset.status = "meshing";
  } else {
    setProgress("");
  }
}
const setProgress = (t) => ($("progress").textContent = t);

// ---------------------------------------------------------------------------------------------
// Errors

function showError(e, domain) {
  const err = e && typeof e === "object" ? e : { code: "ERROR", message: String(e) };
  state.error = { ...err, domain };
  const box = $("error");
  box.hidden = false;
  box.replaceChildren();
  const code = document.createElement("code");
  code.textContent = err.code || "ERROR";
  box.append(code, " ", capitalise(err.message || "something went wrong"));
  if (err.code === "SELF_INTERSECTION") box.append(" The crossing is circled in red on the shape.");
  document.body.dataset.status = "error";
  drawErrorView();
}

function clearError() {
  state.error = null;
  $("error").hidden = true;
  $("error").replaceChildren();
}

const capitalise = (s) => (s ? s[0].toUpperCase() + s.slice(1) + (/[.!?]$/.test(s) ? "" : ".") : s);

// Without a mesh, show the input outline (Path2D understands SVG path data) and circle `at`.
function drawErrorView() {
  const { ctx, w, h, dpr } = prepareCanvas($("mesh-canvas"));
  ctx.fillStyle = "#ffffff";
  ctx.fillRect(0, 0, w, h);
  const o = prepareCanvas($("overlay-canvas")).ctx;
  const err = state.error;
  if (!err || !err.domain) return;
  const bbox = domainBBox(err.domain);
  if (!bbox) return;
  const t = fitTransform(bbox, w, h, dpr, { center: null, zoom: 1 });
  o.save();
  o.setTransform(t.s, 0, 0, -t.s, t.sx, t.sy);
  o.lineWidth = (1.5 * dpr) / t.s;
  o.strokeStyle = "#334155";
  for (const loop of err.domain.boundary || []) {
    const d = typeof loop === "string" ? loop : loop && loop.path;
    try {
      o.stroke(new Path2D(d));
    } catch (_) {
      /* unparsable path: nothing to outline */
    }
  }
  o.restore();
  if (err.at && isFinite(err.at[0]) && isFinite(err.at[1])) {
    const [px, py] = [t.sx + t.s * err.at[0], t.sy - t.s * err.at[1]];
    o.strokeStyle = "#dc2626";
    o.lineWidth = 3 * dpr;
    o.beginPath();
    o.arc(px, py, 12 * dpr, 0, 2 * Math.PI);
    o.stroke();
  }
}

// Bounding box of a domain's paths, measured by the browser's SVG engine.
function domainBBox(domain) {
  const svg = document.createElementNS("http://www.w3.org/2000/svg", "svg");
  svg.setAttribute("width", "0");
  svg.setAttribute("height", "0");
  svg.style.position = "absolute";
  document.body.append(svg);
  let box = null;
  try {
    for (const loop of domain.boundary || []) {
      const d = typeof loop === "string" ? loop : loop && loop.path;
      if (typeof d !== "string") continue;
      const p = document.createElementNS("http://www.w3.org/2000/svg", "path");
      p.setAttribute("d", d);
      svg.append(p);
      const b = p.getBBox();
      if (!(b.width > 0 || b.height > 0)) continue;
      box = box
        ? [Math.min(box[0], b.x), Math.min(box[1], b.y), Math.max(box[2], b.x + b.width), Math.max(box[3], b.y + b.height)]
        : [b.x, b.y, b.x + b.width, b.y + b.height];
    }
  } catch (_) {
    box = null;
  } finally {
    svg.remove();
  }
  return box;
}

// ---------------------------------------------------------------------------------------------
// The view: tiny-skia pixels + canvas 2D overlays

function prepareCanvas(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const rect = canvas.getBoundingClientRect();
  const w = Math.max(1, Math.min(8192, Math.round(rect.width * dpr)));
  const h = Math.max(1, Math.min(8192, Math.round(rect.height * dpr)));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  const ctx = canvas.getContext("2d");
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, w, h);
  return { ctx, w, h, dpr };
}

// Same fit as render.rs: bbox into the image minus padding, then centre and zoom.
function fitTransform(bbox, w, h, dpr, view) {
  const [x0, y0, x1, y1] = bbox;
  const pad = PADDING * dpr;
  const aw = Math.max(1, w - 2 * pad);
  const ah = Math.max(1, h - 2 * pad);
  const bw = x1 - x0;
  const bh = y1 - y0;
  let fit = 1;
  if (Math.max(bw, bh) > 0) fit = !(bw > 0) ? ah / bh : !(bh > 0) ? aw / bw : Math.min(aw / bw, ah / bh);
  const s = fit * view.zoom;
  const [cx, cy] = view.center || [0.5 * (x0 + x1), 0.5 * (y0 + y1)];
  return { s, fit, sx: 0.5 * w - s * cx, sy: 0.5 * h + s * cy };
}

function meshBBox(mesh) {
  const c = mesh.coords;
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i < c.length; i += 2) {
    x0 = Math.min(x0, c[i]);
    x1 = Math.max(x1, c[i]);
    y0 = Math.min(y0, c[i + 1]);
    y1 = Math.max(y1, c[i + 1]);
  }
  return [x0, y0, x1, y1];
}

function currentTransform() {
  const canvas = $("mesh-canvas");
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.width;
  const h = canvas.height;
  const bbox = state.mesh ? meshBBox(state.mesh) : state.base ? domainBBox(state.base) || [0, 0, 1, 1] : [0, 0, 1, 1];
  return { ...fitTransform(bbox, w, h, dpr, state.view), dpr, w, h };
}

// What the mesh view asks the renderer for: the canvas size in device pixels and the style; null
// while the view is hidden or the build has no renderer.
function viewRequest() {
  if ($("panel-mesh").hidden || !state.features || !state.features.render) return null;
  const canvas = $("mesh-canvas");
  const dpr = window.devicePixelRatio || 1;
  const rect = canvas.getBoundingClientRect();
  const width = Math.max(1, Math.min(8192, Math.round(rect.width * dpr)));
  const height = Math.max(1, Math.min(8192, Math.round(rect.height * dpr)));
  const style = viewStyle({
    fill: state.fill,
    nodes: state.overlays.nodes,
    boundary: state.overlays.markers || state.fill === "marker",
    pixelRatio: dpr,
    zoom: state.view.zoom,
    center: state.view.center,
  });
  return { width, height, style };
}

// Puts the worker's pixels on the mesh canvas (a JS-owned Uint8ClampedArray, transferred).
function showPicture(r) {
  const canvas = $("mesh-canvas");
  if (canvas.width !== r.width || canvas.height !== r.height) {
    canvas.width = r.width;
    canvas.height = r.height;
  }
  canvas.getContext("2d").putImageData(new ImageData(r.pixels, r.width, r.height), 0, 0);
}

// After the pixels of the current mesh are shown: the overlays, the draw time, the counter.
function pictureShown(r) {
  drawOverlay();
  const drawStat = document.querySelector('#stats dd[data-stat="draw"]');
  if (drawStat) drawStat.textContent = `${Math.round(r.ms)} ms`;
  document.body.dataset.rendered = String((Number(document.body.dataset.rendered) || 0) + 1);
}

let renderInFlight = false;
let renderAgain = false;
async function renderView() {
  if (!state.mesh) return false;
  if ($("panel-mesh").hidden) return true; // drawn when the Mesh tab is shown again
  if (renderInFlight) {
    renderAgain = true;
    return true;
  }
  renderInFlight = true;
  try {
    if (!state.features.render) throw { code: "UNSUPPORTED", message: "this build of p2mesh has no Mesh.render(); the mesh view cannot be drawn" };
    const r = await request({ type: "render", ...viewRequest() });
    showPicture(r);
    pictureShown(r);
    return true;
  } catch (e) {
    // A render racing a failed or cancelled mesh has nothing to say that the mesh error did not.
    if (!(e && (e.code === "CANCELLED" || e.code === "NO_MESH")) && state.mesh) showError(e, null);
    return false;
  } finally {
    renderInFlight = false;
    if (renderAgain) {
      renderAgain = false;
      requestAnimationFrame(renderView);
    }
  }
}

function drawOverlay() {
  const canvas = $("overlay-canvas");
  const { ctx } = prepareCanvas(canvas);
  if (!state.mesh) return;
  const t = currentTransform();
  const { dpr } = t;
  const toPx = (x, y) => [t.sx + t.s * x, t.sy - t.s * y];
  const m = state.mesh;
  const k = m.order === 2 ? 6 : 3;
  const inView = (p) => p[0] >= -20 && p[1] >= -20 && p[0] <= t.w + 20 && p[1] <= t.h + 20;
  const LABEL_CAP = 3000;
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  ctx.lineWidth = 3 * dpr;
  ctx.strokeStyle = "rgba(255,255,255,0.9)";
  const label = (text, p, color) => {
    ctx.fillStyle = color;
    ctx.strokeText(text, p[0], p[1]);
    ctx.fillText(text, p[0], p[1]);
  };
  if (state.overlays.elementNumbers) {
    ctx.font = `${10 * dpr}px system-ui, sans-serif`;
    let drawn = 0;
    for (let e = 0; e < m.elementCount && drawn < LABEL_CAP; e++) {
      let cx = 0, cy = 0;
      for (let i = 0; i < 3; i++) {
        const v = m.elements[k * e + i];
        cx += m.coords[2 * v] / 3;
        cy += m.coords[2 * v + 1] / 3;
      }
      const p = toPx(cx, cy);
      if (inView(p)) {
        label(String(e), p, "#7c2d12");
        drawn++;
      }
    }
  }
  if (state.overlays.nodeNumbers) {
    ctx.font = `${10 * dpr}px system-ui, sans-serif`;
    let drawn = 0;
    for (let i = 0; i < m.nodeCount && drawn < LABEL_CAP; i++) {
      const p = toPx(m.coords[2 * i], m.coords[2 * i + 1]);
      if (inView(p)) {
        label(String(i), [p[0] + 6 * dpr, p[1] - 6 * dpr], "#1e3a8a");
        drawn++;
      }
    }
  }
  // Density points: filled circles with a ring, draggable.
  for (const s of state.sizes) {
    const p = toPx(s.at[0], s.at[1]);
    ctx.beginPath();
    ctx.arc(p[0], p[1], 6 * dpr, 0, 2 * Math.PI);
    ctx.fillStyle = "rgba(234, 88, 12, 0.85)";
    ctx.fill();
    ctx.lineWidth = 2 * dpr;
    ctx.strokeStyle = "#ffffff";
    ctx.stroke();
  }
  drawPolygonInProgress(ctx, toPx, dpr);
}

function drawPolygonInProgress(ctx, toPx, dpr) {
  if (!state.drawing.length) return;
  ctx.lineWidth = 2 * dpr;
  ctx.strokeStyle = "#9333ea";
  ctx.beginPath();
  state.drawing.forEach((q, i) => {
    const p = toPx(q[0], q[1]);
    if (i === 0) ctx.moveTo(p[0], p[1]);
    else ctx.lineTo(p[0], p[1]);
  });
  ctx.stroke();
  ctx.fillStyle = "#9333ea";
  for (const q of state.drawing) {
    const p = toPx(q[0], q[1]);
    ctx.fillRect(p[0] - 3 * dpr, p[1] - 3 * dpr, 6 * dpr, 6 * dpr);
  }
}

function redrawDrawingOnly() {
  // While drawing without a mesh, show the polygon on a blank view.
  if (state.mesh) return drawOverlay();
  const { ctx } = prepareCanvas($("overlay-canvas"));
  const t = currentTransform();
  drawPolygonInProgress(ctx, (x, y) => [t.sx + t.s * x, t.sy - t.s * y], t.dpr);
}

// ---------------------------------------------------------------------------------------------
// Pointer and keyboard interaction on the view

function screenToWorld(ev) {
  const canvas = $("mesh-canvas");
  const rect = canvas.getBoundingClientRect();
  const t = currentTransform();
  const px = (ev.clientX - rect.left) * t.dpr;
  const py = (ev.clientY - rect.top) * t.dpr;
  return { world: [(px - t.sx) / t.s, (t.sy - py) / t.s], px, py, t };
}

function hitDensityPoint(px, py, t) {
  let best = -1;
  let bestD = (10 * t.dpr) ** 2;
  state.sizes.forEach((s, i) => {
    const d = (t.sx + t.s * s.at[0] - px) ** 2 + (t.sy - t.s * s.at[1] - py) ** 2;
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  });
  return best;
}

function zoomAbout(factor, px, py) {
  const t = currentTransform();
  const z = Math.min(1e5, Math.max(0.05, state.view.zoom * factor));
  const p = [(px - t.sx) / t.s, (t.sy - py) / t.s];
  const s2 = t.fit * z;
  state.view = { zoom: z, center: [p[0] - (px - 0.5 * t.w) / s2, p[1] + (py - 0.5 * t.h) / s2] };
  renderView();
}

function panBy(dxPx, dyPx) {
  const t = currentTransform();
  const c = [(0.5 * t.w - t.sx) / t.s, (t.sy - 0.5 * t.h) / t.s];
  state.view = { zoom: state.view.zoom, center: [c[0] - dxPx / t.s, c[1] + dyPx / t.s] };
  renderView();
}

function setupStage() {
  const stage = $("stage");
  let drag = null;
  stage.addEventListener("pointerdown", (ev) => {
    const { world, px, py, t } = screenToWorld(ev);
    stage.setPointerCapture(ev.pointerId);
    const hit = hitDensityPoint(px, py, t);
    if (hit >= 0) {
      drag = { kind: "point", index: hit, moved: false };
      return;
    }
    if (state.mode === "density") {
      state.sizes.push({ at: world, ratio: state.grading });
      renderDensityList();
      drawOverlay();
      scheduleMesh();
      return;
    }
    if (state.mode === "draw") {
      addDrawingPoint(world, px, py, t);
      return;
    }
    drag = { kind: "pan", x: ev.clientX, y: ev.clientY };
  });
  stage.addEventListener("pointermove", (ev) => {
    if (!drag) return;
    if (drag.kind === "point") {
      state.sizes[drag.index].at = screenToWorld(ev).world;
      drag.moved = true;
      drawOverlay();
    } else {
      const dpr = window.devicePixelRatio || 1;
      panBy((ev.clientX - drag.x) * dpr, (ev.clientY - drag.y) * dpr);
      drag.x = ev.clientX;
      drag.y = ev.clientY;
    }
  });
  const end = () => {
    if (drag && drag.kind === "point" && drag.moved) {
      renderDensityList();
      scheduleMesh();
    }
    drag = null;
  };
  stage.addEventListener("pointerup", end);
  stage.addEventListener("pointercancel", end);
  stage.addEventListener(
    "wheel",
    (ev) => {
      ev.preventDefault();
      const { px, py } = screenToWorld(ev);
      zoomAbout(Math.exp(-ev.deltaY * 0.0015), px, py);
    },
    { passive: false },
  );
  stage.addEventListener("keydown", (ev) => {
    const step = 40 * (window.devicePixelRatio || 1);
    const t = currentTransform();
    const keys = {
      ArrowLeft: () => panBy(step, 0),
      ArrowRight: () => panBy(-step, 0),
      ArrowUp: () => panBy(0, step),
      ArrowDown: () => panBy(0, -step),
      "+": () => zoomAbout(1.25, t.w / 2, t.h / 2),
      "=": () => zoomAbout(1.25, t.w / 2, t.h / 2),
      "-": () => zoomAbout(0.8, t.w / 2, t.h / 2),
      0: () => fitView(),
      Enter: () => finishPolygon(),
      Escape: () => {
        state.drawing = [];
        redrawDrawingOnly();
      },
    };
    const f = keys[ev.key];
    if (f) {
      ev.preventDefault();
      f();
    }
  });
  stage.addEventListener("dragover", (ev) => ev.preventDefault());
  stage.addEventListener("drop", async (ev) => {
    ev.preventDefault();
    const file = ev.dataTransfer && ev.dataTransfer.files && ev.dataTransfer.files[0];
    if (file) loadShapeText(await file.text());
  });
  new ResizeObserver(() => (state.mesh ? renderView() : state.error ? drawErrorView() : null)).observe(stage);
}

function fitView() {
  state.view = { center: null, zoom: 1 };
  renderView();
}

function addDrawingPoint(world, px, py, t) {
  if (state.drawing.length >= 3) {
    const f = state.drawing[0];
    const d = (t.sx + t.s * f[0] - px) ** 2 + (t.sy - t.s * f[1] - py) ** 2;
    if (d < (10 * t.dpr) ** 2) return finishPolygon();
  }
  state.drawing.push(world);
  $("draw-finish").hidden = state.drawing.length < 3;
  redrawDrawingOnly();
}

function finishPolygon() {
  if (state.drawing.length < 3) return;
  const pts = state.drawing;
  state.drawing = [];
  $("draw-finish").hidden = true;
  const path = "M " + pts.map((p) => `${+p[0].toPrecision(6)} ${+p[1].toPrecision(6)}`).join(" L ") + " Z";
  $("shape-text").value = path;
  setShape({ boundary: [path] }, "custom");
  $("preset").value = "custom";
}

// ---------------------------------------------------------------------------------------------
// Shape text: JSON domain, SVG file, or path data

function loadShapeText(text) {
  const s = text.trim();
  $("shape-text").value = s;
  let domain;
  try {
    if (s.startsWith("{")) {
      domain = JSON.parse(s);
      if (!domain || !Array.isArray(domain.boundary)) throw new Error("the JSON domain needs a \"boundary\" array");
    } else if (s.startsWith("<")) {
      const doc = new DOMParser().parseFromString(s, "image/svg+xml");
      if (doc.querySelector("parsererror")) throw new Error("the SVG file does not parse");
      const ds = [...doc.querySelectorAll("path")].map((p) => p.getAttribute("d")).filter(Boolean);
      if (!ds.length) throw new Error("the SVG file has no <path> elements");
      domain = { boundary: ds.flatMap(splitLoops) };
    } else {
      domain = { boundary: splitLoops(s) };
    }
  } catch (e) {
    showError({ code: "INVALID_INPUT", message: e.message }, null);
    return;
  }
  $("preset").value = "custom";
  setShape(domain, "custom");
}

// Splits path data into loops at each absolute "M" (a relative "m" continues its loop's frame).
function splitLoops(d) {
  const parts = d.split(/(?=M)/).map((p) => p.trim()).filter(Boolean);
  return parts.length ? parts : [d];
}

// ---------------------------------------------------------------------------------------------
// Stats, charts, sparsity, legend

/** The stats list of the current mesh; `keepDraw` keeps the draw time shown (same picture). */
function showStats(keepDraw = false) {
  const m = state.mesh;
  const dl = $("stats");
  const drawn = keepDraw ? dl.querySelector('dd[data-stat="draw"]')?.textContent : null;
  dl.replaceChildren();
  const q = m.quality;
  let qmin = Infinity, qsum = 0;
  for (const v of q) {
    qmin = Math.min(qmin, v);
    qsum += v;
  }
  let amin = 180, amax = 0;
  for (const a of m.angles) {
    amin = Math.min(amin, a);
    amax = Math.max(amax, a);
  }
  const rows = [
    ["nodes", m.nodeCount],
    ["elements", m.elementCount],
    ["element", m.order === 2 ? "6-node" : "3-node"],
    ["min Q", qmin.toFixed(3)],
    ["mean Q", (qsum / Math.max(1, q.length)).toFixed(3)],
    ["min angle", `${amin.toFixed(1)}°`],
    ["max angle", `${amax.toFixed(1)}°`],
    // Figures of the numbering: pending while a deferred renumbering runs.
    ["bandwidth", m.renumberPending ? "…" : m.figures.bandwidth],
    ["profile", m.renumberPending ? "…" : m.figures.profile],
    ["time", `${(m.seconds * 1000).toFixed(0)} ms`],
    ["draw", drawn || "…"],
  ];
  const r = m.report;
  if (r && typeof r === "object") {
    if ("boundaryNodes" in r) rows.push(["boundary nodes", r.boundaryNodes]);
    if ("densityNodes" in r) rows.push(["density nodes", r.densityNodes]);
    if ("refinementNodes" in r) rows.push(["refinement nodes", r.refinementNodes]);
    if ("smoothingMoves" in r) rows.push(["smoothing moves", r.smoothingMoves]);
    if ("refinementComplete" in r) rows.push(["quality bound met", r.refinementComplete ? "yes" : "no (budget)"]);
  }
  for (const [k, v] of rows) {
    const div = document.createElement("div");
    const dt = document.createElement("dt");
    const dd = document.createElement("dd");
    dt.textContent = k;
    dd.textContent = String(v);
    dd.dataset.stat = k;
    div.append(dt, dd);
    dl.append(div);
  }
}

function histogram(canvas, values, lo, hi, bins, opts) {
  // Drawn in CSS pixels on a backing store of devicePixelRatio × that size (sharp on HiDPI).
  const dpr = window.devicePixelRatio || 1;
  const W = 480, H = 220;
  canvas.width = W * dpr;
  canvas.height = H * dpr;
  canvas.style.width = `${W}px`;
  const ctx = canvas.getContext("2d");
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, W, H);
  ctx.fillStyle = "#ffffff";
  ctx.fillRect(0, 0, W, H);
  const counts = new Array(bins).fill(0);
  for (const v of values) {
    const b = Math.min(bins - 1, Math.max(0, Math.floor(((v - lo) / (hi - lo)) * bins)));
    counts[b]++;
  }
  const max = Math.max(1, ...counts);
  const left = 40, bottom = 24, top = 10, right = 10;
  const bw = (W - left - right) / bins;
  for (let i = 0; i < bins; i++) {
    const hgt = ((H - top - bottom) * counts[i]) / max;
    ctx.fillStyle = opts.color(lo + ((i + 0.5) / bins) * (hi - lo));
    ctx.fillRect(left + i * bw + 1, H - bottom - hgt, bw - 2, hgt);
  }
  ctx.strokeStyle = "#475569";
  ctx.beginPath();
  ctx.moveTo(left, top);
  ctx.lineTo(left, H - bottom);
  ctx.lineTo(W - right, H - bottom);
  ctx.stroke();
  ctx.fillStyle = "#0f172a";
  ctx.font = "11px system-ui, sans-serif";
  ctx.textAlign = "center";
  for (const x of opts.ticks) ctx.fillText(String(x), left + ((x - lo) / (hi - lo)) * (W - left - right), H - 8);
  ctx.textAlign = "right";
  ctx.fillText(String(max), left - 4, top + 8);
  ctx.fillText("0", left - 4, H - bottom);
  if (opts.mark !== undefined) {
    const x = left + ((opts.mark - lo) / (hi - lo)) * (W - left - right);
    ctx.setLineDash([4, 3]);
    ctx.strokeStyle = "#b91c1c";
    ctx.beginPath();
    ctx.moveTo(x, top);
    ctx.lineTo(x, H - bottom);
    ctx.stroke();
    ctx.setLineDash([]);
  }
}

function qualityCss(q) {
  q = Math.min(1, Math.max(0, q || 0));
  for (let i = 1; i < QUALITY_STOPS.length; i++) {
    const [q1, c1] = QUALITY_STOPS[i];
    const [q0, c0] = QUALITY_STOPS[i - 1];
    if (q <= q1) {
      const t = (q - q0) / (q1 - q0);
      return `rgb(${c0.map((c, j) => Math.round(c + t * (c1[j] - c))).join(",")})`;
    }
  }
  return "rgb(26,152,80)";
}

function drawCharts() {
  const m = state.mesh;
  histogram($("q-hist"), m.quality, 0, 1, 20, { color: qualityCss, ticks: [0, 0.25, 0.5, 0.75, 1] });
  histogram($("angle-hist"), m.angles, 0, 180, 36, { color: () => "#2563eb", ticks: [0, 30, 60, 90, 120, 150, 180], mark: state.minAngle });
}

// The Sparsity tab's data, fetched when the tab is shown: the mesh's pattern (not computed for a
// mesh meshed while the tab was hidden) and the generator-order pattern (a second meshing run).
let beforeRequest = null;
async function ensureBefore() {
  if (!state.mesh || beforeRequest) return;
  const mesh = state.mesh;
  const withAfter = !mesh.sparsity;
  const withBefore = !state.before && state.renumber !== "none";
  if (!withAfter && !withBefore) return;
  beforeRequest = request({ type: "before", sparsitySize: 320, withAfter, withBefore }, (stage) => setProgress(`${stage}…`));
  try {
    const r = await beforeRequest;
    if (state.mesh === mesh) {
      if (r.after) mesh.sparsity = r.after;
      if (r.before) state.before = r.before;
      drawSparsity();
    }
  } catch (e) {
    if (!(e && (e.code === "CANCELLED" || e.code === "NO_MESH"))) showError(e, null);
  } finally {
    beforeRequest = null;
    setProgress("");
  }
}

function drawSparsity() {
  const m = state.mesh;
  const pendingBefore = !state.before && state.renumber !== "none";
  const before = state.before || { figures: m.figures, sparsity: m.sparsity };
  const put = (canvas, pixels) => {
    const size = Math.round(Math.sqrt(pixels.length / 4));
    canvas.width = size;
    canvas.height = size;
    canvas.getContext("2d").putImageData(new ImageData(new Uint8ClampedArray(pixels), size, size), 0, 0);
  };
  // A grey placeholder for a pattern still being computed.
  const pending = (id) => {
    const c = $(id);
    const ctx = c.getContext("2d");
    ctx.fillStyle = "#f1f5f9";
    ctx.fillRect(0, 0, c.width, c.height);
  };
  if (!pendingBefore && before.sparsity) put($("sp-before"), before.sparsity);
  else pending("sp-before");
  if (m.sparsity) put($("sp-after"), m.sparsity);
  else pending("sp-after"); // the tab was hidden when this mesh was made
  $("sp-after-caption").textContent = state.renumber === "none" ? "No renumbering" : `Renumbered (${state.renumber})`;
  const rows = [
    ["half bandwidth", "bandwidth", (x) => x],
    ["envelope Σ(i − fᵢ)", "envelope", (x) => x],
    ["profile (envelope + n)", "profile", (x) => x],
    ["max wavefront", "maxWavefront", (x) => x],
    ["RMS wavefront", "rmsWavefront", (x) => x.toFixed(2)],
  ];
  const tbody = $("figures").querySelector("tbody");
  tbody.replaceChildren();
  for (const [label, key, f] of rows) {
    const tr = document.createElement("tr");
    const th = document.createElement("th");
    th.scope = "row";
    th.textContent = label;
    const a = document.createElement("td");
    a.textContent = pendingBefore ? "…" : f(before.figures[key]);
    const b = document.createElement("td");
    b.textContent = f(m.figures[key]);
    b.dataset.figure = key;
    tr.append(th, a, b);
    tbody.append(tr);
  }
}

function updateLegend() {
  const legend = $("legend");
  legend.replaceChildren();
  if (state.fill === "quality") {
    const span = document.createElement("span");
    const bar = document.createElement("span");
    bar.className = "bar";
    bar.style.background = `linear-gradient(to right, ${QUALITY_STOPS.map(([q, c]) => `rgb(${c}) ${q * 100}%`).join(", ")})`;
    span.append("Q 0", bar, "1");
    legend.append(span);
  }
  if ((state.overlays.markers || state.fill === "marker") && state.mesh) {
    const seen = [...new Set(state.mesh.boundary.markers)].sort((a, b) => a - b);
    for (const mk of seen) {
      const s = document.createElement("span");
      const sw = document.createElement("span");
      sw.className = "swatch";
      sw.style.background = markerColor(mk);
      s.append(sw, `marker ${mk}`);
      legend.append(s);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Exports

function download(name, blob) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
}

async function exportAs(format) {
  const base = `p2mesh-${state.presetKey}-${state.order === 2 ? "p2" : "p1"}`;
  if (!state.mesh) return showError({ code: "NO_MESH", message: "there is no mesh to export yet" }, null);
  if (format === "png") {
    const src = $("mesh-canvas");
    const c = document.createElement("canvas");
    c.width = src.width;
    c.height = src.height;
    const ctx = c.getContext("2d");
    ctx.drawImage(src, 0, 0);
    ctx.drawImage($("overlay-canvas"), 0, 0);
    c.toBlob((b) => (b ? download(`${base}.png`, b) : showError({ code: "EXPORT", message: "the PNG could not be encoded" })), "image/png");
    return;
  }
  const types = { msh: "text/plain", vtu: "application/xml", svg: "image/svg+xml", json: "application/json" };
  try {
    const r = await request({ type: "export", format });
    download(`${base}.${format}`, new Blob([r.text], { type: types[format] }));
  } catch (e) {
    showError(e, null);
  }
}

// ---------------------------------------------------------------------------------------------
// Torsion and learning mode (wired when the binding has them)

async function runTorsion() {
  const tbody = $("torsion-table").querySelector("tbody");
  tbody.replaceChildren();
  const exact = exactTorsion(state.presetKey);
  $("torsion-exact").textContent = exact ? `Exact: J = ${exact.toFixed(10)} (π R⁴ / 2 for the unit disk)` : "No closed-form J for this shape.";
  setBusy(true, "torsion…");
  try {
    const hs = [state.h, state.h / 2, state.h / 4];
    // The skyline solver's cost follows the profile: never solve in the generator's numbering.
    const renumber = state.renumber === "none" ? "sloan" : state.renumber;
    const r = await request({ type: "torsion", domain: scaledDomain(), options: { ...meshOptions(), renumber }, hs }, (s) => setBusy(true, s));
    let prev = null;
    for (const row of r.results) {
      const tr = document.createElement("tr");
      const e = exact ? Math.abs(row.j - exact) : null;
      const err = e === null ? "—" : e.toExponential(2);
      // Observed order of convergence between successive h: log(e₁/e₂) / log(h₁/h₂).
      const rate = prev && e > 0 && prev.e > 0 ? (Math.log(prev.e / e) / Math.log(prev.h / row.h)).toFixed(2) : "—";
      prev = { e, h: row.h };
      for (const [v, key] of [[row.h.toPrecision(3)], [row.nodes], [Number(row.j).toFixed(10), "j"], [err], [rate]]) {
        const td = document.createElement("td");
        td.textContent = String(v);
        if (key) td.dataset.torsion = key;
        tr.append(td);
      }
      tbody.append(tr);
    }
    const last = r.results[r.results.length - 1];
    if (last && last.field) drawTorsionField($("torsion-canvas"), last.field);
  } catch (e) {
    showError(e, null);
  } finally {
    setBusy(false);
  }
}

// φ as flat-shaded sub-triangles plus contour lines (marching triangles, linear per sub-triangle).
function drawTorsionField(canvas, { coords, elements, order, phi }) {
  const ctx = canvas.getContext("2d");
  const W = canvas.width, H = canvas.height;
  ctx.fillStyle = "#fff";
  ctx.fillRect(0, 0, W, H);
  const t = fitTransform(meshBBox({ coords }), W, H, 1, { center: null, zoom: 1 });
  const px = (v) => [t.sx + t.s * coords[2 * v], t.sy - t.s * coords[2 * v + 1]];
  let max = 0;
  for (const v of phi) max = Math.max(max, v);
  if (!(max > 0)) return;
  const k = order === 2 ? 6 : 3;
  const subs = [];
  for (let e = 0; e + k <= elements.length; e += k) {
    const v = elements.subarray(e, e + k);
    if (k === 3) subs.push([v[0], v[1], v[2]]);
    else subs.push([v[0], v[3], v[5]], [v[3], v[1], v[4]], [v[5], v[4], v[2]], [v[3], v[4], v[5]]);
  }
  for (const s of subs) {
    const q = (phi[s[0]] + phi[s[1]] + phi[s[2]]) / (3 * max);
    ctx.fillStyle = `hsl(${220 - 200 * q}, 80%, ${92 - 40 * q}%)`;
    ctx.strokeStyle = ctx.fillStyle;
    ctx.beginPath();
    for (const v of s) ctx.lineTo(...px(v));
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
  }
  ctx.strokeStyle = "#1e293b";
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (let c = 1; c <= 12; c++) {
    const level = (c / 13) * max;
    for (const s of subs) {
      const pts = [];
      for (let i = 0; i < 3; i++) {
        const a = s[i], b = s[(i + 1) % 3];
        const fa = phi[a] - level, fb = phi[b] - level;
        if ((fa < 0) !== (fb < 0)) {
          const u = fa / (fa - fb);
          const [ax, ay] = px(a), [bx, by] = px(b);
          pts.push([ax + u * (bx - ax), ay + u * (by - ay)]);
        }
      }
      if (pts.length === 2) {
        ctx.moveTo(...pts[0]);
        ctx.lineTo(...pts[1]);
      }
    }
  }
  ctx.stroke();
}

// Learning mode: the generator's own record of a run (trace() in the binding), one step at a
// time, each step drawn by tiny-skia in the worker.
const learn = { steps: null, index: 0, key: null, playing: 0, rendering: false, wanted: -1, renders: 0 };
const LEARN_STAGES = [
  ["boundary-nodes", "Boundary nodes"],
  ["boundary-triangulation", "Triangulation"],
  ["density", "Density insertion"],
  ["refinement", "Refinement"],
  ["smoothing", "Smoothing"],
  ["curve-repair", "Curve repair"],
  ["mid-nodes", "Mid-nodes"],
  ["renumbering", "Renumbering"],
];
// Learning mode always shows 6-node elements, so that the mid-node step is there.
const learnRequest = () => ({ domain: scaledDomain(), options: { ...meshOptions(), order: 2 } });

async function loadLearn() {
  const req = learnRequest();
  const key = JSON.stringify(req);
  if (learn.key === key && learn.steps) return drawLearn();
  stopLearnPlay();
  learn.key = key;
  learn.steps = null;
  $("learn-message").hidden = true;
  $("learn-caption").textContent = "Recording the generator…";
  try {
    await workerReady;
    const r = await request({ type: "learn", ...req });
    if (learn.key !== key) return;
    learn.steps = r.steps;
    learn.index = 0;
    const slider = $("learn-slider");
    slider.max = String(r.steps.length - 1);
    slider.value = "0";
    for (const b of document.querySelectorAll("[data-learn-stage]")) {
      const first = r.steps.findIndex((s) => s.stage === b.dataset.learnStage);
      b.disabled = first < 0;
      b.dataset.first = String(first);
      b.title = first < 0 ? "this run has no such step" : `step ${first + 1}`;
    }
    drawLearn();
  } catch (e) {
    if (learn.key !== key) return;
    learn.key = null;
    const box = $("learn-message");
    box.hidden = false;
    box.textContent =
      e && e.code === "TOO_LARGE"
        ? "Learning mode records small meshes only (at most 4000 nodes): make the spacing h larger."
        : `${(e && e.code) || "ERROR"}: ${capitalise((e && e.message) || String(e))}`;
    $("learn-caption").textContent = "";
    $("learn-title").textContent = "";
    const { ctx, w, h } = prepareCanvas($("learn-canvas"));
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, w, h);
  }
}

// One sentence on what this step did.
function stepDetail(s) {
  switch (s.kind) {
    case "boundaryNodes":
      return `Loop ${s.loop + 1}: ${s.nodes} nodes on its curves.`;
    case "boundaryTriangulation":
      return `${s.nodes} nodes, ${s.elements} triangles inside the domain${s.densityPoints ? `, ${s.densityPoints} density point${s.densityPoints > 1 ? "s" : ""} (violet)` : ""}.`;
    case "insertion": {
      const why = { density: "passed the location, space and shape tests", circumcentre: "circumcentre of an element below the angle bound", "boundary-split": "splits a boundary edge on its curve" }[s.reason];
      return `Node ${s.node} (${why}): its cavity of ${s.cavity} triangle${s.cavity > 1 ? "s" : ""} (orange) becomes a fan of ${s.fan} around it (blue).`;
    }
    case "smoothing":
      return `Sweep ${s.sweep + 1} moved ${s.moved} node${s.moved === 1 ? "" : "s"} (green: old → new position).`;
    case "flips":
      return `${s.flips} edge flip${s.flips === 1 ? "" : "s"} restore the Delaunay property (new triangles outlined).`;
    case "midNodes":
      return `${s.nodes} nodes, ${s.elements} elements; ${s.boundaryMidNodes} mid-nodes lie on the boundary curves.`;
    case "renumbering": {
      const b = s.before, a = s.after;
      return `Method ${s.method}: bandwidth ${b.halfBandwidth} → ${a.halfBandwidth}, profile ${b.totalProfile} → ${a.totalProfile}, max wavefront ${b.maxWavefront} → ${a.maxWavefront} (sparsity before | after).`;
    }
    default:
      return "";
  }
}

function drawLearn() {
  const steps = learn.steps;
  if (!steps || !steps.length) return;
  const s = steps[learn.index];
  $("learn-slider").value = String(learn.index);
  $("learn-slider").setAttribute("aria-valuetext", `step ${learn.index + 1} of ${steps.length}: ${s.title}`);
  $("learn-title").textContent = `Step ${learn.index + 1} / ${steps.length}`;
  const cap = $("learn-caption");
  cap.replaceChildren();
  const head = document.createElement("strong");
  head.textContent = `${s.title} (${s.section})`;
  cap.append(head, ` ${s.caption} `, stepDetail(s));
  cap.dataset.stage = s.stage;
  $("learn-prev").disabled = learn.index === 0;
  $("learn-next").disabled = learn.index === steps.length - 1;
  for (const b of document.querySelectorAll("[data-learn-stage]")) b.setAttribute("aria-current", String(b.dataset.learnStage === s.stage));
  renderLearn(learn.index);
}

// Renders the wanted step; while one render is in flight only the latest wish is kept.
async function renderLearn(index) {
  learn.wanted = index;
  if (learn.rendering) return;
  learn.rendering = true;
  try {
    while (learn.wanted >= 0) {
      const i = learn.wanted;
      learn.wanted = -1;
      const canvas = $("learn-canvas");
      const { ctx, w, h, dpr } = prepareCanvas(canvas);
      let r;
      try {
        r = await request({ type: "learn-render", step: i, width: w, height: h, pixelRatio: dpr, focus: $("learn-focus").checked });
      } catch (e) {
        if (e && e.code === "NO_TRACE") {
          // The worker was restarted (a newer mesh request): record again.
          learn.key = null;
          learn.rendering = false;
          return loadLearn();
        }
        throw e;
      }
      if (canvas.width === r.width && canvas.height === r.height) {
        ctx.putImageData(new ImageData(r.pixels, r.width, r.height), 0, 0);
        canvas.dataset.step = String(i);
        learn.renders++;
      }
    }
  } catch (e) {
    showError(e, null);
  } finally {
    learn.rendering = false;
  }
}

function learnGo(i) {
  if (!learn.steps) return;
  learn.index = Math.max(0, Math.min(learn.steps.length - 1, i));
  drawLearn();
}

function stopLearnPlay() {
  clearInterval(learn.playing);
  learn.playing = 0;
  $("learn-play").textContent = "▶ Play";
  $("learn-play").setAttribute("aria-pressed", "false");
}

function toggleLearnPlay() {
  if (learn.playing) return stopLearnPlay();
  if (!learn.steps) return;
  if (learn.index >= learn.steps.length - 1) learnGo(0);
  $("learn-play").textContent = "⏸ Pause";
  $("learn-play").setAttribute("aria-pressed", "true");
  learn.playing = setInterval(() => {
    if (learn.index >= learn.steps.length - 1) return stopLearnPlay();
    learnGo(learn.index + 1);
  }, 350);
}

function setupLearn() {
  const bar = $("learn-stages");
  for (const [stage, label] of LEARN_STAGES) {
    const b = document.createElement("button");
    b.type = "button";
    b.textContent = label;
    b.dataset.learnStage = stage;
    b.disabled = true;
    b.addEventListener("click", () => learnGo(Number(b.dataset.first)));
    bar.append(b);
  }
  $("learn-next").addEventListener("click", () => learnGo(learn.index + 1));
  $("learn-prev").addEventListener("click", () => learnGo(learn.index - 1));
  $("learn-play").addEventListener("click", toggleLearnPlay);
  $("learn-slider").addEventListener("input", () => learnGo(Number($("learn-slider").value)));
  $("learn-focus").addEventListener("change", () => learn.steps && renderLearn(learn.index));
  $("learn-canvas").addEventListener("keydown", (ev) => {
    const moves = { ArrowRight: 1, ArrowDown: 1, ArrowLeft: -1, ArrowUp: -1, PageDown: 10, PageUp: -10 };
    if (ev.key in moves) learnGo(learn.index + moves[ev.key]);
    else if (ev.key === "Home") learnGo(0);
    else if (ev.key === "End") learnGo(Infinity);
    else if (ev.key === " ") toggleLearnPlay();
    else return;
    ev.preventDefault();
  });
  new ResizeObserver(() => {
    if (!$("panel-learn").hidden && learn.steps) renderLearn(learn.index);
  }).observe($("learn-canvas"));
}

// ---------------------------------------------------------------------------------------------
// Controls

const hToSlider = (h) => Math.log10(h);
function syncControls() {
  $("h").value = hToSlider(state.h);
  $("h-out").textContent = state.h.toPrecision(3);
  $("grading").value = state.grading;
  $("grading-out").textContent = state.grading.toFixed(2);
  $("min-angle").value = state.minAngle;
  $("min-angle-out").textContent = `${state.minAngle}°`;
  $("smooth").value = state.smooth;
  $("smooth-out").textContent = state.smooth;
  $("alpha").value = state.alpha;
  $("alpha-out").textContent = state.alpha.toFixed(2);
  renderDensityList();
}

function renderDensityList() {
  const ul = $("density-list");
  ul.replaceChildren();
  state.sizes.forEach((s, i) => {
    const li = document.createElement("li");
    li.textContent = `(${s.at[0].toFixed(3)}, ${s.at[1].toFixed(3)}) h = ${(s.ratio * state.h).toPrecision(3)}`;
    const b = document.createElement("button");
    b.type = "button";
    b.textContent = "×";
    b.setAttribute("aria-label", `Remove density point ${i + 1}`);
    b.addEventListener("click", () => {
      state.sizes.splice(i, 1);
      renderDensityList();
      drawOverlay();
      scheduleMesh();
    });
    li.append(b);
    ul.append(li);
  });
  if (!state.sizes.length) {
    const li = document.createElement("li");
    li.textContent = "none";
    ul.append(li);
  }
}

function setupControls() {
  const sel = $("preset");
  for (const [key, p] of Object.entries(PRESETS)) sel.append(new Option(p.label, key));
  sel.append(new Option("Custom shape", "custom"));
  sel.addEventListener("change", () => {
    if (sel.value === "custom") {
      $("custom-shape").open = true;
      return;
    }
    setShape(structuredClone(PRESETS[sel.value].domain), sel.value);
  });
  const slider = (id, apply) =>
    $(id).addEventListener("input", () => {
      apply(Number($(id).value));
      syncControls();
      scheduleMesh();
    });
  slider("h", (v) => (state.h = Math.pow(10, v)));
  slider("grading", (v) => {
    state.grading = v;
    for (const s of state.sizes) s.ratio = v;
  });
  slider("min-angle", (v) => (state.minAngle = v));
  slider("smooth", (v) => (state.smooth = v));
  slider("alpha", (v) => (state.alpha = v));
  for (const r of document.querySelectorAll('input[name="order"]')) {
    r.addEventListener("change", () => {
      state.order = Number(r.value);
      scheduleMesh(0);
    });
  }
  $("renumber").addEventListener("change", () => {
    state.renumber = $("renumber").value;
    scheduleMesh(0);
  });
  for (const r of document.querySelectorAll('input[name="mode"]')) {
    r.addEventListener("change", () => {
      state.mode = r.value;
      $("stage").className = `mode-${r.value}`;
      if (r.value !== "draw") {
        state.drawing = [];
        $("draw-finish").hidden = true;
        redrawDrawingOnly();
      }
    });
  }
  $("stage").className = "mode-pan";
  $("fill").addEventListener("change", () => {
    state.fill = $("fill").value;
    updateLegend();
    renderView();
  });
  const overlay = (id, key, needsRender) =>
    $(id).addEventListener("change", () => {
      state.overlays[key] = $(id).checked;
      updateLegend();
      needsRender ? renderView() : drawOverlay();
    });
  overlay("show-nodes", "nodes", true);
  overlay("show-markers", "markers", true);
  overlay("show-node-numbers", "nodeNumbers", false);
  overlay("show-element-numbers", "elementNumbers", false);
  $("remesh").addEventListener("click", () => scheduleMesh(0));
  $("cancel").addEventListener("click", cancelMesh);
  $("zoom-in").addEventListener("click", () => {
    const t = currentTransform();
    zoomAbout(1.25, t.w / 2, t.h / 2);
  });
  $("zoom-out").addEventListener("click", () => {
    const t = currentTransform();
    zoomAbout(0.8, t.w / 2, t.h / 2);
  });
  $("zoom-fit").addEventListener("click", fitView);
  $("density-centre").addEventListener("click", () => {
    // Keyboard route to a density point: at the view centre (then drag, or edit the shape's JSON).
    const t = currentTransform();
    state.sizes.push({ at: [(0.5 * t.w - t.sx) / t.s, (t.sy - 0.5 * t.h) / t.s], ratio: state.grading });
    renderDensityList();
    drawOverlay();
    scheduleMesh();
  });
  $("draw-finish").addEventListener("click", finishPolygon);
  $("shape-apply").addEventListener("click", () => loadShapeText($("shape-text").value));
  $("shape-file").addEventListener("change", async () => {
    const f = $("shape-file").files[0];
    if (f) loadShapeText(await f.text());
  });
  for (const b of document.querySelectorAll("[data-export]")) b.addEventListener("click", () => exportAs(b.dataset.export));
  $("torsion-run").addEventListener("click", runTorsion);
  setupLearn();
  setupTabs();
}

function setupTabs() {
  const tabs = [...document.querySelectorAll('[role="tab"]')];
  const select = (tab) => {
    for (const t of tabs) {
      const on = t === tab;
      t.setAttribute("aria-selected", String(on));
      t.tabIndex = on ? 0 : -1;
      $(t.getAttribute("aria-controls")).hidden = !on;
    }
    if (tab.id === "tab-mesh") renderView();
    if (tab.id === "tab-sparsity") ensureBefore();
    if (tab.id === "tab-learn" && state.features && state.features.learn) loadLearn();
    else stopLearnPlay();
  };
  tabs.forEach((tab, i) => {
    tab.addEventListener("click", () => select(tab));
    tab.addEventListener("keydown", (ev) => {
      const d = ev.key === "ArrowRight" ? 1 : ev.key === "ArrowLeft" ? -1 : 0;
      if (!d) return;
      const next = tabs[(i + d + tabs.length) % tabs.length];
      next.focus();
      select(next);
    });
  });
}

function applyFeatures(f) {
  state.features = f;
  $("torsion-unavailable").hidden = f.torsion;
  $("torsion-ui").hidden = !f.torsion;
  $("learn-unavailable").hidden = f.learn;
  $("learn-ui").hidden = !f.learn;
  for (const b of document.querySelectorAll("[data-export]")) {
    const fmt = b.dataset.export;
    if (fmt !== "png" && !f.exports[fmt]) {
      b.disabled = true;
      b.title = "not available in this build";
    }
  }
  const sel = $("renumber");
  for (const o of [...sel.options]) if (!f.methods.includes(o.value)) o.remove();
  if (![...sel.options].some((o) => o.value === state.renumber)) state.renumber = sel.value;
  sel.value = state.renumber;
}

async function main() {
  setupControls();
  setupStage();
  window.p2demo = { state, exportAs, runTorsion, learn };
  try {
    const info = await startWorker();
    applyFeatures(info.features);
    if (info.version) $("version").textContent = `p2mesh ${info.version}.`;
  } catch (e) {
    showError(e, null);
    return;
  }
  $("preset").value = state.presetKey;
  setShape(structuredClone(PRESETS[state.presetKey].domain), state.presetKey);
}

window.addEventListener("error", (ev) => showError({ code: "SCRIPT", message: ev.message }, null));
window.addEventListener("unhandledrejection", (ev) => showError({ code: "SCRIPT", message: String(ev.reason && ev.reason.message ? ev.reason.message : ev.reason) }, null));
main();
