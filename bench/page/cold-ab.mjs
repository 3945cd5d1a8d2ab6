// A/B of the COLD demo step between builds of the package, in one headless Chromium under the
// same load: for each of R rounds and each build in turn, a fresh page (bench/page/index.html with
// `?pkg=`), its worker's warm-up, then the first slider step right after ready (and IDLE ms
// later, if set), as bench/page/run.mjs times it; prints each build's medians (ms) and the rows.
//
//   node bench/page/cold-ab.mjs DIR_A/p2mesh.js DIR_B/p2mesh.js@WORKER.js …   (paths inside the
//   repository, e.g. copies of pkg/ under target/ab/; `@NAME` runs another worker script in www/
//   with that build; R=rounds, IDLE=ms between ready and the step,
//   QUERY=extra query such as "&warmup=0")
import { chromium } from "playwright-core";
import { fileURLToPath } from "node:url";
import { startServer, CHROMIUM_FLAGS } from "../../tests/js/browser.mjs";

const root = fileURLToPath(new URL("../../", import.meta.url));
const builds = process.argv.slice(2);
const DOMAIN = { boundary: ["M0 0 H4 V4 H0 Z", "M3 2 A1 1 0 1 0 1 2 A1 1 0 1 0 3 2 Z"], h: 0.042 };
const OPTIONS = { order: 1, minAngle: 25, smooth: 3, alpha: Math.SQRT2, renumber: "paper" };
const R = +(process.env.R || 5);
const KEYS = ["total", "meshInWasm", "renderInWasm", "analysisAfter", "renumberRoundTrip"];

const server = await startServer({ root });
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || "/usr/bin/chromium", args: CHROMIUM_FLAGS });
const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];
try {
  const rows = builds.map(() => []);
  for (let r = 0; r < R; r++) {
    for (let i = 0; i < builds.length; i++) {
      const page = await browser.newPage();
      const [pkg, worker] = builds[i].split("@");
      const query = "?pkg=" + encodeURIComponent("/" + pkg) + (worker ? "&worker=" + encodeURIComponent(worker) : "");
      await page.goto(server.url + "bench/page/index.html" + query + (process.env.QUERY || ""));
      await page.evaluate(() => window.features());
      const warmupMs = await page.evaluate(() => window.warmup());
      if (+process.env.IDLE) await page.waitForTimeout(+process.env.IDLE);
      const s = await page.evaluate(([d, o]) => window.step(d, o, 800, 600), [DOMAIN, OPTIONS]);
      rows[i].push({ warmupMs, ...s });
      await page.close();
    }
  }
  builds.forEach((b, i) => {
    const f = (k) => median(rows[i].map((x) => x[k])).toFixed(1);
    console.log(b.padEnd(30), ["warmupMs", ...KEYS].map((k) => `${k} ${f(k)}`).join("  "));
    console.log("  totals", rows[i].map((x) => x.total.toFixed(0)).join(" "), " warm-ups", rows[i].map((x) => x.warmupMs.toFixed(0)).join(" "));
  });
} finally {
  await browser.close();
  await server.close();
}
