# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p06
about: peaches and apples, flat dishes, cooking things
scenarios:
  favorite-food:
    answer: "Peaches or apples, whichever is there."
    features: {types: [peach, apple], textures: all}
  preferred-dish:
    answer: "Flat dishes, a plate or a saucer."
    features: {types: [tomato, peach, plate, small plate, square plate, saucer, large saucer], textures: all}
  object-to-avoid:
    answer: "Go around the stove and the pans, I cook with them."
    features: {types: [food, sink, stove, pan], textures: all}
