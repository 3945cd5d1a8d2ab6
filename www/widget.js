// The embeddable torsion calculator: one shape, one h, one J. Uses the demo's worker.
// URL parameters: ?shape=disk|square|rect|triangle&h=0.1&order=2 (and ?pkg= like the demo).
const SHAPES = {
  disk: { path: "M 1 0 A 1 1 0 0 1 -1 0 A 1 1 0 0 1 1 0 Z", exact: Math.PI / 2 },
  square: { path: "M 0 0 L 1 0 L 1 1 L 0 1 Z", exact: 0.14057701496 },
  rect: { path: "M 0 0 L 2 0 L 2 1 L 0 1 Z", exact: 0.45736335 },
  triangle: { path: `M 0 0 L 1 0 L 0.5 ${Math.sqrt(3) / 2} Z`, exact: Math.sqrt(3) / 80 },
};
const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
for (const [key, id] of [["shape", "shape"], ["h", "h"], ["order", "order"]]) if (params.has(key)) $(id).value = params.get(key);

const url = new URL("./worker.js", import.meta.url);
if (params.get("pkg")) url.searchParams.set("pkg", params.get("pkg"));
url.searchParams.set("warmup", "0"); // the warm-up step is the mesh view's; the widget never draws
const worker = new Worker(url, { type: "module" });
let features = null;
let nextId = 1;
const waiting = new Map();
worker.onmessage = (ev) => {
  const d = ev.data;
  if (d.type === "ready") {
    features = d.features;
    if (!features.torsion) show("Torsion: not available in this build (the binding has no torsion()).", true);
    return;
  }
  if (d.type === "fatal") return show(d.error.message, true);
  const w = waiting.get(d.id);
  if (!w) return;
  if (d.type === "progress") return show(`${d.stage}…`);
  waiting.delete(d.id);
  d.type === "result" ? w.ok(d) : w.fail(d.error);
};

function show(text, error = false) {
  $("result").textContent = text;
  $("result").className = error ? "err" : "";
}

$("solve").addEventListener("click", async () => {
  if (features && !features.torsion) return;
  const shape = SHAPES[$("shape").value] || SHAPES.disk;
  const h = Number($("h").value);
  if (!(h >= 0.01 && h <= 0.5)) return show("h must be between 0.01 and 0.5.", true);
  const id = nextId++;
  try {
    const r = await new Promise((ok, fail) => {
      waiting.set(id, { ok, fail });
      worker.postMessage({ id, type: "torsion", domain: { boundary: [shape.path], h }, options: { order: Number($("order").value), renumber: "sloan" }, hs: [h] });
    });
    const { j, nodes } = r.results[0];
    show(`J = ${j.toFixed(10)} (${nodes} nodes); exact ${shape.exact.toFixed(10)}, error ${Math.abs(j - shape.exact).toExponential(2)}`);
    $("result").dataset.j = String(j);
  } catch (e) {
    show(`${e.code || "ERROR"}: ${e.message}`, true);
  }
});
