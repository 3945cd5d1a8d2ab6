#!/usr/bin/env bash
# The demo command of the README:
#   bash scripts/demo.sh [PORT]
# Sets up the toolchain (idempotent), builds the wasm package into pkg/ and www/pkg/, and serves
# the demo site www/ on http://127.0.0.1:PORT/ (default 8080) until Ctrl+C.
set -euo pipefail
cd "$(dirname "$0")/.."
PORT=${1:-${PORT:-8080}}
bash scripts/setup.sh --demo
mkdir -p www
bash scripts/build.sh
echo
exec node scripts/serve.mjs "$PORT"
