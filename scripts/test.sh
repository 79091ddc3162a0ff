#!/usr/bin/env bash
# The README's test command: set up, build with warnings as errors, run every test through ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh" -DPLGA_WERROR=ON -DPLGA_BUILD_TESTS=ON
cd "${BUILD_DIR:-$root/build}"
ctest --output-on-failure -j"$(nproc)"
