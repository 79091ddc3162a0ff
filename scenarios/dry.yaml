# dry: "bring me a cereal bowl", and the user only brings a dry one: from the drying rack or a drying
# towel, never the one still in the sink. Contexts as in ripe: the dry bowl is near and the wet one far, or
# the reverse; the language-only abstraction (every bowl) is the same.
# A bowl stands on its rack, towel or sink (`on: previous`): the world puts it on top.
# Slots: 1 near right, 2 near left, 3 far right, 4 far left, 5 centre.
name: dry
family: pick
command: bring me a cereal bowl
preference: the user only brings a dry bowl, from the drying rack or a drying towel
relevant:            # the paper: bowl, drying rack, drying towel, drying cloth
  types: [bowl, drying rack, drying towel, drying cloth]
  textures: all
language_relevant:   # the command alone: any bowl
  types: [bowl]
  textures: all

train:
  - context: dry near
    objects:
      - {role: distractor, type: [drying rack, drying towel], texture: [wooden, cyan], slots: [1, 2]}
      - {role: target,     type: bowl, texture: [red, blue, yellow], on: previous}
      - {role: distractor, type: sink, texture: metal, slots: [3, 4]}
      - {role: other,      type: bowl, texture: [red, blue, yellow], on: previous}
      - {role: goal,       type: square, texture: green, slots: [5]}
  - context: dry far
    objects:
      - {role: distractor, type: [drying rack, drying towel], texture: [wooden, cyan], slots: [3, 4]}
      - {role: target,     type: bowl, texture: [red, blue, yellow], on: previous}
      - {role: distractor, type: sink, texture: metal, slots: [1, 2]}
      - {role: other,      type: bowl, texture: [red, blue, yellow], on: previous}
      - {role: goal,       type: square, texture: green, slots: [5]}

# test: a drying cloth and bowl colours training never showed, in the training layouts. Choice: a bowl
# on its rack is told from a bowl in the sink by what is under it, a relation no (type, texture) feature
# names; with both bowls relevant the policy must learn it from 20 demonstrations, so the test shifts the
# features and keeps the places.
test:
  - context: new cloth, dry near
    objects:
      - {role: distractor, type: [drying cloth, drying rack], texture: [tiles, granite], slots: [1, 2]}
      - {role: target,     type: bowl, texture: [dark blue, orange, purple], on: previous}
      - {role: distractor, type: sink, texture: metal, slots: [3, 4]}
      - {role: other,      type: bowl, texture: [dark blue, orange, purple], on: previous}
      - {role: goal,       type: square, texture: green, slots: [5]}
  - context: new cloth, dry far
    objects:
      - {role: distractor, type: [drying cloth, drying rack], texture: [tiles, granite], slots: [3, 4]}
      - {role: target,     type: bowl, texture: [dark blue, orange, purple], on: previous}
      - {role: distractor, type: sink, texture: metal, slots: [1, 2]}
      - {role: other,      type: bowl, texture: [dark blue, orange, purple], on: previous}
      - {role: goal,       type: square, texture: green, slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
