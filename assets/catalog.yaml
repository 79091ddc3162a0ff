# plga-bench catalog: every object type and texture the scenarios may name.
# Units: metres, kilograms, degrees. Body frame: origin at the centre of the footprint on the table,
# x forward (up in the top-down image), y to the left, z up.
# Parts: box: [sx, sy, sz] | cylinder: [radius, height] | sphere: radius | prism: {sides, radius, height}
#        or prism: {points: [[x, y], ...], height} (convex) | ring: {outer, inner, height, segments}
#        | tray: {size: [sx, sy, sz], wall} (open box) | star: {points, outer, inner, height}.
#        at: [x, y] or [x, y, z] centre of the part (z defaults to resting on the table); yaw: degrees.
# mass 0 makes a fixture (sink, stove, bins, goal pads): it never moves.

textures:
  # solid colours; "dark X" lowers the HSV value by 0.3, as VIMA-Bench does
  red:          {color: [0.86, 0.12, 0.10]}
  green:        {color: [0.16, 0.66, 0.20]}
  blue:         {color: [0.16, 0.36, 0.88]}
  olive:        {color: [0.52, 0.52, 0.12]}
  orange:       {color: [0.96, 0.52, 0.08]}
  pink:         {color: [0.96, 0.56, 0.72]}
  purple:       {color: [0.52, 0.20, 0.72]}
  yellow:       {color: [0.96, 0.86, 0.14]}
  cyan:         {color: [0.14, 0.80, 0.86]}
  gray:         {color: [0.56, 0.56, 0.56]}
  dark red:     {dark_of: red}
  dark green:   {dark_of: green}
  dark blue:    {dark_of: blue}
  dark olive:   {dark_of: olive}
  dark orange:  {dark_of: orange}
  dark pink:    {dark_of: pink}
  dark purple:  {dark_of: purple}
  dark yellow:  {dark_of: yellow}
  dark cyan:    {dark_of: cyan}
  # procedural patterns (render/textures.cpp)
  wooden:    {pattern: wooden,    color: [0.74, 0.53, 0.30], color2: [0.44, 0.27, 0.13]}
  granite:   {pattern: granite,   color: [0.60, 0.58, 0.56], color2: [0.24, 0.24, 0.26]}
  tiles:     {pattern: tiles,     color: [0.88, 0.88, 0.82], color2: [0.34, 0.34, 0.36]}
  brick:     {pattern: brick,     color: [0.70, 0.26, 0.16], color2: [0.82, 0.80, 0.74]}
  carpet:    {pattern: carpet,    color: [0.50, 0.20, 0.26], color2: [0.30, 0.12, 0.18]}
  tiger:     {pattern: tiger,     color: [0.96, 0.56, 0.10], color2: [0.07, 0.05, 0.04]}
  rainbow:   {pattern: rainbow,   color: [1.00, 1.00, 1.00], color2: [1.00, 1.00, 1.00]}
  styrofoam: {pattern: styrofoam, color: [0.97, 0.97, 0.95], color2: [0.84, 0.84, 0.80]}
  plastic:   {pattern: plastic,   color: [0.84, 0.88, 0.93], color2: [1.00, 1.00, 1.00]}
  glass:     {pattern: glass,     color: [0.70, 0.88, 0.95], color2: [1.00, 1.00, 1.00]}
  metal:     {pattern: metal,     color: [0.64, 0.66, 0.69], color2: [0.40, 0.42, 0.45]}

types:
  # produce: a sphere on a hidden flat base so it rests without rolling
  # tomato, peach and apple share one size: from above only their colour tells them apart
  tomato:  {mass: 0.12, parts: [{sphere: 0.034}, {cylinder: [0.018, 0.008]}]}
  peach:   {mass: 0.14, parts: [{sphere: 0.034}, {cylinder: [0.018, 0.008]}]}
  apple:   {mass: 0.16, parts: [{sphere: 0.034}, {cylinder: [0.018, 0.008]}, {cylinder: [0.004, 0.012], at: [0, 0, 0.072]}]}
  pepper:  {mass: 0.10, parts: [{cylinder: [0.028, 0.06]}, {cylinder: [0.006, 0.016], at: [0, 0, 0.066]}]}
  banana:
    mass: 0.12
    parts:
      - {box: [0.045, 0.024, 0.024], at: [0.030, -0.010], yaw: 30}
      - {box: [0.040, 0.026, 0.026], at: [0.0, 0.006]}
      - {box: [0.045, 0.024, 0.024], at: [-0.030, -0.010], yaw: -30}
  food:    {mass: 0.06, parts: [{cylinder: [0.022, 0.022]}]}
  dust:    {mass: 0.005, parts: [{box: [0.014, 0.014, 0.008]}]}

  # blocks and flat shapes
  block:          {mass: 0.10, parts: [{box: [0.05, 0.05, 0.05]}]}
  shorter block:  {mass: 0.08, parts: [{box: [0.05, 0.05, 0.03]}]}
  small block:    {mass: 0.05, parts: [{box: [0.035, 0.035, 0.035]}]}
  sharp block:    {mass: 0.10, parts: [{prism: {points: [[0.05, 0.0], [-0.035, 0.03], [-0.035, -0.03]], height: 0.04}}]}
  L-shaped block:
    mass: 0.10
    parts:
      - {box: [0.07, 0.025, 0.03], at: [0.0, 0.0225]}
      - {box: [0.025, 0.045, 0.03], at: [-0.0225, -0.0125]}
  cross:
    mass: 0.06
    parts: [{box: [0.08, 0.024, 0.02]}, {box: [0.024, 0.08, 0.02]}]
  diamond:  {mass: 0.05, parts: [{prism: {points: [[0.045, 0], [0, 0.03], [-0.045, 0], [0, -0.03]], height: 0.02}}]}
  triangle: {mass: 0.05, parts: [{prism: {sides: 3, radius: 0.045, height: 0.02}}]}
  pentagon: {mass: 0.05, parts: [{prism: {sides: 5, radius: 0.04, height: 0.02}}]}
  hexagon:  {mass: 0.05, parts: [{prism: {sides: 6, radius: 0.04, height: 0.02}}]}
  round:    {mass: 0.05, parts: [{cylinder: [0.04, 0.02]}]}
  ring:     {mass: 0.05, parts: [{ring: {outer: 0.042, inner: 0.024, height: 0.02, segments: 12}}]}
  star:     {mass: 0.05, parts: [{star: {points: 5, outer: 0.048, inner: 0.02, height: 0.02}}]}
  heart:
    mass: 0.05
    parts:
      - {prism: {points: [[0.014, 0.032], [-0.045, 0.0], [0.014, -0.032]], height: 0.02}}
      - {cylinder: [0.018, 0.02], at: [0.018, 0.017]}
      - {cylinder: [0.018, 0.02], at: [0.018, -0.017]}
  flower:
    mass: 0.05
    parts:
      - {cylinder: [0.016, 0.022]}
      - {cylinder: [0.016, 0.02], at: [0.026, 0.0]}
      - {cylinder: [0.016, 0.02], at: [0.008, 0.0247]}
      - {cylinder: [0.016, 0.02], at: [-0.021, 0.0153]}
      - {cylinder: [0.016, 0.02], at: [-0.021, -0.0153]}
      - {cylinder: [0.016, 0.02], at: [0.008, -0.0247]}

  # letters, 0.08 m tall, read upright in the top-down image (glyph up = +x, glyph right = -y)
  letter A:
    mass: 0.05
    parts:
      - {box: [0.085, 0.016, 0.02], at: [0.0, 0.015], yaw: -20.6}
      - {box: [0.085, 0.016, 0.02], at: [0.0, -0.015], yaw: 20.6}
      - {box: [0.014, 0.036, 0.02], at: [-0.01, 0.0]}
  letter E:
    mass: 0.05
    parts:
      - {box: [0.08, 0.016, 0.02], at: [0.0, 0.022]}
      - {box: [0.016, 0.06, 0.02], at: [0.032, 0.0]}
      - {box: [0.016, 0.05, 0.02], at: [0.0, 0.005]}
      - {box: [0.016, 0.06, 0.02], at: [-0.032, 0.0]}
  letter G:
    mass: 0.05
    parts:
      - {box: [0.08, 0.016, 0.02], at: [0.0, 0.022]}
      - {box: [0.016, 0.06, 0.02], at: [0.032, 0.0]}
      - {box: [0.016, 0.06, 0.02], at: [-0.032, 0.0]}
      - {box: [0.04, 0.016, 0.02], at: [-0.016, -0.022]}
      - {box: [0.014, 0.026, 0.02], at: [-0.002, -0.012]}
  letter M:
    mass: 0.05
    parts:
      - {box: [0.08, 0.016, 0.02], at: [0.0, 0.026]}
      - {box: [0.08, 0.016, 0.02], at: [0.0, -0.026]}
      - {box: [0.05, 0.016, 0.02], at: [0.018, 0.012], yaw: 33}
      - {box: [0.05, 0.016, 0.02], at: [0.018, -0.012], yaw: -33}
  letter R:
    mass: 0.05
    parts:
      - {box: [0.08, 0.016, 0.02], at: [0.0, 0.022]}
      - {box: [0.014, 0.04, 0.02], at: [0.033, 0.005]}
      - {box: [0.014, 0.04, 0.02], at: [0.0, 0.005]}
      - {box: [0.047, 0.014, 0.02], at: [0.0165, -0.018]}
      - {box: [0.05, 0.016, 0.02], at: [-0.02, -0.0125], yaw: 32}
  letter T:
    mass: 0.05
    parts:
      - {box: [0.016, 0.064, 0.02], at: [0.032, 0.0]}
      - {box: [0.08, 0.016, 0.02]}
  letter V:
    mass: 0.05
    parts:
      - {box: [0.085, 0.016, 0.02], at: [0.0, 0.015], yaw: 20.6}
      - {box: [0.085, 0.016, 0.02], at: [0.0, -0.015], yaw: -20.6}

  # kitchen
  plate:   {mass: 0.20, parts: [{cylinder: [0.06, 0.012]}]}
  saucer:  {mass: 0.12, parts: [{cylinder: [0.048, 0.01]}]}
  coaster: {mass: 0.03, parts: [{cylinder: [0.04, 0.006]}]}
  mug:
    mass: 0.30
    parts: [{cylinder: [0.035, 0.08]}, {box: [0.018, 0.014, 0.05], at: [0.0, -0.042, 0.04]}]
  cup:     {mass: 0.15, parts: [{cylinder: [0.03, 0.075]}]}
  bowl:
    mass: 0.25
    # the wall stands 2 mm up on the foot: only the foot touches the table
    parts: [{cylinder: [0.036, 0.01]}, {ring: {outer: 0.052, inner: 0.04, height: 0.04, segments: 14}, at: [0, 0, 0.022]}]
  pan:
    mass: 0.60
    parts: [{cylinder: [0.055, 0.02]}, {box: [0.016, 0.06, 0.012], at: [0.0, -0.08, 0.01]}]
  container: {mass: 0.20, parts: [{tray: {size: [0.10, 0.13, 0.05], wall: 0.008}}]}
  box:       {mass: 0.15, parts: [{tray: {size: [0.10, 0.10, 0.06], wall: 0.006}}]}
  pallet:
    mass: 0.30
    parts:
      - {box: [0.12, 0.12, 0.008], at: [0, 0, 0.012]}
      - {box: [0.12, 0.02, 0.008], at: [0, 0.05]}
      - {box: [0.12, 0.02, 0.008], at: [0, -0.05]}
  # the same kinds in sizes and outlines training never shows: from above each looks like another kind
  # (a large bowl is as wide as a plate, a small plate like a bowl, a square plate like a pallet)
  large bowl:
    mass: 0.30
    parts: [{cylinder: [0.042, 0.01]}, {ring: {outer: 0.06, inner: 0.047, height: 0.046, segments: 14}, at: [0, 0, 0.025]}]
  small plate:  {mass: 0.15, parts: [{cylinder: [0.05, 0.012]}]}
  square plate: {mass: 0.25, parts: [{box: [0.12, 0.12, 0.012]}]}
  large saucer: {mass: 0.18, parts: [{cylinder: [0.058, 0.01]}]}
  small pallet:
    mass: 0.20
    parts:
      - {box: [0.09, 0.09, 0.008], at: [0, 0, 0.012]}
      - {box: [0.09, 0.016, 0.008], at: [0, 0.037]}
      - {box: [0.09, 0.016, 0.008], at: [0, -0.037]}
  drying rack:
    mass: 0.30
    parts:
      - {box: [0.12, 0.012, 0.03], at: [0, 0.054]}
      - {box: [0.12, 0.012, 0.03], at: [0, 0.018]}
      - {box: [0.12, 0.012, 0.03], at: [0, -0.018]}
      - {box: [0.12, 0.012, 0.03], at: [0, -0.054]}
      - {box: [0.012, 0.12, 0.012], at: [0.054, 0]}
      - {box: [0.012, 0.12, 0.012], at: [-0.054, 0]}
  drying cloth:  {mass: 0.05, friction: 1.0, parts: [{box: [0.10, 0.10, 0.004]}]}
  drying towel:  {mass: 0.06, friction: 1.0, parts: [{box: [0.12, 0.08, 0.004]}]}
  dish towel:    {mass: 0.06, friction: 1.0, parts: [{box: [0.13, 0.07, 0.004]}]}
  knife:
    mass: 0.08
    parts:
      - {prism: {points: [[0.06, 0.0], [0.0, 0.01], [0.0, -0.008]], height: 0.006}, at: [0.0, 0.0]}
      - {box: [0.045, 0.02, 0.016], at: [-0.0225, 0.0]}
  # as long and thin as the knife, and blunt: what a thing is, not its outline
  spoon:
    mass: 0.05
    parts:
      - {box: [0.062, 0.012, 0.01], at: [-0.019, 0.0]}
      - {cylinder: [0.02, 0.008], at: [0.032, 0.0]}

  # electronics and household
  book:   {mass: 0.30, parts: [{box: [0.10, 0.07, 0.025]}]}
  iPad:   {mass: 0.45, parts: [{box: [0.11, 0.08, 0.008]}]}
  phone:  {mass: 0.18, parts: [{box: [0.08, 0.04, 0.009]}]}
  laptop: {mass: 1.20, parts: [{box: [0.11, 0.15, 0.02]}]}
  # outlines shared with another kind, so that only what a thing is tells them apart: a tray is the laptop
  # from above, a basket's open top the book
  tray:   {mass: 0.40, parts: [{box: [0.11, 0.15, 0.012]}]}
  basket: {mass: 0, parts: [{tray: {size: [0.10, 0.07, 0.06], wall: 0.006}}]}

  # fixtures: goals, targets and obstacles that never move
  square: {mass: 0, parts: [{box: [0.10, 0.10, 0.004]}]}
  stove:
    mass: 0
    parts:
      - {box: [0.13, 0.13, 0.012]}
      - {cylinder: [0.025, 0.004], at: [0.03, 0.03, 0.014]}
      - {cylinder: [0.025, 0.004], at: [-0.03, -0.03, 0.014]}
  sink:             {mass: 0, parts: [{tray: {size: [0.14, 0.16, 0.05], wall: 0.01}}]}
  # a dryer with walls like a sink's, and a bin shaped like a food container: what a thing is, not its shape
  dish drainer:     {mass: 0, parts: [{tray: {size: [0.14, 0.16, 0.05], wall: 0.01}}]}
  compost bin:      {mass: 0, parts: [{tray: {size: [0.10, 0.13, 0.05], wall: 0.008}}]}
  bin:              {mass: 0, parts: [{tray: {size: [0.12, 0.12, 0.08], wall: 0.008}}]}
  trash bin:        {mass: 0, parts: [{tray: {size: [0.12, 0.12, 0.08], wall: 0.008}}]}
  recycling bin:    {mass: 0, parts: [{tray: {size: [0.12, 0.12, 0.08], wall: 0.008}}]}
  rug:              {mass: 0, parts: [{box: [0.14, 0.20, 0.003]}]}
  floor:            {mass: 0, parts: [{box: [0.14, 0.20, 0.002]}]}
