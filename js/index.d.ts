// Types of the package entry: everything of the generated ./p2mesh.d.ts (Mesh, mesh, Domain,
// MeshOptions, error codes, …) plus the init functions of ./index.js.
export * from "./p2mesh.js";
export { createMesher } from "./mesher.js";
export type { Mesher, MesherConfig, MeshJob, MeshResult } from "./mesher.js";
import type { InitInput, InitOutput, SyncInitInput } from "./p2mesh.js";

/**
 * Loads the WebAssembly module; await it once before calling anything else. Without an
 * argument it fetches `p2mesh_bg.wasm` next to the package (browsers, workers) or reads it
 * from disk (Node).
 */
export default function init(
  input?: InitInput | Promise<InitInput> | { module_or_path: InitInput | Promise<InitInput> },
): Promise<InitOutput>;

/** Instantiates the module synchronously from the `.wasm` bytes or a compiled module. */
export function initSync(bytesOrModule: SyncInitInput | { module: SyncInitInput }): InitOutput;

/** The URL of the `.wasm` file loaded by default. */
export const wasmUrl: string;
