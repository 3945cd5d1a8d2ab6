// Joins the native and wasm results into the markdown table the README quotes, and prints it.
//   node report.mjs native.json wasm.json OUT.md
import { readFileSync, writeFileSync, existsSync } from 'node:fs';
import { execSync } from 'node:child_process';
import os from 'node:os';

const [nativeFile, wasmFile, outFile] = process.argv.slice(2);
const load = (f) => (f && existsSync(f) ? JSON.parse(readFileSync(f, 'utf8')) : []);
const rows = [...load(nativeFile), ...load(wasmFile)];
const get = (platform, name, size) => rows.find((r) => r.platform === platform && r.case === name && r.size === size);
const ms = (s) => (s === undefined ? '—' : s >= 10 ? `${s.toFixed(1)} s` : `${(s * 1000).toFixed(s < 0.01 ? 2 : 1)} ms`);
const ratio = (a, b) => (a && b ? `${(a.median_s / b.median_s).toFixed(2)}×` : '—');
const perItem = (r) => (r ? `${((r.median_s * 1e9) / r.count).toFixed(0)} ns` : '—');
const bytesPer = (r) => (r && r.peak_bytes > 0 ? `${(r.peak_bytes / r.count).toFixed(0)} B` : '—');
const sizes = [1e4, 1e5, 1e6];
const fmtN = (n) => `10^${Math.round(Math.log10(n))}`;
const L = [];

const cpu = os.cpus()[0]?.model ?? 'unknown CPU';
const rustc = (() => { try { return execSync('rustc --version', { encoding: 'utf8' }).trim(); } catch { return 'rustc ?'; } })();
L.push('# Benchmarks');
L.push('');
L.push(`Produced by \`bash scripts/bench.sh\` on ${new Date().toISOString().slice(0, 10)}: ${cpu}, ${os.cpus().length} cores, ` +
  `load average ${os.loadavg().map((x) => x.toFixed(1)).join(' / ')} at the end, Node ${process.version}, ${rustc}. ` +
  'CPU-time medians (user + system) on identical inputs (xorshift32, fixed seed); the tools of one row run round-robin in three fresh processes each (so load changes hit all alike) and the median is over all their runs; wasm "cold" is the first call in a fresh Node process (compile + JIT + memory growth), the median of the three. ' +
  'Ratios are p2mesh ÷ peer in the same run (below 1 = p2mesh faster). Peak memory = growth of the process high-water mark ' +
  'during the case, divided by the triangle count (includes the output; for wasm under Node it is the whole process, so only indicative).');
L.push('');

L.push('## Delaunay triangulation of uniform random points');
L.push('');
L.push('| points | p2mesh | delaunator-rs | spade bulk load | p2mesh ÷ delaunator-rs | p2mesh ÷ spade | p2mesh per point | peak memory per triangle (p2mesh / delaunator-rs / spade) |');
L.push('|---|---|---|---|---|---|---|---|');
for (const n of sizes) {
  const o = get('native', 'delaunay/p2mesh', n), d = get('native', 'delaunay/delaunator-rs', n), s = get('native', 'delaunay/spade', n);
  L.push(`| ${fmtN(n)} native | ${ms(o?.median_s)} | ${ms(d?.median_s)} | ${ms(s?.median_s)} | ${ratio(o, d)} | ${ratio(o, s)} | ${o ? `${((o.median_s * 1e9) / n).toFixed(0)} ns` : '—'} | ${bytesPer(o)} / ${bytesPer(d)} / ${bytesPer(s)} |`);
}
L.push('');
L.push('| points, wasm under Node | p2mesh-wasm warm (cold) | delaunator 5.1 JS warm (cold) | spade-wasm warm (cold) | p2mesh ÷ delaunator warm (cold) | p2mesh ÷ spade-wasm warm (cold) | p2mesh per point |');
L.push('|---|---|---|---|---|---|---|');
const rc = (a, b) => (a && b ? `${(a.median_s / b.median_s).toFixed(2)}× (${(a.cold_s / b.cold_s).toFixed(2)}×)` : '—');
for (const n of sizes) {
  const o = get('wasm', 'delaunay/p2mesh-wasm', n), d = get('wasm', 'delaunay/delaunator-js', n), s = get('wasm', 'delaunay/spade-wasm', n);
  const wc = (r) => (r ? `${ms(r.median_s)} (${ms(r.cold_s)})` : '—');
  L.push(`| ${fmtN(n)} | ${wc(o)} | ${wc(d)} | ${wc(s)} | ${rc(o, d)} | ${rc(o, s)} | ${o ? `${((o.median_s * 1e9) / n).toFixed(0)} ns` : '—'} |`);
}
L.push('');

L.push('## Quality mesh of the unit square');
L.push('');
L.push('p2mesh: `p2mesh::mesh`, minimum angle 25°, density-driven insertion + refinement, one smoothing sweep, no renumbering (it has its own rows below). ' +
  'spade: CDT of the square, `refine` with `AngleLimit::from_deg(20.0)` and a maximum area chosen for a similar triangle count. ' +
  'The counts differ a little, so the ratio is taken per triangle (time ÷ triangles).');
L.push('');
L.push('| target triangles | platform | p2mesh (triangles) | spade refine (triangles) | p2mesh ÷ spade per triangle | p2mesh per triangle | peak memory per triangle (p2mesh / spade) |');
L.push('|---|---|---|---|---|---|---|');
for (const plat of ['native', 'wasm']) {
  for (const n of sizes) {
    const sfx = plat === 'wasm' ? '-wasm' : '';
    const o = get(plat, `mesh/p2mesh${sfx}`, n), s = get(plat, `mesh/spade${sfx}`, n);
    const c = (r) => (r ? `${ms(r.median_s)} (${r.count})` : '—');
    const pr = o && s ? `${((o.median_s / o.count) / (s.median_s / s.count)).toFixed(2)}×` : '—';
    L.push(`| ${fmtN(n)} | ${plat} | ${c(o)} | ${c(s)} | ${pr} | ${perItem(o)} | ${bytesPer(o)} / ${bytesPer(s)} |`);
  }
}
L.push('');

L.push('## Growth: time per triangle from 10^4 to 10^6');
L.push('');
L.push('| case | 10^4 | 10^5 | 10^6 | 10^6 ÷ 10^4 |');
L.push('|---|---|---|---|---|');
for (const [plat, name] of [['native', 'delaunay/p2mesh'], ['wasm', 'delaunay/p2mesh-wasm'], ['native', 'mesh/p2mesh'], ['wasm', 'mesh/p2mesh-wasm'], ['native', 'mesh/spade'], ['wasm', 'mesh/spade-wasm']]) {
  const r = sizes.map((n) => get(plat, name, n));
  const g = r[0] && r[2] ? `${((r[2].median_s / r[2].count) / (r[0].median_s / r[0].count)).toFixed(2)}` : '—';
  L.push(`| ${name} (${plat}) | ${r.map(perItem).join(' | ')} | ${g} |`);
}
L.push('');

L.push('## Post-processing at 10^6 (native)');
L.push('');
L.push('| step | input | time | target |');
L.push('|---|---|---|---|');
const q = get('native', 'quadratic/p2mesh', 1e6), r1 = get('native', 'renumber-rcm/p2mesh', 1e6), r2 = get('native', 'renumber-sloan/p2mesh', 1e6);
L.push(`| 6-node conversion (\`to_quadratic\`) | ${q ? `${q.count} elements` : '—'} | ${ms(q?.median_s)} | ≤ 50 ms |`);
L.push(`| renumber, RCM (\`renumber(…, Method::Rcm)\`) | ${r1 ? `${r1.count} nodes` : '—'} | ${ms(r1?.median_s)} | ≤ 0.3 s |`);
L.push(`| renumber, Sloan | ${r2 ? `${r2.count} nodes` : '—'} | ${ms(r2?.median_s)} | ≤ 1 s |`);
L.push('');

const md = L.join('\n');
if (outFile) writeFileSync(outFile, md);
console.log(md);
