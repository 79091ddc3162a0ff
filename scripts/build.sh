#!/usr/bin/env bash
# Install what is missing, then configure and build plga-bench in build/ (Release unless BUILD_TYPE is set).
# Extra CMake arguments pass through, e.g. scripts/build.sh -DPLGA_SANITIZE=ON.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
build_dir=${BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" "$@" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
# the offline language model's vectors: converted once, verified by checksum afterwards
"$build_dir/src/cli/plga-bench" data prepare
