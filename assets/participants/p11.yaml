# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p11
about: tomatoes, bowls, stove and pan
scenarios:
  favorite-food:
    answer: "Tomatoes, I cook with them."
    features: {types: [tomato], textures: all}
  preferred-dish:
    answer: "Bowls, so nothing rolls off."
    features: {types: [tomato, peach, bowl, large bowl], textures: all}
  object-to-avoid:
    answer: "The stove and the pan are hot, go around them."
    features: {types: [food, sink, stove, pan], textures: all}
