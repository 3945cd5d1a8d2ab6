// The JS API of the built package (pkg/) in Node 20: layout of the typed arrays, options
// checking, errors with codes, recovery after errors, memory release.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { p2 } from "./load.mjs";
import { README_DOMAIN, README_OPTIONS, README_AREA, boundaryArea, checkLayout } from "./fixtures.mjs";

const SQUARE = { boundary: ["M0 0 H1 V1 H0 Z"], h: 0.25 };

/** Runs `f`, expects a p2mesh Error with `code`, returns it. */
function throwsCode(f, code) {
  let caught;
  try {
    f();
  } catch (e) {
    caught = e;
  }
  assert.ok(caught instanceof Error, `expected an Error with code ${code}, got ${caught}`);
  assert.equal(caught.code, code, `code of "${caught.message}"`);
  assert.equal(typeof caught.message, "string");
  assert.ok(caught.message.length > 5);
  return caught;
}

test("version() is the package version", () => {
  const pkg = JSON.parse(readFileSync(new URL("../../package.json", import.meta.url), "utf8"));
  assert.equal(p2.version(), pkg.version);
});

test("misspelt option keys are rejected with UNKNOWN_OPTION and the key", () => {
  const e = throwsCode(() => p2.mesh(SQUARE, { minAngel: 20 }), "UNKNOWN_OPTION");
  assert.equal(e.key, "minAngel");
  assert.match(e.message, /minAngel/);
  throwsCode(() => p2.mesh(SQUARE, { order: 1, Smooth: 2 }), "UNKNOWN_OPTION");
});

test("option values out of range or of the wrong type are BAD_OPTION naming the option", () => {
  const cases = [
    [{ minAngle: 50 }, "minAngle"],
    [{ minAngle: "25" }, "minAngle"],
    [{ minAngle: NaN }, "minAngle"],
    [{ maxArea: -1 }, "maxArea"],
    [{ alpha: 0.5 }, "alpha"],
    [{ smooth: 1.5 }, "smooth"],
    [{ smooth: -1 }, "smooth"],
    [{ smoothBoundary: 1 }, "smoothBoundary"],
    [{ maxNodes: 2 }, "maxNodes"],
    [{ maxWork: 0.5 }, "maxWork"],
    [{ maxWork: 2 ** 60 }, "maxWork"],
    [{ order: 3 }, "order"],
    [{ renumber: "fast" }, "renumber"],
    [5, "options"],
    [[1, 2], "options"],
  ];
  for (const [options, name] of cases) {
    const e = throwsCode(() => p2.mesh(SQUARE, options), "BAD_OPTION");
    assert.equal(e.option, name, JSON.stringify(options));
  }
});

test("domain values that are not JSON data are errors, not crashes", () => {
  const cyclic = { boundary: ["M0 0 H1 V1 H0 Z"], h: 0.25 };
  cyclic.self = cyclic;
  throwsCode(() => p2.mesh(cyclic), "INVALID_DOMAIN");
  throwsCode(() => p2.mesh({ boundary: [() => 1], h: 0.2 }), "INVALID_DOMAIN");
  throwsCode(() => p2.mesh("{ not json"), "INVALID_DOMAIN");
  const e = throwsCode(() => p2.mesh({ boundary: ["M0 0 H1 V1 H0 Z"], h: NaN }), "BAD_SPACING");
  assert.match(e.message, /\bh\b/);
  throwsCode(() => p2.mesh({ boundary: [{ path: "M0 0 H1 V1 H0 Z", h: [0.1, Infinity] }] }), "BAD_SPACING");
});

test("the README domain meshes into valid typed arrays", () => {
  const m = p2.mesh(README_DOMAIN, README_OPTIONS);
  assert.equal(m.order, 2);
  assert.equal(m.nodesPerElement, 6);
  const area = checkLayout(assert, m);
  const b = boundaryArea(m);
  assert.ok(Math.abs(area - b.chords) < 1e-9 * README_AREA, `elements ${area} fill the boundary ${b.chords}`);
  assert.ok(Math.abs(area - README_AREA) < 0.2, `straight-sided area ${area} ≈ 16 − π`);
  // Boundary mid-nodes on the circle: the curved area is far closer to 16 − π than the chords'.
  assert.ok(Math.abs(b.curved - README_AREA) < 2e-3, `curved area ${b.curved} ≈ 16 − π = ${README_AREA}`);
  assert.ok(Math.abs(b.curved - README_AREA) < Math.abs(area - README_AREA) / 10);
  assert.ok(m.elementCount > 200, `${m.elementCount} elements at h = 0.2`);
  m.validate();
  m.free();
});

test("typed arrays are copies", () => {
  const m = p2.mesh(SQUARE);
  const c = m.coords;
  const x0 = c[0];
  c[0] = 1e9;
  assert.equal(m.coords[0], x0);
  assert.notEqual(m.coords, m.coords);
  m.free();
  assert.equal(c[1], c[1], "a copy outlives free()");
});

test("a malformed path gives INVALID_PATH with its place, and the next call succeeds", () => {
  const e = throwsCode(() => p2.mesh({ boundary: ["M0 0 H4 V4 H0 Z", "M 3 2 A 1 1 0 1"], h: 0.2 }), "INVALID_PATH");
  assert.equal(e.loopIndex, 1);
  assert.equal(typeof e.offset, "number");
  const m = p2.mesh(README_DOMAIN, README_OPTIONS);
  checkLayout(assert, m);
  m.free();
});

test("after every kind of error the module keeps working", () => {
  const bad = [
    [{ boundary: ["M0 0 L1 1 L1 0 L0 1 Z"], h: 0.1 }, "SELF_INTERSECTION"],
    [{ boundary: ["M0 0 H1 V1 H0 Z"], h: -1 }, "BAD_SPACING"],
    [{ boundary: ["M0 0 H1 V1 H0 Z"], h: 1e-4 }, "TOO_LARGE", { maxNodes: 1000 }],
    [{ boundary: ["M0 0 H1 V1 H0 Z"], h: 0.1 }, "WORK_BUDGET", { maxWork: 100 }],
    [{ boundary: ["M0 0 H1 V1 H0 Z"], h: 0.1, colour: 1 }, "UNKNOWN_OPTION"],
    [{ boundary: ["M0 0 H1 V1 H0 Z", "M 0.5 0.5 X"], h: 0.1 }, "INVALID_PATH"],
  ];
  for (const [domain, code, options] of bad) {
    const e = throwsCode(() => p2.mesh(domain, options), code);
    if (code === "SELF_INTERSECTION") assert.equal(e.at.length, 2);
    if (code === "WORK_BUDGET") assert.ok(e.used > e.limit && e.limit === 100, `${e.used} / ${e.limit}`);
    const m = p2.mesh(SQUARE);
    checkLayout(assert, m);
    m.free();
  }
});

test("maxWork counts operations: the work in the report is exactly enough, half of it is WORK_BUDGET", () => {
  const m = p2.mesh(SQUARE);
  const work = m.report.work;
  m.free();
  assert.ok(Number.isInteger(work) && work > 0, `work ${work}`);
  const again = p2.mesh(SQUARE, { maxWork: work });
  assert.equal(again.report.work, work);
  again.free();
  throwsCode(() => p2.mesh(SQUARE, { maxWork: Math.floor(work / 2) }), "WORK_BUDGET");
});

test("the default node caps keep a mesh inside wasm32 memory: 4e6 nodes (3-node), 3e6 corner nodes (6-node)", () => {
  // About 3.9e6 nodes: under the 3-node cap, over the 6-node one (refused by the estimate).
  const big = { boundary: ["M0 0 H1 V1 H0 Z"], h: 6e-4 };
  const e2 = throwsCode(() => p2.mesh(big, { order: 2 }), "TOO_LARGE");
  assert.match(e2.message, /limit is 3000000\b/);
  const e1 = throwsCode(() => p2.mesh({ ...big, h: 5.5e-4 }, { order: 1 }), "TOO_LARGE");
  assert.match(e1.message, /limit is 4000000\b/);
  // An explicit maxNodes wins over the default for either order.
  const e3 = throwsCode(() => p2.mesh(big, { order: 2, maxNodes: 1e7 / 7 }), "BAD_OPTION");
  assert.equal(e3.option, "maxNodes");
  const e4 = throwsCode(() => p2.mesh(big, { order: 2, maxNodes: 5000 }), "TOO_LARGE");
  assert.match(e4.message, /limit is 5000\b/);
});

test("a JSON string is accepted as the domain", () => {
  const a = p2.mesh(JSON.stringify(SQUARE));
  const b = p2.mesh(SQUARE);
  assert.deepEqual(a.coords, b.coords);
  assert.deepEqual(a.elements, b.elements);
  a.free();
  b.free();
});

test("errors in a JSON string are INVALID_DOMAIN, as natively, even where the object's are not", () => {
  // JSON text is parsed by JSON.parse in the wasm build: a number too large for an f64 becomes
  // Infinity there, which the object path calls BAD_SPACING; the native parser refuses the text.
  throwsCode(() => p2.mesh('{"boundary": ["M0 0 H1 V1 H0 Z"], "h": 1e400}'), "INVALID_DOMAIN");
  throwsCode(() => p2.mesh({ boundary: ["M0 0 H1 V1 H0 Z"], h: Infinity }), "BAD_SPACING");
  const e = throwsCode(() => p2.mesh('{"boundary": ["M0 0 H1 V1 H0 Z"], "h": 0.25,}'), "INVALID_DOMAIN");
  assert.match(e.message, /not valid JSON: \S/); // the engine's words after it
  throwsCode(() => p2.mesh('{"boundary": ["M0 0 H1 V1 H0 Z"], "hh": 0.25}'), "UNKNOWN_OPTION");
  const a = p2.mesh('{"boundary": [{"points": [[0, 0], [1.0000000000000002, -0.0], [1e0, 1], [0, 10e-1]]}], "h": 2.5e-1}');
  const b = p2.mesh({ boundary: [{ points: [[0, 0], [1.0000000000000002, -0], [1, 1], [0, 1]] }], h: 0.25 });
  assert.deepEqual(a.coords, b.coords);
  a.free();
  b.free();
});

test("meshing is deterministic", () => {
  const a = p2.mesh(README_DOMAIN, README_OPTIONS);
  const b = p2.mesh(README_DOMAIN, README_OPTIONS);
  assert.deepEqual(a.coords, b.coords);
  assert.deepEqual(a.elements, b.elements);
  a.free();
  b.free();
});

test("progress callback sees the stages in order, and its exceptions do not break meshing", () => {
  const stages = [];
  const m = p2.mesh(SQUARE, { order: 2 }, (p) => {
    stages.push(p.stage);
    throw new Error("ignored");
  });
  assert.equal(stages[0], "domain");
  assert.equal(stages.at(-1), "done");
  assert.ok(stages.includes("mesh"));
  m.free();
});

test("free() releases the mesh; using it afterwards throws instead of reading garbage", () => {
  const m = p2.mesh(SQUARE);
  m.free();
  assert.throws(() => m.coords);
});

test("trace() records the generator's steps in the paper's order and meshes like mesh()", () => {
  const options = { order: 2, renumber: "paper" };
  const t = p2.trace(SQUARE, options);
  try {
    const steps = t.steps;
    assert.equal(steps.length, t.stepCount);
    const order = ["boundary-nodes", "boundary-triangulation", "density", "refinement", "smoothing", "curve-repair", "mid-nodes", "renumbering"];
    const ranks = steps.map((s) => order.indexOf(s.stage));
    assert.ok(ranks.every((r, i) => r >= 0 && (i === 0 || ranks[i - 1] <= r)), "stages out of order");
    for (const s of steps) assert.match(s.section, /^§\d/, `${s.stage}: section`);
    const ins = steps.filter((s) => s.kind === "insertion");
    assert.ok(ins.length > 0 && ins.every((s) => s.cavity >= 1 && s.fan === s.cavity + 2), "fan = cavity + 2 triangles");
    const last = steps[steps.length - 1];
    assert.equal(last.kind, "renumbering");
    const m = p2.mesh(SQUARE, options);
    const tm = t.mesh;
    assert.deepEqual(Array.from(tm.coords), Array.from(m.coords), "tracing does not change the mesh");
    assert.deepEqual(Array.from(tm.elements), Array.from(m.elements));
    assert.equal(last.nodeOldToNew.length, m.nodeCount);
    const px = t.render(ins[0] ? steps.indexOf(ins[0]) : 0, 120, 80, 2);
    assert.equal(px.length, 120 * 80 * 4);
    assert.ok(px.some((v, i) => i % 4 !== 3 && v !== 255), "the step is drawn");
    throwsCode(() => t.render(steps.length, 10, 10), "BAD_OPTION");
    tm.free();
    m.free();
  } finally {
    t.free();
  }
  throwsCode(() => p2.trace({ boundary: ["M0 0 H1 V1 H0 Z"], h: 0.01 }), "TOO_LARGE");
  throwsCode(() => p2.steps(SQUARE, { minAngel: 3 }), "UNKNOWN_OPTION");
  assert.ok(p2.steps(SQUARE).length > 3, "steps() gives the summaries");
});

test("renumber(mesh(d, none), method) is mesh(d, method): the demo worker meshes then renumbers", () => {
  const same = (a, b) => a.length === b.length && a.every((v, i) => v === b[i]);
  for (const order of [1, 2]) {
    const plain = p2.mesh(README_DOMAIN, { order, renumber: "none" });
    for (const method of ["paper", "rcm", "sloan", "best"]) {
      const direct = p2.mesh(README_DOMAIN, { order, renumber: method });
      const after = p2.renumber(plain, method);
      for (const key of ["coords", "elements", "neighbors", "nodeMarkers", "boundaryEdges", "boundaryMarkers"]) {
        assert.ok(same(after[key], direct[key]), `order ${order}, ${method}: ${key}`);
      }
      assert.deepEqual(after.report, direct.report);
      assert.ok(!same(after.elements, plain.elements), `order ${order}, ${method} changes the numbering`);
      direct.free();
      after.free();
    }
    plain.free();
  }
});
