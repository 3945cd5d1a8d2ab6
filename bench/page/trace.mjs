// Diagnosis of the cold demo step: one fresh page (bench/page/index.html), its worker's warm-up,
// then STEPS slider steps as bench/page/run.mjs makes them, in a Chromium launched with extra
// flags (EXTRA, space-separated, e.g. EXTRA="--js-flags=--trace-wasm-compilation-times"). The
// browser's output (V8's traces) goes to stderr with the page's marks ("MARK …") interleaved.
//
//   EXTRA="--js-flags=…" QUERY="?warmup=0" STEPS=3 IDLE=0 node bench/page/trace.mjs 2> trace.txt
import { chromium } from "playwright-core";
import { fileURLToPath } from "node:url";
import { startServer, CHROMIUM_FLAGS } from "../../tests/js/browser.mjs";

const root = fileURLToPath(new URL("../../", import.meta.url));
const DOMAIN = { boundary: ["M0 0 H4 V4 H0 Z", "M3 2 A1 1 0 1 0 1 2 A1 1 0 1 0 3 2 Z"], h: 0.042 };
const DEMO = { order: 1, minAngle: 25, smooth: 3, alpha: Math.SQRT2, renumber: "paper" };
const extra = (process.env.EXTRA || "").split(" ").filter(Boolean);
const server = await startServer({ root });
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: [...CHROMIUM_FLAGS, ...extra],
  logger: { isEnabled: (name) => name === "browser", log: (name, sev, msg) => process.stderr.write(msg + "\n") },
});
try {
  const page = await browser.newPage();
  const t0 = Date.now();
  const mark = (s) => process.stderr.write(`${new Date().toISOString()} MARK ${Date.now() - t0} ms ${s}\n`);
  mark("goto");
  await page.goto(server.url + "bench/page/index.html" + (process.env.QUERY || ""));
  await page.evaluate(() => window.features());
  mark(`ready, warm-up ${await page.evaluate(() => window.warmup())} ms`);
  if (+process.env.IDLE) await page.waitForTimeout(+process.env.IDLE);
  for (let k = 0; k < +(process.env.STEPS || 3); k++) {
    mark(`step ${k} start`);
    const r = await page.evaluate(([d, o]) => window.step(d, o, 800, 600), [DOMAIN, DEMO]);
    mark(`step ${k} end ${JSON.stringify(r)}`);
    console.log(`step ${k}`, JSON.stringify(r));
  }
} finally {
  await browser.close();
  await server.close();
}
