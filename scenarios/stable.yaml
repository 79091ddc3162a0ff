# stable: "put down the pan", and the user only puts a pan down on a flat, stable surface, never balanced
# on a cup or a mug. The robot holds the pan (slot 6). Contexts as in non-electronic: the stable surface is
# near the hand and the unstable one far, or the reverse; the language-only abstraction (the pan and every
# place it could go) is the same in both.
# Slots (seen from the robot): 1 near right, 2 near left, 3 far right, 4 far left, 5 centre, 6 the hand, on
# the far left edge. "Near" and "far" in the context names are from the hand: 2 and 4 are near it, 1 and 3 far.
name: stable
family: place
command: put down the pan
preference: the user only puts the pan down on a flat, stable surface
relevant:            # the paper: pan, coaster, pallet
  types: [pan, coaster, pallet]
  textures: all
language_relevant:   # the command alone: the pan and anything it could be put on
  types: [pan, coaster, pallet, cup, mug]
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

# test: stable surfaces and cups in textures training never showed, anywhere
test:
  - context: new textures anywhere
    objects:
      - {role: held,       type: pan,           texture: [metal, dark blue], slots: [6]}
      - {role: target,     type: [pallet, coaster], texture: [granite, dark red, tiles], slots: [1, 2, 3, 4]}
      - {role: other,      type: [cup, mug],    texture: [orange, glass, dark green], slots: [1, 2, 3, 4]}
      - {role: distractor, type: [star, heart, letter E], texture: [purple, pink], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
