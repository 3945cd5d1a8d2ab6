// Uniform points in the unit square from xorshift32 with a fixed seed: the same generator, seed and
// order as `points()` in bench/native/src/main.rs, so every tool gets bit-identical input.
export function points(n) {
  const c = new Float64Array(2 * n);
  let s = 0x9e3779b9 >>> 0;
  for (let i = 0; i < 2 * n; i++) {
    s = (s ^ (s << 13)) >>> 0;
    s = (s ^ (s >>> 17)) >>> 0;
    s = (s ^ (s << 5)) >>> 0;
    c[i] = s / 4294967296;
  }
  return c;
}

// Spacing / spade area giving about `elements` triangles on the unit square (as natively).
export const hFor = (elements) => Math.sqrt(2.7 / elements);
export const spadeAreaFor = (elements) => 1.55 / elements;
