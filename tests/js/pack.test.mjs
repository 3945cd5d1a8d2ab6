// The packed tarball: `npm pack` of the repository, installed into an empty folder with npm, then
// used by a plain Node script: `await init()`, and `initSync` with the file bytes, meshing the
// README's domain; a malformed path gives INVALID_PATH and the next call succeeds.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdtempSync, rmSync, writeFileSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { README_DOMAIN, README_OPTIONS } from "./fixtures.mjs";

const ROOT = fileURLToPath(new URL("../../", import.meta.url));
let dir, tarball, files;

const npm = (args, cwd) => execFileSync("npm", args, { cwd, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });

before(() => {
  dir = mkdtempSync(join(tmpdir(), "p2mesh-pack-"));
  const out = JSON.parse(npm(["pack", "--json", "--pack-destination", dir], ROOT));
  tarball = join(dir, out[0].filename);
  files = out[0].files.map((f) => f.path).sort();
  const app = join(dir, "app");
  execFileSync("mkdir", ["-p", app]);
  writeFileSync(join(app, "package.json"), JSON.stringify({ name: "app", private: true, type: "module" }));
  npm(["install", "--no-audit", "--no-fund", "--offline", tarball], app);
});
after(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

test("the tarball holds exactly the package files", () => {
  for (const f of ["package.json", "README.md", "pkg/index.js", "pkg/index.d.ts", "pkg/p2mesh.js", "pkg/p2mesh.d.ts",
    "pkg/p2mesh_bg.wasm", "pkg/mesher.js", "pkg/mesher.d.ts", "pkg/worker.js"]) {
    assert.ok(files.includes(f), `${f} is packed (files: ${files.join(", ")})`);
  }
  for (const f of files) {
    assert.ok(!/^(src|target|tests|scripts|node_modules|www)\//.test(f), `${f} should not be packed`);
  }
});

/** Writes `code` as app/NAME.mjs, runs it with node, returns its JSON output. */
function run(name, code) {
  const app = join(dir, "app");
  writeFileSync(join(app, name), code);
  return JSON.parse(execFileSync(process.execPath, [name], { cwd: app, encoding: "utf8" }));
}

const USE = `
const domain = ${JSON.stringify(README_DOMAIN)};
const options = ${JSON.stringify(README_OPTIONS)};
const out = { version: version() };
try {
  mesh({ boundary: ["M0 0 H4 V4 H0 Z", "M 3 2 A 1 1 0 1"], h: 0.2 }, options);
} catch (e) {
  out.bad = { isError: e instanceof Error, code: e.code, message: e.message };
}
try {
  const m = mesh(domain, options);
  out.mesh = {
    order: m.order, nodeCount: m.nodeCount, elementCount: m.elementCount,
    types: [m.coords, m.elements, m.neighbors, m.nodeMarkers, m.boundaryEdges].map((a) => a.constructor.name),
    lens: [m.coords.length, m.elements.length, m.neighbors.length],
    finite: m.coords.every(Number.isFinite),
    idsInRange: m.elements.every((v) => v < m.nodeCount),
  };
  m.free();
} catch (e) {
  out.error = { code: e.code, message: e.message };
}
console.log(JSON.stringify(out));
`;

function check(out) {
  assert.match(out.version, /^\d+\.\d+\.\d+/);
  assert.equal(out.error, undefined, JSON.stringify(out.error));
  assert.deepEqual(out.bad && [out.bad.isError, out.bad.code], [true, "INVALID_PATH"]);
  const m = out.mesh;
  assert.equal(m.order, 2);
  assert.deepEqual(m.types, ["Float64Array", "Uint32Array", "Int32Array", "Int32Array", "Uint32Array"]);
  assert.deepEqual(m.lens, [2 * m.nodeCount, 6 * m.elementCount, 3 * m.elementCount]);
  assert.ok(m.elementCount > 200);
  assert.ok(m.finite && m.idsInRange);
}

test("installed package: `await init()` then mesh() in Node", () => {
  check(run("with-init.mjs", `import init, { mesh, version } from "p2mesh";\nawait init();\n${USE}`));
});

test("installed package: initSync with the .wasm bytes", () => {
  const out = run(
    "with-init-sync.mjs",
    `import { initSync, mesh, version } from "p2mesh";
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
initSync(readFileSync(fileURLToPath(import.meta.resolve("p2mesh/p2mesh_bg.wasm"))));
${USE}`,
  );
  check(out);
});

test("installed package: the worker entry and the types resolve", () => {
  const out = run(
    "resolve.mjs",
    `const w = await import("p2mesh/worker");
console.log(JSON.stringify({ createMesher: typeof w.createMesher, types: import.meta.resolve("p2mesh") }));`,
  );
  assert.equal(out.createMesher, "function");
  const pkg = JSON.parse(readFileSync(join(dir, "app/node_modules/p2mesh/package.json"), "utf8"));
  assert.equal(pkg.types, "./pkg/index.d.ts");
});

test("installed package: the README's TypeScript usage type-checks under --strict", () => {
  const app = join(dir, "app");
  writeFileSync(
    join(app, "check.ts"),
    `import init, { mesh, renumber, fromMsh, initSync, version, type Domain, type MeshOptions, type P2meshError } from "p2mesh";
import { createMesher, type MeshResult } from "p2mesh/worker";
await init();
const domain: Domain = ${JSON.stringify(README_DOMAIN)};
const options: MeshOptions = ${JSON.stringify(README_OPTIONS)};
const m = mesh(domain, options);
const xs: Float64Array = m.coords;
const ids: Uint32Array = m.elements;
const nb: Int32Array = m.neighbors;
const q: Float64Array = m.quality;
const px: Uint8ClampedArray = m.render(64, 64, { fill: "quality" });
const r = renumber(m, "rcm");
const back = fromMsh(r.toMsh("2.2"));
const s: string = m.toVtu() + m.toSvg() + version();
try { mesh("{}"); } catch (e) { const code: string = (e as P2meshError).code; void code; }
const mesher = createMesher();
const res: Promise<MeshResult> = mesher.mesh(domain, { order: 2 }, { onProgress: (p) => p.stage, formats: ["msh"] });
void [xs, ids, nb, q, px, back, s, res, initSync];
// @ts-expect-error a misspelt option key is a type error too
mesh(domain, { minAngel: 20 });
m.free();
`,
  );
  const tsc = fileURLToPath(new URL("../../node_modules/typescript/bin/tsc", import.meta.url));
  const run = () => execFileSync(
    process.execPath,
    [tsc, "--noEmit", "--strict", "--module", "nodenext", "--moduleResolution", "nodenext", "--target", "es2022",
      "--lib", "es2022,dom,esnext.disposable", "check.ts"],
    { cwd: app, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] },
  );
  try {
    run();
  } catch (e) {
    assert.fail(`tsc found type errors:\n${e.stdout}${e.stderr}`);
  }
});
