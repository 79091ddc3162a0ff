# favorite-food (personalised): "bring me my favorite food". Which food that is, only the participant
# knows (assets/participants/): their favourites are drawn from the pool, the rest of the pool are the other
# foods. Contexts as in ripe: the favourite is near and another food far, or the reverse. The foods are
# apples, tomatoes and peaches, of one size: a mask that keeps every food shows two equal discs.
# Test (same layouts): the test pool, the same foods in colours training never showed them in, each in
# colours training gave the other foods (a yellow apple when training's peaches were yellow): what a food
# is, which the participant's words name, says which to bring. With swap_textures the colours are picked per
# participant: their favourite wears a colour training gave only the foods they passed over, and those foods a
# colour training gave only their favourites (for one who likes apples and peaches, an orange peach beside a
# red tomato), so colour from training misleads every participant, also those with two favourites.
# Slots: 1 near right, 2 near left, 3 far right, 4 far left, 5 centre.
name: favorite-food
family: pick
personal: true
command: bring me my favorite food
preference: the participant's favourite food (their own words in assets/participants/)
shift: "the participant's food in colours training never showed it in, colours training gave only the foods they passed over, and those foods in their favourites' colours"
pool:                # training's foods; each participant's words pick their favourites
  - {types: [apple], textures: [red, green]}
  - {types: [tomato], textures: [orange, dark red]}
  - {types: [peach], textures: [yellow, pink]}
test_pool:           # the same foods in every other food's colours; swap_textures picks the misleading ones
  - {types: [apple], textures: [yellow, pink, orange, dark red]}
  - {types: [tomato], textures: [red, green, yellow, pink]}
  - {types: [peach], textures: [orange, dark red, red, green]}
swap_textures: true
language_relevant:   # the command alone: any food
  types: [apple, peach, tomato]
  textures: all

train:
  - context: favourite near
    objects:
      - {role: target,     type: their-choice,     slots: [1, 2]}
      - {role: other,      type: not-their-choice, slots: [3, 4]}
      - {role: goal,       type: square, texture: blue, slots: [5]}
      - {role: distractor, type: [heart, ring], texture: [cyan, dark green], slots: [1, 2, 3, 4]}
  - context: favourite far
    objects:
      - {role: target,     type: their-choice,     slots: [3, 4]}
      - {role: other,      type: not-their-choice, slots: [1, 2]}
      - {role: goal,       type: square, texture: blue, slots: [5]}
      - {role: distractor, type: [heart, ring], texture: [cyan, dark green], slots: [1, 2, 3, 4]}

# test (same layouts as training, one state per context in turn): the test pool, a distractor training never showed
test:
  - context: preferred near, new distractor
    objects:
      - {role: target,     type: their-choice,     slots: [1, 2]}
      - {role: other,      type: not-their-choice, slots: [3, 4]}
      - {role: goal,       type: square, texture: blue, slots: [5]}
      - {role: distractor, type: [star, block, letter R], texture: [purple, pink], slots: [1, 2, 3, 4]}
  - context: preferred far, new distractor
    objects:
      - {role: target,     type: their-choice,     slots: [3, 4]}
      - {role: other,      type: not-their-choice, slots: [1, 2]}
      - {role: goal,       type: square, texture: blue, slots: [5]}
      - {role: distractor, type: [star, block, letter R], texture: [purple, pink], slots: [1, 2, 3, 4]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 30}
success: {radius: 0.10}
