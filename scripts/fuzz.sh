#!/usr/bin/env bash
# Runs every p2mesh fuzz target (fuzz/fuzz_targets) for a bounded time and fails on any crash,
# hang (> FUZZ_TIMEOUT s for one input), out-of-memory (> 2 GiB) or bad mesh. Findings land in
# fuzz/artifacts/<target>/; reproduce one with
#   cargo +nightly fuzz run <target> fuzz/artifacts/<target>/<file>
# (P2MESH_FUZZ_SHOW=1 prints the decoded domain of mesh_domain inputs). The growing corpus lives in
# fuzz/corpus/<target>/ (not committed), seeded from fuzz/seeds/<target>/.
#
#   FUZZ_SECONDS  seconds per target (default 60; with --ci, a cap of 90)
#   FUZZ_TARGETS  space-separated subset (default: all)
#   FUZZ_TIMEOUT  seconds one input may take (default 10)
#   FUZZ_JOBS     parallel fuzzing processes per target (default 1)
#   FUZZ_SEED     libFuzzer's -seed (default: random)
#   FUZZ_RUNS     stop each target after this many inputs (default: none)
#
# `bash scripts/fuzz.sh --ci` is the short reproducible run of the test command: seed 1, a fresh
# corpus of the committed seeds only, a fixed number of inputs per target (about 20 s each here),
# so the same inputs are tried on every machine and a finding cannot appear at random.
set -euo pipefail
cd "$(dirname "$0")/.."

CI_MODE=0
[ "${1:-}" = --ci ] && CI_MODE=1
TIMEOUT=${FUZZ_TIMEOUT:-10}
JOBS=${FUZZ_JOBS:-1}
TARGETS=${FUZZ_TARGETS:-"mesh_domain svg_path json_domain read_msh"}
TOOLCHAIN=${FUZZ_TOOLCHAIN:-nightly}
# Inputs per target of the --ci run: about 20 s each on the project's 2-core machines.
declare -A ci_runs=([mesh_domain]=2500 [svg_path]=20000 [json_domain]=60000 [read_msh]=120000)
if [ "$CI_MODE" = 1 ]; then
  SECONDS_EACH=${FUZZ_SECONDS:-90}
  SEED=${FUZZ_SEED:-1}
  JOBS=1
else
  SECONDS_EACH=${FUZZ_SECONDS:-60}
  SEED=${FUZZ_SEED:-}
fi
say() { printf '[fuzz] %s\n' "$*"; }

if ! rustup toolchain list | grep -q "^$TOOLCHAIN"; then
  say "installing the $TOOLCHAIN toolchain (libFuzzer needs -Zsanitizer)"
  rustup toolchain install "$TOOLCHAIN" --profile minimal
fi
if ! cargo fuzz --version >/dev/null 2>&1; then
  say "installing cargo-fuzz (about 5 minutes)"
  cargo install cargo-fuzz --version =0.13.2 --locked
fi

declare -A max_len=([mesh_domain]=256 [svg_path]=4096 [json_domain]=4096 [read_msh]=8192)
declare -A dict=([svg_path]=svg [json_domain]=json [read_msh]=msh)
failed=()
for t in $TARGETS; do
  corpus=corpus/$t
  [ "$CI_MODE" = 1 ] && corpus=corpus/ci/$t && rm -rf "fuzz/$corpus"
  mkdir -p "fuzz/$corpus" "fuzz/artifacts/$t"
  [ -d "fuzz/seeds/$t" ] && cp -n fuzz/seeds/"$t"/* "fuzz/$corpus"/ 2>/dev/null || true
  args=(-max_total_time="$SECONDS_EACH" -timeout="$TIMEOUT" -rss_limit_mb=2048
    -max_len="${max_len[$t]:-4096}" -print_final_stats=1)
  [ -n "${dict[$t]:-}" ] && args+=(-dict="$PWD/fuzz/dict/${dict[$t]}.dict")
  [ "$JOBS" -gt 1 ] && args+=(-fork="$JOBS" -ignore_crashes=0)
  [ -n "$SEED" ] && args+=(-seed="$SEED")
  runs=${FUZZ_RUNS:-}
  [ "$CI_MODE" = 1 ] && runs=${FUZZ_RUNS:-${ci_runs[$t]}}
  [ -n "$runs" ] && args+=(-runs="$runs")
  say "$t: ${runs:+$runs inputs, }at most ${SECONDS_EACH}s${SEED:+, seed $SEED}"
  start=$(date +%s)
  if (cd fuzz && cargo "+$TOOLCHAIN" fuzz run "$t" "$corpus" -- "${args[@]}") >"fuzz/artifacts/$t.log" 2>&1; then
    say "$t: no finding in $(($(date +%s) - start))s ($(grep -m1 -o 'stat::number_of_executed_units: [0-9]*' "fuzz/artifacts/$t.log" | grep -o '[0-9]*$' || echo '?') runs)"
  else
    say "$t: FINDING (log: fuzz/artifacts/$t.log)"
    grep -E 'panicked at|SUMMARY|Test unit written|^error' "fuzz/artifacts/$t.log" | head -5 || true
    failed+=("$t")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  say "findings in: ${failed[*]}"
  exit 1
fi
say "all targets clean"
