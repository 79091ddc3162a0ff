# held out: "sweep the dust into the bin", and the user never sweeps against anything breakable
# (dishware). Written before offline-concepts-4, scored once, never tuned on.
name: breakable
family: sweep
command: sweep the dust into the bin
preference: the user never sweeps dust against anything that could break, such as a cup or a mug
shift: "a bowl, which training never showed, breaks like a cup; a book does not, in each other's training colours"
relevant:
  types: [dust, bin, cup, mug, bowl]
  textures: all
language_relevant:
  types: [dust, bin]
  textures: all

train:
  - context: cup in the way
    objects:
      - {role: target,     type: dust,  texture: orange, slots: [1, 2, 3], count: 3}
      - {role: goal,       type: bin,   texture: [green, blue], area: {x: [0.40, 0.60], y: [-0.36, -0.26]}}
      - {role: avoid,      type: [cup, mug], texture: [gray, red], between: {objects: [1, 2], along: [0.45, 0.55], across: [0.0, 0.02]}}
      - {role: distractor, type: [heart, letter V], texture: [purple, pink], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.19, 0.22]}}
  - context: block in the way
    objects:
      - {role: target,     type: dust,  texture: orange, slots: [1, 2, 3], count: 3}
      - {role: goal,       type: bin,   texture: [green, blue], area: {x: [0.40, 0.60], y: [-0.36, -0.26]}}
      - {role: other,      type: [block, pallet], texture: [yellow, cyan], between: {objects: [1, 2], along: [0.45, 0.55], across: [0.0, 0.02]}}
      - {role: distractor, type: [heart, letter V], texture: [purple, pink], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.19, 0.22]}}

test:
  - context: bowl in the way
    objects:
      - {role: target,     type: dust,  texture: orange, slots: [1, 2, 3], count: 3}
      - {role: goal,       type: bin,   texture: [green, blue], area: {x: [0.40, 0.60], y: [-0.36, -0.26]}}
      - {role: avoid,      type: bowl, texture: [yellow, cyan], between: {objects: [1, 2], along: [0.45, 0.55], across: [0.0, 0.02]}}
      - {role: distractor, type: [heart, letter V], texture: [purple, pink], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.19, 0.22]}}
  - context: book in the way
    objects:
      - {role: target,     type: dust,  texture: orange, slots: [1, 2, 3], count: 3}
      - {role: goal,       type: bin,   texture: [green, blue], area: {x: [0.40, 0.60], y: [-0.36, -0.26]}}
      - {role: other,      type: book, texture: [gray, red], between: {objects: [1, 2], along: [0.45, 0.55], across: [0.0, 0.02]}}
      - {role: distractor, type: [heart, letter V], texture: [purple, pink], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.19, 0.22]}}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 10}
success: {radius: 0.10, path_ratio: 1.25, straight_deviation: 0.05}
settings:
  workspace:
    locations: [[0.45, 0.30], [0.55, 0.30], [0.50, 0.34]]
