#!/usr/bin/env bash
# The install, tested as a user meets it (scripts/test.sh runs this after ctest): install to a prefix and run
# from PATH; build the Debian package with cpack
# from BUILD_DIR (configured with CMAKE_INSTALL_PREFIX=/usr), check its Depends against
# scripts/packages-runtime.txt, install it with apt, run bench/quick.yaml from another directory with no
# PLGA_* variable set and compare the outputs with the build tree's, build a project against the installed
# plga-benchConfig.cmake, import the installed Python package; then remove the package.
set -euo pipefail
build=$(cd "$1" && pwd)
root=$(cd "$(dirname "$0")/../.." && pwd)
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
unset PLGA_ASSETS PLGA_SCENARIOS PLGA_DATA PYTHONPATH PLGA_CLI PLGA_POLICY_CACHE
work=$(mktemp -d /tmp/plga-package.XXXXXX)
# a plga-bench package installed before the test is replaced by this one and left installed; otherwise the
# test removes what it installed
if dpkg-query -W -f='${Status}' plga-bench 2>/dev/null | grep -q "install ok installed"; then
  echo "test_package: plga-bench is installed here already; it is replaced by this build's package and kept"
  trap 'rm -rf "$work"' EXIT
else
  trap '$sudo dpkg -r plga-bench >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
fi
fail() { echo "test_package: $*" >&2; exit 1; }

# a relocated install (cmake --install --prefix), started through PATH, finds its data beside itself
cmake --install "$build" --prefix "$work/prefix" >/dev/null
[ -e "$work/prefix/include/plga-bench/policy/policy.hpp" ] || fail "the policy module's header is not installed"
for internal in policy/impl.hpp policy/network.hpp lm/offline_internal.hpp; do  # behind the pimpl: not part of the interface
  [ ! -e "$work/prefix/include/plga-bench/$internal" ] || fail "the internal header $internal is installed"
done
if [ ! -e /usr/share/plga-bench ]; then  # else a wrong lookup could still find the installed data
  (cd / && PATH="$work/prefix/bin:$PATH" plga-bench render "$work/prefix/share/plga-bench/scenarios/ripe.yaml" \
     --out "$work/render" >/dev/null) || fail "plga-bench installed under $work/prefix does not find its data"
  echo "test_package: cmake --install --prefix DIR runs from PATH with its data under DIR/share/plga-bench"
fi

(cd "$build" && cpack -G DEB -B "$work/deb" >/dev/null)
deb=$(ls "$work"/deb/plga-bench_*.deb)
want=$(sed -e 's/#.*//' -e 's/[[:space:]]//g' -e '/^$/d' "$root/scripts/packages-runtime.txt" | paste -sd, | sed 's/,/, /g')
got=$(dpkg-deb -f "$deb" Depends)
[ "$got" = "$want" ] || fail "Depends is '$got', scripts/packages-runtime.txt lists '$want'"
echo "test_package: $(basename "$deb") ($(du -h "$deb" | cut -f1)), Depends: $got"
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --reinstall --no-install-recommends "$deb" >/dev/null 2>&1 \
  || fail "apt-get install $deb failed"
[ -x /usr/bin/plga-bench ] || fail "/usr/bin/plga-bench is not installed"

# a user's own copy of the experiment, run from its directory: scenarios, assets and data come from /usr/share
mkdir -p "$work/mine/bench"
cp /usr/share/plga-bench/bench/quick.yaml "$work/mine/bench/"
# (the build tree's run below loads the networks this one trains: PLGA_POLICY_CACHE, docs/experiments.md)
(cd "$work/mine" && LP_NUM_THREADS=0 PLGA_POLICY_CACHE="$work/policies" plga-bench run bench/quick.yaml --out out >"$work/installed.log" 2>&1) \
  || { cat "$work/installed.log"; fail "the installed plga-bench run bench/quick.yaml failed"; }
# the reference committed for this CPU family (tests/support.hpp, cpu_family): oneDNN's kernels, and so the
# trained weights, differ between vector units
family="$(uname -m)"
if [ "$family" = x86_64 ]; then
  if grep -qw avx512f /proc/cpuinfo; then family+=-avx512; elif grep -qw avx2 /proc/cpuinfo; then family+=-avx2; else family+=-sse; fi
fi
reference="$root/results/reference/$family/quick.json"
if [ -f "$reference" ]; then
  (cd "$work/mine" && plga-bench check out --against "$reference" >/dev/null) \
    || fail "the installed run does not pass the regression gate $reference"
else
  echo "test_package: warning: no regression reference for CPU family $family ($reference); the gate is not checked"
fi
(cd "$work" && LP_NUM_THREADS=0 PLGA_POLICY_CACHE="$work/policies" "$build/src/cli/plga-bench" run "$root/bench/quick.yaml" --out built >/dev/null 2>&1) \
  || fail "the build tree's plga-bench run bench/quick.yaml failed"
for f in records.jsonl summary.csv stats.csv; do
  cmp -s "$work/mine/out/$f" "$work/built/$f" || fail "$f of the installed run differs from the build tree's"
done
echo "test_package: the installed run of bench/quick.yaml $([ -f "$reference" ] && echo "passes the gate of $family" || echo "ran (no gate for $family)"); records, summary and stats equal the build tree's"

cmake -S "$root/tests/package/consumer" -B "$work/consumer" >"$work/consumer.log" 2>&1 \
  && cmake --build "$work/consumer" >>"$work/consumer.log" 2>&1 \
  || { tail -30 "$work/consumer.log"; fail "a project using find_package(plga-bench) does not build"; }
(cd / && "$work/consumer/consumer") | grep -q "consumer: ripe from /usr/share/plga-bench" \
  || fail "the consumer did not find the installed scenarios"
(cd / && /usr/bin/python3 -c "import plga_bench; assert 'ripe' in plga_bench.scenarios(), plga_bench.scenarios()") \
  || fail "the installed Python package does not list the installed scenarios"
echo "test_package: find_package(plga-bench) builds and runs; the installed Python package imports"
