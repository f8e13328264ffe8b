# Task 8.5, variant 21: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 3 at (0, 0).
task: "8.5"
variant: "21"
title: "Block 3 on a fixed axis: load 1 on one side, the horizontal rod 6 as a counterweight on the other; a spring ties load 1 to the floor"
picture: >-
  Block 3 (radius of gyration i_x = 2r) turns about a fixed horizontal axis; two threads are wound
  on its hub of radius r. Load 1 hangs on the right thread; rod 6, horizontal, hangs by its middle
  on the left thread and translates up and down. A vertical spring joins load 1 to the floor
  below. The rod is heavier than the load: at rest the spring is stretched and pulls load 1 down.
assumptions:
  - "Block 3 is a stepped block: the threads are wound on its hub of radius r, its mass lies farther out (i_x = 2r > r); r cancels (only i_x/r = 2 enters)."
  - "The row gives m6 but no l: rod 6 hangs horizontally by its middle and translates (its length does not enter)."
  - "The threads are weightless and do not slip; they and the spring stay vertical."
reasoning: >-
  The row gives m1, m3 with i_x = 2r, m6 and c, but no l and no block 2: a single block 3 with load
  1 and rod 6 on its two sides uses them all, the length-free rod being a translating
  counterweight. Both hang on radius r, so v6 = v1 = ẏ and ω3 = ẏ/r: A = m1 + m3 i_x²/r² + m6 =
  1 + 8 + 3 = 12 kg. The spring shortens by y, so C = c = 3200 N/m; statics c f_st = (m6 − m1) g
  (f_st = 6.13 mm, stretched) clears the linear terms, and no weight changes height to second
  order. k = sqrt(3200/12) = 16.33 1/s, T = 0.3848 s. Every given enters: m1, m3, i_x, m6 through A,
  c through C; y0 = 0, ẏ0 = 8 cm/s give a = ẏ0/k = 0.4899 cm.
assumed:
  r: {value: 10, unit: cm, why: "hub radius of block 3 (i_x = 2r): only i_x/r enters, r cancels", changes_answer: false}
cancels:
  r: "ω3 = ẏ/r and J3 = m3 (2r)²: T3 = 4 m3 ẏ²/2 whatever r"
scene:
  title: "8.5 variant 21"
  parameters: {m1: kg, m345: kg, m6: kg, c: N/m, r: m, ix: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "3", mass: m345, shape: gyration, gyration: ix}
    - {name: "6", mass: m6}
  connections:
    - {kind: fixed, body: "3", x: 0, y: 0}
    - {kind: slides, body: "1", x: r, y: -0.5, angle: 270, coordinate: y}
    - kind: thread
      name: "1-3"
      segments: [{a: {body: "3", radius: r, side: left}, b: {body: "1"}, angle: 270}]
    - {kind: slides, body: "6", x: -r, y: -0.4, angle: 90}
    - kind: thread
      name: "3-6"
      segments: [{a: {body: "3", radius: r, side: right}, b: {body: "6"}, angle: 270}]
  forces:
    # the anchor on the floor below load 1: e points up (from anchor to the load)
    - {kind: spring, name: c, body: "1", angle: 90, c: c}
