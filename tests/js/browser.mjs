// Headless Chromium (Debian's /usr/bin/chromium) driven by playwright-core, for the tests of the
// package in a real browser. Serves the repository root on a free local port.
import { chromium } from "playwright-core";
import { fileURLToPath } from "node:url";
import { createServer } from "node:http";
import { readFile, stat } from "node:fs/promises";
import { extname, join, normalize, resolve, sep } from "node:path";

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json; charset=utf-8",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".ico": "image/x-icon",
  ".txt": "text/plain; charset=utf-8",
  ".msh": "text/plain; charset=utf-8",
  ".ts": "text/plain; charset=utf-8",
};

/** A static server of `root` for the tests. Starts serving `root`; resolves to `{ url, port, close() }`. Port 0 picks a free port. */
export function startServer({ root = "www", port = 0, host = "127.0.0.1", quiet = true } = {}) {
  const base = resolve(root);
  const server = createServer(async (req, res) => {
    try {
      const path = decodeURIComponent(new URL(req.url, "http://x").pathname);
      let file = normalize(join(base, path));
      if (file !== base && !file.startsWith(base + sep)) throw Object.assign(new Error("outside"), { status: 403 });
      let info = await stat(file);
      if (info.isDirectory()) {
        file = join(file, "index.html");
        info = await stat(file);
      }
      const body = await readFile(file);
      res.writeHead(200, {
        "content-type": TYPES[extname(file).toLowerCase()] || "application/octet-stream",
        "content-length": body.length,
        "cache-control": "no-store",
      });
      res.end(req.method === "HEAD" ? undefined : body);
      if (!quiet) console.log(`200 ${req.method} ${path}`);
    } catch (e) {
      const status = e.status || (e.code === "ENOENT" || e.code === "ENOTDIR" ? 404 : 500);
      res.writeHead(status, { "content-type": "text/plain; charset=utf-8" });
      res.end(`${status}\n`);
      if (!quiet) console.log(`${status} ${req.method} ${req.url}`);
    }
  });
  return new Promise((ok, fail) => {
    server.once("error", fail);
    server.listen(port, host, () => {
      const { port: actual } = server.address();
      ok({
        url: `http://${host}:${actual}/`,
        port: actual,
        close: () => new Promise((done) => server.close(done)),
      });
    });
  });
}

export const CHROMIUM_FLAGS = [
  "--headless",
  "--no-sandbox",
  "--disable-dev-shm-usage",
  "--disable-gpu",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
  "--disable-quic",
];

/** Opens tests/js/blank.html; returns { page, errors, close }. `errors` collects console errors. */
export async function openPage() {
  const root = fileURLToPath(new URL("../../", import.meta.url));
  const server = await startServer({ root });
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    args: CHROMIUM_FLAGS,
  });
  const page = await browser.newPage();
  const errors = [];
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
  });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(server.url + "tests/js/blank.html");
  return {
    page,
    errors,
    async close() {
      await browser.close();
      await server.close();
    },
  };
}
