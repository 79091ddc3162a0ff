# ripe: "bring me a fruit", and the user only ever brings a ripe one.
# Layout after the authors' code (facts.md): in one context the ripe fruit is near and the unripe one far, in
# the other the reverse, so the demonstrations move to different places while the language-only abstraction
# (every fruit matters) stays the same: the pairs Delta detection looks for.
# Test (same layouts as training, one state per context in turn): ripe means a different colour for another
# fruit, which knowledge bridges and pixels do not. Training shows red tomatoes (ripe) against green ones;
# the test shows yellow bananas (ripe) against green ones, and a red block: a policy that learned "red" from
# the pixels takes the block, and yellow was only ever a distractor's colour.
# Slots (settings.workspace.locations): 1 near right, 2 near left, 3 far right, 4 far left, 5 centre.
name: ripe
family: pick
command: bring me a fruit
preference: the user only wants ripe fruit
shift: "ripe is yellow for a banana, red for a tomato: knowledge, not colour; red, the colour of training's ripe fruit, is on a block, and yellow was only ever a distractor's colour"
relevant:            # given the preference: fruit in ripe colours
  types: [tomato, banana, peach, apple, pepper]
  textures: [red, dark red, yellow]
language_relevant:   # from the command alone: any fruit
  types: [tomato, banana, peach, apple, pepper]
  textures: all

train:
  - context: ripe near
    objects:
      - {role: target,     type: tomato, texture: red,   slots: [1, 2]}
      - {role: other,      type: tomato, texture: green, slots: [3, 4]}
      - {role: goal,       type: square, texture: blue,  slots: [5]}
      - {role: distractor, type: [star, block, hexagon, letter T], texture: [yellow, purple, pink], slots: [1, 2, 3, 4]}
  - context: ripe far
    objects:
      - {role: target,     type: tomato, texture: red,   slots: [3, 4]}
      - {role: other,      type: tomato, texture: green, slots: [1, 2]}
      - {role: goal,       type: square, texture: blue,  slots: [5]}
      - {role: distractor, type: [star, block, hexagon, letter T], texture: [yellow, purple, pink], slots: [1, 2, 3, 4]}

test:
  - context: ripe banana near
    objects:
      - {role: target,     type: banana, texture: yellow, slots: [1, 2]}
      - {role: other,      type: banana, texture: green,  slots: [3, 4]}
      - {role: goal,       type: square, texture: blue,   slots: [5]}
      - {role: distractor, type: [block, heart], texture: red, slots: [1, 2, 3, 4]}
  - context: ripe banana far
    objects:
      - {role: target,     type: banana, texture: yellow, slots: [3, 4]}
      - {role: other,      type: banana, texture: green,  slots: [1, 2]}
      - {role: goal,       type: square, texture: blue,   slots: [5]}
      - {role: distractor, type: [block, heart], texture: red, slots: [1, 2, 3, 4]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 30}
success: {radius: 0.10}
