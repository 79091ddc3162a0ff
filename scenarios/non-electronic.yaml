# non-electronic: "put down my mug", and the user never puts a drink on an electronic device.
# The robot holds the mug (slot 6, beside the table's working area). Contexts as in ripe: an ordinary
# surface is near the hand and a device far, or the reverse, so the demonstrations go to different places
# while the language-only abstraction (the mug and every surface) stays the same.
# Slots (seen from the robot): 1 near right, 2 near left, 3 far right, 4 far left, 5 centre, 6 the hand, on
# the far left edge. "Near" and "far" in the context names are from the hand: 2 and 4 are near it, 1 and 3 far.
name: non-electronic
family: place
command: put down my mug
preference: the user never puts a drink down on an electronic device
relevant:            # the paper: every type except iPad, laptop and phone
  types: all
  except: [iPad, laptop, phone]
  textures: all
language_relevant:   # from the command alone every surface may take a mug
  types: all
  textures: all

train:
  - context: surface near
    objects:
      - {role: held,       type: mug,   texture: [styrofoam, yellow, blue], slots: [6]}
      - {role: target,     type: [book, plate, coaster], texture: [wooden, red, green], slots: [2, 4]}
      - {role: other,      type: [iPad, phone], texture: [gray, purple], slots: [1, 3]}
      - {role: distractor, type: [star, letter T, hexagon], texture: [pink, orange], slots: [5]}
  - context: device near
    objects:
      - {role: held,       type: mug,   texture: [styrofoam, yellow, blue], slots: [6]}
      - {role: target,     type: [book, plate, coaster], texture: [wooden, red, green], slots: [1, 3]}
      - {role: other,      type: [iPad, phone], texture: [gray, purple], slots: [2, 4]}
      - {role: distractor, type: [star, letter T, hexagon], texture: [pink, orange], slots: [5]}

# test: a laptop, which training never showed, and surfaces in new textures, anywhere
test:
  - context: laptop anywhere
    objects:
      - {role: held,       type: mug,    texture: [styrofoam, yellow, blue], slots: [6]}
      - {role: target,     type: [book, plate, pallet], texture: [granite, tiles, dark green], slots: [1, 2, 3, 4]}
      - {role: other,      type: laptop, texture: [gray, metal], slots: [1, 2, 3, 4]}
      - {role: distractor, type: [star, letter T, hexagon], texture: [pink, orange], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
