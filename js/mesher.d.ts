// Types of createMesher() (./mesher.js): meshing in a Web Worker behind promises.
import type { Domain, MeshOptions, MeshReport, P2meshError } from "./p2mesh.js";

export interface MesherConfig {
  /** Where worker.js is served from (default: next to mesher.js). */
  workerUrl?: string | URL;
  /** Where p2mesh_bg.wasm is served from (default: next to the package's p2mesh.js). */
  wasmUrl?: string | URL;
}

export interface MeshJob {
  /** Called with `{ stage }` as each stage of the job starts ("domain", "mesh", …, "done"). */
  onProgress?: (p: { stage: string }) => void;
  /** Aborting cancels the job (it rejects with `code === "CANCELLED"`). */
  signal?: AbortSignal;
  /** Export texts to produce in the same round trip, returned in `result.exports`. */
  formats?: ("msh" | "vtu" | "svg" | "json")[];
  /** RGBA pixels to draw in the same round trip (see `Mesh.render`). */
  render?: { width: number; height: number; style?: object };
}

/** A finished mesh as plain data (the typed arrays are transferred from the worker). */
export interface MeshResult {
  order: 1 | 2;
  nodeCount: number;
  elementCount: number;
  nodesPerElement: 3 | 6;
  coords: Float64Array;
  elements: Uint32Array;
  neighbors: Int32Array;
  nodeMarkers: Int32Array;
  boundaryEdges: Uint32Array;
  boundaryMarkers: Int32Array;
  quality?: Float64Array;
  stats?: object;
  report: MeshReport;
  exports: { msh?: string; vtu?: string; svg?: string; json?: object };
  pixels?: Uint8ClampedArray;
  width?: number;
  height?: number;
  /** Time spent in the worker, in milliseconds. */
  elapsedMs: number;
}

export interface Mesher {
  /** Meshes `domain` in the worker; rejects with the same `Error`s (and codes) as `mesh()`. */
  mesh(domain: Domain | string, options?: MeshOptions, job?: MeshJob): Promise<MeshResult>;
  /** Reads MSH text in the worker. */
  fromMsh(text: string, job?: MeshJob): Promise<MeshResult>;
  /** Stops the running job and drops the queued ones (they reject with `CANCELLED`). */
  cancel(): void;
  /** Cancels everything and ends the worker. */
  terminate(): void;
  /** Jobs waiting or running. */
  readonly pending: number;
}

/** Starts a mesher backed by one module Web Worker (browsers). */
export function createMesher(config?: MesherConfig): Mesher;

export type { P2meshError };
