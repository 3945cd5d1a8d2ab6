// createMesher(): meshing in a Web Worker behind promises, so that a page never freezes.
//
//   import { createMesher } from "p2mesh/worker";
//   const mesher = createMesher();
//   const r = await mesher.mesh(domain, { order: 2 }, { formats: ["svg"], onProgress: console.log });
//   r.coords, r.elements, …, r.exports.svg
//
// Jobs run one at a time in submission order. cancel() (or aborting a job's signal) stops the
// running job at once by terminating the worker; a fresh worker starts for the next job.

function rebuildError(data) {
  const err = new Error(data.message);
  for (const k of Object.keys(data)) if (k !== "message") err[k] = data[k];
  return err;
}

function cancelled() {
  return Object.assign(new Error("meshing was cancelled"), { code: "CANCELLED" });
}

/**
 * Starts a mesher backed by one module Web Worker.
 * @param {{ workerUrl?: string | URL, wasmUrl?: string | URL }} [config]
 */
export function createMesher(config = {}) {
  const workerUrl = config.workerUrl || new URL("./worker.js", import.meta.url);
  const wasmUrl = config.wasmUrl ? String(config.wasmUrl) : undefined;
  let worker = null;
  let nextId = 1;
  let running = null; // the job the worker is busy with
  const queue = [];
  let closed = false;

  function spawn() {
    worker = new Worker(workerUrl, { type: "module" });
    worker.onmessage = (event) => {
      const msg = event.data;
      const job = running;
      if (!job || msg.id !== job.id) return;
      if (msg.type === "progress") {
        if (job.onProgress) {
          try {
            job.onProgress({ stage: msg.stage });
          } catch (_) {
            /* a throwing progress callback does not stop the job */
          }
        }
        return;
      }
      running = null;
      if (msg.type === "done") job.resolve(msg.result);
      else job.reject(rebuildError(msg.error));
      pump();
    };
    worker.onerror = (event) => {
      event.preventDefault?.();
      const err = Object.assign(new Error(`the p2mesh worker failed: ${event.message || "could not load"}`), {
        code: "WORKER_FAILED",
      });
      restart(err);
    };
  }

  function restart(err) {
    if (worker) worker.terminate();
    worker = null;
    if (running) {
      running.reject(err);
      running = null;
    }
    pump();
  }

  function pump() {
    if (running || closed) return;
    const job = queue.shift();
    if (!job) return;
    if (!worker) spawn();
    running = job;
    worker.postMessage({ id: job.id, op: job.op, domain: job.domain, options: job.options, want: job.want, wasmUrl });
  }

  function submit(op, domain, options, extra = {}) {
    if (closed) return Promise.reject(Object.assign(new Error("the mesher was terminated"), { code: "CANCELLED" }));
    const { onProgress, signal, formats, render } = extra;
    return new Promise((resolve, reject) => {
      const job = { id: nextId++, op, domain, options, want: { formats, render }, onProgress, resolve, reject };
      if (signal) {
        if (signal.aborted) return reject(cancelled());
        signal.addEventListener(
          "abort",
          () => {
            const i = queue.indexOf(job);
            if (i >= 0) {
              queue.splice(i, 1);
              reject(cancelled());
            } else if (running === job) {
              restart(cancelled());
            }
          },
          { once: true },
        );
      }
      queue.push(job);
      pump();
    });
  }

  return {
    /** Meshes `domain` with `options` (as `mesh()`); resolves to plain data and typed arrays. */
    mesh(domain, options, extra) {
      return submit("mesh", domain, options, extra);
    },
    /** Reads an MSH file's text (as `fromMsh()`) in the worker. */
    fromMsh(text, extra) {
      return submit("fromMsh", text, undefined, extra);
    },
    /** Stops the running job and drops the queued ones; their promises reject with CANCELLED. */
    cancel() {
      for (const job of queue.splice(0)) job.reject(cancelled());
      if (running) restart(cancelled());
    },
    /** Cancels everything and ends the worker; the mesher cannot be used afterwards. */
    terminate() {
      this.cancel();
      closed = true;
      if (worker) worker.terminate();
      worker = null;
    },
    /** Jobs waiting or running. */
    get pending() {
      return queue.length + (running ? 1 : 0);
    },
  };
}
