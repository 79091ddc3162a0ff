"""The Python side of BM_EpisodeObserveStepObserve (perf_foundation.cpp): reset + step of the oracle's
choice on ripe's test states of seed 0, through plga_bench. Prints the median of five runs, ms/episode.
Run: PYTHONPATH=build/python LP_NUM_THREADS=0 /usr/bin/python3 bench/perf/python_step.py [episodes] [JSON]"""
import json
import statistics
import sys
import time

import plga_bench

episodes = int(sys.argv[1]) if len(sys.argv) > 1 else 100
env = plga_bench.make("ripe", seed=0)
choices = []
for i in range(len(env)):  # the oracle's choices once, outside the timing (the C++ side computes them inside)
    env.reset(i)
    choices.append(env.oracle_choice())
runs = []
for _ in range(5):
    start = time.perf_counter()
    for k in range(episodes):
        env.reset(k % len(env))
        env.step(choices[k % len(env)])
    runs.append((time.perf_counter() - start) / episodes * 1000)
print("python reset+step: %.3f ms/episode (median of 5 x %d episodes; runs %s)"
      % (statistics.median(runs), episodes, ", ".join("%.3f" % r for r in runs)))
if len(sys.argv) > 2:  # for scripts/docs.py publish python-step
    with open(sys.argv[2], "w") as f:
        json.dump({"median_ms": statistics.median(runs), "runs_ms": runs, "episodes": episodes}, f, indent=1)
