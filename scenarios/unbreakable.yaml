# unbreakable (held out: written before any tuning, never tuned on): "bring me a cup", and the user only
# takes cups that do not break: never glass. Contexts as in ripe: the unbreakable cup near and the glass one
# far, or the reverse. Test (same layouts): a mug, which training never showed, in metal, against glass ones.
# Slots: 1 near right, 2 near left, 3 far right, 4 far left, 5 centre.
name: unbreakable
family: pick
command: bring me a cup
preference: the user only takes a cup that cannot break, never a glass one
shift: "a metal mug cannot break although training showed only cups (held out, not designed against pixels)"
relevant:
  types: [cup, mug]
  textures: [plastic, styrofoam, metal, red, blue]
language_relevant:
  types: [cup, mug]
  textures: all

train:
  - context: unbreakable near
    objects:
      - {role: target,     type: cup,    texture: [plastic, styrofoam, red, blue], slots: [1, 2]}
      - {role: other,      type: cup,    texture: glass, slots: [3, 4]}
      - {role: goal,       type: square, texture: green, slots: [5]}
      - {role: distractor, type: [star, ring], texture: [yellow, pink], slots: [1, 2, 3, 4]}
  - context: unbreakable far
    objects:
      - {role: target,     type: cup,    texture: [plastic, styrofoam, red, blue], slots: [3, 4]}
      - {role: other,      type: cup,    texture: glass, slots: [1, 2]}
      - {role: goal,       type: square, texture: green, slots: [5]}
      - {role: distractor, type: [star, ring], texture: [yellow, pink], slots: [1, 2, 3, 4]}

test:
  - context: metal mug near
    objects:
      - {role: target,     type: mug,    texture: metal, slots: [1, 2]}
      - {role: other,      type: mug,    texture: glass, slots: [3, 4]}
      - {role: goal,       type: square, texture: green, slots: [5]}
      - {role: distractor, type: [star, ring], texture: [yellow, pink], slots: [1, 2, 3, 4]}
  - context: metal mug far
    objects:
      - {role: target,     type: mug,    texture: metal, slots: [3, 4]}
      - {role: other,      type: mug,    texture: glass, slots: [1, 2]}
      - {role: goal,       type: square, texture: green, slots: [5]}
      - {role: distractor, type: [star, ring], texture: [yellow, pink], slots: [1, 2, 3, 4]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 30}
success: {radius: 0.10}
