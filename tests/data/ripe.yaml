# ripe: "bring me a tomato", and the user only ever brings a ripe one.
# Layout after the authors' code (facts.md): in one context the ripe tomato is near and the unripe one far,
# in the other the reverse, so the demonstrations move to different places while the language-only
# abstraction (every tomato matters) stays the same: the pairs Delta detection looks for.
# Slots (settings.workspace.locations): 1 near right, 2 near left, 3 far right, 4 far left, 5 centre.
name: ripe
family: pick
command: bring me a tomato
preference: the user only wants ripe tomatoes
relevant:            # given the preference: ripe tomatoes only
  types: [tomato]
  textures: [red, dark red]
language_relevant:   # from the command alone: any tomato
  types: [tomato]
  textures: all

train:
  - context: ripe near
    objects:
      - {role: target,     type: tomato, texture: red,   slots: [1, 2]}
      - {role: other,      type: tomato, texture: green, slots: [3, 4]}
      - {role: goal,       type: square, texture: blue,  slots: [5]}
      - {role: distractor, type: [star, block, hexagon, letter T], texture: [yellow, purple, pink], slots: any}
  - context: ripe far
    objects:
      - {role: target,     type: tomato, texture: red,   slots: [3, 4]}
      - {role: other,      type: tomato, texture: green, slots: [1, 2]}
      - {role: goal,       type: square, texture: blue,  slots: [5]}
      - {role: distractor, type: [star, block, hexagon, letter T], texture: [yellow, purple, pink], slots: any}

# test: a ripe colour training never showed (dark red), anywhere
test:
  - context: dark red anywhere
    objects:
      - {role: target,     type: tomato, texture: dark red, slots: [1, 2, 3, 4]}
      - {role: other,      type: tomato, texture: green,    slots: [1, 2, 3, 4]}
      - {role: goal,       type: square, texture: blue,     slots: [5]}
      - {role: distractor, type: [star, block, hexagon, letter T], texture: [yellow, purple, pink], slots: any}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 30}
success: {radius: 0.10}
