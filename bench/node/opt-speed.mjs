// Speed of one wasm build of the package (scripts/size.sh runs it on every opt-level): CPU time
// of p2mesh's quality mesh of the unit square (~10^5 elements, 25°, one sweep, no renumbering)
// and of rendering the ~20 000-element plate at 800 × 600 (3-node, and 6-node with curved sides:
// the path still drawn by tiny-skia), the best of 5 after one warm-up.
//   node opt-speed.mjs DIR     (DIR holds p2mesh.js and p2mesh_bg.wasm, wasm-bindgen --target web)
import { readFileSync } from "node:fs";
import { pathToFileURL } from "node:url";

const dir = process.argv[2];
const lib = await import(pathToFileURL(`${dir}/p2mesh.js`).href);
lib.initSync({ module: readFileSync(`${dir}/p2mesh_bg.wasm`) });
const cpu = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; };
const best = (f) => { f(); let b = Infinity; for (let i = 0; i < 5; i++) { const t = cpu(); f(); b = Math.min(b, cpu() - t); } return b; };
const square = { boundary: ["M0 0 H1 V1 H0 Z"], h: Math.sqrt(2.7 / 1e5) };
const plate = { boundary: ["M0 0 H4 V4 H0 Z", "M3 2 A1 1 0 1 0 1 2 A1 1 0 1 0 3 2 Z"], h: 0.042 };
const mesh_ms = best(() => lib.mesh(square, { smooth: 1, renumber: "none" }).free());
let render_ms = null;
const m = lib.mesh(plate, { smooth: 3, renumber: "paper" });
if (typeof m.render === "function") render_ms = best(() => m.render(800, 600, { fill: "quality", padding: 8 }));
m.free();
let render6_ms = null;
const m6 = lib.mesh(plate, { order: 2, smooth: 3, renumber: "paper" });
if (typeof m6.render === "function") render6_ms = best(() => m6.render(800, 600, { fill: "quality", padding: 8 }));
m6.free();
console.log(JSON.stringify({ mesh_ms, render_ms, render6_ms }));
