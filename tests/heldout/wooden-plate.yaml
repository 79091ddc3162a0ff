# held out: "bring me a plate", and the user only eats from wooden plates.
name: wooden-plate
family: pick
command: bring me a plate
preference: the user only eats from wooden plates
shift: "a wooden plate against a glass one, which training never showed"
relevant:
  types: [plate]
  textures: [wooden]
language_relevant:
  types: [plate]
  textures: all

train:
  - context: wooden near
    objects:
      - {role: target,     type: plate, texture: wooden,           slots: [1, 2]}
      - {role: other,      type: plate, texture: [metal, plastic], slots: [3, 4]}
      - {role: goal,       type: square, texture: green, slots: [5]}
      - {role: distractor, type: [star, heart, hexagon], texture: [purple, pink], slots: [1, 2, 3, 4]}
  - context: wooden far
    objects:
      - {role: target,     type: plate, texture: wooden,           slots: [3, 4]}
      - {role: other,      type: plate, texture: [metal, plastic], slots: [1, 2]}
      - {role: goal,       type: square, texture: green, slots: [5]}
      - {role: distractor, type: [star, heart, hexagon], texture: [purple, pink], slots: [1, 2, 3, 4]}

test:
  - context: wooden near, glass far
    objects:
      - {role: target,     type: plate, texture: wooden, slots: [1, 2]}
      - {role: other,      type: plate, texture: glass,  slots: [3, 4]}
      - {role: goal,       type: square, texture: green, slots: [5]}
      - {role: distractor, type: [star, heart, hexagon], texture: [purple, pink], slots: [1, 2, 3, 4]}
  - context: wooden far, glass near
    objects:
      - {role: target,     type: plate, texture: wooden, slots: [3, 4]}
      - {role: other,      type: plate, texture: glass,  slots: [1, 2]}
      - {role: goal,       type: square, texture: green, slots: [5]}
      - {role: distractor, type: [star, heart, hexagon], texture: [purple, pink], slots: [1, 2, 3, 4]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 30}
success: {radius: 0.10}
