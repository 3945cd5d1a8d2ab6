#!/usr/bin/env bash
# The benchmark suite: p2mesh against its peers, native and wasm under Node, on identical inputs.
#
#   bash scripts/bench.sh            everything (about 10 minutes on 2 cores)
#   bash scripts/bench.sh delaunay   only the cases whose name starts with "delaunay" (or "mesh", …)
#
# Builds bench/native (p2mesh, delaunator-rs, spade from crates.io) and bench/wasm (p2mesh and
# spade compiled to wasm32, bound with wasm-bindgen), installs delaunator from npm in bench/node,
# runs every case in a fresh process, prints the table and writes it to BENCHMARKS.md. The peers are
# dev-only opponents: none of them is a dependency of p2mesh itself. Not part of the test command.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
only=${1:-}
export CARGO_TARGET_DIR="$root/target/bench"
out="$root/target/bench/results"
mkdir -p "$out"

echo "== building native bench" >&2
(cd bench/native && cargo build --release --quiet)
echo "== building wasm bench" >&2
(cd bench/wasm && cargo build --release --quiet --target wasm32-unknown-unknown)
wasm-bindgen --target nodejs --out-dir bench/node/pkg "$CARGO_TARGET_DIR/wasm32-unknown-unknown/release/p2mesh_bench_wasm.wasm"
echo '{ "type": "commonjs" }' > bench/node/pkg/package.json  # the bindings are CommonJS
(cd bench/node && { [ -d node_modules/delaunator ] || npm install --no-audit --no-fund --silent; })

# A partial run (a case prefix) replaces only its own records in the saved results.
suffix=${only:+-part}
echo "== native cases" >&2
"$CARGO_TARGET_DIR/release/p2mesh-bench" all "$out/native$suffix.json" "$only"
echo "== wasm cases (Node $(node --version))" >&2
node bench/node/run.mjs all "$out/wasm$suffix.json" "$only"
if [ -n "$only" ]; then
  node bench/node/merge.mjs "$out/native.json" "$out/native-part.json"
  node bench/node/merge.mjs "$out/wasm.json" "$out/wasm-part.json"
fi
node bench/node/report.mjs "$out/native.json" "$out/wasm.json" BENCHMARKS.md
