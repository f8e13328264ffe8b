# Task 8.5, variant 26: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 3 at (0, 0).
task: "8.5"
variant: "26"
title: "Block 3 on a fixed axis: load 1 on one thread, a vertical spring to the floor on the other"
picture: >-
  Block 3 (radius of gyration i_x = r√2) turns about a fixed horizontal axis; two threads are
  wound on its hub of radius r. Load 1 hangs on the right thread; the left thread goes straight
  down to a vertical spring anchored to the floor. At rest the spring is stretched and balances
  the weight of load 1.
assumptions:
  - "Block 3 is stepped: the threads are wound on its hub of radius r, its mass lies farther out (i_x = r√2 > r); r cancels (only i_x/r enters)."
  - "The threads are weightless and do not slip; they and the spring stay vertical (small vibrations)."
reasoning: >-
  The row gives only m1, m3 with i_x = r√2 and c: the smallest system is block 3 carrying load 1
  on one side of its hub and the spring on the other. ω3 = ẏ/r, so A = m1 + m3 i_x²/r² = 1 + 4 =
  5 kg. The spring's end rises by λ = r sin φ ≈ y: C = c = 4000 N/m; statics c f_st = G1
  (f_st = 2.45 mm) removes G1 from Π. k = sqrt(4000/5) = 28.28 1/s, T = 0.2221 s. Every given
  enters: m1, m3, i_x through A, c through C; y0 = 0.3 cm, ẏ0 = 0 give a = 0.3 cm.
assumed:
  r: {value: 6, unit: cm, why: "hub radius of block 3 (i_x = r√2): only i_x/r enters, r cancels", changes_answer: false}
cancels:
  r: "ω3 = ẏ/r and J3 = m3 (r√2)²: T3 = 2 m3 ẏ²/2 whatever r"
scene:
  title: "8.5 variant 26"
  parameters: {m1: kg, m345: kg, c: N/m, r: m, ix: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "3", mass: m345, shape: gyration, gyration: ix}
  connections:
    - {kind: fixed, body: "3", x: 0, y: 0}
    - {kind: slides, body: "1", x: r, y: -0.5, angle: 270, coordinate: y}
    - kind: thread
      name: "1-3"
      segments: [{a: {body: "3", radius: r, side: left}, b: {body: "1"}, angle: 270}]
  forces:
    # the thread's tangent point on the left of the hub; the anchor on the floor below: e points up
    - {kind: spring, name: c, body: "3", radius: r, at: 180, angle: 90, c: c}
