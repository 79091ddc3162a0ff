#!/usr/bin/env bash
# The README's test command. Set up (with the test-only packages), build with warnings as errors and run
# every test through ctest, the one-node Slurm test and the Python package's pytest suite included; build the
# Debian package, install it and test it as a user would (tests/package/test_package.sh); then
# build the suite again with clang under AddressSanitizer and UndefinedBehaviorSanitizer (without the Python
# package) and run it with every libFuzzer target (tests/fuzz) for PLGA_FUZZ_SECONDS (60) each. PLGA_TEST_SANITIZE=0 skips the second part (for a quick local run only).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh" --test
"$root/scripts/build.sh" -DPLGA_WERROR=ON -DPLGA_BUILD_TESTS=ON -DCMAKE_INSTALL_PREFIX=/usr
(cd "${BUILD_DIR:-$root/build}" && ctest --output-on-failure -j"$(nproc)")
"$root/tests/package/test_package.sh" "${BUILD_DIR:-$root/build}"

[ "${PLGA_TEST_SANITIZE:-1}" = 0 ] && exit 0
# the asan preset of CMakePresets.json (clang, build-asan/) with the libFuzzer targets. A sanitizer report fails
# the test it happens in. The preset leaves out the Slurm test (scheduling, ran above) and the ten tests that
# train hundreds of policies (the 3-seed method comparisons, the quick and bounds gates, two end-to-end runs;
# training is 13x slower under the sanitizers); their code paths run in the smaller tests.
cd "$root"
cmake --preset asan -DPLGA_FUZZ=ON -DPLGA_FUZZ_SECONDS="${PLGA_FUZZ_SECONDS:-60}" >/dev/null
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan -j"$(nproc)"
