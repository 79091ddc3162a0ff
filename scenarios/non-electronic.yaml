# non-electronic: "put down my mug", and the user never puts a drink down on an electronic device.
# Contexts: the allowed surface nearer the hand and the device farther, or the reverse.
# Test (same layouts): a laptop against a tray, which training never showed either, with the laptop's
# outline, so that only what each is tells them apart (a plate or a book against the laptop let outlines
# decide); the colours are swapped: training's devices were gray or purple and its surfaces wooden, red or
# green; the test's laptop comes in the surfaces' colours and the tray in the devices'.
# Slots: 1 near right, 2 near left, 3 far right, 4 far left, 5 centre, 6 the hand (where the mug waits).
name: non-electronic
family: place
command: put down my mug
preference: the user never puts a drink down on an electronic device
shift: "a laptop is a device and a tray is not, and training showed neither: from above they are one rectangle, and the colours are swapped, so the laptop looks like training's surfaces and the tray like its devices"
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

test:
  - context: tray near, laptop far
    objects:
      - {role: held,       type: mug,    texture: [styrofoam, yellow, blue], slots: [6]}
      - {role: target,     type: tray,   texture: [gray, purple], slots: [2, 4]}
      - {role: other,      type: laptop, texture: [wooden, red, green], slots: [1, 3]}
      - {role: distractor, type: [star, letter T, hexagon], texture: [pink, orange], slots: [5]}
  - context: laptop near
    objects:
      - {role: held,       type: mug,    texture: [styrofoam, yellow, blue], slots: [6]}
      - {role: target,     type: tray,   texture: [gray, purple], slots: [1, 3]}
      - {role: other,      type: laptop, texture: [wooden, red, green], slots: [2, 4]}
      - {role: distractor, type: [star, letter T, hexagon], texture: [pink, orange], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
