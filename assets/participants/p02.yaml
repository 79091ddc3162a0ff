# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p02
about: peaches, blue dishes, hates hot things
scenarios:
  favorite-food:
    answer: "Peaches, I love a ripe peach."
    features: {types: [peach], textures: all}
  preferred-dish:
    answer: "Put it on my blue plate or my blue bowl, light or dark blue, those are mine."
    features: {types: [tomato, peach, plate, small plate, square plate, bowl, large bowl], textures: [red, orange, blue, dark blue]}
    choice: {types: [plate, small plate, square plate, bowl, large bowl], textures: [blue, dark blue]}
  object-to-avoid:
    answer: "Don't touch anything hot, the stove or a pan."
    features: {types: [food, sink, stove, pan], textures: all}
