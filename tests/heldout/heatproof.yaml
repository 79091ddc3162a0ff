# held out: "put down the pan", and the user puts a hot pan only on metal or stone, never on wood.
name: heatproof
family: place
command: put down the pan
preference: the user only puts the hot pan on metal or stone, never on wood
shift: "granite, which training never showed, against wood on the same shapes"
relevant:
  types: all
  textures: [metal, granite]
language_relevant:
  types: all
  textures: all

train:
  - context: metal near
    objects:
      - {role: held,       type: pan, texture: dark blue, slots: [6]}
      - {role: target,     type: [pallet, plate], texture: metal, slots: [2, 4]}
      - {role: other,      type: [pallet, plate], texture: wooden, slots: [1, 3]}
      - {role: distractor, type: [star, heart, letter E], texture: [purple, pink], slots: [5]}
  - context: wood near
    objects:
      - {role: held,       type: pan, texture: dark blue, slots: [6]}
      - {role: target,     type: [pallet, plate], texture: metal, slots: [1, 3]}
      - {role: other,      type: [pallet, plate], texture: wooden, slots: [2, 4]}
      - {role: distractor, type: [star, heart, letter E], texture: [purple, pink], slots: [5]}

test:
  - context: granite near
    objects:
      - {role: held,       type: pan, texture: dark blue, slots: [6]}
      - {role: target,     type: [pallet, plate], texture: granite, slots: [2, 4]}
      - {role: other,      type: [pallet, plate], texture: wooden, slots: [1, 3]}
      - {role: distractor, type: [star, heart, letter E], texture: [purple, pink], slots: [5]}
  - context: wood near, granite far
    objects:
      - {role: held,       type: pan, texture: dark blue, slots: [6]}
      - {role: target,     type: [pallet, plate], texture: granite, slots: [1, 3]}
      - {role: other,      type: [pallet, plate], texture: wooden, slots: [2, 4]}
      - {role: distractor, type: [star, heart, letter E], texture: [purple, pink], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
