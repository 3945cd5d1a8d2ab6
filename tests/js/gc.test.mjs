// Meshes that are never free()d are released when garbage-collected (wasm-bindgen's
// FinalizationRegistry): wasm memory stops growing once the collector runs, because the freed
// blocks are reused. Runs in a child `node --expose-gc`.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { fileURLToPath } from "node:url";

const PKG = fileURLToPath(new URL("../../pkg/", import.meta.url));

const SCRIPT = `
import { readFileSync } from "node:fs";
const p2 = await import(${JSON.stringify(PKG + "index.js")});
const wasm = p2.initSync(readFileSync(${JSON.stringify(PKG + "p2mesh_bg.wasm")}));
const domain = { boundary: ["M0 0 H1 V1 H0 Z"], h: 0.02 };
const collect = async () => { for (let i = 0; i < 3; i++) { globalThis.gc(); await new Promise((r) => setTimeout(r, 20)); } };
let nodes = 0;
const round = async (count) => { for (let i = 0; i < count; i++) nodes += p2.mesh(domain, { renumber: "none" }).nodeCount; await collect(); };
await round(10);
const before = wasm.memory.buffer.byteLength;
for (let r = 0; r < 8; r++) await round(10);
const after = wasm.memory.buffer.byteLength;
console.log(JSON.stringify({ before, after, nodes }));
`;

test("meshes left to the garbage collector are released", () => {
  const out = JSON.parse(
    execFileSync(process.execPath, ["--expose-gc", "--input-type=module", "-e", SCRIPT], { encoding: "utf8" }),
  );
  // 80 more meshes of ~3000 nodes each (~200 kB of arrays apiece) kept alive would need > 16 MB.
  assert.ok(out.nodes > 80 * 2000, `meshed ${out.nodes} nodes`);
  assert.ok(out.after - out.before < 4 << 20, `memory grew from ${out.before} to ${out.after} bytes`);
});
