#!/usr/bin/env bash
# Installs everything p2mesh needs to build, test and serve its demo, on a machine that has
# only the base image (rustup + cargo, Node 20, npm, Debian's apt). Idempotent: each piece is
# skipped when it is already present at the pinned version. See ../shared/TOOLCHAIN.md.
#   bash scripts/setup.sh          everything (the test command's setup)
#   bash scripts/setup.sh --demo   only what building and serving the demo needs (no fuzzing
#                                  toolchain, no Chromium, no meshio)
set -euo pipefail
cd "$(dirname "$0")/.."
DEMO_ONLY=0
[ "${1:-}" = --demo ] && DEMO_ONLY=1

WASM_PACK_VERSION=0.15.1
CARGO_FUZZ_VERSION=0.13.2
# Must equal the wasm-bindgen version pinned in Cargo.toml / Cargo.lock.
WASM_BINDGEN_VERSION=$(grep -A1 '^name = "wasm-bindgen"$' Cargo.lock | sed -n 's/^version = "\(.*\)"/\1/p' | head -1)
WASM_BINDGEN_VERSION=${WASM_BINDGEN_VERSION:-0.2.130}

say() { printf '[setup] %s\n' "$*"; }

node_major=$(node -p 'process.versions.node.split(".")[0]' 2>/dev/null || echo 0)
if [ "$node_major" -lt 20 ]; then
  echo "[setup] Node 20 or newer is needed (found: $(node --version 2>/dev/null || echo none))" >&2
  exit 1
fi

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi

if [ "$DEMO_ONLY" = 0 ] && ! rustup component list --installed | grep -q '^rustfmt'; then
  say "adding rustfmt (the test command checks the formatting)"
  rustup component add rustfmt
fi

if [ "$DEMO_ONLY" = 0 ] && ! rustup component list --installed | grep -q '^clippy'; then
  say "adding clippy (the test command lints the crate)"
  rustup component add clippy
fi

if [ "$(wasm-pack --version 2>/dev/null || true)" != "wasm-pack $WASM_PACK_VERSION" ]; then
  say "installing wasm-pack $WASM_PACK_VERSION (several minutes)"
  cargo install wasm-pack --version "=$WASM_PACK_VERSION" --locked
fi

if [ "$(wasm-bindgen --version 2>/dev/null || true)" != "wasm-bindgen $WASM_BINDGEN_VERSION" ]; then
  say "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (several minutes)"
  # Not --locked: its lockfile pins a webpki-roots the registry lacks.
  cargo install wasm-bindgen-cli --version "=$WASM_BINDGEN_VERSION" --force
fi

# The fuzz step of the test command: libFuzzer needs a nightly toolchain and cargo-fuzz.
if [ "$DEMO_ONLY" = 0 ] && ! rustup toolchain list | grep -q '^nightly'; then
  say "installing the nightly toolchain (for cargo-fuzz)"
  rustup toolchain install nightly --profile minimal
fi
if [ "$DEMO_ONLY" = 0 ] && [ "$(cargo fuzz --version 2>/dev/null || true)" != "cargo-fuzz $CARGO_FUZZ_VERSION" ]; then
  say "installing cargo-fuzz $CARGO_FUZZ_VERSION (about 5 minutes)"
  cargo install cargo-fuzz --version "=$CARGO_FUZZ_VERSION" --locked
fi

if [ "$DEMO_ONLY" = 0 ] && { ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; }; then
  say "installing Debian's chromium and chromium-driver"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq chromium chromium-driver
fi

if [ -f package-lock.json ]; then
  if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
    say "installing npm dev dependencies"
    npm ci --no-audit --no-fund
  fi
else
  npm install --no-audit --no-fund
fi
# Python readers used by the export tests to check the files p2mesh writes (PyPI).
if [ "$DEMO_ONLY" = 1 ]; then
  :
elif command -v python3 >/dev/null; then
  if ! python3 -c 'import meshio' 2>/dev/null; then
    say "installing meshio (PyPI)"
    python3 -m pip install --quiet meshio
  fi
else
  say "python3 not found: the export tests that read files back with meshio will fail"
fi
say "done"
