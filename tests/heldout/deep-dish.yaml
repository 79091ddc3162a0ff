# held out: "bring me a dish", and the user only wants a deep one (a bowl), never a flat one. Written with
# offline-concepts-2, scored once, never tuned on.
name: deep-dish
family: pick
command: bring me a dish
preference: the user only wants a deep dish they can eat soup from, never a flat one
shift: "a large bowl, as wide as training's plates, against a small plate, as wide as training's bowls"
relevant:
  types: [bowl, large bowl]
  textures: all
language_relevant:
  types: [bowl, large bowl, plate, small plate, saucer]
  textures: all

train:
  - context: bowl near
    objects:
      - {role: target,     type: bowl, texture: [red, blue], slots: [1, 2]}
      - {role: other,      type: [plate, saucer], texture: [red, blue], slots: [3, 4]}
      - {role: goal,       type: square, texture: gray, slots: [5]}
      - {role: distractor, type: [star, letter T], texture: [purple, pink], slots: [1, 2, 3, 4]}
  - context: bowl far
    objects:
      - {role: target,     type: bowl, texture: [red, blue], slots: [3, 4]}
      - {role: other,      type: [plate, saucer], texture: [red, blue], slots: [1, 2]}
      - {role: goal,       type: square, texture: gray, slots: [5]}
      - {role: distractor, type: [star, letter T], texture: [purple, pink], slots: [1, 2, 3, 4]}

test:
  - context: large bowl near
    objects:
      - {role: target,     type: large bowl,  texture: [green, yellow], slots: [1, 2]}
      - {role: other,      type: small plate, texture: [green, yellow], slots: [3, 4]}
      - {role: goal,       type: square, texture: gray, slots: [5]}
      - {role: distractor, type: [star, letter T], texture: [purple, pink], slots: [1, 2, 3, 4]}
  - context: large bowl far
    objects:
      - {role: target,     type: large bowl,  texture: [green, yellow], slots: [3, 4]}
      - {role: other,      type: small plate, texture: [green, yellow], slots: [1, 2]}
      - {role: goal,       type: square, texture: gray, slots: [5]}
      - {role: distractor, type: [star, letter T], texture: [purple, pink], slots: [1, 2, 3, 4]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 30}
success: {radius: 0.10}
