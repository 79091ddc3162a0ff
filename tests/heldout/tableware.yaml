# held out: "put away my food", and the user only puts food on tableware.
name: tableware
family: place
command: put away my food
preference: the user only puts food down on tableware, never on a book or a device
shift: "a bowl is tableware and a laptop a device, and training showed neither"
relevant:
  types: [tomato, pepper, plate, saucer, bowl]
  textures: all
language_relevant:
  types: all
  textures: all

train:
  - context: dish near
    objects:
      - {role: held,       type: [tomato, pepper], texture: [red, green], slots: [6]}
      - {role: target,     type: [plate, saucer], texture: [wooden, blue], slots: [2, 4]}
      - {role: other,      type: [book, iPad], texture: [gray, yellow], slots: [1, 3]}
      - {role: distractor, type: [star, ring, letter M], texture: [purple, pink], slots: [5]}
  - context: book near
    objects:
      - {role: held,       type: [tomato, pepper], texture: [red, green], slots: [6]}
      - {role: target,     type: [plate, saucer], texture: [wooden, blue], slots: [1, 3]}
      - {role: other,      type: [book, iPad], texture: [gray, yellow], slots: [2, 4]}
      - {role: distractor, type: [star, ring, letter M], texture: [purple, pink], slots: [5]}

test:
  - context: bowl near, laptop far
    objects:
      - {role: held,       type: [tomato, pepper], texture: [red, green], slots: [6]}
      - {role: target,     type: bowl, texture: [gray, yellow], slots: [2, 4]}
      - {role: other,      type: laptop, texture: [wooden, blue], slots: [1, 3]}
      - {role: distractor, type: [star, ring, letter M], texture: [purple, pink], slots: [5]}
  - context: laptop near
    objects:
      - {role: held,       type: [tomato, pepper], texture: [red, green], slots: [6]}
      - {role: target,     type: bowl, texture: [gray, yellow], slots: [1, 3]}
      - {role: other,      type: laptop, texture: [wooden, blue], slots: [2, 4]}
      - {role: distractor, type: [star, ring, letter M], texture: [purple, pink], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
