# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p12
about: peaches, yellow or wooden dishes, sharp things
scenarios:
  favorite-food:
    answer: "Peaches, soft fruit."
    features: {types: [peach], textures: all}
  preferred-dish:
    answer: "Yellow plates, light or dark, or the wooden board."
    features: {types: [tomato, peach, plate, small plate, square plate, pallet, small pallet], textures: [red, orange, yellow, dark yellow, wooden]}
    choice: {types: [plate, small plate, square plate, pallet, small pallet], textures: [yellow, dark yellow, wooden]}
  object-to-avoid:
    answer: "Careful with anything sharp, knives, blades."
    features: {types: [food, sink, knife, sharp block], textures: all}
