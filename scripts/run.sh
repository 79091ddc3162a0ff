#!/usr/bin/env bash
# The main job: set up, build, render the ripe scenario, write its oracle demonstrations and measure the
# offline language model on it, under results/runs/ (later issues turn this into the paper's sweep).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
bench="${BUILD_DIR:-$root/build}/src/cli/plga-bench"
out="$root/results/runs/ripe"
"$bench" render "$root/scenarios/ripe.yaml" --seed 3 --out "$out/render"
"$bench" demos "$root/scenarios/ripe.yaml" --seed 0 --out "$out/demos"
"$bench" lm eval "$root/scenarios/ripe.yaml" --json "$out/lm_eval.json"
echo "run: results in $out (open $out/demos/contact_sheet.png)"
