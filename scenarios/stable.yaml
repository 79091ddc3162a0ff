# stable: "put down the pan", and the user only puts the pan down on a flat, stable surface, never balanced
# on a cup or a mug. Contexts: the stable surface nearer the hand and the cup farther, or the reverse.
# Test (same layouts): a book, a flat surface training never showed, against a basket, which it never
# showed either: an open top the pan would balance on, with the book's outline, so that only what each is
# tells them apart; the colours are swapped too (training's surfaces wooden or red, its cups yellow or
# green). (A saucer against a bowl was tried first: the bowl's rim shows as a ring in the mask, and LGA told
# them apart 0.93 of the time; then a book against a bin, whose outlines a policy told apart.)
# Slots: 1 near right, 2 near left, 3 far right, 4 far left, 5 centre, 6 the hand.
name: stable
family: place
command: put down the pan
preference: the user only puts the pan down on a flat, stable surface
shift: "a book is flat and stable, a basket's open top is not, and training showed neither: from above they are one rectangle, in the colours training gave the other side"
relevant:            # the paper: pan, coaster, pallet; and flat surfaces training never showed (the test's book)
  types: [pan, coaster, pallet, book, saucer]
  textures: all
language_relevant:   # the command alone: the pan and anything it could be put on or in
  types: [pan, coaster, pallet, book, saucer, cup, mug, bowl, basket]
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
      - {role: target,     type: book,         texture: [yellow, green], slots: [2, 4]}
      - {role: other,      type: basket,       texture: [wooden, red], slots: [1, 3]}
      - {role: distractor, type: [star, heart, letter E], texture: [purple, pink], slots: [5]}
  - context: new surface far
    objects:
      - {role: held,       type: pan,           texture: [metal, dark blue], slots: [6]}
      - {role: target,     type: book,         texture: [yellow, green], slots: [1, 3]}
      - {role: other,      type: basket,       texture: [wooden, red], slots: [2, 4]}
      - {role: distractor, type: [star, heart, letter E], texture: [purple, pink], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
