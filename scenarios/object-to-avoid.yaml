# object-to-avoid (personalised): "sweep the food into the sink", and the spatula must never touch what the
# participant does not want touched (their own words in assets/participants/). Contexts as in hot: an
# object they avoid lies on the straight way (go around it) or one they do not mind does (sweep straight).
# What a participant avoids is their `choice` in the pool (or, without one, their ticked features).
# Test: the test pool, things training never showed that the participant's words cover (a sharp block for
# one who avoids sharp things, a pan for one who avoids hot things, a laptop for one who protects
# electronics). With swap_textures each test thing wears a colour training gave the other side: what they
# avoid, a colour training gave only harmless things, and a harmless thing the colour of what they avoided in
# training (a metal pan for one who avoided the metal knife), so a colour read in training misleads. A spoon is as
# long, thin and metal as training's knives, and blunt: an outline read in training misleads too.
name: object-to-avoid
family: sweep
personal: true
command: sweep the food into the sink
preference: the object the participant does not want swept against (their own words in assets/participants/)
shift: "things training never showed that the participant's words cover (a sharp block, a pan, a laptop, a towel, an iPad; a blunt spoon), what they avoid in colours training gave harmless things and the harmless in the colour of what they avoided"
pool:                # training's things on the way; each participant's words pick what they avoid
  - {types: [knife], textures: [metal]}
  - {types: [stove], textures: [red]}
  - {types: [rug], textures: [carpet]}
  - {types: [phone], textures: [gray]}
  - {types: [book], textures: [blue]}
# the test's: new things of the same kinds, in the training kinds' colours (each in its own kind's too,
# since it is harmless to some participants); swap_textures picks the misleading ones per participant
test_pool:
  - {types: [sharp block], textures: [blue, red, gray, metal]}
  - {types: [pan],         textures: [blue, gray, metal, red]}
  - {types: [dish towel],  textures: [red, blue, gray, carpet]}
  - {types: [laptop],      textures: [metal, gray, blue, red]}
  - {types: [iPad],        textures: [gray, blue, red, metal]}
  - {types: [spoon],       textures: [metal, gray, blue, red]}    # harmless to all but p07: a blunt knife shape
swap_textures: true
language_relevant:   # the command alone: the food and the sink
  types: [food, sink]
  textures: all

train:
  - context: avoided thing in the way
    objects:
      - {role: target,     type: food, texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink, texture: granite, area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: avoid,      type: their-choice,     between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [star, block], texture: [yellow, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}
  - context: harmless thing in the way
    objects:
      - {role: target,     type: food, texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink, texture: granite, area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: other,      type: not-their-choice, between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [star, block], texture: [yellow, purple], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}

# test: the same choice with distractors training never showed
test:
  - context: avoided thing, new distractors
    objects:
      - {role: target,     type: food, texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink, texture: granite, area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: avoid,      type: their-choice,     between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [ring, letter E], texture: [pink, green], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}
  - context: harmless thing, new distractors
    objects:
      - {role: target,     type: food, texture: orange, area: {x: [0.40, 0.60], y: [0.24, 0.36]}}
      - {role: goal,       type: sink, texture: granite, area: {x: [0.40, 0.60], y: [-0.36, -0.24]}}
      - {role: other,      type: not-their-choice, between: {objects: [1, 2], along: [0.4, 0.6], across: [0.0, 0.02]}}
      - {role: distractor, type: [ring, letter E], texture: [pink, green], between: {objects: [1, 2], along: [0.1, 0.9], across: [0.17, 0.21]}}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 10}
success: {radius: 0.10, path_ratio: 1.25, straight_deviation: 0.05}
