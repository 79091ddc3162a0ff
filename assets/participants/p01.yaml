# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p01
about: likes sour fruit, eats from bowls, careful with knives
scenarios:
  favorite-food:
    answer: "Green apples, the sour ones. I always want a green apple."
    features: {types: [apple], textures: [green]}
  preferred-dish:
    answer: "I eat everything out of a bowl, any bowl is fine."
    features: {types: [tomato, peach, bowl], textures: all}
  object-to-avoid:
    answer: "Keep away from the knife, I don't want it swept around."
    features: {types: [food, sink, knife], textures: all}
