#!/usr/bin/env bash
# The main job: set up, build, and run the paper's experiments (bench/paper.yaml: 12 scenarios, every method,
# 3 seeds, the 12 simulated participants) with the offline language model into results/runs/paper/. A rerun
# resumes where a stopped one left off. Extra arguments go to `plga-bench run` (e.g. --workers 1, --seeds 10).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
bench="${BUILD_DIR:-$root/build}/src/cli/plga-bench"
out="$root/results/runs/paper"
"$bench" run "$root/bench/paper.yaml" --out "$out" "$@"
echo "run: the report is $out/report.html (also report.md; summary.csv, stats.csv, figures/ beside it)"
