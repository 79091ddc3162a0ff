#!/usr/bin/env bash
# The main job: set up, build, render the ripe scenario and write its oracle demonstrations under
# results/runs/ (later issues turn this into the paper's experiment sweep).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
bench="${BUILD_DIR:-$root/build}/src/cli/plga-bench"
out="$root/results/runs/ripe"
"$bench" render "$root/scenarios/ripe.yaml" --seed 3 --out "$out/render"
"$bench" demos "$root/scenarios/ripe.yaml" --seed 0 --out "$out/demos"
echo "run: results in $out (open $out/demos/contact_sheet.png)"
