# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p03
about: tomatoes on everything, wooden boards, cloth
scenarios:
  favorite-food:
    answer: "Tomatoes please, nothing else."
    features: {types: [tomato], textures: all}
  preferred-dish:
    answer: "On the board, the pallet thing."
    features: {types: [tomato, peach, pallet, small pallet], textures: all}
  object-to-avoid:
    answer: "Never sweep over cloth, a rug or a towel, crumbs get stuck in it."
    features: {types: [food, sink, rug, dish towel], textures: all}
