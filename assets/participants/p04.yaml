# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p04
about: loves peaches, small saucers, protects what they read
scenarios:
  favorite-food:
    answer: "Peaches, any colour, I just love peaches."
    features: {types: [peach], textures: all}
  preferred-dish:
    answer: "A saucer is enough for me."
    features: {types: [tomato, peach, saucer, large saucer], textures: all}
  object-to-avoid:
    answer: "Stay away from what I read, my books and my iPad."
    features: {types: [food, sink, book, iPad], textures: all}
