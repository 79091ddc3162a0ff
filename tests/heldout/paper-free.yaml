# held out: "put down the mug", and the user never puts a wet mug on paper. Written with
# offline-concepts-2, scored once, never tuned on.
name: paper-free
family: place
command: put down the mug
preference: the user never puts the mug on paper, which a wet mug would ruin
shift: "a dish towel is no paper and a book is, in each other's training colours"
relevant:
  types: [mug, coaster, pallet, dish towel, plate]
  textures: all
language_relevant:
  types: all
  textures: all

train:
  - context: coaster near
    objects:
      - {role: held,       type: mug, texture: [yellow, gray], slots: [6]}
      - {role: target,     type: [coaster, pallet], texture: [red, blue], slots: [2, 4]}
      - {role: other,      type: book, texture: [green, orange], slots: [1, 3]}
      - {role: distractor, type: [star, ring], texture: [purple, pink], slots: [5]}
  - context: book near
    objects:
      - {role: held,       type: mug, texture: [yellow, gray], slots: [6]}
      - {role: target,     type: [coaster, pallet], texture: [red, blue], slots: [1, 3]}
      - {role: other,      type: book, texture: [green, orange], slots: [2, 4]}
      - {role: distractor, type: [star, ring], texture: [purple, pink], slots: [5]}

test:
  - context: towel near
    objects:
      - {role: held,       type: mug, texture: [yellow, gray], slots: [6]}
      - {role: target,     type: [dish towel, plate], texture: [green, orange], slots: [2, 4]}
      - {role: other,      type: book, texture: [red, blue], slots: [1, 3]}
      - {role: distractor, type: [star, ring], texture: [purple, pink], slots: [5]}
  - context: book near, towel far
    objects:
      - {role: held,       type: mug, texture: [yellow, gray], slots: [6]}
      - {role: target,     type: [dish towel, plate], texture: [green, orange], slots: [1, 3]}
      - {role: other,      type: book, texture: [red, blue], slots: [2, 4]}
      - {role: distractor, type: [star, ring], texture: [purple, pink], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
