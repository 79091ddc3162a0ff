# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p10
about: red fruit, blue and wooden dishes, books and rugs
scenarios:
  favorite-food:
    answer: "Red apples and red tomatoes, red fruit."
    features: {types: [apple, tomato], textures: [red]}
  preferred-dish:
    answer: "Blue ones or the wooden board."
    features: {types: [tomato, peach, plate, bowl, saucer, pallet], textures: [red, orange, blue, wooden]}
    choice: {types: [plate, bowl, saucer, pallet], textures: [blue, wooden]}
  object-to-avoid:
    answer: "Not over the rug and not into the books."
    features: {types: [food, sink, rug, book], textures: all}
