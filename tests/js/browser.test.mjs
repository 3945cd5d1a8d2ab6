// The built package (pkg/) in real headless Chromium, loaded as plain ES modules from a static
// server (no bundler): init() fetching the .wasm, and createMesher() running mesh() in a Web
// Worker behind promises.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { openPage } from "./browser.mjs";
import { README_DOMAIN, README_OPTIONS } from "./fixtures.mjs";

let ctx;
before(async () => {
  ctx = await openPage();
});
after(async () => {
  await ctx?.close();
});

const SQUARE = { boundary: ["M0 0 H1 V1 H0 Z"], h: 0.25 };

test("init() fetches the wasm next to the module; errors keep their code in the browser", async () => {
  const r = await ctx.page.evaluate(async (square) => {
    const p2 = await import("/pkg/index.js");
    await p2.default();
    const out = { version: p2.version() };
    try {
      p2.mesh(square, { minAngel: 20 });
    } catch (e) {
      out.isError = e instanceof Error;
      out.code = e.code;
      out.key = e.key;
    }
    return out;
  }, SQUARE);
  assert.match(r.version, /^\d+\.\d+\.\d+/);
  assert.deepEqual([r.isError, r.code, r.key], [true, "UNKNOWN_OPTION", "minAngel"]);
});

test("createMesher() forwards errors from the worker with code and fields", async () => {
  const r = await ctx.page.evaluate(async (square) => {
    const { createMesher } = await import("/pkg/mesher.js");
    const mesher = createMesher();
    const out = {};
    try {
      await mesher.mesh(square, { order: 3 });
    } catch (e) {
      out.first = { isError: e instanceof Error, code: e.code, option: e.option, message: e.message };
    }
    try {
      await mesher.mesh(square, { smooht: 1 });
    } catch (e) {
      out.second = { code: e.code, key: e.key };
    }
    mesher.terminate();
    try {
      await mesher.mesh(square);
    } catch (e) {
      out.afterTerminate = e.code;
    }
    return out;
  }, SQUARE);
  assert.equal(r.first.isError, true);
  assert.equal(r.first.code, "BAD_OPTION");
  assert.equal(r.first.option, "order");
  assert.match(r.first.message, /order/);
  assert.deepEqual(r.second, { code: "UNKNOWN_OPTION", key: "smooht" });
  assert.equal(r.afterTerminate, "CANCELLED");
});

test("createMesher() meshes off the main thread, reports progress, cancels and recovers", async () => {
  const r = await ctx.page.evaluate(
    async ({ domain, options, square }) => {
      const { createMesher } = await import("/pkg/mesher.js");
      const mesher = createMesher();
      const stages = [];
      const res = await mesher.mesh(domain, options, { onProgress: (p) => stages.push(p.stage), formats: [] });
      const out = {
        stages,
        order: res.order,
        types: [res.coords, res.elements, res.neighbors].map((a) => a.constructor.name),
        n: res.nodeCount,
        ne: res.elementCount,
        lens: [res.coords.length, res.elements.length, res.neighbors.length],
      };
      // A long job: the main thread keeps ticking while it runs, and cancel() stops it.
      let ticks = 0;
      const timer = setInterval(() => ticks++, 10);
      const big = mesher.mesh({ boundary: ["M0 0 H1 V1 H0 Z"], h: 0.002 }, { maxNodes: 5000000 });
      await new Promise((ok) => setTimeout(ok, 300));
      mesher.cancel();
      try {
        await big;
        out.big = "finished";
      } catch (e) {
        out.big = e.code;
      }
      clearInterval(timer);
      out.ticks = ticks;
      const again = await mesher.mesh(square);
      out.againElements = again.elementCount;
      // An AbortSignal cancels its own job only: the job queued behind it still runs.
      const ctl = new AbortController();
      const first = mesher.mesh({ boundary: ["M0 0 H1 V1 H0 Z"], h: 0.002 }, { maxNodes: 5000000 }, { signal: ctl.signal });
      const second = mesher.mesh(square);
      setTimeout(() => ctl.abort(), 200);
      out.aborted = await first.then(() => "finished", (e) => e.code);
      out.second = (await second).elementCount;
      mesher.terminate();
      return out;
    },
    { domain: README_DOMAIN, options: README_OPTIONS, square: SQUARE },
  );
  assert.equal(r.stages[0], "domain");
  assert.equal(r.stages.at(-1), "done");
  assert.equal(r.order, 2);
  assert.deepEqual(r.types, ["Float64Array", "Uint32Array", "Int32Array"]);
  assert.deepEqual(r.lens, [2 * r.n, 6 * r.ne, 3 * r.ne]);
  assert.equal(r.big, "CANCELLED", "a 350 000-node job takes seconds; cancel() after 300 ms stops it");
  assert.equal(r.aborted, "CANCELLED");
  assert.equal(r.second, r.againElements, "the job queued behind the aborted one still runs");
  assert.ok(r.ticks >= 10, `main thread ticked ${r.ticks} times in 300 ms`);
  assert.ok(r.againElements > 0);
});

test("no console errors in the page", () => {
  assert.deepEqual(ctx.errors, []);
});
