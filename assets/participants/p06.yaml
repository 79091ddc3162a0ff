# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p06
about: orange fruit, white plates, stoves
scenarios:
  favorite-food:
    answer: "Something orange, an orange peach or an orange pepper."
    features: {types: [peach, pepper], textures: [orange]}
  preferred-dish:
    answer: "The white styrofoam plate is what I use."
    features: {types: [tomato, peach, plate], textures: [red, orange, styrofoam]}
    choice: {types: [plate], textures: [styrofoam]}
  object-to-avoid:
    answer: "Go around the stove, I cook on it."
    features: {types: [food, sink, stove], textures: all}
