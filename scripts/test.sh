#!/usr/bin/env bash
# The one test command of p2mesh (named in the README; .ci/run calls it):
#   bash scripts/test.sh
# Sets up the toolchain (idempotent), then runs every test, building the wasm package once:
#      format        cargo fmt --check (rustfmt.toml)
#      lint          cargo clippy -D warnings, native and wasm32, every target (Cargo.toml [lints])
#   1. native        cargo test (profile `ci`: optimised, overflow checks and debug assertions on)
#      no-render     the wasm library without the renderer feature still compiles
#      wasm-unit     the unit tests of wasm's own SIMD arithmetic, run in wasm32 under Node
#      fuzz          scripts/fuzz.sh --ci: every fuzz target for a fixed number of inputs (about
#                    20 s each) from the committed seeds with a fixed seed; FUZZ_SECONDS=600
#                    bash scripts/fuzz.sh fuzzes longer on demand (see fuzz/README.md)
#   2. build         scripts/build.sh → pkg/ (and www/pkg/ for the demo)
#   3. browser       wasm-pack test --headless --chrome on tests/wasm_*.rs (real Chromium)
#   4. node          node --test tests/js/: the built package in Node 20, the packed tarball
#                    installed into an empty folder, the package and its Web Worker in Chromium
#   5. page          node --test tests/e2e/ (the demo site in Chromium), when present
# Every step runs even if an earlier one failed (except those that need the build); the exit
# status is non-zero when any failed. Set P2MESH_SKIP_SETUP=1 to skip the setup step.
set -uo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/node_modules/.bin:$HOME/.cargo/bin:$PATH"

T0=$SECONDS
declare -a NAMES=() RESULTS=() TIMES=()
FAILED=0

step() { # step NAME COMMAND...
  local name=$1
  shift
  local t=$SECONDS
  printf '\n=== [test.sh] %s: %s\n' "$name" "$*"
  if "$@"; then RESULTS+=(ok); else RESULTS+=(FAILED); FAILED=$((FAILED + 1)); fi
  NAMES+=("$name")
  TIMES+=($((SECONDS - t)))
}

skip() { # skip NAME REASON
  NAMES+=("$1")
  RESULTS+=("skipped ($2)")
  TIMES+=(0)
}

if [ "${P2MESH_SKIP_SETUP:-0}" != 1 ]; then
  step setup bash scripts/setup.sh || true
  if [ "${RESULTS[0]}" != ok ]; then
    echo "[test.sh] setup failed; not running the tests" >&2
    exit 1
  fi
fi

step format cargo fmt --check
lint() {
  cargo clippy --quiet --all-targets -- -D warnings &&
    cargo clippy --quiet --all-targets --target wasm32-unknown-unknown -- -D warnings
}
step lint lint
step native cargo test --profile ci
# The package without the renderer (cargo feature `render` off) must keep compiling for wasm.
step no-render cargo check --quiet --lib --no-default-features --target wasm32-unknown-unknown
# The unit tests whose answers come from wasm's own instructions (geometry::Pair's f64x2 lanes
# against the scalar operations, smoothing's side sort on them), compiled to wasm32 and run in
# Node by wasm-bindgen-test-runner: natively they test the [f64; 2] fallback only.
wasm_unit_tests() {
  local filter
  for filter in geometry::pair:: mesher::smooth::; do
    CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
      cargo test --profile ci --target wasm32-unknown-unknown --lib "$filter" || return 1
  done
}
step wasm-unit wasm_unit_tests
step fuzz bash scripts/fuzz.sh --ci

step build bash scripts/build.sh
BUILT=${RESULTS[-1]}

browser_tests() {
  local args=() f
  for f in tests/wasm_*.rs; do
    grep -q 'wasm_bindgen_test_configure!(run_in_browser)' "$f" || {
      echo "$f lacks wasm_bindgen_test_configure!(run_in_browser); it would be skipped silently" >&2
      return 1
    }
    args+=(--test "$(basename "$f" .rs)")
  done
  wasm-pack test --headless --chrome "${args[@]}"
}
step browser browser_tests

if [ "$BUILT" = ok ]; then
  step node node --test tests/js/
  if compgen -G "tests/e2e/*.test.mjs" >/dev/null; then
    step page node --test tests/e2e/
  else
    skip page "no tests/e2e/*.test.mjs yet"
  fi
else
  skip node "the build failed"
  skip page "the build failed"
fi

printf '\n=== [test.sh] summary (total %ss)\n' $((SECONDS - T0))
PASSED=0
for i in "${!NAMES[@]}"; do
  printf '  %-8s %-40s %5ss\n' "${NAMES[$i]}" "${RESULTS[$i]}" "${TIMES[$i]}"
  [ "${RESULTS[$i]}" = ok ] && PASSED=$((PASSED + 1))
done
echo "steps: $PASSED passed, $FAILED failed"
[ "$FAILED" -eq 0 ]
