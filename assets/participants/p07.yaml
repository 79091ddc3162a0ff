# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p07
about: yellow everything, yellow dishes, red things are hot
scenarios:
  favorite-food:
    answer: "Yellow fruit: bananas, yellow apples, yellow peppers."
    features: {types: [apple, banana, pepper], textures: [yellow]}
  preferred-dish:
    answer: "My yellow dishes, always."
    features: {types: [tomato, peach, plate, bowl, saucer, pallet], textures: [red, orange, yellow]}
    choice: {types: [plate, bowl, saucer, pallet], textures: [yellow]}
  object-to-avoid:
    answer: "Anything red on the counter is hot, avoid it."
    features: {types: [food, sink, stove, pan, knife, rug, book, phone], textures: [orange, metal, red]}
    choice: {types: [knife, stove, rug, book, phone, pan], textures: [red]}
