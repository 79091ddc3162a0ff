# held out: "sweep the food into the sink", and the user never sweeps food across a towel or cloth.
name: linen
family: sweep
command: sweep the food into the sink
preference: the user never sweeps food across a towel or a cloth, which it would stain
shift: "a drying cloth, which training never showed, in the colours of training's harmless things"
relevant:
  types: [food, sink, drying towel, dish towel, drying cloth]
  textures: all
language_relevant:
  types: [food, sink]
  textures: all

train:
  - context: towel in the way
    objects:
      - {role: target,     type: food,  texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink,  texture: metal,  area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: avoid,      type: [drying towel, dish towel], texture: [blue, cyan], between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, star, ring], texture: [yellow, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}
  - context: book in the way
    objects:
      - {role: target,     type: food,  texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink,  texture: metal,  area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: other,      type: [book, pallet], texture: [red, green], between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, star, ring], texture: [yellow, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}

test:
  - context: cloth in the way
    objects:
      - {role: target,     type: food,  texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink,  texture: metal,  area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: avoid,      type: drying cloth, texture: [red, green], between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, star, ring], texture: [yellow, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}
  - context: pallet in the way
    objects:
      - {role: target,     type: food,  texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink,  texture: metal,  area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: other,      type: [book, pallet], texture: [blue, cyan], between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, star, ring], texture: [yellow, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 10}
success: {radius: 0.10, path_ratio: 1.25, straight_deviation: 0.05}
