// A tiny static file server for the demo and the browser tests (no dependencies).
//   node scripts/serve.mjs [ROOT=www] [--port 8080] [--host 127.0.0.1]
// Serves .wasm as application/wasm (needed by WebAssembly.instantiateStreaming), never a file
// outside ROOT, and no directory listings (a directory serves its index.html).
import { createServer } from "node:http";
import { readFile, stat } from "node:fs/promises";
import { extname, join, normalize, resolve, sep } from "node:path";
import { fileURLToPath } from "node:url";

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

/** Starts serving `root`; resolves to `{ url, port, close() }`. Port 0 picks a free port. */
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

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const args = process.argv.slice(2);
  const opt = (name, dflt) => {
    const i = args.indexOf(name);
    if (i < 0) return dflt;
    const [v] = args.splice(i, 2).slice(1);
    return v;
  };
  const port = Number(opt("--port", process.env.PORT || 8080));
  const host = opt("--host", "127.0.0.1");
  const root = args[0] || "www";
  const s = await startServer({ root, port, host, quiet: false });
  console.log(`Serving ${resolve(root)} at ${s.url}  (Ctrl+C to stop)`);
}
