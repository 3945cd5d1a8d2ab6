// p2mesh: the package entry. Re-exports the wasm-bindgen API (./p2mesh.js, generated) and adds an
// `init()` that also works in Node (it reads the .wasm file instead of fetching it) and an
// `initSync()` that takes the file bytes directly.
import wasmInit, { initSync as wasmInitSync } from "./p2mesh.js";

export * from "./p2mesh.js";
export { createMesher } from "./mesher.js";

const WASM_URL = new URL("./p2mesh_bg.wasm", import.meta.url);

function isNodeFile() {
  const p = globalThis.process;
  return !!(p && p.versions && p.versions.node) && WASM_URL.protocol === "file:";
}

/**
 * Loads and instantiates the WebAssembly module; call (and await) once before anything else.
 * Without an argument it fetches `p2mesh_bg.wasm` next to this file (browsers, workers) or
 * reads it from disk (Node). Accepts the same inputs as wasm-bindgen's init: a URL, a
 * Response, bytes or a compiled `WebAssembly.Module`.
 */
export default async function init(input) {
  if (input !== undefined && input !== null && typeof input === "object" && "module_or_path" in input) {
    return wasmInit(input);
  }
  if (input === undefined && isNodeFile()) {
    // A computed specifier keeps bundlers from trying to resolve a Node built-in for the web.
    const fsName = "node:fs/promises";
    const { readFile } = await import(/* webpackIgnore: true */ /* @vite-ignore */ fsName);
    return wasmInitSync({ module: await readFile(WASM_URL) });
  }
  return wasmInit(input === undefined ? undefined : { module_or_path: input });
}

/**
 * Instantiates the module synchronously from its bytes (e.g. `fs.readFileSync` of
 * `p2mesh/p2mesh_bg.wasm`) or a compiled `WebAssembly.Module`.
 */
export function initSync(bytesOrModule) {
  if (bytesOrModule && typeof bytesOrModule === "object" && "module" in bytesOrModule) {
    return wasmInitSync(bytesOrModule);
  }
  return wasmInitSync({ module: bytesOrModule });
}

/** The URL of the `.wasm` file this package loads by default. */
export const wasmUrl = WASM_URL.href;
