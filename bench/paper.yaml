# The paper's simulated experiments (Peng et al., HRI 2024): the nine generic scenarios with GCBC, LGA and
# passive PLGA; the three personalised ones with all five methods over the twelve simulated participants
# (assets/participants/); 3 seeds x 5 test states, the paper's training settings. The offline language
# model by default: `lm: {backend: openai, model: gpt-4, cache: ../results/lm-cache}` asks GPT-4 instead.
# Run: plga-bench run bench/paper.yaml   (results/runs/paper/report.html)
name: paper
description: >-
  The paper's simulated experiments: 9 generic scenarios x {GCBC, LGA, PLGA} and 3 personalised scenarios x
  {GCBC, LGA, PLGA, active PLGA, active LGA}, each beside its floor and ceiling, x 12 simulated participants, 3 seeds each, offline language model.
lm: {backend: offline}
human: simulated
workers: 0             # one per core
seeds: 3               # 0, 1, 2 as in the paper; `--seeds 10` (or seeds: 10 here) for ten
train: {epochs: 750, batch: 10, learning_rate: 0.001, threads: 1}
abstraction: {kappa: 0.2, epsilon: 1.0}
runs:
  - scenarios: [ripe, container, dry, non-electronic, stable, content, hot, sweepable, sharp]
    methods: [gcbc, lga, plga, floor, ceiling]
  - scenarios: [favorite-food, preferred-dish, object-to-avoid]
    methods: [gcbc, lga, plga, active-plga, active-lga, floor, ceiling]
    participants: all
