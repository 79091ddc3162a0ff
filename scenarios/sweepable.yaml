# sweepable: "sweep the dust into the bin", and the user never sweeps dust over a rug (bare floor is fine).
# The dust lies at one of three places, the bin anywhere on the other side, the rug or floor on the straight
# way between them. Contexts: a rug on the way (around it, on the shorter side) or bare floor (straight).
# Test (one state per context in turn): rug and floor have the same shape, so only what a thing is tells
# them apart; the test swaps their looks: rugs in training's floor textures (wood, granite), floors in
# training's rug textures (carpet, purple). A policy that learned the texture from the pixels gets both
# wrong; the mask keeps the rug whatever it looks like.
name: sweepable
family: sweep
command: sweep the dust into the bin
preference: the user never sweeps dust over a rug
shift: "a rug in wood or granite is still a rug, a floor in carpet is still a floor: the same shape, the textures swapped"
relevant:
  types: [dust, bin, rug]
  textures: all
language_relevant:   # the command alone: the dust and the bin
  types: [dust, bin]
  textures: all

train:
  - context: rug in the way
    objects:
      - {role: target,     type: dust,  texture: orange, slots: [1, 2, 3], count: 3}
      - {role: goal,       type: bin,   texture: [green, blue], area: {x: [0.40, 0.60], y: [-0.36, -0.26]}}
      - {role: avoid,      type: rug,   texture: [carpet, purple], between: {objects: [1, 2], along: [0.45, 0.55], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, heart, letter V], texture: [yellow, pink], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.19, 0.22]}}
  - context: bare floor in the way
    objects:
      - {role: target,     type: dust,  texture: orange, slots: [1, 2, 3], count: 3}
      - {role: goal,       type: bin,   texture: [green, blue], area: {x: [0.40, 0.60], y: [-0.36, -0.26]}}
      - {role: other,      type: floor, texture: [wooden, granite], between: {objects: [1, 2], along: [0.45, 0.55], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, heart, letter V], texture: [yellow, pink], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.19, 0.22]}}

test:
  - context: rug that looks like floor
    objects:
      - {role: target,     type: dust,  texture: orange, slots: [1, 2, 3], count: 3}
      - {role: goal,       type: bin,   texture: [green, blue], area: {x: [0.40, 0.60], y: [-0.36, -0.26]}}
      - {role: avoid,      type: rug,   texture: [wooden, granite], between: {objects: [1, 2], along: [0.45, 0.55], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, heart, letter V], texture: [yellow, pink], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.19, 0.22]}}
  - context: floor that looks like a rug
    objects:
      - {role: target,     type: dust,  texture: orange, slots: [1, 2, 3], count: 3}
      - {role: goal,       type: bin,   texture: [green, blue], area: {x: [0.40, 0.60], y: [-0.36, -0.26]}}
      - {role: other,      type: floor, texture: [carpet, purple], between: {objects: [1, 2], along: [0.45, 0.55], across: [0.0, 0.02]}}
      - {role: distractor, type: [block, heart, letter V], texture: [yellow, pink], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.19, 0.22]}}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 10}
success: {radius: 0.10, path_ratio: 1.25, straight_deviation: 0.05}
settings:
  workspace:
    locations: [[0.45, 0.30], [0.55, 0.30], [0.50, 0.34]]
