#!/usr/bin/env bash
# run_fuzzer.sh TARGET SECONDS SEED_DIR...: one libFuzzer target for a bounded time, starting from the seed
# directories (which hold the committed regression cases too). Fails on any crash, timeout, out-of-memory
# or sanitizer report, and keeps the input that caused it: add it to tests/fuzz/corpus/ as a regression case.
set -euo pipefail
target=$1 seconds=$2
shift 2
work=$(mktemp -d /tmp/plga-fuzz.XXXXXX)
trap 'rm -rf "$work"' EXIT
mkdir "$work/corpus"
seeds=()
for d in "$@"; do [ -d "$d" ] && seeds+=("$d"); done
if ! "$target" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 -max_len=16384 -print_final_stats=1 \
     -artifact_prefix="$work/" "$work/corpus" "${seeds[@]}" >"$work/log" 2>&1; then
  tail -n 60 "$work/log"
  kept=$(dirname "$target")/fuzz-findings
  mkdir -p "$kept"
  find "$work" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'leak-*' \) -exec cp {} "$kept/" \;
  echo "run_fuzzer: $(basename "$target") failed; the inputs are in $kept" >&2
  exit 1
fi
grep -E '^stat::(number_of_executed_units|peak_rss_mb)|^Done' "$work/log" | tr '\n' ' '
echo "(corpus $(find "$work/corpus" -type f | wc -l) new inputs)"
