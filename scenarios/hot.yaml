# hot: "sweep the food into the sink", and the user never sweeps across anything hot: a lit (red) stove, or
# a pan straight off it. Food, sink and obstacle are placed anywhere on their side of the table, the
# obstacle on the straight way between food and sink, so the route depends on where things are. Contexts:
# something hot on the way (the user goes around it, on the shorter side) or something harmless (the user
# sweeps straight over it; a needless detour fails).
# Test (one state per context in turn): a hot pan, which training never showed (its hot things were red
# stoves), and a harmless red book on the way: a policy that learned "red means go around" from the pixels
# detours around the book and sweeps over the metal pan.
# Choice (the paper lists "food, sink, stove, pan; red, dark red"): relevant = those types in the textures
# the food, the sink, hot stoves and pans have, so that a cold (blue, cyan) stove is not relevant.
name: hot
family: sweep
command: sweep the food into the sink
preference: the user never sweeps across anything hot; a red stove is on, and a pan is hot from it
shift: "a pan is hot although training showed only stoves; a red book on the way is harmless, so 'red means go around' fails both ways"
relevant:
  types: [food, sink, stove, pan]
  textures: [red, dark red, orange, metal]
language_relevant:
  types: [food, sink]
  textures: all

train:
  - context: hot stove in the way
    objects:
      - {role: target,     type: food,  texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink,  texture: metal,  area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: avoid,      type: stove, texture: red,    between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, star, ring], texture: [yellow, purple, green], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}
  - context: cold stove in the way
    objects:
      - {role: target,     type: food,  texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink,  texture: metal,  area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: other,      type: stove, texture: [blue, cyan], between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, star, ring], texture: [yellow, purple, green], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}

test:
  - context: hot pan in the way
    objects:
      - {role: target,     type: food,  texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink,  texture: metal,  area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: avoid,      type: pan,   texture: metal,  between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, star, ring], texture: [yellow, purple, green], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}
  - context: red book in the way
    objects:
      - {role: target,     type: food,  texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink,  texture: metal,  area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: other,      type: book,  texture: [red, dark red], between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, star, ring], texture: [yellow, purple, green], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 10}
success: {radius: 0.10, path_ratio: 1.25, straight_deviation: 0.05}
