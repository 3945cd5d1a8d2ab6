#!/usr/bin/env bash
# Sets up the toolchain (idempotent) and runs every test of p2mesh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo test --release
