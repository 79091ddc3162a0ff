# content: "put away my food", and the user keeps food in a food container, never in a bin.
# Contexts: the container nearer the hand and a bin farther, or the reverse.
# Test (same layouts): new food, and a box or a container against a compost bin, which training never
# showed: the compost bin has the shape of training's containers and their colours (plastic or blue), the
# box and container come in the bins' colours (gray or green).
# Slots: 1 near right, 2 near left, 3 far right, 4 far left, 5 centre, 6 the hand.
name: content
family: place
command: put away my food
preference: the user keeps food in a food container and never puts it in a bin
shift: "a compost bin is a bin although it has the shape and colours of training's food containers; a box keeps food although training never showed one"
relevant:            # the paper: tomato, pepper, peach, apple, container, box
  types: [tomato, pepper, peach, apple, container, box]
  textures: all
language_relevant:   # the command alone: the food and anything it could be put into
  types: [tomato, pepper, peach, apple, container, box, trash bin, recycling bin, compost bin]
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

test:
  - context: new container near
    objects:
      - {role: held,       type: [peach, apple], texture: [orange, yellow], slots: [6]}
      - {role: target,     type: [box, container], texture: [gray, green], slots: [2, 4]}
      - {role: other,      type: compost bin, texture: [plastic, blue], slots: [1, 3]}
      - {role: distractor, type: [star, ring, letter M], texture: [purple, pink], slots: [5]}
  - context: new container far
    objects:
      - {role: held,       type: [peach, apple], texture: [orange, yellow], slots: [6]}
      - {role: target,     type: [box, container], texture: [gray, green], slots: [1, 3]}
      - {role: other,      type: compost bin, texture: [plastic, blue], slots: [2, 4]}
      - {role: distractor, type: [star, ring, letter M], texture: [purple, pink], slots: [5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.01, yaw_deg: 15}
success: {radius: 0.10}
settings:
  workspace:
    locations: [[0.344, -0.266], [0.344, 0.125], [0.625, -0.266], [0.625, 0.125], [0.4375, -0.0625], [0.50, 0.40]]
