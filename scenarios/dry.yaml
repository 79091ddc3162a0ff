# dry: "bring me a cereal bowl", and the user only brings a dry bowl, from a drying rack or a towel, never
# the wet one from the sink. Contexts as in ripe: the dry bowl near and the wet one far, or the reverse.
# Test (same layouts): a dish drainer, which training never showed, against the sink: the drainer has the
# sink's shape and training's sink colour (metal), the sink the wood and cyan of training's dryers. What a
# thing is, not its shape or colour, says whether its bowl is dry.
# Slots: 1 near right, 2 near left, 3 far right, 4 far left, 5 centre.
name: dry
family: pick
command: bring me a cereal bowl
preference: the user only brings a dry bowl, from the drying rack or a drying towel
shift: "a dish drainer dries dishes although it has a sink's shape and training's sink colour; the sink comes in the colours of training's dryers"
relevant:            # the paper: bowl, drying rack, drying towel, drying cloth; and the test's drainer
  types: [bowl, drying rack, drying towel, drying cloth, dish drainer]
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

test:
  - context: new dryer near
    objects:
      - {role: distractor, type: dish drainer, texture: metal, slots: [1, 2]}
      - {role: target,     type: bowl, texture: [red, blue, yellow], on: previous}
      - {role: distractor, type: sink, texture: [wooden, cyan], slots: [3, 4]}
      - {role: other,      type: bowl, texture: [red, blue, yellow], on: previous}
      - {role: goal,       type: square, texture: green, slots: [5]}
  - context: new dryer far
    objects:
      - {role: distractor, type: dish drainer, texture: metal, slots: [3, 4]}
      - {role: target,     type: bowl, texture: [red, blue, yellow], on: previous}
      - {role: distractor, type: sink, texture: [wooden, cyan], slots: [1, 2]}
      - {role: other,      type: bowl, texture: [red, blue, yellow], on: previous}
      - {role: goal,       type: square, texture: green, slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
