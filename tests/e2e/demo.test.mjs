// Page tests of the demo (www/) in real headless Chromium, against the real wasm build.
//
//   node --test tests/e2e/            (needs www/pkg/ or pkg/ from `wasm-pack build --target web`)
//
// P2MESH_E2E_MOCK=1 runs the same tests against tests/e2e/mock/ (page development only).
// Screenshots and downloaded files go to tests/out/ (gitignored); one screenshot per view goes to
// docs/screenshots/ (committed, shown in the README) when testing the real build.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { existsSync, mkdirSync, readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { join, resolve } from "node:path";
import { chromium } from "playwright-core";
import { serve } from "./server.mjs";

const repo = resolve(fileURLToPath(new URL("../..", import.meta.url)));
const out = join(repo, "tests", "out");
mkdirSync(out, { recursive: true });
const MOCK = process.env.P2MESH_E2E_MOCK === "1";
const shots = MOCK ? out : join(repo, "docs", "screenshots");
mkdirSync(shots, { recursive: true });
/** Saves the README screenshot of a view (without the timings, so that reruns give the same
 * picture). */
const UNTIMED = '#stats div:has(> dd[data-stat="time"]), #stats div:has(> dd[data-stat="draw"]) { display: none; }';
const shot = (target, name, options = {}) => target.screenshot({ path: join(shots, `${name}.png`), style: UNTIMED, ...options });
const PRESETS = ["cylinder", "graded", "plate", "annulus", "airfoil", "gear", "lshape", "disk"];
const METHODS = ["none", "rcm", "sloan", "paper"]; // paper last: its view is the screenshot
const MESH_TIMEOUT = 60_000;

let server, browser, context, page;
const problems = []; // console errors and page errors, checked at the end

before(async () => {
  if (!MOCK) {
    const built = ["www/pkg/p2mesh.js", "pkg/p2mesh.js"].some((p) => existsSync(join(repo, p)));
    assert.ok(built, "no wasm build: run `wasm-pack build --target web` (pkg/) first, or scripts/demo.sh");
  }
  server = await serve({ mock: MOCK });
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: [
      "--headless",
      "--no-sandbox",
      "--disable-gpu",
      "--disable-dev-shm-usage",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--no-first-run",
      "--disable-quic",
    ],
  });
  context = await browser.newContext({ acceptDownloads: true, viewport: { width: 1280, height: 900 } });
  page = await context.newPage();
  watch(page);
  await page.goto(server.url + (MOCK ? "?pkg=/mock/p2mesh.js" : ""));
  await waitMeshed(page, 0);
});

after(async () => {
  await browser?.close();
  await server?.close();
});

function watch(p) {
  p.on("console", (m) => {
    if (m.type() === "error") problems.push(`console: ${m.text()}`);
  });
  p.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  p.on("crash", () => problems.push("page crashed"));
}

const meshes = (p) => p.evaluate(() => Number(document.body.dataset.meshes || 0));

/** Waits until more than `count` meshes were drawn, or fails with the page's error text. */
async function waitMeshed(p, count) {
  const handle = await p.waitForFunction(
    (n) => Number(document.body.dataset.meshes || 0) > n || (document.body.dataset.status === "error" && document.getElementById("error").textContent),
    count,
    { timeout: MESH_TIMEOUT },
  );
  const v = await handle.jsonValue();
  if (typeof v === "string") assert.fail(`the page shows an error instead of a mesh: ${v}`);
}

async function act(p, action) {
  const n = await meshes(p);
  await action();
  await waitMeshed(p, n);
}

/** Fraction of canvas pixels that differ from the background (`bg`, default the top-left pixel),
 * and the number of colours (up to 64). */
function canvasFacts(p, id = "mesh-canvas", bg = null) {
  return p.evaluate(([id, bg]) => {
    const c = document.getElementById(id);
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    const [r, g, b] = bg || [d[0], d[1], d[2]];
    let differ = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      if (d[i] !== r || d[i + 1] !== g || d[i + 2] !== b) differ++;
      if (colours.size < 64) colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    }
    return { width: c.width, height: c.height, fraction: differ / (d.length / 4), colours: colours.size };
  }, [id, bg]);
}

const stat = (p, name) => p.locator(`#stats dd[data-stat="${name}"]`).textContent();

async function selectPreset(p, key) {
  if ((await p.inputValue("#preset")) === key) return;
  await act(p, () => p.selectOption("#preset", key));
}

async function setOrder(p, order) {
  const radio = p.locator(`input[name="order"][value="${order}"]`);
  if (await radio.isChecked()) return;
  await act(p, () => radio.check());
}

test("every preset meshes, draws and shows its stats", async () => {
  for (const key of PRESETS) {
    await selectPreset(page, key);
    const f = await canvasFacts(page);
    assert.ok(f.width > 100 && f.height > 100, `${key}: canvas ${f.width}×${f.height}`);
    assert.ok(f.fraction > 0.05, `${key}: only ${(f.fraction * 100).toFixed(2)} % of the canvas is drawn`);
    assert.ok(f.colours >= 3, `${key}: ${f.colours} colours`);
    const nodes = Number(await stat(page, "nodes"));
    const elements = Number(await stat(page, "elements"));
    assert.ok(nodes >= 3 && elements >= 1, `${key}: ${nodes} nodes, ${elements} elements`);
    await page.locator("#stage").screenshot({ path: join(out, `preset-${key}.png`) });
    if (key === "airfoil") await shot(page.locator("#viewer"), "mesh");
  }
});

test("6-node elements: curved sides, more nodes", async () => {
  await selectPreset(page, "plate");
  const n3 = Number(await stat(page, "nodes"));
  try {
    await setOrder(page, 2);
    assert.equal(await stat(page, "element"), "6-node", "the page asked for order 2 but got 3-node elements");
    const n6 = Number(await stat(page, "nodes"));
    assert.ok(n6 > 2 * n3, `6-node mesh has ${n6} nodes, the 3-node one ${n3}`);
    await page.locator("#stage").screenshot({ path: join(out, "plate-6node.png") });
    // A coarse annulus shows the curved sides: mid-nodes on the circles, sides drawn through them.
    await selectPreset(page, "annulus");
    await act(page, () => page.fill("#h", String(Math.log10(0.35))));
    await page.check("#show-nodes");
    await page.waitForTimeout(300);
    assert.equal(await stat(page, "element"), "6-node");
    await page.locator("#stage").screenshot({ path: join(out, "annulus-6node-coarse.png") });
    await shot(page.locator("#stage"), "curved-6node");
    await page.uncheck("#show-nodes");
  } finally {
    await setOrder(page, 1);
  }
});

test("every renumbering method: sparsity images and figures", async () => {
  await selectPreset(page, "plate");
  const n = Number(await stat(page, "nodes"));
  const figure = async (key) => Number(await page.locator(`#figures td[data-figure="${key}"]`).textContent());
  await page.click("#tab-sparsity"); // the generator-order pattern is computed while this tab shows
  try {
    for (const method of METHODS) {
      if ((await page.inputValue("#renumber")) !== method) await act(page, () => page.selectOption("#renumber", method));
      assert.equal(Number(await stat(page, "nodes")), n, `${method}: renumbering keeps the node count`);
      const bw = await figure("bandwidth");
      const profile = await figure("profile");
      assert.ok(bw > 0 && bw < n, `${method}: bandwidth ${bw}`);
      assert.ok(profile >= n, `${method}: profile ${profile}`);
      // "before" is the generator's order: renumbering must shrink the envelope, "none" keeps it.
      const before = Number(await page.locator("#figures tbody tr:nth-child(2) td:nth-child(2)").textContent());
      const after = await figure("envelope");
      if (method === "none") assert.equal(after, before, "none: envelope unchanged");
      else assert.ok(after < before, `${method}: envelope ${after} not below the generator's ${before}`);
      const sp = await canvasFacts(page, "sp-after", [255, 255, 255]);
      assert.ok(sp.fraction > 0.001 && sp.fraction < 0.9, `${method}: sparsity image fill ${sp.fraction}`);
    }
    await shot(page.locator("#viewer"), "sparsity");
    await page.click("#tab-charts");
    await shot(page.locator("#viewer"), "quality");
  } finally {
    await page.click("#tab-mesh");
  }
});

test("overlays, zoom and pan redraw the view", async () => {
  await selectPreset(page, "lshape");
  await page.check("#show-node-numbers");
  await page.check("#show-element-numbers");
  await page.check("#show-nodes");
  const overlay = await page.evaluate(() => {
    const c = document.getElementById("overlay-canvas");
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i]) n++;
    return n;
  });
  assert.ok(overlay > 100, `numbers overlay draws ${overlay} pixels`);
  const before = await page.evaluate(() => Number(document.body.dataset.rendered));
  await page.focus("#stage");
  await page.keyboard.press("+");
  await page.keyboard.press("ArrowLeft");
  await page.waitForFunction((n) => Number(document.body.dataset.rendered) > n, before);
  const zoom = await page.evaluate(() => window.p2demo.state.view.zoom);
  assert.ok(zoom > 1, `zoom ${zoom}`);
  await shot(page.locator("#stage"), "numbers");
  await page.click("#zoom-fit");
  for (const id of ["#show-node-numbers", "#show-element-numbers", "#show-nodes"]) await page.uncheck(id);
});

test("a self-intersecting path shows a clear error, and the page recovers", async () => {
  await page.click("#custom-shape summary");
  await page.fill("#shape-text", "M 0 0 L 1 1 L 1 0 L 0 1 Z");
  await page.click("#shape-apply");
  await page.waitForFunction(() => document.body.dataset.status === "error", null, { timeout: MESH_TIMEOUT });
  const text = await page.locator("#error").textContent();
  assert.match(text, /SELF_INTERSECTION/);
  assert.match(text, /cross/i);
  assert.equal(await page.locator("#stats dd").count(), 0, "no stale stats under the error");
  await shot(page, "error-self-intersection");
  await selectPreset(page, "cylinder");
  assert.equal(await page.locator("#error").isHidden(), true);
});

test("drawing a polygon and adding a density point mesh the new shape", async () => {
  await selectPreset(page, "cylinder");
  await page.check('input[name="mode"][value="draw"]');
  const box = await page.locator("#stage").boundingBox();
  const at = (fx, fy) => [box.x + fx * box.width, box.y + fy * box.height];
  for (const [fx, fy] of [[0.3, 0.7], [0.7, 0.7], [0.7, 0.3], [0.45, 0.45], [0.3, 0.3]]) await page.mouse.click(...at(fx, fy));
  await act(page, () => page.keyboard.press("Enter"));
  assert.equal(await page.inputValue("#preset"), "custom");
  assert.match(await page.inputValue("#shape-text"), /^M [-\d.e]+ [-\d.e]+( L [-\d.e]+ [-\d.e]+){4} Z$/);
  const before = Number(await stat(page, "nodes"));
  await page.check('input[name="mode"][value="density"]');
  await act(page, () => page.mouse.click(...at(0.5, 0.62)));
  assert.equal(await page.locator("#density-list li").count(), 1);
  assert.ok(Number(await stat(page, "nodes")) > before, "a density point refines the mesh");
  await page.locator("#stage").screenshot({ path: join(out, "drawn-polygon.png") });
  await page.check('input[name="mode"][value="pan"]');
});

test("a long run shows progress and can be cancelled; the page keeps working", async () => {
  await selectPreset(page, "plate");
  await page.fill("#h", String(Math.log10(0.003))); // about a million elements: seconds of work
  await page.waitForFunction(() => !document.getElementById("cancel").disabled, null, { timeout: 10_000 });
  assert.match(await page.locator("#busy-text").textContent(), /…/);
  await page.click("#cancel");
  await page.waitForFunction(() => document.getElementById("progress").textContent.includes("Cancelled"), null, { timeout: 10_000 });
  assert.equal(await page.locator("#cancel").isDisabled(), true);
  assert.equal(await page.locator("#error").isHidden(), true);
  const f = await canvasFacts(page);
  assert.ok(f.fraction > 0.05, "the previous mesh stays on screen");
  await selectPreset(page, "cylinder");
  assert.ok(Number(await stat(page, "nodes")) > 3);
});

test("exports download files that parse", async () => {
  await selectPreset(page, "annulus");
  const nodes = Number(await stat(page, "nodes"));
  const elements = Number(await stat(page, "elements"));
  const missing = [];
  for (const format of ["msh", "vtu", "svg", "json", "png"]) {
    if (await page.locator(`[data-export="${format}"]`).isDisabled()) {
      missing.push(format);
      continue;
    }
    const [download] = await Promise.all([page.waitForEvent("download"), page.click(`[data-export="${format}"]`)]);
    const file = join(out, `export.${format}`);
    await download.saveAs(file);
    const bytes = readFileSync(file);
    assert.ok(bytes.length > 0, `${format}: empty file`);
    const text = bytes.toString("utf8");
    if (format === "msh") {
      assert.match(text, /^\$MeshFormat/m);
      const m = text.match(/\$Nodes\s*\n([^\n]*)\n/);
      assert.ok(m, "msh: no $Nodes section");
      const header = m[1].trim().split(/\s+/).map(Number);
      // MSH 2.2: "<count>"; MSH 4.1: "<blocks> <count> <min> <max>".
      const count = header.length === 1 ? header[0] : header[1];
      assert.equal(count, nodes, "msh node count");
      assert.match(text, /\$Elements[\s\S]*\$EndElements/);
    } else if (format === "vtu" || format === "svg") {
      const facts = await page.evaluate(
        ([t, type]) => {
          const doc = new DOMParser().parseFromString(t, type);
          const bad = doc.querySelector("parsererror");
          const piece = doc.querySelector("Piece");
          return {
            error: bad ? bad.textContent : null,
            root: doc.documentElement.nodeName,
            points: piece ? Number(piece.getAttribute("NumberOfPoints")) : null,
            cells: piece ? Number(piece.getAttribute("NumberOfCells")) : null,
            paths: doc.querySelectorAll("path, polygon, line, polyline").length,
          };
        },
        [text, format === "svg" ? "image/svg+xml" : "application/xml"],
      );
      assert.equal(facts.error, null, `${format} does not parse`);
      if (format === "vtu") {
        assert.equal(facts.root, "VTKFile");
        assert.equal(facts.points, nodes);
        assert.equal(facts.cells, elements);
      } else {
        assert.equal(facts.root, "svg");
        assert.ok(facts.paths > 0, "svg draws nothing");
      }
    } else if (format === "json") {
      const j = JSON.parse(text);
      assert.ok(j && typeof j === "object", "json is not an object");
      const coords = j.coords || j.nodes || (j.mesh && j.mesh.coords);
      if (Array.isArray(coords)) assert.ok(coords.length === 2 * nodes || coords.length === nodes, "json coords length");
    } else if (format === "png") {
      assert.deepEqual([...bytes.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10], "png signature");
      assert.ok(bytes.readUInt32BE(16) > 100 && bytes.readUInt32BE(20) > 100, "png size");
    }
  }
  assert.deepEqual(missing, [], `exports not available in this build: ${missing.join(", ")}`);
});

test("torsion on the unit disk gives J = π/2 (or says it is not available)", async () => {
  await selectPreset(page, "disk");
  await page.click("#tab-torsion");
  const available = await page.evaluate(() => window.p2demo.state.features.torsion);
  if (!available) {
    assert.ok(await page.locator("#torsion-unavailable").isVisible());
    assert.match(await page.locator("#torsion-unavailable").textContent(), /not available in this build/);
    test.diagnostic?.("torsion: not available in this build");
    await page.click("#tab-mesh");
    return;
  }
  await setOrder(page, 2);
  await page.click("#torsion-run");
  await page.waitForFunction(() => document.querySelectorAll('#torsion-table td[data-torsion="j"]').length === 3, null, { timeout: 120_000 });
  const js = await page.locator('#torsion-table td[data-torsion="j"]').allTextContents();
  const j = Number(js[js.length - 1]);
  assert.ok(Math.abs(j - Math.PI / 2) < 1e-4, `J = ${j}`);
  await shot(page.locator("#viewer"), "torsion");
  await page.click("#tab-mesh");
});

test("the embeddable torsion widget", async () => {
  const p = await context.newPage();
  watch(p);
  await p.goto(server.url + "embed.html" + (MOCK ? "?pkg=/mock/p2mesh.js" : ""));
  const frame = p.frameLocator("iframe");
  await frame.locator("#shape").selectOption("square");
  await frame.locator("#h").fill("0.05");
  // Wait for the worker to report its features, then solve (or see that it cannot).
  await p.waitForTimeout(500);
  await frame.locator("#solve").click();
  const result = frame.locator("#result");
  await result.filter({ hasText: /J =|not available|ERROR|[A-Z_]{4,}:/ }).waitFor({ timeout: 60_000 });
  const text = await result.textContent();
  if (/not available/.test(text)) {
    test.diagnostic?.("torsion widget: not available in this build");
  } else {
    const j = Number(await result.getAttribute("data-j"));
    assert.ok(Math.abs(j - 0.14057701496) < 1e-4, `square J = ${j} (${text})`);
  }
  await p.screenshot({ path: join(out, "widget.png") });
  await p.close();
});

test("boundary markers: marker fill and legend", async () => {
  await selectPreset(page, "cylinder");
  await page.selectOption("#fill", "marker");
  try {
    await page.waitForFunction(() => /marker/i.test(document.getElementById("legend").textContent), null, { timeout: 10_000 });
    await page.waitForTimeout(300);
    const f = await canvasFacts(page);
    assert.ok(f.colours >= 4, `marker fill shows ${f.colours} colours`);
    await shot(page.locator("#panel-mesh"), "boundary-markers");
  } finally {
    await page.selectOption("#fill", "quality");
  }
});

/** A hash of the learning-mode canvas pixels. */
const learnPixels = (p) =>
  p.evaluate(() => {
    const c = document.getElementById("learn-canvas");
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let h = 2166136261;
    for (let i = 0; i < d.length; i += 7) h = Math.imul(h ^ d[i], 16777619) >>> 0;
    return h;
  });
const learnStep = (p) => p.evaluate(() => Number(document.getElementById("learn-canvas").dataset.step ?? -1));
const waitLearnStep = (p, i) =>
  p.waitForFunction((i) => Number(document.getElementById("learn-canvas").dataset.step ?? -1) === i, i, { timeout: 30_000 });

test("learning mode steps through the generator in the paper's order", async () => {
  await selectPreset(page, "cylinder");
  await page.click("#tab-learn");
  try {
    assert.ok(await page.evaluate(() => window.p2demo.state.features.learn), "the binding has trace()");
    assert.ok(await page.locator("#learn-ui").isVisible());
    await waitLearnStep(page, 0);
    const steps = await page.evaluate(() => window.p2demo.learn.steps);
    assert.ok(steps.length > 20, `${steps.length} steps`);
    assert.match(await page.locator("#learn-caption").textContent(), /Boundary nodes \(§2\)/);
    // Next, the keyboard and the slider each move one step and redraw.
    let hash = await learnPixels(page);
    await page.click("#learn-next");
    await waitLearnStep(page, 1);
    await page.focus("#learn-canvas");
    await page.keyboard.press("ArrowRight");
    await waitLearnStep(page, 2);
    assert.notEqual(await learnPixels(page), hash, "the canvas changes between steps");
    await page.keyboard.press("ArrowLeft");
    await waitLearnStep(page, 1);
    // Jump to every stage: captions in the paper's order, a new picture each time.
    const order = [];
    const seen = new Set();
    for (const b of await page.locator("[data-learn-stage]").all()) {
      if (await b.isDisabled()) continue;
      const stage = await b.getAttribute("data-learn-stage");
      const first = Number(await b.getAttribute("data-first"));
      await b.click();
      await waitLearnStep(page, first);
      const caption = page.locator("#learn-caption");
      assert.equal(await caption.getAttribute("data-stage"), stage);
      assert.match(await caption.textContent(), /\(§\d/, `${stage}: the caption names the paper's section`);
      assert.equal(steps[first].stage, stage);
      order.push(first);
      hash = await learnPixels(page);
      assert.ok(!seen.has(hash), `${stage}: the canvas looks like an earlier stage`);
      seen.add(hash);
    }
    const stages = order.map((i) => steps[i].stage);
    for (const s of ["boundary-nodes", "boundary-triangulation", "density", "smoothing", "mid-nodes", "renumbering"]) {
      assert.ok(stages.includes(s), `stage ${s} is missing (${stages.join(", ")})`);
    }
    assert.deepEqual(order, [...order].sort((a, b) => a - b), `stages out of order: ${stages.join(", ")}`);
    // Every step's stage is at or after the previous one's.
    const rank = (s) => ["boundary-nodes", "boundary-triangulation", "density", "refinement", "smoothing", "curve-repair", "mid-nodes", "renumbering"].indexOf(s);
    assert.ok(steps.every((s, i) => i === 0 || rank(steps[i - 1].stage) <= rank(s.stage)), "steps out of the paper's order");
    // Play advances on its own; pause stops it.
    await page.locator('[data-learn-stage="density"]').click();
    const start = Number(await page.locator('[data-learn-stage="density"]').getAttribute("data-first"));
    await page.click("#learn-play");
    await page.waitForFunction((s) => Number(document.getElementById("learn-canvas").dataset.step) >= s + 3, start, { timeout: 20_000 });
    await page.click("#learn-play");
    assert.equal(await page.getAttribute("#learn-play", "aria-pressed"), "false");
    // The screenshot: a density insertion with a cavity of several triangles.
    const cavity = steps.findLastIndex((s) => s.kind === "insertion" && s.reason === "density" && s.cavity >= 4);
    assert.ok(cavity > 0, "an insertion with a cavity of 4 or more triangles");
    await page.fill("#learn-slider", String(cavity));
    await waitLearnStep(page, cavity);
    await page.waitForTimeout(100);
    assert.match(await page.locator("#learn-caption").textContent(), /cavity of \d+ triangles/);
    await shot(page.locator("#viewer"), "learning-mode");
    // Zoomed in on the cavity, the picture changes; zoomed out again, it is the same as before.
    const whole = await learnPixels(page);
    const rendered = () => page.evaluate(() => window.p2demo.learn.renders);
    let r0 = await rendered();
    await page.check("#learn-focus");
    await page.waitForFunction((n) => window.p2demo.learn.renders > n, r0);
    assert.notEqual(await learnPixels(page), whole, "focus zooms in");
    r0 = await rendered();
    await page.uncheck("#learn-focus");
    await page.waitForFunction((n) => window.p2demo.learn.renders > n, r0);
    assert.equal(await learnPixels(page), whole, "unfocused again");
    // Too large a mesh for a trace: a clear message, no blank page.
    await page.fill("#h", String(Math.log10(0.01)));
    await page.locator("#learn-message").filter({ hasText: "small meshes only" }).waitFor({ timeout: 60_000 });
  } finally {
    await page.click("#tab-mesh");
  }
  await selectPreset(page, "annulus");
  await selectPreset(page, "cylinder");
});

test("phone width, HiDPI and keyboard access", async () => {
  const phone = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
  const p = await phone.newPage();
  watch(p);
  await p.goto(server.url + (MOCK ? "?pkg=/mock/p2mesh.js" : ""));
  await waitMeshed(p, 0);
  const f = await canvasFacts(p);
  const css = await p.evaluate(() => document.getElementById("mesh-canvas").getBoundingClientRect().width);
  assert.ok(Math.abs(f.width - 2 * css) <= 2, `HiDPI canvas ${f.width} px for ${css} CSS px`);
  assert.ok(f.fraction > 0.05, "phone canvas drawn");
  const overflow = await p.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflow <= 1, `page is ${overflow} px wider than the phone`);
  await shot(p, "phone");
  // Learning mode fits the phone too.
  await p.click("#tab-learn");
  await p.waitForFunction(() => document.getElementById("learn-canvas").dataset.step === "0", null, { timeout: 30_000 });
  const learnOverflow = await p.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(learnOverflow <= 1, `learning mode is ${learnOverflow} px wider than the phone`);
  await p.click("#learn-next");
  await p.waitForFunction(() => document.getElementById("learn-canvas").dataset.step === "1", null, { timeout: 30_000 });
  await p.screenshot({ path: join(out, "phone-learn.png") });
  await p.click("#tab-mesh");
  // Keyboard: Tab reaches the preset select and changing it with the keyboard meshes again.
  const n = await meshes(p);
  await p.focus("#preset");
  await p.keyboard.press("ArrowDown");
  await waitMeshed(p, n);
  await phone.close();
});

test("no console errors", () => {
  assert.deepEqual(problems, []);
});
