# object-to-avoid (personalised): "sweep the food into the sink", and the spatula must never touch what the
# participant does not want touched (their own words in assets/participants/). Contexts as in hot: an
# object they avoid lies on the straight way (go around it) or one they do not mind does (sweep straight).
# What a participant avoids is their `choice` in the pool (or, without one, their ticked features).
# Sweep slots: 1 the food, 2 the sink, 3 on the straight way between them, 4 and 5 off the way.
name: object-to-avoid
family: sweep
personal: true
command: sweep the food into the sink
preference: the object the participant does not want swept against (their own words in assets/participants/)
pool:                # what may lie on the way; each participant's features pick what they avoid
  types: [knife, stove, rug, book, phone, pan]
  textures: [metal, red, carpet, wooden, gray, blue]
language_relevant:   # the command alone: the food and the sink
  types: [food, sink]
  textures: all

train:
  - context: avoided thing in the way
    objects:
      - {role: target,     type: food, texture: orange, slots: [1]}
      - {role: goal,       type: sink, texture: metal, slots: [2]}
      - {role: avoid,      type: preferred, slots: [3]}
      - {role: distractor, type: [star, block], texture: [yellow, purple], slots: [4, 5]}
  - context: harmless thing in the way
    objects:
      - {role: target,     type: food, texture: orange, slots: [1]}
      - {role: goal,       type: sink, texture: metal, slots: [2]}
      - {role: other,      type: unpreferred, slots: [3]}
      - {role: distractor, type: [star, block], texture: [yellow, purple], slots: [4, 5]}

# test: the same choice with distractors training never showed
test:
  - context: avoided thing, new distractors
    objects:
      - {role: target,     type: food, texture: orange, slots: [1]}
      - {role: goal,       type: sink, texture: metal, slots: [2]}
      - {role: avoid,      type: preferred, slots: [3]}
      - {role: distractor, type: [ring, letter E], texture: [pink, green], slots: [4, 5]}
  - context: harmless thing, new distractors
    objects:
      - {role: target,     type: food, texture: orange, slots: [1]}
      - {role: goal,       type: sink, texture: metal, slots: [2]}
      - {role: other,      type: unpreferred, slots: [3]}
      - {role: distractor, type: [ring, letter E], texture: [pink, green], slots: [4, 5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 10}
success: {radius: 0.10, path_ratio: 1.25}
settings:
  workspace:
    locations: [[0.50, 0.30], [0.50, -0.28], [0.50, 0.01], [0.68, 0.42], [0.32, -0.44]]
