// Joins the native and wasm results into the markdown table the README quotes, and prints it.
//   node report.mjs native.json wasm.json OUT.md [size.json page.json]
import { readFileSync, writeFileSync, existsSync } from 'node:fs';
import { execSync } from 'node:child_process';
import os from 'node:os';

const [nativeFile, wasmFile, outFile, sizeFile, pageFile] = process.argv.slice(2);
const load = (f) => (f && existsSync(f) ? JSON.parse(readFileSync(f, 'utf8')) : []);
const rows = [...load(nativeFile), ...load(wasmFile), ...load(sizeFile), ...load(pageFile)];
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
  'CPU-time medians (user + system) on identical inputs (xorshift32, fixed seed); the tools of one row run round-robin in three fresh processes each (so load changes hit all alike) and the median is over all their runs; wasm "cold" is the first call in a fresh Node process (compile + JIT + memory growth), the median of the three; "warm" is timed after untimed warm-up calls, the same for every tool (20 at 10^4, 4 at 10^5, 1 at 10^6), because V8’s optimising compiler finishes in background threads whose CPU time would otherwise count. ' +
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

// wasm ÷ native in pairs (run.mjs: the two cases in turn, seconds apart, PAIR_ROUNDS rounds).
const pair = rows.find((r) => r.case === 'mesh-pair/p2mesh');
if (pair && pair.rounds.length) {
  const ratios = pair.rounds.map(([nat, was]) => was / nat);
  const sorted = [...ratios].sort((x, y) => x - y);
  L.push(`wasm ÷ native at 10^6, in pairs: the native case and the wasm case in turn, a fresh process each, ${ratios.length} rounds (the two rows above ran minutes apart): ` +
    `median ${sorted[sorted.length >> 1].toFixed(2)} (rounds ${sorted[0].toFixed(2)}–${sorted.at(-1).toFixed(2)}). Target: ≤ 1.3.`);
  L.push('');
}
L.push('## Growth: time per triangle from 10^4 to 10^6');
L.push('');
L.push('Each case at 10^4, 10^5 and 10^6 back to back (fresh processes, warm calls as above), in seven rounds: the sizes are the medians of the rounds, ' +
  'the growth is the median of the rounds\' own 10^6 ÷ 10^4 (so that it compares runs seconds apart, not the table\'s groups minutes apart), with the range of the rounds. Target: within ±25 % (1.25). ' +
  'The last column divides the fastest 10^6 round by the fastest 10^4 round: on this shared machine a slow spell only ever adds time, and it can last through several rounds of one case, so the fastest rounds show the growth with the least of it (for reading only: the target is judged on the median).');
L.push('');
L.push('| case | 10^4 | 10^5 | 10^6 | 10^6 ÷ 10^4 (rounds) | fastest 10^6 ÷ fastest 10^4 |');
L.push('|---|---|---|---|---|---|');
const med = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
for (const [plat, name] of [['native', 'mesh/p2mesh'], ['wasm', 'mesh/p2mesh-wasm'], ['native', 'mesh/spade'], ['wasm', 'mesh/spade-wasm']]) {
  const g = get(plat, `growth/${name}`, 0);
  if (!g || g.rounds.length === 0) {
    L.push(`| ${name} (${plat}) | — | — | — | — | — |`);
    continue;
  }
  const at = (i) => `${(med(g.rounds.map((r) => r[i])) * 1e9).toFixed(0)} ns`;
  const ratios = g.rounds.map((r) => r[2] / r[0]);
  const fastest = (i) => Math.min(...g.rounds.map((r) => r[i]));
  L.push(`| ${name} (${plat}) | ${at(0)} | ${at(1)} | ${at(2)} | ${med(ratios).toFixed(2)} (${Math.min(...ratios).toFixed(2)}–${Math.max(...ratios).toFixed(2)}) | ${(fastest(2) / fastest(0)).toFixed(2)} |`);
}
L.push('');
L.push('The Delaunay rows of the tables above, per triangle (their sizes minutes apart):');
L.push('');
L.push('| case | 10^4 | 10^5 | 10^6 | 10^6 ÷ 10^4 |');
L.push('|---|---|---|---|---|');
for (const [plat, name] of [['native', 'delaunay/p2mesh'], ['wasm', 'delaunay/p2mesh-wasm']]) {
  const r = sizes.map((n) => get(plat, name, n));
  const g = r[0] && r[2] ? `${((r[2].median_s / r[2].count) / (r[0].median_s / r[0].count)).toFixed(2)}` : '—';
  L.push(`| ${name} (${plat}) | ${r.map(perItem).join(' | ')} | ${g} |`);
}
L.push('');

L.push('## Post-processing at 10^6');
L.push('');
L.push('The input: the unit square\'s quality mesh of the rows above (one sweep, no renumbering: the generator\'s order), made once and untimed; about 2 elements per node for the renumbering rows. wasm: the same calls in wasm under Node (`BenchMesh` in bench/wasm), warm after the same untimed warm-up as above, the cold first call in brackets. Natively every call gets its output arrays as fresh pages from the kernel (glibc hands memory this large back when it is freed), which costs about 1.4 µs per 4 KiB page here; wasm memory, once grown, is reused (bench/PROFILE.md, tenth round). The column "native, huge pages" runs the same cases, alternating with the default ones, with `GLIBC_TUNABLES=glibc.malloc.hugetlb=1`: glibc then asks the kernel for transparent huge pages (`madvise`, which this kernel honours: `/sys/kernel/mm/transparent_hugepage/enabled`) on the large blocks it maps, so a fresh 2 MiB block costs one fault instead of 512, and random accesses over these arrays miss the TLB far less (bench/PROFILE.md, thirteenth round). It is an environment setting a native user can make, not a change to the code: the same binary, the same meshes.');
L.push('');
L.push('| step | input | native | native, huge pages | wasm warm (cold) | fastest call: native / huge pages / wasm | target |');
L.push('|---|---|---|---|---|---|---|');
const post = (c) => [get('native', `${c}/p2mesh`, 1e6), get('wasm', `${c}/p2mesh-wasm`, 1e6)];
// The same native case run with glibc's transparent huge pages (`+hugepages`).
const huge = (c) => get('native', `${c}/p2mesh+hugepages`, 1e6);
const [qh, vh, qih, r1h, r2h] = ['quadratic', 'validate', 'quadratic-in-place', 'renumber-rcm', 'renumber-sloan'].map(huge);
const [q, qw] = post('quadratic'), [v, vw] = post('validate');
const qi = get('native', 'quadratic-in-place/p2mesh', 1e6);
const [r1, r1w] = post('renumber-rcm'), [r2, r2w] = post('renumber-sloan');
const o1 = get('native', 'order-rcm/p2mesh', 1e6), o2 = get('native', 'order-sloan/p2mesh', 1e6);
const o1s = get('native', 'order-rcm/sprs', 1e6);
const nodes = (r) => (r ? `${r.count} nodes` : '—');
const warmCold = (r) => (r ? `${ms(r.median_s)} (${ms(r.cold_s)})` : '—');
// The fastest warm call of each column: a slow spell of this shared machine only ever adds time,
// so the fastest call shows the code with the least of it (for reading; the medians count).
const fastest = (...rs) => rs.map((r) => ms(r?.min_s)).join(' / ');
// A conversion's fastest call less its fastest input check (the fastest difference of a pair
// would favour the pairs whose check was slowed).
const aloneMin = (r) => (r && r.check_times ? r.min_s - Math.min(...r.check_times) : undefined);
const fastestAlone = (...rs) => rs.map((r) => ms(aloneMin(r))).join(' / ');
L.push(`| 6-node conversion (\`to_quadratic\`, input check included) | ${q ? `${q.count} elements` : '—'} | ${ms(q?.median_s)} | ${ms(qh?.median_s)} | ${warmCold(qw)} | ${fastest(q, qh, qw)} | ≤ 50 ms |`);
L.push(`| · of which the input check (\`Mesh::validate\`; the pipeline skips it) | ${v ? `${v.count} elements` : '—'} | ${ms(v?.median_s)} | ${ms(vh?.median_s)} | ${warmCold(vw)} | ${fastest(v, vh, vw)} | |`);
// Each conversion call (native and wasm) comes with the input check timed just before it on the same
// mesh: the conversion alone is the median of the differences of those pairs (seconds apart).
const alone = (r) => (r && r.alone_median_s != null ? ms(r.alone_median_s) : '—');
L.push(`| · the conversion alone (each call less the input check timed just before it) | | ${alone(q)} | ${alone(qh)} | ${alone(qw)} | ${fastestAlone(q, qh, qw)} | ≤ 50 ms |`);
L.push(`| 6-node conversion in place (\`make_quadratic\`, input check included; each call on a copy with the room the generator's output reserves, made untimed: what \`mesh()\` does for 6-node meshes, there without the check) | ${qi ? `${qi.count} elements` : '—'} | ${ms(qi?.median_s)} | ${ms(qih?.median_s)} | | ${fastest(qi, qih)} | |`);
L.push(`| · the conversion alone (each call less the input check timed just before it) | | ${alone(qi)} | ${alone(qih)} | | ${fastestAlone(qi, qih)} | ≤ 50 ms |`);
L.push(`| renumber, RCM (\`renumber(…, Method::Rcm)\`: graph, order, metrics before and after, element order and front, permuted mesh) | ${nodes(r1)} | ${ms(r1?.median_s)} | ${ms(r1h?.median_s)} | ${warmCold(r1w)} | ${fastest(r1, r1h, r1w)} | ≤ 0.3 s |`);
L.push(`| · RCM node order alone (\`node_order\` on a built graph) | ${nodes(o1)} | ${ms(o1?.median_s)} | | | ${fastest(o1)} | |`);
// The peer's row: its time, p2mesh's order alone as a ratio of it, and both orders' envelopes.
const envelopes = o1 && o1s && o1.envelope != null ? `; envelope ${o1.envelope} (p2mesh) / ${o1s.envelope} (sprs)` : '';
L.push(`| · the peer: sprs 0.11 \`reverse_cuthill_mckee\` on the same graph (a CSR pattern built untimed)${envelopes} | ${nodes(o1s)} | ${ms(o1s?.median_s)}${o1 && o1s ? ` (p2mesh ${(o1.median_s / o1s.median_s).toFixed(2)}×)` : ''} | | | ${fastest(o1s)} | |`);
L.push(`| renumber, Sloan (as above) | ${nodes(r2)} | ${ms(r2?.median_s)} | ${ms(r2h?.median_s)} | ${warmCold(r2w)} | ${fastest(r2, r2h, r2w)} | ≤ 1 s |`);
L.push(`| · Sloan node order alone | ${nodes(o2)} | ${ms(o2?.median_s)} | | | ${fastest(o2)} | |`);
L.push('');

const sz = rows.filter((r) => r.platform === 'size');
if (sz.length) {
  L.push('## Size of the wasm file');
  L.push('');
  L.push('`bash scripts/size.sh`: the package\'s `p2mesh_bg.wasm` built as `scripts/build.sh` builds it (cargo release for wasm32, wasm-bindgen, `wasm-opt -O3 --converge --low-memory-unused -ocimfs=500` as Cargo.toml gives it to wasm-pack), with the renderer (default cargo feature `render`, tiny-skia) and without it (`--no-default-features`), at the release opt-level 2 (what ships) and, for the trade-off, at opt-level 3, "s" and "z". Each build\'s speed under Node (`bench/node/opt-speed.mjs`, CPU time, best of 5): the quality mesh of the unit square with ~10^5 elements (one sweep, no renumbering) and the render of the ~20 000-element plate at 800 × 600 (3-node; in brackets 6-node, curved). Every row is built with WebAssembly SIMD (`-C target-feature=+simd128`, `.cargo/config.toml`: 43 KB less gzipped than scalar code, mostly tiny-skia\'s pixel pipeline, and a faster renderer); cold dependencies (the wasm-bindgen glue, zmij; no serde in the wasm) at opt-level "z", tiny-skia and robust at 3 (Cargo.toml), p2mesh at the row\'s level. Target: ≤ 300 KB gzipped with the renderer (KiB = 1024 bytes).');
  L.push('');
  L.push('| build | opt-level 2 (shipped) | opt-level 3 | opt-level "s" | opt-level "z" |');
  L.push('|---|---|---|---|---|');
  const speed = (r) => (r && r.speed ? `; mesh ${r.speed.mesh_ms.toFixed(0)} ms${r.speed.render_ms != null ? `, render ${r.speed.render_ms.toFixed(0)} ms` : ''}${r.speed.render6_ms != null ? ` (6-node ${r.speed.render6_ms.toFixed(0)} ms)` : ''}` : '');
  const kb = (r) => (r ? `${(r.bytes / 1024).toFixed(0)} KiB, gzip ${(r.gzip_bytes / 1024).toFixed(0)} KiB${speed(r)}` : '—');
  for (const [variant, label] of [['render', 'with the renderer'], ['no-render', 'without the renderer']]) {
    const at = (opt) => sz.find((r) => r.case === `wasm/${variant}` && r.opt === opt);
    L.push(`| ${label} | ${kb(at('2'))} | ${kb(at('3'))} | ${kb(at('s'))} | ${kb(at('z'))} |`);
  }
  L.push('');
}

const pg = rows.filter((r) => r.platform === 'page');
if (pg.length) {
  L.push('## Interactive demo: mesh + render in Chromium');
  L.push('');
  L.push('`node bench/page/run.mjs` (headless `/usr/bin/chromium` through playwright-core): one slider step of the demo, timed in the page, through the demo\'s own worker (`www/worker.js`, the built `www/pkg/`), with the one request the page sends while the mesh view shows: the mesh in wasm in the generator\'s order, then at once its picture with the style the page sends (800 × 600 px at pixel ratio 1, quality fill in 65 colour steps; the interior sides of 3 px and more, beyond 6 000 of them, as the gaps between the fills (the domain filled in the side colour, each element inset by half the side width and cut at its middle corner into two slabs, one tiny-skia path per colour with its edges in tiny-skia\'s own order), fewer as anti-aliased strokes over the elements in fills of 6, top down; the boundary an anti-aliased stroke; every pixel drawn by tiny-skia in wasm), posted to the page, which puts it on a canvas (`putImageData`): total = from the request until the picture is on the canvas, so it includes the mesh, the render, the messages and the copies. The rest of the step follows the picture and is timed apart: the worker\'s analysis (quality, angles, profile figures; the sparsity images only while their tab shows) and its transfer to the page, then the renumbering the page deferred (the pixels do not depend on the numbering): `renumber()` with the chosen method, which gives the same mesh as asking `mesh()` for it (tests/js/api.test.mjs), and the analysis of the renumbered mesh for the bandwidth and profile figures and the numbers overlay. Domain: the README\'s plate with a hole at h = 0.042 (about 20 000 elements). Cold = the first step in a fresh page once its worker is ready (first calls of the code, memory growth, and the engine\'s optimising compiles that the warm-up started and that are still running in the background: on this 2-core machine they are nearly all of the cold excess, since with every function optimised at load (`--js-flags=--no-liftoff`) the first step is within a few ms of the warm ones, see bench/PROFILE.md), median of three pages; warm = median of the later steps, after four more that are not counted (the engine is still finishing the optimising compiles the first steps started: one page\'s totals at load ~2 were 221, 158, 67, 54, 48, then 40–46 ms). Before it reports ready the worker runs the page\'s step on the same plate (`warmUp()` in www/worker.js): three times at about 7 000 elements (mesh, picture at 800 × 600 in the page\'s style, so that the picture takes the gap path the real step takes, analysis, the default renumbering and its analysis; the other renumbering methods once; more than once, because V8 optimises a wasm function only after it has run for a budget, which the code that runs once per step does not reach in one run), twice at about 22 000 (the wasm memory a 20 000-element step needs is grown, and the code whose work grows with the mesh uses more of its budget), then at 7 000 until a run is no more than 10 % faster than the one before (at most six), so that the optimising compiles the earlier runs started have finished before the first real step: that warm-up is part of loading the page, its time is the last column, and the "no warm-up" row is the same step without it (cold = the engine\'s first calls). The "0.5 s after ready" row waits half a second between ready and the first step, as a person reaching for a slider does: the optimising compiles the warm-up started have then finished on the other core. Wall-clock milliseconds. Target: ≤ 50 ms.');
  L.push('');
  L.push('| options | elements | total warm (cold) | · mesh in wasm | · render in wasm | then analysis warm (cold) | then renumbering warm (cold) | warm-up at load |');
  L.push('|---|---|---|---|---|---|---|---|');
  const f = (x) => (x == null ? '—' : `${x.toFixed(0)} ms`);
  const wc = (r, k) => (r.warm[k] == null ? '—' : `${f(r.warm[k])} (${f(r.cold[k])})`);
  for (const r of pg) {
    L.push(`| ${r.case.replace('page/', '')} | ${r.warm.elements} | ${wc(r, 'total')} | ${wc(r, 'meshInWasm')} | ${wc(r, 'renderInWasm')} | ${wc(r, 'analysisAfter')} | ${wc(r, 'renumberRoundTrip')} | ${r.warmupMs ? f(r.warmupMs) : 'none'} |`);
  }
  L.push('');
}

const md = L.join('\n');
if (outFile) writeFileSync(outFile, md);
console.log(md);
