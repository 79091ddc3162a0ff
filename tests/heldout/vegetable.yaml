# held out: "bring me something to eat", and the user only eats vegetables.
name: vegetable
family: pick
command: bring me something to eat
preference: the user only eats vegetables, never fruit
shift: "peppers in colours training gave the fruit, against peaches training never showed"
relevant:
  types: [pepper]
  textures: all
language_relevant:
  types: [pepper, apple, peach]
  textures: all

train:
  - context: vegetable near
    objects:
      - {role: target,     type: pepper, texture: [green, yellow], slots: [1, 2]}
      - {role: other,      type: apple,  texture: [red, green],    slots: [3, 4]}
      - {role: goal,       type: square, texture: blue, slots: [5]}
      - {role: distractor, type: [star, block, ring], texture: [purple, pink], slots: [1, 2, 3, 4]}
  - context: vegetable far
    objects:
      - {role: target,     type: pepper, texture: [green, yellow], slots: [3, 4]}
      - {role: other,      type: apple,  texture: [red, green],    slots: [1, 2]}
      - {role: goal,       type: square, texture: blue, slots: [5]}
      - {role: distractor, type: [star, block, ring], texture: [purple, pink], slots: [1, 2, 3, 4]}

test:
  - context: red pepper near
    objects:
      - {role: target,     type: pepper, texture: red,    slots: [1, 2]}
      - {role: other,      type: peach,  texture: orange, slots: [3, 4]}
      - {role: goal,       type: square, texture: blue, slots: [5]}
      - {role: distractor, type: [star, block, ring], texture: [purple, pink], slots: [1, 2, 3, 4]}
  - context: red pepper far
    objects:
      - {role: target,     type: pepper, texture: red,    slots: [3, 4]}
      - {role: other,      type: peach,  texture: orange, slots: [1, 2]}
      - {role: goal,       type: square, texture: blue, slots: [5]}
      - {role: distractor, type: [star, block, ring], texture: [purple, pink], slots: [1, 2, 3, 4]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 30}
success: {radius: 0.10}
