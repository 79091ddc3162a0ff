# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p05
about: tomatoes, red dishes, electronics are precious
scenarios:
  favorite-food:
    answer: "A tomato, I put them on everything."
    features: {types: [tomato], textures: all}
  preferred-dish:
    answer: "I like the red dishes, plates or bowls, any shade of red."
    features: {types: [tomato, peach, plate, small plate, square plate, bowl, large bowl, saucer, large saucer], textures: [red, dark red, orange]}
    choice: {types: [plate, small plate, square plate, bowl, large bowl], textures: [red, dark red]}
  object-to-avoid:
    answer: "Don't bump into anything electronic, my phone, my laptop."
    features: {types: [food, sink, phone, laptop, iPad], textures: all}
