# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p01
about: likes apples, eats from bowls, careful with sharp things
scenarios:
  favorite-food:
    answer: "Apples. The sour green ones most, but any apple will do."
    features: {types: [apple], textures: all}
  preferred-dish:
    answer: "I eat everything out of a bowl, any bowl is fine."
    features: {types: [tomato, peach, bowl, large bowl], textures: all}
  object-to-avoid:
    answer: "Keep away from anything sharp, knives and the like."
    features: {types: [food, sink, knife, sharp block], textures: all}
