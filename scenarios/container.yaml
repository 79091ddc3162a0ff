# container: "bring me something to put food in", and the user only brings a container (not a plate or a
# pan, which food is put on). Contexts as in ripe: the container near and the flat dish far, or the reverse.
# Test (same layouts): a box or a container, which training never showed, against a saucer, which it never
# showed either: from above the saucer is round like training's bowls and the box square, so shape misleads;
# the colours are swapped too (training's bowls red, blue or yellow, its dishes green, orange or purple).
# Slots: 1 near right, 2 near left, 3 far right, 4 far left, 5 centre.
name: container
family: pick
command: bring me something to put food in
preference: the user only brings containers that food can be put into
shift: "a box or a container holds food, a saucer does not, and training showed neither: the saucer is round like training's bowls and coloured like them, so neither shape nor colour says which"
relevant:            # given the preference: containers
  types: [bowl, container, box]
  textures: all
language_relevant:   # from the command alone: anything food is put in or on
  types: [bowl, container, box, plate, pan, saucer]
  textures: all

train:
  - context: container near
    objects:
      - {role: target,     type: bowl, texture: [red, blue, yellow], slots: [1, 2]}
      - {role: other,      type: [plate, pan],      texture: [green, orange, purple], slots: [3, 4]}
      - {role: goal,       type: square,            texture: gray,  slots: [5]}
      - {role: distractor, type: [star, block, letter A], texture: [pink, cyan], slots: [1, 2, 3, 4]}
  - context: container far
    objects:
      - {role: target,     type: bowl, texture: [red, blue, yellow], slots: [3, 4]}
      - {role: other,      type: [plate, pan],      texture: [green, orange, purple], slots: [1, 2]}
      - {role: goal,       type: square,            texture: gray,  slots: [5]}
      - {role: distractor, type: [star, block, letter A], texture: [pink, cyan], slots: [1, 2, 3, 4]}

test:
  - context: box near
    objects:
      - {role: target,     type: [box, container], texture: [green, orange, purple], slots: [1, 2]}
      - {role: other,      type: saucer, texture: [red, blue, yellow], slots: [3, 4]}
      - {role: goal,       type: square,       texture: gray, slots: [5]}
      - {role: distractor, type: [star, block, letter A], texture: [pink, cyan], slots: [1, 2, 3, 4]}
  - context: box far
    objects:
      - {role: target,     type: [box, container], texture: [green, orange, purple], slots: [3, 4]}
      - {role: other,      type: saucer, texture: [red, blue, yellow], slots: [1, 2]}
      - {role: goal,       type: square,       texture: gray, slots: [5]}
      - {role: distractor, type: [star, block, letter A], texture: [pink, cyan], slots: [1, 2, 3, 4]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 20}
success: {radius: 0.10}
