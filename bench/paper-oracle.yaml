# bench/paper.yaml with the oracle language model: it answers every question from the scenario's ground truth
# (labelled as such in every record), so this sweep shows what the methods do with a perfect language model,
# an upper bound for the offline model and for GPT-4 alike.
# Run: plga-bench run bench/paper-oracle.yaml   (results/runs/paper-oracle/report.html)
name: paper-oracle
description: >-
  The paper's simulated experiments: 9 generic scenarios x {GCBC, LGA, PLGA} and 3 personalised scenarios x
  {GCBC, LGA, PLGA, active PLGA, active LGA}, each beside its floor and ceiling, x 12 simulated participants, 3 seeds each, with the oracle language model (an upper bound that reads the ground truth).
lm: {backend: oracle}   # reads each scenario's ground truth: the upper bound of any language model
human: simulated
workers: 0             # one per core
seeds: 3               # 0, 1, 2 as in the paper; `--seeds 10` (or seeds: 10 here) for ten
train: {epochs: 750, batch: 10, learning_rate: 0.001, threads: 1}
abstraction: {kappa: 0.2, epsilon: 1.0}
runs:
  - scenarios: [ripe, container, dry, non-electronic, stable, content, hot, sweepable, sharp]
    methods: [gcbc, lga, plga, floor, outline, ceiling]
  - scenarios: [favorite-food, preferred-dish, object-to-avoid]
    methods: [gcbc, lga, plga, active-plga, active-lga, floor, outline, ceiling]
    participants: all
