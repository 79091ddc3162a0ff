#!/usr/bin/env bash
# The README's test command. Set up (with the test-only packages), build with warnings as errors and run
# every test through ctest, the one-node Slurm test and the Python package's pytest suite included; then
# build the suite again with clang under AddressSanitizer and UndefinedBehaviorSanitizer (without the Python
# package) and run it with every libFuzzer target (tests/fuzz) for PLGA_FUZZ_SECONDS (60) each. PLGA_TEST_SANITIZE=0 skips the second part (for a quick local run only).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh" --test
"$root/scripts/build.sh" -DPLGA_WERROR=ON -DPLGA_BUILD_TESTS=ON
(cd "${BUILD_DIR:-$root/build}" && ctest --output-on-failure -j"$(nproc)")

[ "${PLGA_TEST_SANITIZE:-1}" = 0 ] && exit 0
sanitize_dir=${SANITIZE_BUILD_DIR:-$root/build-sanitize}
CC=clang CXX=clang++ BUILD_TYPE=RelWithDebInfo BUILD_DIR=$sanitize_dir "$root/scripts/build.sh" \
  -DPLGA_WERROR=ON -DPLGA_BUILD_TESTS=ON -DPLGA_BUILD_BENCH=OFF -DPLGA_BUILD_PYTHON=OFF -DPLGA_SANITIZE=ON -DPLGA_FUZZ=ON \
  -DPLGA_FUZZ_SECONDS="${PLGA_FUZZ_SECONDS:-60}"
# A sanitizer report fails the test it happens in. Left out: the Slurm test (scheduling, ran above) and the
# ten tests that train hundreds of policies (the 3-seed method comparisons, the quick and bounds gates, two
# end-to-end runs; training is 13x slower under the sanitizers); their code
# paths run in the smaller tests.
heavy='^slurm_job_array$|oracle LM, 3 seeds|^bench/quick.yaml|^bench/bounds.yaml|^run: results do not depend|^run: a rerun after Ctrl-C'
cd "$sanitize_dir"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
LSAN_OPTIONS=suppressions=$root/tests/sanitizer/lsan.supp \
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --output-on-failure -j"$(nproc)" -E "$heavy"
