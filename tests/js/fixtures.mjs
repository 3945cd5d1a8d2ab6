// Shared inputs of the node tests. README_DOMAIN is the domain the README's quick start meshes.
export const README_DOMAIN = {
  boundary: ["M0 0 H4 V4 H0 Z", "M3 2 A1 1 0 1 0 1 2 A1 1 0 1 0 3 2 Z"],
  h: 0.2,
};
export const README_OPTIONS = { order: 2, minAngle: 25, smooth: 5, renumber: "sloan" };

/** Area of the README domain: a 4×4 square minus a unit disk. */
export const README_AREA = 16 - Math.PI;

/** Twice the signed area of triangle (a, b, c) given node ids into coords. */
export function area2(coords, a, b, c) {
  const ax = coords[2 * a], ay = coords[2 * a + 1];
  return (coords[2 * b] - ax) * (coords[2 * c + 1] - ay) - (coords[2 * b + 1] - ay) * (coords[2 * c] - ax);
}

/**
 * Checks the layout of a mesh's arrays: types, lengths, ids in range, CCW corners, symmetric
 * neighbours across the shared side, -1 exactly on the boundary sides. Returns the corner area.
 */
export function checkLayout(assert, m) {
  const { coords, elements, neighbors, nodeMarkers, boundaryEdges } = m;
  assert.ok(coords instanceof Float64Array, "coords is a Float64Array");
  assert.ok(elements instanceof Uint32Array, "elements is a Uint32Array");
  assert.ok(neighbors instanceof Int32Array, "neighbors is an Int32Array");
  assert.ok(nodeMarkers instanceof Int32Array, "nodeMarkers is an Int32Array");
  assert.ok(boundaryEdges instanceof Uint32Array, "boundaryEdges is a Uint32Array");
  const k = m.order === 2 ? 6 : 3;
  const n = coords.length / 2;
  const ne = elements.length / k;
  assert.equal(m.nodeCount, n);
  assert.equal(m.elementCount, ne);
  assert.equal(neighbors.length, 3 * ne);
  assert.equal(nodeMarkers.length, n);
  assert.equal(boundaryEdges.length % (k === 6 ? 3 : 2), 0);
  let area = 0;
  let open = 0;
  for (let e = 0; e < ne; e++) {
    const v = elements.subarray(k * e, k * e + k);
    for (const id of v) assert.ok(id < n, `node id ${id} in range`);
    const a2 = area2(coords, v[0], v[1], v[2]);
    assert.ok(a2 > 0, `element ${e} is counter-clockwise`);
    area += a2 / 2;
    for (let i = 0; i < 3; i++) {
      const nb = neighbors[3 * e + i];
      if (nb === -1) {
        open++;
        continue;
      }
      assert.ok(nb >= 0 && nb < ne, "neighbour in range");
      const w = elements.subarray(k * nb, k * nb + k);
      const a = v[i], b = v[(i + 1) % 3];
      const j = [0, 1, 2].find((j) => w[j] === b && w[(j + 1) % 3] === a);
      assert.notEqual(j, undefined, `element ${e} side ${i} is shared with its neighbour`);
      assert.equal(neighbors[3 * nb + j], e, "adjacency is symmetric");
      if (k === 6) assert.equal(w[3 + j], v[3 + i], "neighbours share the mid-node");
    }
  }
  assert.equal(open, boundaryEdges.length / (k === 6 ? 3 : 2), "one boundary edge per open side");
  return area;
}

/**
 * Area enclosed by the boundary edges (domain on their left): the shoelace sum over the chords
 * and, for 3-id edges [a, b, mid], the parabolic segment through the mid-node (4/3 of the
 * triangle a, b, mid, on the side the mid-node lies).
 */
export function boundaryArea(m) {
  const { coords, boundaryEdges } = m;
  const be = m.order === 2 ? 3 : 2;
  let chords = 0;
  let curved = 0;
  for (let i = 0; i < boundaryEdges.length; i += be) {
    const a = boundaryEdges[i], b = boundaryEdges[i + 1];
    chords += (coords[2 * a] * coords[2 * b + 1] - coords[2 * b] * coords[2 * a + 1]) / 2;
    if (be === 3) curved -= (2 / 3) * area2(coords, a, b, boundaryEdges[i + 2]);
  }
  return { chords, curved: chords + curved };
}
