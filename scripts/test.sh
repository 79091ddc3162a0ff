#!/usr/bin/env bash
# The README's test command: every test, in two lanes.
# 1. Set up (with the test-only packages), build with warnings as errors, run every ctest test (labels fast,
#    slow, cluster: the one-node Slurm test; the Python package's pytest suite), then build the Debian
#    package, install it and test it as a user would (tests/package/test_package.sh).
# 2. Build again with clang under AddressSanitizer and UndefinedBehaviorSanitizer and run the tests labelled
#    `sanitize` (the parsers, loaders, pool, cache and policy file: what the sanitizers can find) and every
#    libFuzzer target, PLGA_FUZZ_SECONDS (150) split between them.
# Prints the time of each stage and the slowest tests at the end, and writes them to build/test-profile.json.
# PLGA_TEST_SANITIZE=0 skips the second lane (a quick local run only). For the edit loop: ctest -L fast.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
asan=$root/build-asan
stages=()
profile() {
  local args=() s
  for s in "${stages[@]}"; do args+=(--stage "$s"); done
  [ -f "$build/ctest.xml" ] && args+=(--ctest "$build" "$build/ctest.xml")
  [ -f "$asan/ctest.xml" ] && args+=(--ctest "$asan" "$asan/ctest.xml")
  mkdir -p "$build"
  python3 "$root/scripts/test_profile.py" "$build/test-profile.json" "${args[@]}" || true
}
trap profile EXIT
stage() {  # stage NAME COMMAND...: runs it and keeps its wall time, also when it fails
  local name=$1 start=$SECONDS status=0
  shift
  "$@" || status=$?
  stages+=("$name=$((SECONDS - start))")
  return $status
}
rm -f "$build/ctest.xml" "$asan/ctest.xml"

stage setup "$root/scripts/setup.sh" --test
stage build "$root/scripts/build.sh" -DPLGA_WERROR=ON -DPLGA_BUILD_TESTS=ON -DCMAKE_INSTALL_PREFIX=/usr
stage ctest ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --output-junit "$build/ctest.xml"
stage package "$root/tests/package/test_package.sh" "$build"

[ "${PLGA_TEST_SANITIZE:-1}" = 0 ] && exit 0
# the asan preset of CMakePresets.json (clang, build-asan/) with the libFuzzer targets, only what the lane runs
# (the executables of the tests labelled sanitize, the fuzzers); a sanitizer report fails the test it happens in
cd "$root"
stage asan-build bash -c "cmake --preset asan -DPLGA_FUZZ=ON -DPLGA_FUZZ_SECONDS='${PLGA_FUZZ_SECONDS:-150}' >/dev/null \
  && cmake --build --preset asan --target plga_sanitize_lane -j'$(nproc)'"
stage asan-ctest ctest --preset asan --output-junit "$asan/ctest.xml"
