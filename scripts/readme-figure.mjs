// Renders the README's picture with p2mesh itself: the quick-start domain meshed with curved
// 6-node elements, coloured by quality Q, drawn by tiny-skia through the built package (pkg/),
// written as a PNG (encoded here with node:zlib; the pixels are exactly what render() returns).
//   bash scripts/build.sh && node scripts/readme-figure.mjs [docs/mesh.png]
import { readFileSync, writeFileSync, mkdirSync } from "node:fs";
import { dirname } from "node:path";
import { deflateSync } from "node:zlib";

const out = process.argv[2] || "docs/mesh.png";
const p2 = await import(new URL("../pkg/index.js", import.meta.url).href);
p2.initSync(readFileSync(new URL("../pkg/p2mesh_bg.wasm", import.meta.url)));

const m = p2.mesh(
  { boundary: ["M0 0 H4 V4 H0 Z", "M3 2 A1 1 0 1 0 1 2 A1 1 0 1 0 3 2 Z"], h: 0.2 },
  { order: 2, minAngle: 25, smooth: 5, renumber: "sloan" },
);
const W = 640, H = 640;
const rgba = m.render(W, H, { fill: "quality", edgeWidth: 1, boundaryWidth: 3, padding: 12, pixelRatio: 1 });
const s = m.stats;
console.log(`${m.nodeCount} nodes, ${m.elementCount} elements, Q min ${s.qMin.toFixed(3)}, mean ${s.qMean.toFixed(3)}, min angle ${s.minAngle.toFixed(1)}°`);
m.free();

/** A minimal PNG writer: 8-bit RGBA, no interlace, one IDAT chunk. */
function png(width, height, pixels) {
  const crcTable = Array.from({ length: 256 }, (_, n) => {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    return c >>> 0;
  });
  const crc = (buf) => {
    let c = 0xffffffff;
    for (const b of buf) c = crcTable[(c ^ b) & 0xff] ^ (c >>> 8);
    return (c ^ 0xffffffff) >>> 0;
  };
  const chunk = (type, data) => {
    const body = Buffer.concat([Buffer.from(type, "ascii"), data]);
    const len = Buffer.alloc(4);
    len.writeUInt32BE(data.length);
    const sum = Buffer.alloc(4);
    sum.writeUInt32BE(crc(body));
    return Buffer.concat([len, body, sum]);
  };
  const header = Buffer.alloc(13);
  header.writeUInt32BE(width, 0);
  header.writeUInt32BE(height, 4);
  header[8] = 8; // bit depth
  header[9] = 6; // RGBA
  const raw = Buffer.alloc(height * (1 + 4 * width));
  for (let y = 0; y < height; y++) {
    raw[y * (1 + 4 * width)] = 0; // filter: none
    Buffer.from(pixels.buffer, pixels.byteOffset + 4 * width * y, 4 * width).copy(raw, y * (1 + 4 * width) + 1);
  }
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk("IHDR", header),
    chunk("IDAT", deflateSync(raw, { level: 9 })),
    chunk("IEND", Buffer.alloc(0)),
  ]);
}

mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, png(W, H, rgba));
console.log(`wrote ${out}`);
