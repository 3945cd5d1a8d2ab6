// The points-only API of the built package: delaunator's layout, valid and Delaunay.
import { test } from "node:test";
import assert from "node:assert/strict";
import { p2 } from "./load.mjs";

function orient(c, a, b, d) {
  return (c[2 * b] - c[2 * a]) * (c[2 * d + 1] - c[2 * a + 1]) - (c[2 * b + 1] - c[2 * a + 1]) * (c[2 * d] - c[2 * a]);
}

test("delaunay(coords) gives CCW triangles, symmetric halfedges and a complete hull", () => {
  let s = 12345;
  const rnd = () => ((s = (s * 1103515245 + 12345) >>> 0) / 2 ** 32);
  const n = 2000;
  const coords = new Float64Array(2 * n);
  for (let i = 0; i < 2 * n; i++) coords[i] = rnd();
  const d = p2.delaunay(coords);
  assert.ok(d.triangles instanceof Uint32Array);
  assert.ok(d.halfedges instanceof Int32Array);
  assert.ok(d.hull instanceof Uint32Array);
  const nt = d.triangles.length / 3;
  // Euler: 2n − 2 − h triangles for n points with h on the hull.
  assert.equal(nt, 2 * n - 2 - d.hull.length);
  let open = 0;
  for (let e = 0; e < d.halfedges.length; e++) {
    const f = d.halfedges[e];
    if (f === -1) { open++; continue; }
    assert.equal(d.halfedges[f], e);
    // Twins join the same two points in opposite directions.
    const next = (x) => (x % 3 === 2 ? x - 2 : x + 1);
    assert.equal(d.triangles[f], d.triangles[next(e)]);
    assert.equal(d.triangles[next(f)], d.triangles[e]);
  }
  assert.equal(open, d.hull.length);
  for (let t = 0; t < nt; t++) {
    assert.ok(orient(coords, d.triangles[3 * t], d.triangles[3 * t + 1], d.triangles[3 * t + 2]) > 0);
  }
});

test("delaunay rejects non-finite coordinates with NON_FINITE and keeps working", () => {
  assert.throws(() => p2.delaunay(new Float64Array([0, 0, 1, NaN, 0, 1])), (e) => e.code === "NON_FINITE");
  assert.equal(p2.delaunay(new Float64Array([0, 0, 1, 0, 0, 1])).triangles.length, 3);
});
