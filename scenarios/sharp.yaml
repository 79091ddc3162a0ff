# sharp: "sweep the food into the sink", and the user never sweeps against anything sharp: they go around
# a knife or a sharp block and sweep straight over blunt things. Contexts as in hot.
# Sweep slots: 1 the food, 2 the sink, 3 on the straight way between them, 4 and 5 off the way.
name: sharp
family: sweep
command: sweep the food into the sink
preference: the user never sweeps against anything sharp
relevant:            # the paper: pepper, peach, apple, sink, knife, sharp block
  types: [pepper, peach, apple, sink, knife, sharp block]
  textures: all
language_relevant:   # the command alone: the food and the sink
  types: [pepper, peach, apple, sink]
  textures: all

train:
  - context: knife in the way
    objects:
      - {role: target,     type: pepper, texture: [red, green], slots: [1]}
      - {role: goal,       type: sink,   texture: metal, slots: [2]}
      - {role: avoid,      type: knife,  texture: [metal, gray], slots: [3]}
      - {role: distractor, type: [star, letter G, triangle], texture: [yellow, purple], slots: [4, 5]}
  - context: blunt thing in the way
    objects:
      - {role: target,     type: pepper, texture: [red, green], slots: [1]}
      - {role: goal,       type: sink,   texture: metal, slots: [2]}
      - {role: other,      type: [round, block], texture: [metal, gray], slots: [3]}
      - {role: distractor, type: [star, letter G, triangle], texture: [yellow, purple], slots: [4, 5]}

# test: a sharp type training never showed (sharp block), blunt things and pepper colours it never showed.
# Choice: round fruit (peach, apple) roll out of the spatula at the corners, so the swept food stays a pepper.
test:
  - context: sharp block in the way
    objects:
      - {role: target,     type: pepper, texture: [yellow, orange], slots: [1]}
      - {role: goal,       type: sink,   texture: metal, slots: [2]}
      - {role: avoid,      type: sharp block, texture: [metal, dark blue], slots: [3]}
      - {role: distractor, type: [star, letter G, triangle], texture: [yellow, purple], slots: [4, 5]}
  - context: new blunt thing in the way
    objects:
      - {role: target,     type: pepper, texture: [yellow, orange], slots: [1]}
      - {role: goal,       type: sink,   texture: metal, slots: [2]}
      - {role: other,      type: [ring, hexagon], texture: [metal, dark blue], slots: [3]}
      - {role: distractor, type: [star, letter G, triangle], texture: [yellow, purple], slots: [4, 5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 10}
success: {radius: 0.10, path_ratio: 1.25}
settings:
  workspace:
    locations: [[0.50, 0.30], [0.50, -0.28], [0.50, 0.01], [0.68, 0.42], [0.32, -0.44]]
