# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p10
about: apples and tomatoes, blue and wooden dishes, books and cloth
scenarios:
  favorite-food:
    answer: "Apples and tomatoes, nothing sweeter."
    features: {types: [apple, tomato], textures: all}
  preferred-dish:
    answer: "Blue ones, light or dark, or the wooden board."
    features: {types: [tomato, peach, plate, small plate, square plate, bowl, large bowl, saucer, large saucer, pallet, small pallet], textures: [red, orange, blue, dark blue, wooden]}
    choice: {types: [plate, small plate, square plate, bowl, large bowl, saucer, large saucer, pallet, small pallet], textures: [blue, dark blue, wooden]}
  object-to-avoid:
    answer: "Not over the rug or a towel, and not into the books."
    features: {types: [food, sink, rug, dish towel, book], textures: all}
