# A simulated participant: each personalised scenario's preference in their own words (active PLGA is
# told this when it asks), the features they would tick (active LGA; their ground truth) and, where ticked
# types and textures would combine into more than they mean, their choice in the scenario's pool.
name: p07
about: apples and peaches, yellow dishes, red things are hot
scenarios:
  favorite-food:
    answer: "Apples or peaches, the sweet ones."
    features: {types: [apple, peach], textures: all}
  preferred-dish:
    answer: "My yellow dishes, always, light or dark yellow."
    features: {types: [tomato, peach, plate, small plate, square plate, bowl, large bowl, saucer, large saucer, pallet, small pallet], textures: [red, orange, yellow, dark yellow]}
    choice: {types: [plate, small plate, square plate, bowl, large bowl, saucer, large saucer, pallet, small pallet], textures: [yellow, dark yellow]}
  object-to-avoid:
    answer: "Anything red on the counter is hot, avoid it."
    features: {types: [food, sink, stove, pan, knife, rug, book, phone, sharp block, dish towel, laptop, iPad, spoon], textures: [orange, granite, red]}
    choice: {types: [knife, stove, rug, book, phone, sharp block, pan, dish towel, laptop, iPad, spoon], textures: [red]}
