#!/usr/bin/env bash
# The benchmark suite: p2mesh against its peers, native and wasm under Node, on identical inputs.
#
#   bash scripts/bench.sh            everything (10–15 minutes on 2 cores)
#   bash scripts/bench.sh delaunay   only the cases whose name starts with "delaunay" (or "mesh",
#                                    "quadratic", "renumber", …; "size" for the wasm file sizes,
#                                    "page" for the demo in Chromium)
#
# Builds bench/native (p2mesh, delaunator-rs, spade and, for RCM, sprs from crates.io) and bench/wasm (p2mesh and
# spade compiled to wasm32, bound with wasm-bindgen), installs delaunator from npm in bench/node,
# runs every case in a fresh process, measures the package's wasm size with and without the
# renderer (scripts/size.sh) and one slider step of the demo in headless Chromium (bench/page/,
# on the package scripts/build.sh built into www/pkg/), prints the table and writes it to
# BENCHMARKS.md. The peers are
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
# (The native harness too, for the rounds that run the quality mesh natively and in wasm in turn.)
P2MESH_BENCH_NATIVE="$CARGO_TARGET_DIR/release/p2mesh-bench" node bench/node/run.mjs all "$out/wasm$suffix.json" "$only"
case "size" in "$only"*)
  echo "== wasm file size" >&2
  bash scripts/size.sh "$out/size$suffix.json" ;;
esac
case "page" in "$only"*)
  echo "== demo page in Chromium" >&2
  [ -f www/pkg/p2mesh_bg.wasm ] || bash scripts/build.sh
  node bench/page/run.mjs "$out/page$suffix.json" ;;
esac
if [ -n "$only" ]; then
  for f in native wasm size page; do
    [ -f "$out/$f-part.json" ] && node bench/node/merge.mjs "$out/$f.json" "$out/$f-part.json"
    rm -f "$out/$f-part.json"
  done
fi
node bench/node/report.mjs "$out/native.json" "$out/wasm.json" BENCHMARKS.md "$out/size.json" "$out/page.json"
