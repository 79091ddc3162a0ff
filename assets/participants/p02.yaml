# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks) and the features they would tick (active LGA; their ground truth).
name: p02
about: banana person, blue dishes, hates hot pans
scenarios:
  favorite-food:
    answer: "Bananas. Yellow ones, ripe."
    features: {types: [banana], textures: [yellow]}
  preferred-dish:
    answer: "Put it on my blue plate or my blue bowl, those are mine."
    features: {types: [tomato, peach, plate, bowl], textures: [red, orange, blue]}
  object-to-avoid:
    answer: "Don't touch the pan, it might still be hot."
    features: {types: [food, sink, pan], textures: all}
