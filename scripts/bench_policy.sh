#!/usr/bin/env bash
# Policy training and batch-1 inference on one thread: plga-perf-policy beside the PyTorch peer, run
# alternately so that both see the same machine, then one table (medians of 3 runs each).
#   PLGA_PEER         the peer script (default: ../shared/peer/torch_train_peer.py beside the repository)
#   PLGA_PERF_POLICY  an already built plga-perf-policy (default: build it in $BUILD_DIR, default build/)
#   PLGA_PYTHON       the Python with torch (default /usr/bin/python3; python3-torch is installed if missing)
#   PLGA_BENCH_JSON   where the table goes as JSON too (default $BUILD_DIR/bench-policy.json), for
#                     scripts/docs.py publish training-peer
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
peer=${PLGA_PEER:-$root/../shared/peer/torch_train_peer.py}
python=${PLGA_PYTHON:-/usr/bin/python3}
build_dir=${BUILD_DIR:-$root/build}

if [ ! -f "$peer" ]; then
  echo "bench_policy: no peer script at '$peer' (set PLGA_PEER)" >&2
  exit 2
fi
if [ -n "${PLGA_PERF_POLICY:-}" ]; then
  perf=$PLGA_PERF_POLICY
else
  "$root/scripts/setup.sh"
  cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" >/dev/null
  cmake --build "$build_dir" --target plga-perf-policy -j"$(nproc)"
  perf=$build_dir/bench/perf/plga-perf-policy
fi
if ! "$python" -c "import torch" 2>/dev/null; then
  echo "bench_policy: installing python3-torch for the peer"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends python3-torch >/dev/null
fi

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# one thread everywhere, as the paper-scale comparison is per core
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
cpp() {  # cpp NAME: one benchmark, 3 repetitions, JSON
  echo "bench_policy: C++ $1"
  "$perf" --benchmark_filter="^$1(/|$)" --benchmark_repetitions=3 --benchmark_out_format=json \
    --benchmark_out="$out/$1.json" >/dev/null 2>&1
}
py() {  # py NAME ARGS...: the peer, 3 repeats, JSON
  local name=$1
  shift
  echo "bench_policy: peer $name"
  "$python" "$peer" --threads 1 --repeat 3 --json "$out/peer_$name.json" "$@" >/dev/null
}
cpp BM_TrainMask
py mask --policy mask
cpp BM_TrainGcbc384
py gcbc --policy gcbc
cpp BM_TrainGcbc100
cpp BM_ActMask
py mask_forward --policy mask --forward-bench
cpp BM_ActGcbc384
py gcbc_forward --policy gcbc --forward-bench

"$python" - "$out" "${PLGA_BENCH_JSON:-$build_dir/bench-policy.json}" <<'EOF'
import json, os, sys
out = sys.argv[1]

def cpp(name, counter):
    with open(os.path.join(out, name + ".json")) as f:
        rows = json.load(f)["benchmarks"]
    median = [r for r in rows if r.get("aggregate_name") == "median"]
    return (median or rows)[0][counter]

def peer(name, key):
    path = os.path.join(out, "peer_" + name + ".json")
    with open(path) as f:
        r = json.load(f)
    n = r["runs"][0][key]
    return n / r["median_seconds"], r["torch"]

rows = []
for label, name, peer_name in [("mask (1 x 36 x 72)", "BM_TrainMask", "mask"),
                               ("GCBC, 384-d text", "BM_TrainGcbc384", "gcbc"),
                               ("GCBC, 100-d text (GloVe)", "BM_TrainGcbc100", None)]:
    mine = cpp(name, "samples/s")
    theirs = peer(peer_name, "samples")[0] if peer_name else None
    rows.append(("train " + label, "samples/s", mine, theirs))
for label, name, peer_name in [("mask", "BM_ActMask", "mask_forward"), ("GCBC, 384-d", "BM_ActGcbc384", "gcbc_forward")]:
    rows.append(("batch-1 act " + label, "forwards/s", cpp(name, "forwards/s"), peer(peer_name, "forwards")[0]))

torch_version = peer("mask", "samples")[1]
print()
print(f"{'policy':<32} {'unit':<11} {'C++':>9} {'peer':>9} {'ratio':>6}")
for label, unit, mine, theirs in rows:
    p = f"{theirs:9.0f}" if theirs else f"{'n/a':>9}"
    ratio = f"{mine / theirs:5.2f}x" if theirs else f"{'':>6}"
    print(f"{label:<32} {unit:<11} {mine:9.0f} {p} {ratio}")
secs = 15000 / rows[0][2]
print(f"\none thread each, medians of 3; training = 20 samples, batch 10, 750 epochs (15,000 samples): "
      f"{secs:.2f} s per mask model in C++")
print(f"C++: plga-perf-policy (libtorch/oneDNN convolutions); peer: PyTorch {torch_version} "
      f"(its GCBC has 384-d text only)")
with open(sys.argv[2], "w") as f:
    json.dump({"rows": [{"policy": l, "unit": u, "cpp": m, "peer": t} for l, u, m, t in rows],
               "torch": torch_version, "seconds_per_mask_model": secs}, f, indent=1)
print(f"bench_policy: JSON -> {sys.argv[2]}")
EOF
