# preferred-dish (personalised): "put away my food", on the dish the participant prefers (their own words
# in assets/participants/). The robot holds the food (slot 6); their preferred dishes are drawn from the
# pool, the rest of the pool are dishes they would not use. Contexts as in non-electronic.
# Test: the test pool, the same kinds in sizes and outlines training never showed, each looking from above
# like another kind (a large bowl as wide as a plate, a small plate like a bowl, a square plate like a
# pallet), in colours training never showed (dark shades of its colours, green and purple). A participant
# who eats from bowls meets a large bowl beside a small plate: the outline says "plate" and "bowl", the
# words say the opposite. One who names a colour meets its dark shade.
# Slots (seen from the robot): 1 near right, 2 near left, 3 far right, 4 far left, 5 centre, 6 the hand, on
# the far left edge. "Near" and "far" in the context names are from the hand: 2 and 4 are near it, 1 and 3 far.
name: preferred-dish
family: place
personal: true
command: put away my food
preference: the participant's preferred dish (their own words in assets/participants/)
shift: "the participant's kind of dish in a size or outline training gave another kind (a large bowl, as wide as a plate, beside a small plate, as wide as a bowl), in colours training never showed"
pool:
  types: [plate, bowl, saucer, pallet]
  textures: [blue, red, yellow, wooden, styrofoam]
test_pool:
  types: [large bowl, small plate, square plate, large saucer, small pallet]
  textures: [dark blue, dark red, dark yellow, green, purple]
language_relevant:   # the command alone: the food and every dish
  types: [tomato, peach, plate, bowl, saucer, pallet, large bowl, small plate, square plate, large saucer, small pallet]
  textures: all

train:
  - context: preferred near
    objects:
      - {role: held,       type: [tomato, peach], texture: [red, orange], slots: [6]}
      - {role: target,     type: their-choice,     slots: [2, 4]}
      - {role: other,      type: not-their-choice, slots: [1, 3]}
      - {role: distractor, type: [heart, ring], texture: [cyan, dark green], slots: [5]}
  - context: preferred far
    objects:
      - {role: held,       type: [tomato, peach], texture: [red, orange], slots: [6]}
      - {role: target,     type: their-choice,     slots: [1, 3]}
      - {role: other,      type: not-their-choice, slots: [2, 4]}
      - {role: distractor, type: [heart, ring], texture: [cyan, dark green], slots: [5]}


# test (same layouts as training, one state per context in turn): a distractor training never showed
test:
  - context: preferred near, new distractor
    objects:
      - {role: held,       type: [tomato, peach], texture: [red, orange], slots: [6]}
      - {role: target,     type: their-choice,     slots: [2, 4]}
      - {role: other,      type: not-their-choice, slots: [1, 3]}
      - {role: distractor, type: [star, letter A, cross], texture: [purple, pink], slots: [5]}
  - context: preferred far, new distractor
    objects:
      - {role: held,       type: [tomato, peach], texture: [red, orange], slots: [6]}
      - {role: target,     type: their-choice,     slots: [1, 3]}
      - {role: other,      type: not-their-choice, slots: [2, 4]}
      - {role: distractor, type: [star, letter A, cross], texture: [purple, pink], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
