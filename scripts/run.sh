#!/usr/bin/env bash
# The main job: set up, build, write every scenario's oracle demonstrations (physically executed, with a
# contact sheet) and measure the offline language model on all twelve, under results/runs/ (a later issue
# turns this into the paper's sweep).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
bench="${BUILD_DIR:-$root/build}/src/cli/plga-bench"
out="$root/results/runs/scenarios"
"$bench" render "$root/scenarios/ripe.yaml" --seed 3 --out "$out/ripe/render"
for file in "$root"/scenarios/*.yaml; do
  name=$(basename "$file" .yaml)
  "$bench" demos "$file" --seed 0 --out "$out/$name/demos"
done
"$bench" lm eval "$root"/scenarios/*.yaml --json "$out/lm_eval.json"
echo "run: results in $out (open $out/<scenario>/demos/contact_sheet.png; the table is docs/scenarios.md)"
