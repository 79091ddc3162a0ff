# held out: "put away my food", and the user leaves food on a plate or a saucer, never in a bowl or a box:
# "put away" does not always mean into something. Written before offline-concepts-6, scored once, never
# tuned on.
name: plate-keeper
family: place
command: put away my food
preference: the user puts food away on a plate or a saucer, never into a bowl or a box
shift: "a small plate is a plate and a container is not, and training showed neither, in each other's training colours"
relevant:
  types: [tomato, peach, plate, saucer, small plate]
  textures: all
language_relevant:
  types: all
  textures: all

train:
  - context: plate near
    objects:
      - {role: held,       type: [tomato, peach], texture: [red, orange], slots: [6]}
      - {role: target,     type: [plate, saucer], texture: [blue, yellow], slots: [2, 4]}
      - {role: other,      type: [bowl, box], texture: [green, wooden], slots: [1, 3]}
      - {role: distractor, type: [star, ring, letter M], texture: [purple, pink], slots: [5]}
  - context: plate far
    objects:
      - {role: held,       type: [tomato, peach], texture: [red, orange], slots: [6]}
      - {role: target,     type: [plate, saucer], texture: [blue, yellow], slots: [1, 3]}
      - {role: other,      type: [bowl, box], texture: [green, wooden], slots: [2, 4]}
      - {role: distractor, type: [star, ring, letter M], texture: [purple, pink], slots: [5]}

test:
  - context: small plate near
    objects:
      - {role: held,       type: [tomato, peach], texture: [red, orange], slots: [6]}
      - {role: target,     type: small plate, texture: [green, wooden], slots: [2, 4]}
      - {role: other,      type: container, texture: [blue, yellow], slots: [1, 3]}
      - {role: distractor, type: [star, ring, letter M], texture: [purple, pink], slots: [5]}
  - context: small plate far
    objects:
      - {role: held,       type: [tomato, peach], texture: [red, orange], slots: [6]}
      - {role: target,     type: small plate, texture: [green, wooden], slots: [1, 3]}
      - {role: other,      type: container, texture: [blue, yellow], slots: [2, 4]}
      - {role: distractor, type: [star, ring, letter M], texture: [purple, pink], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
