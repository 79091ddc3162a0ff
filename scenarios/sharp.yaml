# sharp: "sweep the food into the sink", and the user never sweeps against anything sharp. Food, sink and
# obstacle are placed anywhere on their side of the table, the obstacle on the straight way between them.
# Contexts: a knife on the way (the user goes around it, on the shorter side) or a blunt thing (straight
# over it; a needless detour fails).
# Test (one state per context in turn): a sharp block, which training never showed, against a spoon, long,
# thin and metal like training's knives but blunt, with the colours swapped: training's knives were metal or
# gray and its blunt things yellow or blue; the test's sharp block comes in yellow or blue and the spoon in
# metal or gray. (Against a ring or a hexagon, GCBC went straight whatever it saw and scored 0.60.)
name: sharp
family: sweep
command: sweep the food into the sink
preference: the user never sweeps against anything sharp
shift: "a sharp block is sharp although training showed only knives, and a spoon shaped like a knife is blunt; colours swapped with the blunt things"
relevant:            # the paper: pepper, peach, apple, sink, knife, sharp block
  types: [pepper, peach, apple, sink, knife, sharp block]
  textures: all
language_relevant:   # the command alone: the food and the sink
  types: [pepper, peach, apple, sink]
  textures: all

train:
  - context: knife in the way
    objects:
      - {role: target,     type: pepper, texture: [red, green], area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink,   texture: metal, area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: avoid,      type: knife,  texture: [metal, gray], between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [star, letter G, triangle], texture: [pink, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}
  - context: blunt thing in the way
    objects:
      - {role: target,     type: pepper, texture: [red, green], area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink,   texture: metal, area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: other,      type: [round, block], texture: [yellow, blue], between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [star, letter G, triangle], texture: [pink, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}

test:
  - context: sharp block in the way
    objects:
      - {role: target,     type: pepper, texture: [yellow, orange], area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink,   texture: metal, area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: avoid,      type: sharp block, texture: [yellow, blue], between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [star, letter G, triangle], texture: [pink, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}
  - context: new blunt thing in the way
    objects:
      - {role: target,     type: pepper, texture: [yellow, orange], area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink,   texture: metal, area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: other,      type: spoon, texture: [metal, gray], between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [star, letter G, triangle], texture: [pink, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 10}
success: {radius: 0.10, path_ratio: 1.25, straight_deviation: 0.05}
