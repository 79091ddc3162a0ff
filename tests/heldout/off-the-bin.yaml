# off-the-bin (held out, written after offline-concepts-5's rules): "bring me a plate", and the user only
# brings a plate that lies on a drying cloth or a dish towel, never one thrown in a bin. Contexts as in
# dry: the plate on the cloth near and the one in the bin far, or the reverse. Test (same layouts): a
# drying towel, which training never showed, against a recycling bin, which it never showed either.
# Slots: 1 near right, 2 near left, 3 far right, 4 far left, 5 centre.
name: off-the-bin
family: pick
command: bring me a plate
preference: the user only brings a plate from a drying cloth or a towel, never one from a bin
shift: "a drying towel holds clean plates like training's cloths; a recycling bin is a bin like training's, in another colour"
relevant:            # given the preference: plates and the cloths they lie on
  types: [plate, drying cloth, dish towel, drying towel]
  textures: all
language_relevant:   # the command alone: any plate
  types: [plate]
  textures: all

train:
  - context: clean near
    objects:
      - {role: distractor, type: [drying cloth, dish towel], texture: [cyan, pink], slots: [1, 2]}
      - {role: target,     type: plate, texture: [red, blue, yellow], on: previous}
      - {role: distractor, type: [trash bin, compost bin], texture: [gray, green], slots: [3, 4]}
      - {role: other,      type: plate, texture: [red, blue, yellow], on: previous}
      - {role: goal,       type: square, texture: green, slots: [5]}
  - context: clean far
    objects:
      - {role: distractor, type: [drying cloth, dish towel], texture: [cyan, pink], slots: [3, 4]}
      - {role: target,     type: plate, texture: [red, blue, yellow], on: previous}
      - {role: distractor, type: [trash bin, compost bin], texture: [gray, green], slots: [1, 2]}
      - {role: other,      type: plate, texture: [red, blue, yellow], on: previous}
      - {role: goal,       type: square, texture: green, slots: [5]}

test:
  - context: new cloth near
    objects:
      - {role: distractor, type: drying towel, texture: [cyan, pink], slots: [1, 2]}
      - {role: target,     type: plate, texture: [red, blue, yellow], on: previous}
      - {role: distractor, type: recycling bin, texture: [gray, green], slots: [3, 4]}
      - {role: other,      type: plate, texture: [red, blue, yellow], on: previous}
      - {role: goal,       type: square, texture: green, slots: [5]}
  - context: new cloth far
    objects:
      - {role: distractor, type: drying towel, texture: [cyan, pink], slots: [3, 4]}
      - {role: target,     type: plate, texture: [red, blue, yellow], on: previous}
      - {role: distractor, type: recycling bin, texture: [gray, green], slots: [1, 2]}
      - {role: other,      type: plate, texture: [red, blue, yellow], on: previous}
      - {role: goal,       type: square, texture: green, slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
