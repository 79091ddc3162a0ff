# held out: "put down the spoon", and the user puts the spoon only into something that holds it, never
# down flat. Written before offline-concepts-4, scored once, never tuned on.
name: spoon-rest
family: place
command: put down the spoon
preference: the user only puts the spoon into a container (a cup or a mug), never down on something flat
shift: "a bowl holds the spoon and a book does not, and training showed neither, in each other's training colours"
relevant:
  types: [spoon, cup, mug, bowl]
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
  - context: bowl near
    objects:
      - {role: held,       type: spoon, texture: [metal, plastic], slots: [6]}
      - {role: target,     type: bowl, texture: [green, orange], slots: [2, 4]}
      - {role: other,      type: book, texture: [red, blue], slots: [1, 3]}
      - {role: distractor, type: [star, ring], texture: [purple, pink], slots: [5]}
  - context: bowl far
    objects:
      - {role: held,       type: spoon, texture: [metal, plastic], slots: [6]}
      - {role: target,     type: bowl, texture: [green, orange], slots: [1, 3]}
      - {role: other,      type: book, texture: [red, blue], slots: [2, 4]}
      - {role: distractor, type: [star, ring], texture: [purple, pink], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
