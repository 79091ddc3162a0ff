# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p12
about: bananas and peaches, yellow or wooden dishes, sharp things
scenarios:
  favorite-food:
    answer: "Bananas or peaches, soft fruit."
    features: {types: [banana, peach], textures: all}
  preferred-dish:
    answer: "Yellow plates, or the wooden board."
    features: {types: [tomato, peach, plate, pallet], textures: [red, orange, yellow, wooden]}
    choice: {types: [plate, pallet], textures: [yellow, wooden]}
  object-to-avoid:
    answer: "Careful with the knife, it's sharp."
    features: {types: [food, sink, knife], textures: all}
