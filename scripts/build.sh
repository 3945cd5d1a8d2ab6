#!/usr/bin/env bash
# Builds the npm package into pkg/: the wasm (wasm-pack --target web, release, wasm-opt from the
# binaryen npm package) plus the hand-written wrapper in js/. Copies the result to www/pkg/ when
# the demo site exists. Run scripts/setup.sh first (scripts/test.sh and scripts/demo.sh do).
set -euo pipefail
cd "$(dirname "$0")/.."
# wasm-pack uses the wasm-opt it finds on PATH (binaryen@132 from npm), never a download.
export PATH="$PWD/node_modules/.bin:$PATH"

wasm-pack build --target web --release --out-dir pkg --out-name p2mesh --no-pack
# wasm-pack writes pkg/.gitignore ("*"); the package's files whitelist decides what ships.
rm -f pkg/.gitignore pkg/package.json pkg/README.md
cp js/index.js js/index.d.ts js/mesher.js js/mesher.d.ts js/worker.js pkg/

if [ -d www ]; then
  rm -rf www/pkg
  mkdir -p www/pkg
  cp pkg/*.js pkg/*.d.ts pkg/p2mesh_bg.wasm www/pkg/
fi
printf '[build] pkg/: %s\n' "$(cd pkg && ls | tr '\n' ' ')"
