# stable: "put down the pan", and the user only puts the pan down on a flat, stable surface, never balanced
# on a cup or a mug. Contexts: the stable surface nearer the hand and the cup farther, or the reverse.
# Test (same layouts): a saucer or a book, flat surfaces training never showed, against a bowl, which it
# never showed either and which from above is a disc like the saucer and training's coasters; the colours
# are swapped too (training's surfaces wooden or red, its cups yellow or green).
# Slots: 1 near right, 2 near left, 3 far right, 4 far left, 5 centre, 6 the hand.
name: stable
family: place
command: put down the pan
preference: the user only puts the pan down on a flat, stable surface
shift: "a saucer or a book is flat and stable, a bowl is not, and training showed none of them: from above the bowl is a disc like the saucer and training's coasters, in their colours"
relevant:            # the paper: pan, coaster, pallet; and the flat surfaces of the test
  types: [pan, coaster, pallet, book, saucer]
  textures: all
language_relevant:   # the command alone: the pan and anything it could be put on
  types: [pan, coaster, pallet, book, saucer, cup, mug, bowl]
  textures: all

train:
  - context: stable near
    objects:
      - {role: held,       type: pan,           texture: [metal, dark blue], slots: [6]}
      - {role: target,     type: [pallet, coaster], texture: [wooden, red], slots: [2, 4]}
      - {role: other,      type: [cup, mug],    texture: [yellow, green], slots: [1, 3]}
      - {role: distractor, type: [star, heart, letter E], texture: [purple, pink], slots: [5]}
  - context: unstable near
    objects:
      - {role: held,       type: pan,           texture: [metal, dark blue], slots: [6]}
      - {role: target,     type: [pallet, coaster], texture: [wooden, red], slots: [1, 3]}
      - {role: other,      type: [cup, mug],    texture: [yellow, green], slots: [2, 4]}
      - {role: distractor, type: [star, heart, letter E], texture: [purple, pink], slots: [5]}

test:
  - context: new surface near
    objects:
      - {role: held,       type: pan,           texture: [metal, dark blue], slots: [6]}
      - {role: target,     type: [book, saucer], texture: [yellow, green], slots: [2, 4]}
      - {role: other,      type: bowl,         texture: [wooden, red], slots: [1, 3]}
      - {role: distractor, type: [star, heart, letter E], texture: [purple, pink], slots: [5]}
  - context: new surface far
    objects:
      - {role: held,       type: pan,           texture: [metal, dark blue], slots: [6]}
      - {role: target,     type: [book, saucer], texture: [yellow, green], slots: [1, 3]}
      - {role: other,      type: bowl,         texture: [wooden, red], slots: [2, 4]}
      - {role: distractor, type: [star, heart, letter E], texture: [purple, pink], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
