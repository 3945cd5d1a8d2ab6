// A stand-in for the wasm package with the same JS API, for developing the page before the
// binding and the mesher exist. It "meshes" a structured grid over the shape's polygon and draws
// with OffscreenCanvas. Used only when the page is opened with ?pkg=/mock/p2mesh.js (the page
// tests never use it unless P2MESH_E2E_MOCK=1).

export default async function init() {}
export const version = () => "mock";
export const RENUMBER_METHODS = ["paper", "rcm", "sloan", "none"];

function err(code, message, extra = {}) {
  const e = new Error(message);
  e.code = code;
  Object.assign(e, extra);
  return e;
}

function polygonOf(d) {
  const nums = (d.match(/-?\d*\.?\d+(?:e[-+]?\d+)?/gi) || []).map(Number);
  const pts = [];
  for (let i = 0; i + 1 < nums.length; i += 2) pts.push([nums[i], nums[i + 1]]);
  return { pts, exact: /^[\sMLZ\d.eE+-]*$/i.test(d) };
}

function cross(a, b, c, d) {
  const o = (p, q, r) => Math.sign((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
  return o(a, b, c) * o(a, b, d) < 0 && o(c, d, a) * o(c, d, b) < 0;
}

function inside(p, poly) {
  let c = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const [xi, yi] = poly[i], [xj, yj] = poly[j];
    if (yi > p[1] !== yj > p[1] && p[0] < ((xj - xi) * (p[1] - yi)) / (yj - yi) + xi) c = !c;
  }
  return c;
}

export class Mesh {
  constructor(coords, elements, order) {
    this.coords = coords;
    this.elements = elements;
    this.order = order;
    this.nodeCount = coords.length / 2;
    this.elementCount = elements.length / (order === 2 ? 6 : 3);
    this.report = { boundaryNodes: 0, densityNodes: 0, refinementNodes: 0, refinementComplete: true };
  }
  render(w, h, style) {
    const c = new OffscreenCanvas(w, h);
    const ctx = c.getContext("2d");
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, w, h);
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (let i = 0; i < this.coords.length; i += 2) {
      x0 = Math.min(x0, this.coords[i]);
      x1 = Math.max(x1, this.coords[i]);
      y0 = Math.min(y0, this.coords[i + 1]);
      y1 = Math.max(y1, this.coords[i + 1]);
    }
    const pad = (style.padding ?? 8) * (style.pixelRatio ?? 1);
    const s = Math.min((w - 2 * pad) / (x1 - x0), (h - 2 * pad) / (y1 - y0)) * (style.zoom ?? 1);
    const [cx, cy] = style.center || [(x0 + x1) / 2, (y0 + y1) / 2];
    const k = this.order === 2 ? 6 : 3;
    ctx.strokeStyle = "#334155";
    ctx.fillStyle = "#a6d96a";
    for (let e = 0; e < this.elementCount; e++) {
      ctx.beginPath();
      for (let i = 0; i < 3; i++) {
        const v = this.elements[k * e + i];
        ctx.lineTo(w / 2 + s * (this.coords[2 * v] - cx), h / 2 - s * (this.coords[2 * v + 1] - cy));
      }
      ctx.closePath();
      ctx.fill();
      ctx.stroke();
    }
    return new Uint8Array(ctx.getImageData(0, 0, w, h).data.buffer);
  }
  toMsh() {
    const n = this.nodeCount;
    let s = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" + n + "\n";
    for (let i = 0; i < n; i++) s += `${i + 1} ${this.coords[2 * i]} ${this.coords[2 * i + 1]} 0\n`;
    s += "$EndNodes\n$Elements\n" + this.elementCount + "\n";
    for (let e = 0; e < this.elementCount; e++) s += `${e + 1} 2 0 ${[0, 1, 2].map((i) => this.elements[3 * e + i] + 1).join(" ")}\n`;
    return s + "$EndElements\n";
  }
  toVtu() {
    return `<?xml version="1.0"?><VTKFile type="UnstructuredGrid"><UnstructuredGrid><Piece NumberOfPoints="${this.nodeCount}" NumberOfCells="${this.elementCount}"></Piece></UnstructuredGrid></VTKFile>`;
  }
  toSvg() {
    return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1 1"><path d="M0 0L1 0L0 1Z"/></svg>`;
  }
  toJSON() {
    return JSON.stringify({ coords: Array.from(this.coords), elements: Array.from(this.elements), order: this.order });
  }
  free() {}
}

export function mesh(domain, options = {}, progress) {
  if (typeof domain === "string") domain = JSON.parse(domain);
  progress?.({ stage: "domain" });
  const loops = domain.boundary.map((l) => (typeof l === "string" ? l : l.path));
  const polys = loops.map(polygonOf);
  polys.forEach((p, li) => {
    if (!p.exact) return;
    const q = p.pts;
    for (let i = 0; i < q.length; i++) {
      for (let j = i + 2; j < q.length; j++) {
        if (i === 0 && j === q.length - 1) continue;
        const a = q[i], b = q[(i + 1) % q.length], c = q[j], d = q[(j + 1) % q.length];
        if (cross(a, b, c, d)) {
          throw err("SELF_INTERSECTION", `boundary ${li} crosses or touches itself near (${(a[0] + b[0]) / 2}, ${(a[1] + b[1]) / 2})`, {
            at: [(a[0] + b[0] + c[0] + d[0]) / 4, (a[1] + b[1] + c[1] + d[1]) / 4],
          });
        }
      }
    }
  });
  const all = polys.flatMap((p) => p.pts);
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const [x, y] of all) {
    x0 = Math.min(x0, x);
    x1 = Math.max(x1, x);
    y0 = Math.min(y0, y);
    y1 = Math.max(y1, y);
  }
  progress?.({ stage: "mesh" });
  const h = domain.h || 0.1;
  const nx = Math.max(2, Math.min(60, Math.ceil((x1 - x0) / h)));
  const ny = Math.max(2, Math.min(60, Math.ceil((y1 - y0) / h)));
  const coords = [];
  for (let j = 0; j <= ny; j++) for (let i = 0; i <= nx; i++) coords.push(x0 + ((x1 - x0) * i) / nx, y0 + ((y1 - y0) * j) / ny);
  const id = (i, j) => j * (nx + 1) + i;
  const tris = [];
  const outer = polys[0].exact ? polys[0].pts : null;
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      for (const t of [[id(i, j), id(i + 1, j), id(i + 1, j + 1)], [id(i, j), id(i + 1, j + 1), id(i, j + 1)]]) {
        const c = [0, 1].map((a) => (coords[2 * t[0] + a] + coords[2 * t[1] + a] + coords[2 * t[2] + a]) / 3);
        if (!outer || inside(c, outer)) tris.push(...t);
      }
    }
  }
  if (!tris.length) throw err("DEGENERATE_LOOP", "boundary 0 encloses no area");
  progress?.({ stage: "done" });
  // The mock ignores order 2 mid-nodes and renumbering: it only keeps the API's shape.
  return new Mesh(Float64Array.from(coords), Uint32Array.from(tris), 1);
}

/** Mock torsion: the unit disk's exact Prandtl function φ = (1 − r²)/2 and J = π/2. */
export function torsion(m) {
  const phi = new Float64Array(m.nodeCount);
  for (let i = 0; i < m.nodeCount; i++) phi[i] = Math.max(0, (1 - m.coords[2 * i] ** 2 - m.coords[2 * i + 1] ** 2) / 2);
  return { j: Math.PI / 2, phi, maxStress: 1 };
}
