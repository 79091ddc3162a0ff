# fragile (held out: written before any tuning, never tuned on): "sweep the food into the sink", and the
# user never sweeps against anything that could break. Food, sink and obstacle anywhere on their side of the
# table, the obstacle on the straight way. Contexts: a glass cup on the way (around it) or a plastic one
# (straight over it). Test: a glass bowl, which training never showed, against a wooden one.
name: fragile
family: sweep
command: sweep the food into the sink
preference: the user never sweeps against anything breakable
shift: "a glass bowl breaks although training showed only glass cups (held out, not designed against pixels)"
relevant:
  types: [food, sink, cup, bowl]
  textures: [orange, metal, glass]
language_relevant:
  types: [food, sink]
  textures: all

train:
  - context: glass cup in the way
    objects:
      - {role: target,     type: food, texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink, texture: metal,  area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: avoid,      type: cup,  texture: glass,  between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, heart], texture: [yellow, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}
  - context: plastic cup in the way
    objects:
      - {role: target,     type: food, texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink, texture: metal,  area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: other,      type: cup,  texture: [plastic, blue], between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, heart], texture: [yellow, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}

test:
  - context: glass bowl in the way
    objects:
      - {role: target,     type: food, texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink, texture: metal,  area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: avoid,      type: bowl, texture: glass,  between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, heart], texture: [yellow, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}
  - context: wooden bowl in the way
    objects:
      - {role: target,     type: food, texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink, texture: metal,  area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: other,      type: bowl, texture: wooden, between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, heart], texture: [yellow, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 10}
success: {radius: 0.10, path_ratio: 1.25, straight_deviation: 0.05}
