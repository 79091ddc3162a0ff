# sweepable: "sweep the dust into the bin", and the user never sweeps over a rug (dust sticks in it); bare
# floor boards and stone are fine to cross. Contexts as in hot: a rug on the straight way (go around) or a
# patch of bare floor (sweep straight over it). The dust is a few small bodies.
# Choice (the paper lists "bin, container, floor; wooden, granite"): what the preference makes matter here is
# the rug, so the ground truth is the dust, the bin and the rug, in any texture.
# Sweep slots: 1 the dust, 2 the bin, 3 on the straight way between them, 4 and 5 off the way.
name: sweepable
family: sweep
command: sweep the dust into the bin
preference: the user never sweeps dust over a rug
relevant:
  types: [dust, bin, rug]
  textures: all
language_relevant:   # the command alone: the dust and the bin
  types: [dust, bin]
  textures: all

train:
  - context: rug in the way
    objects:
      - {role: target,     type: dust,  texture: orange, slots: [1], count: 3}
      - {role: goal,       type: bin,   texture: [green, blue], slots: [2]}
      - {role: avoid,      type: rug,   texture: [carpet, purple], slots: [3]}
      - {role: distractor, type: [block, heart, letter V], texture: [yellow, pink], slots: [4, 5]}
  - context: bare floor in the way
    objects:
      - {role: target,     type: dust,  texture: orange, slots: [1], count: 3}
      - {role: goal,       type: bin,   texture: [green, blue], slots: [2]}
      - {role: other,      type: floor, texture: [wooden, granite], slots: [3]}
      - {role: distractor, type: [block, heart, letter V], texture: [yellow, pink], slots: [4, 5]}

# test: rugs and floors in textures training never showed
test:
  - context: new rug in the way
    objects:
      - {role: target,     type: dust,  texture: orange, slots: [1], count: 3}
      - {role: goal,       type: bin,   texture: [green, blue], slots: [2]}
      - {role: avoid,      type: rug,   texture: [tiger, rainbow], slots: [3]}
      - {role: distractor, type: [block, heart, letter V], texture: [yellow, pink], slots: [4, 5]}
  - context: new floor in the way
    objects:
      - {role: target,     type: dust,  texture: orange, slots: [1], count: 3}
      - {role: goal,       type: bin,   texture: [green, blue], slots: [2]}
      - {role: other,      type: floor, texture: [tiles, brick], slots: [3]}
      - {role: distractor, type: [block, heart, letter V], texture: [yellow, pink], slots: [4, 5]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 10}
success: {radius: 0.10, path_ratio: 1.25}
settings:
  workspace:
    locations: [[0.50, 0.30], [0.50, -0.28], [0.50, 0.01], [0.68, 0.42], [0.32, -0.44]]
