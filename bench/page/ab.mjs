// A/B of one demo slider step between builds of the package, in one headless Chromium under the
// same load: one page per build (bench/page/index.html with `?pkg=`), steps alternating between
// them; prints the medians of the later steps (ms, as bench/page/run.mjs times them).
//
//   node bench/page/ab.mjs DIR_A/p2mesh.js DIR_B/p2mesh.js …   (paths inside the repository,
//   e.g. copies of pkg/ under target/ab/; N=steps per build, SMOOTH=sweeps)
import { chromium } from "playwright-core";
import { fileURLToPath } from "node:url";
import { startServer, CHROMIUM_FLAGS } from "../../tests/js/browser.mjs";

const root = fileURLToPath(new URL("../../", import.meta.url));
const builds = process.argv.slice(2);
const DOMAIN = { boundary: ["M0 0 H4 V4 H0 Z", "M3 2 A1 1 0 1 0 1 2 A1 1 0 1 0 3 2 Z"], h: 0.042 };
const OPTIONS = { order: 1, minAngle: 25, smooth: +(process.env.SMOOTH || 3), alpha: Math.SQRT2, renumber: "paper" };
const N = +(process.env.N || 12);
const KEYS = ["total", "meshInWasm", "renderInWasm", "analysisAfter"];

const server = await startServer({ root });
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || "/usr/bin/chromium", args: CHROMIUM_FLAGS });
try {
  const pages = [];
  for (const b of builds) {
    const page = await browser.newPage();
    await page.goto(server.url + "bench/page/index.html?pkg=" + encodeURIComponent("/" + b));
    await page.evaluate(() => window.features());
    pages.push(page);
  }
  const steps = builds.map(() => []);
  for (let k = 0; k < N; k++) {
    for (let i = 0; i < pages.length; i++) {
      steps[i].push(await pages[i].evaluate(([d, o]) => window.step(d, o, 800, 600), [DOMAIN, OPTIONS]));
    }
  }
  const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];
  builds.forEach((b, i) => {
    const later = steps[i].slice(2);
    console.log(b.padEnd(30), KEYS.map((k) => `${k} ${median(later.map((x) => x[k])).toFixed(1)}`).join("  "));
  });
} finally {
  await browser.close();
  await server.close();
}
