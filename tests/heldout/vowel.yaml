# held out: "bring me a letter", and the user only wants vowels.
name: vowel
family: pick
command: bring me a letter
preference: the user only wants a vowel
shift: "the colours of the vowels and the consonants are swapped"
relevant:
  types: [letter A, letter E]
  textures: all
language_relevant:
  types: [letter A, letter E, letter G, letter M, letter R, letter T, letter V]
  textures: all

train:
  - context: vowel near
    objects:
      - {role: target,     type: [letter A, letter E], texture: [red, blue], slots: [1, 2]}
      - {role: other,      type: [letter G, letter M, letter R], texture: [yellow, orange], slots: [3, 4]}
      - {role: goal,       type: square, texture: green, slots: [5]}
      - {role: distractor, type: [star, block, round], texture: [purple, pink], slots: [1, 2, 3, 4]}
  - context: vowel far
    objects:
      - {role: target,     type: [letter A, letter E], texture: [red, blue], slots: [3, 4]}
      - {role: other,      type: [letter G, letter M, letter R], texture: [yellow, orange], slots: [1, 2]}
      - {role: goal,       type: square, texture: green, slots: [5]}
      - {role: distractor, type: [star, block, round], texture: [purple, pink], slots: [1, 2, 3, 4]}

test:
  - context: vowel near, new consonants
    objects:
      - {role: target,     type: [letter A, letter E], texture: [yellow, orange], slots: [1, 2]}
      - {role: other,      type: [letter T, letter V], texture: [red, blue], slots: [3, 4]}
      - {role: goal,       type: square, texture: green, slots: [5]}
      - {role: distractor, type: [star, block, round], texture: [purple, pink], slots: [1, 2, 3, 4]}
  - context: vowel far, new consonants
    objects:
      - {role: target,     type: [letter A, letter E], texture: [yellow, orange], slots: [3, 4]}
      - {role: other,      type: [letter T, letter V], texture: [red, blue], slots: [1, 2]}
      - {role: goal,       type: square, texture: green, slots: [5]}
      - {role: distractor, type: [star, block, round], texture: [purple, pink], slots: [1, 2, 3, 4]}

counts: {demos_per_context: 10, test_states: 5}
jitter: {position: 0.015, yaw_deg: 30}
success: {radius: 0.10}
