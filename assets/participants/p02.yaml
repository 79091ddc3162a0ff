# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p02
about: banana person, blue dishes, hates hot pans
scenarios:
  favorite-food:
    answer: "Bananas. Yellow ones, ripe."
    features: {types: [banana], textures: [yellow]}
  preferred-dish:
    answer: "Put it on my blue plate or my blue bowl, those are mine."
    features: {types: [tomato, peach, plate, bowl], textures: [red, orange, blue]}
    choice: {types: [plate, bowl], textures: [blue]}
  object-to-avoid:
    answer: "Don't touch the pan, it might still be hot."
    features: {types: [food, sink, pan], textures: all}
