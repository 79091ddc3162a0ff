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
shift: "not semantic yet: the same pool as training, new distractors; positions vary as in every sweep"
pool:                # what may lie on the way; each participant's features pick what they avoid
  types: [knife, stove, rug, book, phone, pan]
  textures: [metal, red, carpet, wooden, gray, blue]
language_relevant:   # the command alone: the food and the sink
  types: [food, sink]
  textures: all

train:
  - context: avoided thing in the way
    objects:
      - {role: target,     type: food, texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink, texture: metal, area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: avoid,      type: preferred, between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [star, block], texture: [yellow, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}
  - context: harmless thing in the way
    objects:
      - {role: target,     type: food, texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink, texture: metal, area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: other,      type: unpreferred, between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [star, block], texture: [yellow, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}

# test: the same choice with distractors training never showed
test:
  - context: avoided thing, new distractors
    objects:
      - {role: target,     type: food, texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink, texture: metal, area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: avoid,      type: preferred, between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [ring, letter E], texture: [pink, green], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}
  - context: harmless thing, new distractors
    objects:
      - {role: target,     type: food, texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink, texture: metal, area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: other,      type: unpreferred, between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [ring, letter E], texture: [pink, green], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 10}
success: {radius: 0.10, path_ratio: 1.25, straight_deviation: 0.05}
