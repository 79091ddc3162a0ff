# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p08
about: apples of any kind, bowls and saucers, edges
scenarios:
  favorite-food:
    answer: "Apples. Red, green, yellow, whatever apple there is."
    features: {types: [apple], textures: all}
  preferred-dish:
    answer: "Bowl or saucer, never a flat plate."
    features: {types: [tomato, peach, bowl, large bowl, saucer, large saucer], textures: all}
  object-to-avoid:
    answer: "Don't sweep against knives or anything with an edge."
    features: {types: [food, sink, knife, sharp block], textures: all}
