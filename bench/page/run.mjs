// The interactive-demo benchmark: mesh + render of a ~20 000-element domain in headless
// Chromium, through the demo's worker, cold (the first step in a fresh page once its worker is
// ready: first calls, memory growth; the worker's warm-up run at load, timed apart, unless the
// config turns it off) and warm (the median of the steps after SETTLE more). Writes JSON records.
//
//   node bench/page/run.mjs OUT.json        (after scripts/build.sh; run by scripts/bench.sh;
//   PKG=dir/p2mesh.js, WORKER=name.js: another build of the package, another worker in www/)
import { chromium } from "playwright-core";
import { writeFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { startServer, CHROMIUM_FLAGS } from "../../tests/js/browser.mjs";

const out = process.argv[2] || "page.json";
const root = fileURLToPath(new URL("../../", import.meta.url));
// The README's quick-start plate with a hole; h = 0.042 gives about 20 000 elements.
const DOMAIN = { boundary: ["M0 0 H4 V4 H0 Z", "M3 2 A1 1 0 1 0 1 2 A1 1 0 1 0 3 2 Z"], h: 0.042 };
const DEMO = { order: 1, minAngle: 25, smooth: 3, alpha: Math.SQRT2, renumber: "paper" };
const CONFIGS = [
  // The demo's defaults (www/app.js): three smoothing sweeps, the paper's renumbering (deferred by
  // the page until the picture is drawn).
  { name: "demo defaults", options: DEMO },
  // The same without the worker's warm-up run at load: cold is then the engine's first call.
  { name: "demo defaults, no warm-up", options: DEMO, query: "?warmup=0" },
  // What a live slider could ask for while it moves: one sweep, no renumbering.
  { name: "one sweep, no renumbering", options: { order: 1, minAngle: 25, smooth: 1, alpha: Math.SQRT2, renumber: "none" } },
  // The demo's defaults with the first step half a second after the worker is ready (as when a
  // person reaches for a slider): the engine's optimising compiles that the warm-up started have
  // had time to finish on the other core.
  { name: "demo defaults, first step 0.5 s after ready", options: DEMO, idleMs: 500 },
];
const WIDTH = 800, HEIGHT = 600, PAGES = 3, WARM = 9;
// Steps after the cold one that are not counted as warm: the engine is still finishing the
// optimising compiles the first steps started (one page's totals, load ~2: 221, 158, 67, 54, 48,
// then 40–46 ms; bench/PROFILE.md, demo step, fifth round).
const SETTLE = 4;

const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
const server = await startServer({ root });
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || "/usr/bin/chromium", args: CHROMIUM_FLAGS });
const records = [];
try {
  for (const cfg of CONFIGS) {
    const cold = [], warm = [], warmups = [];
    for (let p = 0; p < PAGES; p++) {
      const page = await browser.newPage();
      const errors = [];
      page.on("pageerror", (e) => errors.push(String(e)));
      const query = new URLSearchParams(cfg.query || "");
      // Another build (PKG=path/p2mesh.js inside the repository) or worker script in www/
      // (WORKER=name.js), for before/after runs in the same minutes.
      if (process.env.PKG) query.set("pkg", "/" + process.env.PKG);
      if (process.env.WORKER) query.set("worker", process.env.WORKER);
      await page.goto(server.url + "bench/page/index.html" + (query.size ? "?" + query : ""));
      const features = await page.evaluate(() => window.features());
      warmups.push(await page.evaluate(() => window.warmup()));
      if (!features.render) throw new Error("this build has no Mesh.render(): build the package with the renderer");
      if (cfg.idleMs) await page.waitForTimeout(cfg.idleMs);
      const run = () => page.evaluate(([d, o, w, h]) => window.step(d, o, w, h), [DOMAIN, cfg.options, WIDTH, HEIGHT]);
      cold.push(await run());
      for (let k = 0; k < SETTLE; k++) await run();
      for (let k = 0; k < (p === 0 ? WARM : 3); k++) warm.push(await run());
      if (errors.length) throw new Error(errors.join("\n"));
      await page.close();
    }
    const pick = (list) => Object.fromEntries(Object.keys(list[0]).map((k) => [k, median(list.map((x) => x[k]))]));
    const rec = { platform: "page", case: `page/${cfg.name}`, size: 20000, cold: pick(cold), warm: pick(warm), warmupMs: median(warmups), runs: warm.length, width: WIDTH, height: HEIGHT };
    console.error(JSON.stringify(rec));
    records.push(rec);
  }
} finally {
  await browser.close();
  await server.close();
}
writeFileSync(out, JSON.stringify(records, null, 1) + "\n");
