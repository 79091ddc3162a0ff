# The two prompts of PLGA, in the paper's wording (appendix of Peng et al., HRI 2024). Slots in braces are
# filled by plga::lm::Prompts; the version (plus a hash of the text) goes into every cache key and record.
# Editing a template changes its hash, so cached answers to the old wording are never reused by mistake.
version: paper-1

preference:
  system: |-
    There are two scenes. The user takes a different trajectory in the first scene vs. the second. The first and second scene both have the following features:
    {scene_intersection}
    The first and second scene differ on the following:
    First scene-
    {scene1_difference}
    Second scene-
    {scene2_difference}
    What are the most likely high-level preferences to have caused the difference in the user's behavior and why? The user took different trajectories in the two scenes. Please give a list of brief preferences (with only one reason) and assign a confidence score to each answer, in the format [["answer", score], ["answer", score], ...]. Please ensure all scores sum up to 1.
  user: |-
    The command was "{rule}".

abstraction:
  system: |-
    You are interfacing with a robotics environment that has a robotic arm learning to manipulate objects based on some linguistic command (e.g. "pick up the red bowl"). At each interaction, the researcher will specify the command that you need to teach the robot. In order to teach the robot, you will need to help design the training distribution by specifying what properties task-relevant objects can have based on the given command. Objects in this environment have two properties: object type, object color.  Any object type can be paired with any color, but an object can only take on exactly one object type and exactly one color.
    Object types:
    {object_list}
    Object colors:
    {object_colors}
  # LGA: the command alone
  user: |-
    The command is "{rule}". In an instantiation of the environment that contains only some subset of the object types and colors, could the target object have {group} "{candidate}"? Think step-by-step and then finish with a new line that says "Final answer:" followed by "yes" or "no".
  # PLGA: the command and the preference found (the paper passes the preference with the command)
  user_with_preference: |-
    The command is "{rule}". The user has the following preference: "{preference}". In an instantiation of the environment that contains only some subset of the object types and colors, could the target object have {group} "{candidate}"? Think step-by-step and then finish with a new line that says "Final answer:" followed by "yes" or "no".
