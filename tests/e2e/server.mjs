// The page tests' static server: serves www/ and, when www/pkg/ is absent, the wasm-pack output
// in pkg/ at /pkg/ (and tests/e2e/mock/ at /mock/ when asked). Only GET/HEAD, only files under
// those roots. The tests start it on 127.0.0.1 with a random port.
import { createServer } from "node:http";
import { readFile, stat } from "node:fs/promises";
import { extname, join, normalize, resolve, sep } from "node:path";
import { fileURLToPath } from "node:url";

const repo = resolve(fileURLToPath(new URL("../..", import.meta.url)));

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".ts": "text/plain; charset=utf-8",
};

async function isFile(p) {
  try {
    return (await stat(p)).isFile();
  } catch {
    return false;
  }
}

/** Maps a URL path to a file: `mounts` is a list of [prefix, directory], first match wins. */
async function locate(urlPath, mounts) {
  let path = decodeURIComponent(urlPath.split("?")[0]);
  if (path.endsWith("/")) path += "index.html";
  for (const [prefix, dir] of mounts) {
    if (!path.startsWith(prefix)) continue;
    const root = resolve(dir);
    const file = normalize(join(root, path.slice(prefix.length)));
    if (file !== root && !file.startsWith(root + sep)) continue;
    if (await isFile(file)) return file;
  }
  return null;
}

/** Starts the server; resolves to { server, port, url, close() }. */
export async function serve({ port = 0, host = "127.0.0.1", mock = false } = {}) {
  const mounts = [["/", join(repo, "www")], ["/pkg/", join(repo, "pkg")]];
  if (mock) mounts.unshift(["/mock/", join(repo, "tests", "e2e", "mock")]);
  const server = createServer(async (req, res) => {
    if (req.method !== "GET" && req.method !== "HEAD") {
      res.writeHead(405).end();
      return;
    }
    try {
      const file = await locate(req.url || "/", mounts);
      if (!file) {
        res.writeHead(404, { "content-type": "text/plain" }).end("not found");
        return;
      }
      const body = await readFile(file);
      res.writeHead(200, {
        "content-type": TYPES[extname(file)] || "application/octet-stream",
        "cache-control": "no-store",
      });
      res.end(req.method === "HEAD" ? undefined : body);
    } catch (e) {
      res.writeHead(500, { "content-type": "text/plain" }).end(String(e));
    }
  });
  await new Promise((ok, fail) => server.once("error", fail).listen(port, host, ok));
  const actual = server.address().port;
  return {
    server,
    port: actual,
    url: `http://${host}:${actual}/`,
    close: () => new Promise((ok) => server.close(ok)),
  };
}
