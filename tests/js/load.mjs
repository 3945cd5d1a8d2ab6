// Loads the built package (pkg/, made by scripts/build.sh) the way a Node 20 user does:
// initSync with the bytes of the .wasm file.
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";

export const PKG = new URL("../../pkg/", import.meta.url);
export const p2 = await import(new URL("index.js", PKG).href);
p2.initSync(readFileSync(fileURLToPath(new URL("p2mesh_bg.wasm", PKG))));
