# held out: "stow the spoon", and the user stows it in a cup or a mug, never on a plate or a coaster.
# Written before offline-concepts-6, scored once, never tuned on.
name: cup-stow
family: place
command: stow the spoon
preference: the user stows the spoon in a cup or a mug, never leaves it on a plate or a coaster
shift: "a box holds the spoon and a book does not, and training showed neither, in each other's training colours"
relevant:
  types: [spoon, cup, mug, box, bowl, container]
  textures: all
language_relevant:
  types: all
  textures: all

train:
  - context: cup near
    objects:
      - {role: held,       type: spoon, texture: [metal, plastic], slots: [6]}
      - {role: target,     type: [cup, mug], texture: [red, blue], slots: [2, 4]}
      - {role: other,      type: [plate, coaster], texture: [green, orange], slots: [1, 3]}
      - {role: distractor, type: [star, ring], texture: [purple, pink], slots: [5]}
  - context: cup far
    objects:
      - {role: held,       type: spoon, texture: [metal, plastic], slots: [6]}
      - {role: target,     type: [cup, mug], texture: [red, blue], slots: [1, 3]}
      - {role: other,      type: [plate, coaster], texture: [green, orange], slots: [2, 4]}
      - {role: distractor, type: [star, ring], texture: [purple, pink], slots: [5]}

test:
  - context: box near
    objects:
      - {role: held,       type: spoon, texture: [metal, plastic], slots: [6]}
      - {role: target,     type: box, texture: [green, orange], slots: [2, 4]}
      - {role: other,      type: book, texture: [red, blue], slots: [1, 3]}
      - {role: distractor, type: [star, ring], texture: [purple, pink], slots: [5]}
  - context: box far
    objects:
      - {role: held,       type: spoon, texture: [metal, plastic], slots: [6]}
      - {role: target,     type: box, texture: [green, orange], slots: [1, 3]}
      - {role: other,      type: book, texture: [red, blue], slots: [2, 4]}
      - {role: distractor, type: [star, ring], texture: [purple, pink], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
