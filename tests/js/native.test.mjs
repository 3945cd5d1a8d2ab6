// Determinism across targets: the same domain and options give the same mesh, byte for byte,
// from the wasm package in Node and from the native CLI (`p2mesh mesh`, built with cargo), for
// every fixture (curves, holes, sharp angles, the torture set) and both orders; inputs the
// mesher refuses get the same error code from both. MSH 4.1 text carries every coordinate in its
// shortest round-trip form, so equal text means equal bits.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync, spawnSync } from "node:child_process";
import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { fileURLToPath } from "node:url";
import { join } from "node:path";
import { p2 } from "./load.mjs";

const ROOT = fileURLToPath(new URL("../../", import.meta.url));
const FIXTURES = [join(ROOT, "tests/fixtures"), join(ROOT, "tests/fixtures/torture")].flatMap((dir) =>
  readdirSync(dir)
    .filter((f) => f.endsWith(".json"))
    .sort()
    .map((f) => join(dir, f)),
);
// The CLI's and the wasm build's default node caps differ (10M and 4M); the test sets one.
const MAX_NODES = 4_000_000;

/** The native CLI of the test profile (a no-op build when the native test step made it). */
function nativeCli() {
  execFileSync("cargo", ["build", "--quiet", "--profile", "ci", "--bin", "p2mesh"], { cwd: ROOT, stdio: "inherit" });
  const target = process.env.CARGO_TARGET_DIR || join(ROOT, "target");
  return join(target, "ci", "p2mesh");
}

function native(cli, file, order) {
  const args = ["mesh", file, "--order", String(order), "--max-nodes", String(MAX_NODES), "--format", "msh"];
  const r = spawnSync(cli, args, { encoding: "utf8", maxBuffer: 1 << 30 });
  if (r.status === 0) return { msh: r.stdout };
  const code = /error ([A-Z_]+):/.exec(r.stderr);
  assert.ok(code, `native CLI failed without an error code on ${file}: ${r.stderr}`);
  return { code: code[1] };
}

function wasm(file, order) {
  try {
    return { msh: p2.mesh(readFileSync(file, "utf8"), { order, maxNodes: MAX_NODES }).toMsh() };
  } catch (e) {
    assert.ok(typeof e.code === "string", `wasm threw without a code on ${file}: ${e}`);
    return { code: e.code };
  }
}

test("native and wasm give the same mesh byte for byte (every fixture, orders 1 and 2)", () => {
  const cli = nativeCli();
  let meshes = 0;
  for (const file of FIXTURES) {
    for (const order of [1, 2]) {
      const n = native(cli, file, order);
      const w = wasm(file, order);
      const name = `${file.slice(ROOT.length)} order ${order}`;
      if (n.code || w.code) {
        assert.equal(w.code, n.code, `${name}: the same error`);
        continue;
      }
      // Not assert.equal on the whole text: a failure names the first differing line.
      if (n.msh !== w.msh) {
        const a = n.msh.split("\n");
        const b = w.msh.split("\n");
        const i = a.findIndex((line, k) => line !== b[k]);
        assert.fail(`${name}: native and wasm differ from line ${i + 1}: ${a[i]} | ${b[i]}`);
      }
      meshes++;
    }
  }
  // Most fixtures mesh (the torture set also holds inputs that must be refused).
  assert.ok(meshes >= 30, `${meshes} meshes compared`);
});

test("native and wasm give the same mesh byte for byte when density insertion goes tile by tile", () => {
  // A uniform spacing and more than 32 768 expected nodes: the unit square at h = 0.005 is
  // refined in 4 × 4 tiles (Report::density_tiles), a path no fixture takes.
  const cli = nativeCli();
  const dir = mkdtempSync(join(tmpdir(), "p2mesh-tiles-"));
  const file = join(dir, "square.json");
  writeFileSync(file, JSON.stringify({ boundary: ["M0 0 H1 V1 H0 Z"], h: 0.005 }));
  try {
    const m = p2.mesh(readFileSync(file, "utf8"), { order: 1, maxNodes: MAX_NODES });
    assert.equal(m.report.densityTiles, 16);
    const n = native(cli, file, 1);
    assert.ok(n.msh, `native: ${n.code}`);
    assert.ok(n.msh === m.toMsh(), "native and wasm differ on the tiled square");
    m.free?.();
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
