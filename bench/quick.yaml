# The paper's experiment in miniature, for CI and a first look: every scenario and method of bench/paper.yaml,
# one seed, one participant, the same training settings; its time is in docs/performance.md. The committed
# regression reference is results/reference/<cpu family>/quick.json (plga-bench check RUN_DIR --against
# results/reference/x86_64-avx2/quick.json, say).
name: quick
description: >-
  bench/paper.yaml in miniature: 9 generic scenarios x {GCBC, LGA, PLGA} and 3 personalised scenarios x
  {GCBC, LGA, PLGA, active PLGA, active LGA} for participant p01, seed 0, offline language model.
lm: {backend: offline}
human: simulated
seeds: [0]
train: {epochs: 750, batch: 10, learning_rate: 0.001, threads: 1}
runs:
  - scenarios: [ripe, container, dry, non-electronic, stable, content, hot, sweepable, sharp]
    methods: [gcbc, lga, plga]
  - scenarios: [favorite-food, preferred-dish, object-to-avoid]
    methods: [gcbc, lga, plga, active-plga, active-lga]
    participants: [p01]
