#!/usr/bin/env bash
# Runs every cargo-fuzz target (fuzz/, libFuzzer) for a time budget each, from its seeds; not
# part of scripts/test.sh (it needs nightly and cargo-fuzz; the test suite runs the same
# properties under proptest). docs/reliability.md gives the budgets run so far.
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     (default 300 s, every target)
#
# Needs: rustup toolchain install nightly; cargo install cargo-fuzz. New inputs that grow
# coverage accumulate in fuzz/corpus/TARGET (not committed); a failing input is saved in
# fuzz/artifacts/TARGET and the run stops with its message: reproduce it with
#   cargo +nightly fuzz run -O TARGET fuzz/artifacts/TARGET/crash-…
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-300}
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(scenario_toml motion_file muscle_table grf_file)

seeds() {
  case $1 in
    scenario_toml) echo fuzz/seeds/scenario_toml ;;
    motion_file) echo fuzz/seeds/motion_file ;;
    muscle_table) echo data/muscles ;;
    grf_file) echo fuzz/seeds/grf_file ;;
  esac
}

mkdir -p fuzz/logs
for t in "${targets[@]}"; do
  mkdir -p "fuzz/corpus/$t"
  printf '\n=== %s: %s s (log: fuzz/logs/%s.log)\n' "$t" "$seconds" "$t"
  # -timeout: an input taking longer hangs; -rss_limit_mb: one using more memory is a failure.
  status=0
  cargo +nightly fuzz run -O "$t" "fuzz/corpus/$t" "$(seeds "$t")" -- \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 >"fuzz/logs/$t.log" 2>&1 || status=$?
  grep -E '^(Done|stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)|INFO: seed corpus|SUMMARY|==[0-9]+==|.*panicked)' "fuzz/logs/$t.log" || true
  if [[ $status -ne 0 ]]; then
    tail -n 40 "fuzz/logs/$t.log"
    echo "=== $t FAILED"
    exit 1
  fi
done
