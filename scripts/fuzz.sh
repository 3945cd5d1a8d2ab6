#!/usr/bin/env bash
# Runs every p2mesh fuzz target (fuzz/fuzz_targets) for a bounded time and fails on any crash,
# hang (> FUZZ_TIMEOUT s for one input), out-of-memory (> 2 GiB) or bad mesh. Findings land in
# fuzz/artifacts/<target>/; reproduce one with
#   cargo +nightly fuzz run <target> fuzz/artifacts/<target>/<file>
# (P2MESH_FUZZ_SHOW=1 prints the decoded domain of mesh_domain inputs). The growing corpus lives in
# fuzz/corpus/<target>/ (not committed), seeded from fuzz/seeds/<target>/.
#
#   FUZZ_SECONDS  seconds per target (default 60)
#   FUZZ_TARGETS  space-separated subset (default: all)
#   FUZZ_TIMEOUT  seconds one input may take (default 10)
#   FUZZ_JOBS     parallel fuzzing processes per target (default 1)
set -euo pipefail
cd "$(dirname "$0")/.."

SECONDS_EACH=${FUZZ_SECONDS:-60}
TIMEOUT=${FUZZ_TIMEOUT:-10}
JOBS=${FUZZ_JOBS:-1}
TARGETS=${FUZZ_TARGETS:-"mesh_domain svg_path json_domain read_msh"}
say() { printf '[fuzz] %s\n' "$*"; }

if ! rustup toolchain list | grep -q '^nightly'; then
  say "installing the nightly toolchain (libFuzzer needs -Zsanitizer)"
  rustup toolchain install nightly --profile minimal
fi
if ! cargo fuzz --version >/dev/null 2>&1; then
  say "installing cargo-fuzz (about 5 minutes)"
  cargo install cargo-fuzz --locked
fi

declare -A max_len=([mesh_domain]=256 [svg_path]=4096 [json_domain]=4096 [read_msh]=8192)
declare -A dict=([svg_path]=svg [json_domain]=json [read_msh]=msh)
failed=()
for t in $TARGETS; do
  corpus=fuzz/corpus/$t
  mkdir -p "$corpus" "fuzz/artifacts/$t"
  [ -d "fuzz/seeds/$t" ] && cp -n fuzz/seeds/"$t"/* "$corpus"/ 2>/dev/null || true
  args=(-max_total_time="$SECONDS_EACH" -timeout="$TIMEOUT" -rss_limit_mb=2048
    -max_len="${max_len[$t]:-4096}" -print_final_stats=1)
  [ -n "${dict[$t]:-}" ] && args+=(-dict="$PWD/fuzz/dict/${dict[$t]}.dict")
  [ "$JOBS" -gt 1 ] && args+=(-fork="$JOBS" -ignore_crashes=0)
  say "$t: ${SECONDS_EACH}s"
  start=$(date +%s)
  if (cd fuzz && cargo +nightly fuzz run "$t" "corpus/$t" -- "${args[@]}") >"fuzz/artifacts/$t.log" 2>&1; then
    say "$t: no finding in $(($(date +%s) - start))s ($(grep -m1 -o 'stat::number_of_executed_units: [0-9]*' "fuzz/artifacts/$t.log" | grep -o '[0-9]*$' || echo '?') runs)"
  else
    say "$t: FINDING (log: fuzz/artifacts/$t.log)"
    grep -E 'panicked at|SUMMARY|Test unit written' "fuzz/artifacts/$t.log" | head -5 || true
    failed+=("$t")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  say "findings in: ${failed[*]}"
  exit 1
fi
say "all targets clean"
