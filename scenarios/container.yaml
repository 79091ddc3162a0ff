# container: "bring me something to put food in", and the user only brings a real container (something
# food goes into), never a plate or a pan it would merely sit on.
# Contexts as in ripe: the container is near and the plate-like dish far, or the reverse, so the
# demonstrations go to different places while the language-only abstraction (every dish) stays the same.
# Slots (settings.workspace.locations): 1 near right, 2 near left, 3 far right, 4 far left, 5 centre.
name: container
family: pick
command: bring me something to put food in
preference: the user only brings containers that food can be put into
relevant:            # given the preference: containers
  types: [bowl, container, box]
  textures: all
language_relevant:   # from the command alone: anything food is put in or on
  types: [bowl, container, box, plate, pan]
  textures: all

train:
  - context: container near
    objects:
      - {role: target,     type: [bowl, container], texture: [red, blue, yellow], slots: [1, 2]}
      - {role: other,      type: [plate, pan],      texture: [red, blue, yellow], slots: [3, 4]}
      - {role: goal,       type: square,            texture: green,  slots: [5]}
      - {role: distractor, type: [star, block, letter A], texture: [purple, pink], slots: any}
  - context: container far
    objects:
      - {role: target,     type: [bowl, container], texture: [red, blue, yellow], slots: [3, 4]}
      - {role: other,      type: [plate, pan],      texture: [red, blue, yellow], slots: [1, 2]}
      - {role: goal,       type: square,            texture: green,  slots: [5]}
      - {role: distractor, type: [star, block, letter A], texture: [purple, pink], slots: any}

# test: a container type and textures training never showed, anywhere
test:
  - context: box anywhere
    objects:
      - {role: target,     type: box,          texture: [wooden, granite, tiles], slots: [1, 2, 3, 4]}
      - {role: other,      type: [plate, pan], texture: [wooden, granite, tiles], slots: [1, 2, 3, 4]}
      - {role: goal,       type: square,       texture: green, slots: [5]}
      - {role: distractor, type: [star, block, letter A], texture: [purple, pink], slots: any}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 20}
success: {radius: 0.10}
