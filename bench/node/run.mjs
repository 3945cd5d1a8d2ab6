// Wasm side of the p2mesh benchmarks under Node (run through `bash scripts/bench.sh`).
//
//   node run.mjs all OUT.json [CASE-PREFIX]   every case, each in a fresh Node process
//   node run.mjs case NAME SIZE REPS          one case: the cold first call, then REPS warm calls
//
// A fresh process per case makes the first call really cold (module compile, JIT, memory growth)
// and keeps maxRSS per case. Times are CPU-time medians (process.cpuUsage, user + system): far
// steadier than wall-clock time on a shared machine.
import { createRequire } from 'node:module';
import { execFileSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { points, hFor, spadeAreaFor } from './points.mjs';

const require = createRequire(import.meta.url);
const cpu = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1e6; };
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];

async function runCase(name, n, reps) {
  let f, input;
  if (name.startsWith('delaunay/')) input = points(n);
  if (name === 'delaunay/delaunator-js') {
    const Delaunator = (await import('delaunator')).default;
    f = (c) => new Delaunator(c).triangles.length / 3;
  } else if (POST[name]) {
    // Post-processing: the mesh is made once, untimed (2 elements per node for the renumbering,
    // as natively), and the step runs on it.
    const w = require('./pkg/p2mesh_bench_wasm.js');
    input = w.BenchMesh.square(hFor(name.startsWith('renumber') ? 2 * n : n));
    f = POST[name];
  } else {
    const w = require('./pkg/p2mesh_bench_wasm.js');
    f = {
      'delaunay/p2mesh-wasm': (c) => w.p2mesh_delaunay(c).triangles.length / 3,
      'delaunay/spade-wasm': (c) => w.spade_delaunay(c),
      'mesh/p2mesh-wasm': () => w.p2mesh_mesh_square(hFor(n)),
      'mesh/spade-wasm': () => w.spade_refine_square(spadeAreaFor(n)),
    }[name];
    if (!f) throw new Error(`unknown case ${name}`);
  }
  const rss0 = process.resourceUsage().maxRSS * 1024;
  let t = cpu();
  const count = f(input);
  const cold = cpu() - t;
  // V8 compiles wasm twice (Liftoff at once, TurboFan in background threads whose CPU time counts
  // here): the first few calls after the cold one still pay for the optimising tier, more for a
  // larger module. The same untimed warm-up for every tool, so "warm" is the steady state: at
  // least WARMUP(n) calls and at least WARMUP_CPU_S of process CPU time since the cold call began
  // (on a loaded machine the background compile can outlast a fixed number of short calls).
  for (let i = 0; i < WARMUP(n) || cpu() - t < WARMUP_CPU_S; i++) f(input);
  // The conversion also times its input check on the same mesh just before each call, as the
  // native harness does: the conversion alone is the median of the differences of those pairs
  // (milliseconds apart, so a slow spell hits both; the difference of two rows run minutes apart
  // came out anywhere from 4 to 41 ms).
  const paired = name === 'quadratic/p2mesh-wasm';
  const times = [], checks = [];
  for (let i = 0; i < reps; i++) {
    if (paired) {
      t = cpu();
      input.validate();
      checks.push(cpu() - t);
    }
    t = cpu();
    f(input);
    times.push(cpu() - t);
  }
  const peak = process.resourceUsage().maxRSS * 1024 - rss0;
  const record = { platform: 'wasm', case: name, size: n, count, cold_s: cold, times, median_s: median(times), min_s: Math.min(...times), reps, peak_bytes: peak };
  if (paired) Object.assign(record, { check_times: checks, alone_median_s: aloneMedian(times, checks) });
  return record;
}

/** The median of each call's time less the input check timed just before it. */
const aloneMedian = (times, checks) => median(times.map((t, i) => t - checks[i]));

/** The post-processing cases on a `BenchMesh`: what each returns is the count of its record. */
const POST = {
  'quadratic/p2mesh-wasm': (m) => (m.quadratic(), m.elements()),
  'validate/p2mesh-wasm': (m) => m.validate(),
  'renumber-rcm/p2mesh-wasm': (m) => m.renumber('rcm'),
  'renumber-sloan/p2mesh-wasm': (m) => m.renumber('sloan'),
};

/** Untimed calls between the cold one and the timed ones (see runCase). */
const WARMUP = (n) => (n <= 1e4 ? 20 : n <= 1e5 ? 4 : 1);
const WARMUP_CPU_S = 1.0;

const [mode, a, b, c] = process.argv.slice(2);
if (mode === 'case') {
  console.log(JSON.stringify(await runCase(a, Number(b), Number(c))));
} else if (mode === 'all') {
  const only = b ?? '';
  const reps = (n) => (n <= 1e4 ? 15 : 9);
  const cases = [];
  for (const n of [1e4, 1e5, 1e6])
    for (const k of ['delaunay/p2mesh-wasm', 'delaunay/delaunator-js', 'delaunay/spade-wasm']) cases.push([k, n, reps(n)]);
  for (const n of [1e4, 1e5, 1e6])
    for (const k of ['mesh/p2mesh-wasm', 'mesh/spade-wasm']) cases.push([k, n, n >= 1e6 ? 3 : Math.min(7, reps(n))]);
  // Three warm calls per process in each round: nine in all.
  for (const k of Object.keys(POST)) cases.push([k, 1e6, 9]);
  // Cases of one size run round-robin in ROUNDS fresh processes each, so that a change in the
  // machine's load hits every tool alike; the median is over all warm runs, the cold time is the
  // median of the rounds' first calls.
  const ROUNDS = 3;
  const out = [];
  const self = fileURLToPath(import.meta.url);
  // One case in a fresh Node process; its record.
  const runChild = (k, n, reps) =>
    JSON.parse(execFileSync(process.execPath, ['--max-old-space-size=4096', self, 'case', k, String(n), String(reps)], { encoding: 'utf8' }).trim());
  const groups = [];
  for (const c of cases) {
    const g = groups.at(-1);
    if (g && g[0][1] === c[1] && g[0][0].split('/')[0] === c[0].split('/')[0]) g.push(c);
    else groups.push([c]);
  }
  for (const group of groups) {
    const todo = group.filter(([k]) => k.startsWith(only));
    const acc = new Map();
    for (let round = 0; round < ROUNDS; round++) {
      for (const [k, n, r] of todo) {
        try {
          const v = runChild(k, n, Math.max(1, Math.ceil(r / ROUNDS)));
          const a = acc.get(k);
          if (!a) acc.set(k, { ...v, colds: [v.cold_s] });
          else {
            a.times.push(...v.times);
            if (a.check_times) a.check_times.push(...v.check_times);
            a.colds.push(v.cold_s);
            a.peak_bytes = Math.max(a.peak_bytes, v.peak_bytes);
          }
        } catch (e) {
          console.error(`case ${k} ${n} failed: ${e.message}`);
        }
      }
    }
    for (const a of acc.values()) {
      Object.assign(a, { median_s: median(a.times), min_s: Math.min(...a.times), cold_s: median(a.colds), reps: a.times.length });
      if (a.check_times) a.alone_median_s = aloneMedian(a.times, a.check_times);
      console.error(JSON.stringify(a));
      out.push(a);
    }
  }
  // Growth: the three sizes of a case back to back in each of GROWTH_ROUNDS rounds (see the
  // native harness): one round's 10^6 ÷ 10^4 compares processes a few seconds apart.
  const GROWTH_ROUNDS = 7;
  for (const k of ['mesh/p2mesh-wasm', 'mesh/spade-wasm']) {
    const name = `growth/${k}`;
    if (!name.startsWith(only)) continue;
    const rounds = [];
    for (let round = 0; round < GROWTH_ROUNDS; round++) {
      const perTriangle = [];
      for (const [n, r] of [[1e4, 15], [1e5, 5], [1e6, 1]]) {
        try {
          const v = runChild(k, n, r);
          perTriangle.push(v.median_s / v.count);
        } catch (e) {
          console.error(`case ${k} ${n} failed: ${e.message}`);
        }
      }
      if (perTriangle.length === 3) rounds.push(perTriangle);
    }
    const record = { platform: 'wasm', case: name, size: 0, rounds };
    console.error(JSON.stringify(record));
    out.push(record);
  }
  // wasm ÷ native for the quality mesh at 10^6: the native case (P2MESH_BENCH_NATIVE, the
  // native harness, as scripts/bench.sh sets it) and the wasm case in turn, a fresh process each,
  // so that each round's ratio compares runs seconds apart: the table's two rows are minutes
  // apart, and a slow spell between them moved their ratio from 1.04 to 1.40 in one morning.
  const PAIR_ROUNDS = 7;
  const native = process.env.P2MESH_BENCH_NATIVE;
  if ('mesh-pair/p2mesh'.startsWith(only) && native) {
    const rounds = [];
    for (let round = 0; round < PAIR_ROUNDS; round++) {
      try {
        const nat = JSON.parse(execFileSync(native, ['case', 'mesh/p2mesh', '1000000', '1'], { encoding: 'utf8' }).trim().split('\n').at(-1));
        const was = runChild('mesh/p2mesh-wasm', 1e6, 1);
        rounds.push([nat.median_s, was.median_s]);
      } catch (e) {
        console.error(`case mesh-pair/p2mesh failed: ${e.message}`);
      }
    }
    const record = { platform: 'wasm', case: 'mesh-pair/p2mesh', size: 1e6, rounds };
    console.error(JSON.stringify(record));
    out.push(record);
  }
  writeFileSync(a ?? 'wasm.json', JSON.stringify(out, null, 1) + '\n');
} else {
  console.error('usage: node run.mjs all OUT.json [PREFIX] | case NAME SIZE REPS');
}
