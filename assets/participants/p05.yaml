# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p05
about: spicy food, red dishes, phone is precious
scenarios:
  favorite-food:
    answer: "Peppers! Red or green, I like them both."
    features: {types: [pepper], textures: [red, green]}
  preferred-dish:
    answer: "I like the red dishes, plates or bowls."
    features: {types: [tomato, peach, plate, bowl, saucer], textures: [red, orange]}
    choice: {types: [plate, bowl], textures: [red]}
  object-to-avoid:
    answer: "Don't bump into my phone."
    features: {types: [food, sink, phone], textures: all}
