#!/usr/bin/env node
// The demo's static server: www/ at /, and the built package pkg/ at /pkg/ when www/pkg/ is
// absent. GET/HEAD only, only files under those folders, .wasm as application/wasm (needed by
// WebAssembly.instantiateStreaming), no caching.
//
//   node scripts/serve.mjs [PORT]        (default 8080; 0 picks a free port)
//
// Tests import `serve` and start it on 127.0.0.1 with a free port.
import { createServer } from "node:http";
import { readFile, stat } from "node:fs/promises";
import { extname, join, normalize, resolve, sep } from "node:path";
import { fileURLToPath } from "node:url";

const REPO = resolve(fileURLToPath(new URL("..", import.meta.url)));

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json; charset=utf-8",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".txt": "text/plain; charset=utf-8",
  ".ts": "text/plain; charset=utf-8",
};

/** The file for URL path `path` under the first mount [prefix, folder] that has it, or null. */
async function find(path, mounts) {
  if (path.endsWith("/")) path += "index.html";
  for (const [prefix, folder] of mounts) {
    if (!path.startsWith(prefix)) continue;
    const file = normalize(join(folder, path.slice(prefix.length)));
    if (file !== folder && !file.startsWith(folder + sep)) continue;
    try {
      if ((await stat(file)).isFile()) return file;
    } catch {
      /* not here: try the next mount */
    }
  }
  return null;
}

/** Starts the server; resolves to `{ server, port, url, close() }`. `mock` also mounts
 * tests/e2e/mock/ at /mock/ (page development). */
export async function serve({ port = 0, host = "127.0.0.1", mock = false } = {}) {
  const mounts = [["/", join(REPO, "www")], ["/pkg/", join(REPO, "pkg")]];
  if (mock) mounts.unshift(["/mock/", join(REPO, "tests", "e2e", "mock")]);
  const server = createServer(async (req, res) => {
    if (req.method !== "GET" && req.method !== "HEAD") {
      res.writeHead(405).end();
      return;
    }
    try {
      const path = decodeURIComponent(new URL(req.url || "/", "http://x").pathname);
      const file = await find(path, mounts);
      if (!file) {
        res.writeHead(404, { "content-type": "text/plain; charset=utf-8" }).end("not found\n");
        return;
      }
      const body = await readFile(file);
      res.writeHead(200, {
        "content-type": TYPES[extname(file).toLowerCase()] || "application/octet-stream",
        "content-length": body.length,
        "cache-control": "no-store",
      });
      res.end(req.method === "HEAD" ? undefined : body);
    } catch (e) {
      res.writeHead(500, { "content-type": "text/plain; charset=utf-8" }).end(String(e));
    }
  });
  await new Promise((ok, fail) => server.once("error", fail).listen(port, host, ok));
  const actual = server.address().port;
  return { server, port: actual, url: `http://${host}:${actual}/`, close: () => new Promise((ok) => server.close(ok)) };
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const port = Number(process.argv[2] ?? process.env.PORT ?? 8080);
  const s = await serve({ port, mock: process.env.P2MESH_MOCK === "1" });
  console.log(`p2mesh demo at ${s.url}  (Ctrl+C stops the server)`);
}
