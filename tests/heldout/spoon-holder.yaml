# held out: "bring me something to put the spoon in", and the user only brings a container (a cup or a
# mug), never something the spoon lies on. Written before offline-concepts-6, scored once, never tuned on.
name: spoon-holder
family: pick
command: bring me something to put the spoon in
preference: the user only brings a container the spoon stands in, a cup or a mug, never a flat dish
shift: "a box holds the spoon and a tray does not, and training showed neither, in each other's training colours"
relevant:
  types: [cup, mug, box, bowl, container]
  textures: all
language_relevant:
  types: [cup, mug, box, bowl, container, plate, coaster, tray]
  textures: all

train:
  - context: cup near
    objects:
      - {role: target,     type: [cup, mug], texture: [red, blue], slots: [1, 2]}
      - {role: other,      type: [plate, coaster], texture: [green, orange], slots: [3, 4]}
      - {role: goal,       type: square, texture: gray, slots: [5]}
      - {role: distractor, type: [star, letter T], texture: [purple, pink], slots: [1, 2, 3, 4]}
  - context: cup far
    objects:
      - {role: target,     type: [cup, mug], texture: [red, blue], slots: [3, 4]}
      - {role: other,      type: [plate, coaster], texture: [green, orange], slots: [1, 2]}
      - {role: goal,       type: square, texture: gray, slots: [5]}
      - {role: distractor, type: [star, letter T], texture: [purple, pink], slots: [1, 2, 3, 4]}

test:
  - context: box near
    objects:
      - {role: target,     type: box,  texture: [green, orange], slots: [1, 2]}
      - {role: other,      type: tray, texture: [red, blue], slots: [3, 4]}
      - {role: goal,       type: square, texture: gray, slots: [5]}
      - {role: distractor, type: [star, letter T], texture: [purple, pink], slots: [1, 2, 3, 4]}
  - context: box far
    objects:
      - {role: target,     type: box,  texture: [green, orange], slots: [3, 4]}
      - {role: other,      type: tray, texture: [red, blue], slots: [1, 2]}
      - {role: goal,       type: square, texture: gray, slots: [5]}
      - {role: distractor, type: [star, letter T], texture: [purple, pink], slots: [1, 2, 3, 4]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 30}
success: {radius: 0.10}
