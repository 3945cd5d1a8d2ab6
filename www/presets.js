// Preset domains in p2mesh's JSON domain format. Coordinates are y-up; nesting decides holes.

const circle = (cx, cy, r) =>
  `M ${cx + r} ${cy} A ${r} ${r} 0 0 1 ${cx - r} ${cy} A ${r} ${r} 0 0 1 ${cx + r} ${cy} Z`;

const fmt = (x) => (Math.abs(x) < 1e-12 ? "0" : x.toFixed(6).replace(/\.?0+$/, ""));

// NACA 0012, chord 1 from (0, 0) to (1, 0), closed trailing edge, cosine-spaced points.
function naca0012(points = 48) {
  const t = 0.12;
  const y = (x) => 5 * t * (0.2969 * Math.sqrt(x) - 0.126 * x - 0.3516 * x * x + 0.2843 * x ** 3 - 0.1036 * x ** 4);
  const xs = [];
  for (let i = 0; i <= points; i++) xs.push(0.5 * (1 - Math.cos((Math.PI * i) / points)));
  const upper = xs.slice().reverse().map((x) => [x, y(x)]); // trailing edge → leading edge
  const lower = xs.slice(1, -1).map((x) => [x, -y(x)]); // leading edge → trailing edge (open)
  const pts = upper.concat(lower);
  return "M " + pts.map(([a, b]) => `${fmt(a)} ${fmt(b)}`).join(" L ") + " Z";
}

// A spur gear: `teeth` trapezoidal teeth between root radius r0 and tip radius r1.
function gear(teeth = 12, r0 = 0.8, r1 = 1.0) {
  const pts = [];
  for (let i = 0; i < teeth; i++) {
    const a = (2 * Math.PI * i) / teeth;
    const step = (2 * Math.PI) / teeth;
    const at = (r, f) => [r * Math.cos(a + f * step), r * Math.sin(a + f * step)];
    pts.push(at(r0, 0), at(r1, 0.15), at(r1, 0.45), at(r0, 0.6));
  }
  return "M " + pts.map(([a, b]) => `${fmt(a)} ${fmt(b)}`).join(" L ") + " Z";
}

export const PRESETS = {
  cylinder: {
    label: "Upsetting cylinder (half-section r = 1, h = 1)",
    domain: {
      boundary: [
        // Markers: 1 axis (r = 0), 2 bottom die, 3 free surface, 4 top die.
        { path: "M 0 0 L 1 0 L 1 1 L 0 1 Z", marker: [2, 3, 4, 1] },
      ],
      h: 0.2,
    },
  },
  graded: {
    label: "Graded (Fig. 2 style)",
    domain: {
      boundary: [{ path: "M 0 0 L 2 0 L 2 1 L 0 1 Z", h: 0.15 }],
      h: 0.15,
      sizes: [
        { at: [0.2, 0.2], h: 0.02 },
        { at: [1.5, 0.8], h: 0.05 },
      ],
    },
  },
  plate: {
    label: "Plate with holes",
    domain: {
      boundary: [
        { path: "M 0 0 L 4 0 L 4 2 L 0 2 Z", marker: 1 },
        { path: circle(1, 1, 0.4), marker: 2, h: 0.06 },
        { path: circle(2.5, 1.2, 0.3), marker: 3, h: 0.05 },
        { path: circle(3.3, 0.5, 0.2), marker: 4, h: 0.04 },
      ],
      h: 0.2,
    },
  },
  annulus: {
    label: "Annulus (r = 0.5 … 1)",
    domain: {
      boundary: [
        { path: circle(0, 0, 1), marker: 1 },
        { path: circle(0, 0, 0.5), marker: 2 },
      ],
      h: 0.1,
    },
  },
  airfoil: {
    label: "NACA 0012 airfoil in a far field",
    domain: {
      boundary: [
        { path: circle(0.5, 0, 4), marker: 1, h: 0.8 },
        { path: naca0012(), marker: 2, h: 0.02 },
      ],
      h: 0.5,
    },
  },
  gear: {
    label: "Gear (12 teeth, bore)",
    domain: {
      boundary: [
        { path: gear(), marker: 1, h: 0.05 },
        { path: circle(0, 0, 0.3), marker: 2, h: 0.05 },
      ],
      h: 0.1,
    },
  },
  lshape: {
    label: "L-shape",
    domain: {
      boundary: [{ path: "M 0 0 L 2 0 L 2 1 L 1 1 L 1 2 L 0 2 Z", marker: 1 }],
      h: 0.15,
      sizes: [{ at: [1, 1], h: 0.02 }],
    },
  },
  disk: {
    label: "Unit disk (torsion check: J = π/2)",
    domain: { boundary: [{ path: circle(0, 0, 1), marker: 1 }], h: 0.1 },
    torsionExact: Math.PI / 2,
  },
};

/** Exact Saint-Venant torsion constants for presets that have one (J = 2∫φ, G θ = 1). */
export function exactTorsion(key) {
  return PRESETS[key] && PRESETS[key].torsionExact;
}
