// The outputs of a Mesh through the JS API: exports read back by meshio (an independent reader)
// and by fromMsh, pixels drawn by tiny-skia at the right places, renumbering as a permutation,
// stats consistent with the arrays, torsion of the unit disk against the exact J = π/2.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { p2 } from "./load.mjs";
import { README_DOMAIN, README_OPTIONS, area2, checkLayout } from "./fixtures.mjs";

const m1 = p2.mesh(README_DOMAIN, { order: 1, renumber: "none" });
const m2 = p2.mesh(README_DOMAIN, README_OPTIONS);

function meshioAvailable() {
  try {
    execFileSync("python3", ["-c", "import meshio"], { stdio: "ignore" });
    return true;
  } catch {
    return false;
  }
}
// CI installs meshio (scripts/setup.sh); elsewhere its absence skips the check instead of failing.
const MESHIO = meshioAvailable();
const needsMeshio = MESHIO || process.env.CI ? {} : { skip: "python3 -m pip install meshio to run this" };

test("MSH 4.1, MSH 2.2, VTK and VTU exports are read by meshio with the same counts", needsMeshio, () => {
  const dir = mkdtempSync(join(tmpdir(), "p2mesh-io-"));
  try {
    for (const [m, cell] of [[m1, "triangle"], [m2, "triangle6"]]) {
      const files = { "a.msh": m.toMsh(), "b.msh": m.toMsh("2.2"), "c.vtk": m.toVtk(), "d.vtu": m.toVtu() };
      for (const [name, text] of Object.entries(files)) writeFileSync(join(dir, name), text);
      const script = `
import json, sys, meshio
out = {}
for name in sys.argv[1:]:
    r = meshio.read(name)
    out[name.rsplit("/", 1)[-1]] = {"points": len(r.points),
        "cells": {c.type: len(c.data) for c in r.cells}}
print(json.dumps(out))`;
      const got = JSON.parse(
        execFileSync("python3", ["-c", script, ...Object.keys(files).map((f) => join(dir, f))], { encoding: "utf8" }),
      );
      for (const name of Object.keys(files)) {
        assert.equal(got[name].points, m.nodeCount, `${name} nodes`);
        assert.equal(got[name].cells[cell], m.elementCount, `${name} ${cell} cells (${JSON.stringify(got[name].cells)})`);
      }
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test("fromMsh reads back both MSH versions: same nodes, elements and markers", () => {
  for (const m of [m1, m2]) {
    for (const version of ["4.1", "2.2"]) {
      const back = p2.fromMsh(m.toMsh(version));
      assert.equal(back.order, m.order);
      assert.deepEqual(back.elements, m.elements, `elements survive MSH ${version}`);
      const a = m.coords, b = back.coords;
      assert.equal(b.length, a.length);
      for (let i = 0; i < a.length; i++) assert.ok(Math.abs(a[i] - b[i]) <= 1e-12 * (1 + Math.abs(a[i])));
      checkLayout(assert, back);
      back.free();
    }
  }
});

test("fromMsh rejects a broken file with INVALID_MESH and a line number", () => {
  let err;
  try {
    p2.fromMsh("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 1 2\n");
  } catch (e) {
    err = e;
  }
  assert.ok(err instanceof Error);
  assert.equal(err.code, "INVALID_MESH");
  assert.equal(typeof err.line, "number");
});

test("toJSON() is the JSON export as an object, so JSON.stringify(mesh) writes it", () => {
  const o = m2.toJSON();
  assert.equal(o.order, 2);
  assert.deepEqual(o.coords, Array.from(m2.coords));
  assert.deepEqual(o.elements, Array.from(m2.elements));
  assert.equal(JSON.stringify(m2), JSON.stringify(o));
});

test("toSvg() and toTriangle() give their texts", () => {
  const svg = m2.toSvg();
  assert.match(svg, /^<svg[\s>]/);
  assert.match(svg.trim(), /<\/svg>$/);
  const t = m1.toTriangle();
  // Triangle's .node header: <#nodes> <dim = 2> …; .ele header: <#elements> <nodes per element> …
  assert.deepEqual(t.node.trim().split(/\s+/).slice(0, 2).map(Number), [m1.nodeCount, 2]);
  const ele = t.ele.split("\n").find((l) => l.trim() && !l.trim().startsWith("#"));
  assert.deepEqual(ele.trim().split(/\s+/).slice(0, 2).map(Number), [m1.elementCount, 3]);
  assert.match(t.poly, /\d/);
});

test("render() draws with y up, fitted to the image: material filled, the hole left as background", () => {
  const W = 100, H = 100;
  const style = { background: "#102030", fill: "solid", fillColor: "#ff0000", edgeWidth: 0, boundary: false, padding: 8 };
  for (const m of [m1, m2]) {
    const px = m.render(W, H, style);
    assert.ok(px instanceof Uint8ClampedArray);
    assert.equal(px.length, W * H * 4);
    const at = (x, y) => Array.from(px.subarray(4 * (y * W + x), 4 * (y * W + x) + 4));
    for (let i = 3; i < px.length; i += 4) assert.equal(px[i], 255, "opaque");
    // The 4×4 square fills [8, 92]²: world (0.5, 0.5) is pixel (18, 81) (y up), inside the
    // material; world (2, 2) is the disk's centre, a hole; the image corner is outside.
    assert.deepEqual(at(18, 81), [255, 0, 0, 255], "material");
    assert.deepEqual(at(50, 50), [16, 32, 48, 255], "hole");
    assert.deepEqual(at(1, 1), [16, 32, 48, 255], "outside");
  }
});

test("render() rejects misspelt style keys and bad sizes, then keeps working", () => {
  for (const [w, h, style, code] of [
    [10, 10, { edgeColour: "#000000" }, "UNKNOWN_OPTION"],
    [0, 10, {}, "BAD_OPTION"],
    [10.5, 10, {}, "BAD_OPTION"],
    [10, 1e9, {}, "BAD_OPTION"],
    [10, 10, { fill: "plaid" }, "BAD_OPTION"],
  ]) {
    assert.throws(() => m1.render(w, h, style), (e) => e instanceof Error && e.code === code, JSON.stringify([w, h, style]));
  }
  assert.equal(m1.render(8, 8).length, 256);
});

test("render() reads a style key by key: types checked, the first wrong key in sorted order decides", () => {
  const same = (a, b) => a.length === b.length && a.every((v, i) => v === b[i]);
  for (const [style, code] of [
    [{ zoom: "x", edgeColour: "red" }, "UNKNOWN_OPTION"], // edgeColour sorts first
    [{ aaa: 1, background: 3 }, "UNKNOWN_OPTION"],
    [{ background: 3, zzz: 1 }, "BAD_OPTION"], // background sorts first
    [{ edgeWidth: "1" }, "BAD_OPTION"],
    [{ boundary: 1 }, "BAD_OPTION"],
    [{ background: "#12" }, "BAD_OPTION"],
    [{ markerColors: "#fff" }, "BAD_OPTION"],
    [{ markerColors: ["#fff", 3] }, "BAD_OPTION"],
    [{ center: [1] }, "BAD_OPTION"],
    [{ center: [0, 0], centre: [0, 0] }, "BAD_OPTION"],
    [{ zoom: NaN }, "BAD_OPTION"],
    [{ unknown: () => 1 }, "BAD_OPTION"], // not JSON data
  ]) {
    assert.throws(() => m2.render(16, 16, style), (e) => e.code === code, JSON.stringify(Object.keys(style)));
  }
  // Every key changes the picture (against the style without it), and its forms agree.
  const base = m2.render(40, 30);
  for (const [style, against] of [
    [{ background: "#102030" }, {}],
    [{ edgeColor: "#ff0000" }, {}],
    [{ edgeWidth: 2 }, {}],
    [{ fill: "solid" }, {}],
    [{ fill: "solid", fillColor: "#00ff00" }, { fill: "solid" }],
    [{ boundary: false }, {}],
    [{ boundaryWidth: 4 }, {}],
    [{ markerColors: ["#123456", "#abcdef80"] }, {}],
    [{ nodes: true }, {}],
    [{ nodes: true, nodeRadius: 3 }, { nodes: true }],
    [{ nodes: true, nodeColor: "#f00" }, { nodes: true }],
    [{ curved: false }, {}],
    [{ center: [1, 1] }, {}],
    [{ zoom: 2 }, {}],
    [{ padding: 0 }, {}],
    [{ pixelRatio: 2 }, {}],
    [{ minSidePixels: 20 }, {}],
  ]) {
    assert.ok(!same(m2.render(40, 30, style), m2.render(40, 30, against)), JSON.stringify(style));
  }
  const centred = m2.render(40, 30, { center: [1, 1], zoom: 2 });
  assert.ok(same(m2.render(40, 30, { center: new Float64Array([1, 1]), zoom: 2 }), centred), "center as a typed array");
  assert.ok(same(m2.render(40, 30, { centre: [1, 1], zoom: 2 }), centred), "centre is center");
  assert.ok(same(m2.render(40, 30, { center: null }), base), "center null fits the mesh");
});

test("stats, report and trace steps keep their keys in sorted order", () => {
  const sorted = (o, what) => {
    const keys = Object.keys(o);
    assert.deepEqual(keys, [...keys].sort(), what);
  };
  for (const m of [m1, m2]) {
    sorted(m.stats, "stats");
    sorted(m.report, "report");
  }
  const r = m2.stats.renumbering;
  for (const [o, what] of [[r, "renumbering"], [r.before, "before"], [r.after, "after"]]) sorted(o, what);
  assert.equal(m1.stats.renumbering, null);
  assert.ok(["halfBandwidth", "envelope", "totalProfile", "averageProfile", "maxWavefront", "rmsWavefront"].every((k) => k in m1.stats));
  const steps = p2.steps({ boundary: ["M0 0 H1 V1 H0 Z"], h: 0.25 }, { order: 2, renumber: "rcm" });
  const kinds = new Set(steps.map((s) => s.kind));
  for (const k of ["boundaryNodes", "boundaryTriangulation", "insertion", "smoothing", "midNodes", "renumbering"]) {
    assert.ok(kinds.has(k), `a ${k} step`);
  }
  for (const s of steps) sorted(s, s.kind);
  const t = m1.toTriangle();
  assert.deepEqual(Object.keys(t), ["ele", "node", "poly"]);
});

test("sparsity() marks the diagonal of the stiffness pattern", () => {
  const n = 64;
  const px = m1.sparsity(n);
  assert.equal(px.length, n * n * 4);
  for (let i = 0; i < n; i++) {
    const o = 4 * (i * n + i);
    assert.notDeepEqual(Array.from(px.subarray(o, o + 3)), [255, 255, 255], `diagonal pixel ${i} is set`);
  }
});

/** Element corner sets as sorted coordinate keys: invariant under any renumbering. */
function elementKeys(m) {
  const { coords, elements } = m;
  const k = m.nodesPerElement;
  const keys = [];
  for (let e = 0; e < m.elementCount; e++) {
    const pts = Array.from(elements.subarray(k * e, k * e + k), (v) => `${coords[2 * v]},${coords[2 * v + 1]}`);
    keys.push(pts.sort().join(";"));
  }
  return keys.sort();
}

test("renumber() permutes nodes and elements, keeps the input, and 'best' has the smallest profile", () => {
  const keys = elementKeys(m2);
  const before = m2.coords;
  const profiles = {};
  for (const method of ["paper", "rcm", "sloan", "best", "none"]) {
    const r = p2.renumber(m2, method);
    checkLayout(assert, r);
    r.validate();
    assert.deepEqual(elementKeys(r), keys, `${method} keeps every element's nodes`);
    const s = r.stats;
    assert.ok(s.renumbering, `${method} reports what it measured`);
    assert.equal(s.totalProfile, s.renumbering.after.totalProfile);
    profiles[method] = s.renumbering.after.totalProfile;
    r.free();
  }
  assert.deepEqual(m2.coords, before, "the input mesh is unchanged");
  assert.equal(profiles.best, Math.min(profiles.paper, profiles.rcm, profiles.sloan));
  assert.throws(() => p2.renumber(m2, "fastest"), (e) => e.code === "BAD_OPTION");
});

test("stats agree with the arrays: counts, Q range, smallest angle", () => {
  for (const m of [m1, m2]) {
    const s = m.stats;
    const q = m.quality;
    assert.equal(q.length, m.elementCount);
    assert.equal(s.elements, m.elementCount);
    assert.equal(s.nodes, m.nodeCount);
    assert.equal(s.order, m.order);
    assert.ok(Math.abs(s.qMin - Math.min(...q)) < 1e-12);
    assert.ok(s.qMin <= s.qMean && s.qMean <= 1);
    let minAngle = 180;
    const { coords, elements } = m;
    const k = m.nodesPerElement;
    for (let e = 0; e < m.elementCount; e++) {
      const v = [0, 1, 2].map((i) => elements[k * e + i]);
      for (let i = 0; i < 3; i++) {
        const [a, b, c] = [v[i], v[(i + 1) % 3], v[(i + 2) % 3]];
        const ux = coords[2 * b] - coords[2 * a], uy = coords[2 * b + 1] - coords[2 * a + 1];
        const wx = coords[2 * c] - coords[2 * a], wy = coords[2 * c + 1] - coords[2 * a + 1];
        const angle = (Math.atan2(Math.abs(ux * wy - uy * wx), ux * wx + uy * wy) * 180) / Math.PI;
        minAngle = Math.min(minAngle, angle);
      }
      assert.ok(area2(coords, v[0], v[1], v[2]) > 0);
    }
    assert.ok(Math.abs(s.minAngle - minAngle) < 1e-9, `stats.minAngle ${s.minAngle} = ${minAngle}`);
    assert.ok(s.minAngle >= 20, `the 25° bound holds up to smoothing (${s.minAngle})`);
    assert.equal(s.histogram.reduce((a, b) => a + b, 0), m.elementCount);
  }
});

test("torsion of the unit disk: J = π/2, far more accurate with curved 6-node elements", () => {
  const disk = { boundary: ["M1 0 A1 1 0 1 1 -1 0 A1 1 0 1 1 1 0 Z"], h: 0.1 };
  const err = {};
  for (const order of [1, 2]) {
    const m = p2.mesh(disk, { order });
    const t = m.torsion();
    assert.ok(t.phi instanceof Float64Array);
    assert.equal(t.phi.length, m.nodeCount);
    err[order] = Math.abs(t.j - Math.PI / 2);
    m.free();
  }
  assert.ok(err[2] < 2e-6, `P2 error ${err[2]} (the fem tests reach below 1e-6 at h = 0.1)`);
  assert.ok(err[2] < err[1] / 1000, `P2 error ${err[2]} ≪ P1 error ${err[1]}`);
});
