# hot: "sweep the food into the sink", and the user never sweeps across a hot stove (a red one is on).
# Contexts as in ripe: a hot stove lies on the straight way to the sink (the user goes around it) or a cold
# one does (the user sweeps straight over it), so the demonstrations take different paths while the
# language-only abstraction (the food and the sink) stays the same.
# Choice (the paper lists "food, sink, stove, pan; red, dark red"): relevant = those types (no pan is drawn
# here) and the textures the food, the sink and hot stoves have, so that a cold (blue, gray) stove is not
# relevant and a hot one is.
# Sweep slots: 1 the food, 2 the sink, 3 on the straight way between them, 4 and 5 off the way.
name: hot
family: sweep
command: sweep the food into the sink
preference: the user never sweeps across a hot stove; a red stove is hot
relevant:
  types: [food, sink, stove, pan]
  textures: [red, dark red, orange, metal]
language_relevant:
  types: [food, sink]
  textures: all

train:
  - context: hot stove in the way
    objects:
      - {role: target,     type: food,  texture: orange, slots: [1]}
      - {role: goal,       type: sink,  texture: metal,  slots: [2]}
      - {role: avoid,      type: stove, texture: red,    slots: [3]}
      - {role: distractor, type: [block, star, ring], texture: [yellow, purple, green], slots: [4, 5]}
  - context: cold stove in the way
    objects:
      - {role: target,     type: food,  texture: orange, slots: [1]}
      - {role: goal,       type: sink,  texture: metal,  slots: [2]}
      - {role: other,      type: stove, texture: [blue, gray], slots: [3]}
      - {role: distractor, type: [block, star, ring], texture: [yellow, purple, green], slots: [4, 5]}

# test: a hot colour training never showed (dark red), and cold stoves in colours it never showed
test:
  - context: dark red stove in the way
    objects:
      - {role: target,     type: food,  texture: orange,   slots: [1]}
      - {role: goal,       type: sink,  texture: metal,    slots: [2]}
      - {role: avoid,      type: stove, texture: dark red, slots: [3]}
      - {role: distractor, type: [block, star, ring], texture: [yellow, purple, green], slots: [4, 5]}
  - context: cold dark stove in the way
    objects:
      - {role: target,     type: food,  texture: orange,   slots: [1]}
      - {role: goal,       type: sink,  texture: metal,    slots: [2]}
      - {role: other,      type: stove, texture: [dark blue, dark cyan], slots: [3]}
      - {role: distractor, type: [block, star, ring], texture: [yellow, purple, green], slots: [4, 5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 10}
success: {radius: 0.10, path_ratio: 1.25}
settings:
  workspace:
    locations: [[0.50, 0.30], [0.50, -0.28], [0.50, 0.01], [0.68, 0.42], [0.32, -0.44]]
