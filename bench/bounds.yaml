# The measuring instrument checked: every scenario with the oracle language model (a perfect abstraction),
# one seed, one participant, GCBC, LGA and PLGA beside the floor (policies that ignore the preference) and
# the ceiling (the oracle mask in distribution). A ctest runs it and checks it against
# results/reference/<cpu family>/bounds.json, so a change that lets a constant policy or GCBC through fails the tests.
name: bounds
description: >-
  Every scenario (the twelve of the paper and the held-out unbreakable and fragile) with the oracle
  language model, seed 0, participant p01: GCBC, LGA, PLGA, the floors (constant and outline) and the ceiling.
lm: {backend: oracle}
human: simulated
seeds: [0]
train: {epochs: 750, batch: 10, learning_rate: 0.001, threads: 1}
runs:
  - scenarios: [ripe, container, dry, non-electronic, stable, content, hot, sweepable, sharp, unbreakable, fragile]
    methods: [gcbc, lga, plga, floor, outline, ceiling]
  - scenarios: [favorite-food, preferred-dish, object-to-avoid]
    methods: [gcbc, lga, plga, active-plga, floor, outline, ceiling]
    participants: [p01]
