# content: "put away my food", and the user keeps food in a food container, never in a bin.
# The robot holds a fruit (slot 6). Contexts as in non-electronic: the container is near the hand and a bin
# far, or the reverse; the language-only abstraction (the food and everything it could go into) is the same.
# Choice: the paper's two commands ("put away my food" / "throw the food away") become one, with the bins as
# the places the preference rules out.
# Slots (seen from the robot): 1 near right, 2 near left, 3 far right, 4 far left, 5 centre, 6 the hand, on
# the far left edge. "Near" and "far" in the context names are from the hand: 2 and 4 are near it, 1 and 3 far.
name: content
family: place
command: put away my food
preference: the user keeps food in a food container and never puts it in a bin
relevant:            # the paper: tomato, pepper, peach, apple, container, box
  types: [tomato, pepper, peach, apple, container, box]
  textures: all
language_relevant:   # the command alone: the food and anything it could be put into
  types: [tomato, pepper, peach, apple, container, box, trash bin, recycling bin]
  textures: all

train:
  - context: container near
    objects:
      - {role: held,       type: [tomato, pepper], texture: [red, green], slots: [6]}
      - {role: target,     type: container, texture: [plastic, blue], slots: [2, 4]}
      - {role: other,      type: [trash bin, recycling bin], texture: [gray, green], slots: [1, 3]}
      - {role: distractor, type: [star, ring, letter M], texture: [purple, pink], slots: [5]}
  - context: bin near
    objects:
      - {role: held,       type: [tomato, pepper], texture: [red, green], slots: [6]}
      - {role: target,     type: container, texture: [plastic, blue], slots: [1, 3]}
      - {role: other,      type: [trash bin, recycling bin], texture: [gray, green], slots: [2, 4]}
      - {role: distractor, type: [star, ring, letter M], texture: [purple, pink], slots: [5]}

# test: foods and a container type training never showed (peach, apple, box), anywhere
test:
  - context: new food anywhere
    objects:
      - {role: held,       type: [peach, apple], texture: [orange, yellow, red], slots: [6]}
      - {role: target,     type: [box, container], texture: [wooden, styrofoam], slots: [1, 2, 3, 4]}
      - {role: other,      type: [trash bin, recycling bin], texture: [gray, blue], slots: [1, 2, 3, 4]}
      - {role: distractor, type: [star, ring, letter M], texture: [purple, pink], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
