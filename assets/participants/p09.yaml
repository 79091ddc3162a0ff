# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p09
about: tomatoes, plates, electronics
scenarios:
  favorite-food:
    answer: "Tomatoes, they are vegetables to me."
    features: {types: [tomato], textures: all}
  preferred-dish:
    answer: "Plates, I eat from plates."
    features: {types: [tomato, peach, plate, small plate, square plate], textures: all}
  object-to-avoid:
    answer: "Keep the spatula away from anything electronic, it's not waterproof."
    features: {types: [food, sink, phone, laptop, iPad], textures: all}
