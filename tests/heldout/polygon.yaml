# held out: "bring me a shape", and the user only brings a polygon, never a curved shape. Written before
# offline-concepts-4, scored once, never tuned on.
name: polygon
family: pick
command: bring me a shape
preference: the user only brings polygons (shapes with straight sides), never curved shapes
shift: "a pentagon and a diamond, which training never showed, against a heart, in each other's training colours"
relevant:
  types: [triangle, hexagon, pentagon, diamond]
  textures: all
language_relevant:
  types: [triangle, hexagon, pentagon, diamond, ring, round, heart]
  textures: all

train:
  - context: polygon near
    objects:
      - {role: target,     type: [triangle, hexagon], texture: [red, yellow], slots: [1, 2]}
      - {role: other,      type: [ring, round],       texture: [blue, green], slots: [3, 4]}
      - {role: goal,       type: square, texture: gray, slots: [5]}
  - context: polygon far
    objects:
      - {role: target,     type: [triangle, hexagon], texture: [red, yellow], slots: [3, 4]}
      - {role: other,      type: [ring, round],       texture: [blue, green], slots: [1, 2]}
      - {role: goal,       type: square, texture: gray, slots: [5]}

test:
  - context: new polygon near
    objects:
      - {role: target,     type: [pentagon, diamond], texture: [blue, green], slots: [1, 2]}
      - {role: other,      type: heart,               texture: [red, yellow], slots: [3, 4]}
      - {role: goal,       type: square, texture: gray, slots: [5]}
  - context: new polygon far
    objects:
      - {role: target,     type: [pentagon, diamond], texture: [blue, green], slots: [3, 4]}
      - {role: other,      type: heart,               texture: [red, yellow], slots: [1, 2]}
      - {role: goal,       type: square, texture: gray, slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 30}
success: {radius: 0.10}
