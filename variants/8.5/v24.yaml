# Task 8.5, variant 24: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of disk 5 at (0, 0).
task: "8.5"
variant: "24"
title: "Disk 5 on a fixed axis: load 1 on one side, the guided horizontal rod 6 on the other, the rod hung from the ceiling by a spring"
picture: >-
  Disk 5 (radius of gyration i'_x = r√3) turns about a fixed horizontal axis; two threads are
  wound on its hub of radius r. Load 1 hangs on the right thread. Rod 6, horizontal, hangs by its
  middle on the left thread and slides in vertical guides (it translates). A vertical spring from
  the ceiling holds the rod at a point beside the thread. The rod is heavier than the load: at
  rest the spring is stretched and carries the rest of its weight.
assumptions:
  - "Disk 5 is stepped: the threads are wound on its hub of radius r, its mass lies farther out (i'_x = r√3 > r); r cancels (only i'_x/r enters)."
  - "The row gives m6 but no l: rod 6 stays horizontal and translates in guides, so its length does not enter."
  - "The threads are weightless and do not slip; they and the spring stay vertical; the guides are smooth."
reasoning: >-
  The row gives m1, m5 with i'_x = r√3, m6 and c, without block 2 and without l: disk 5 alone
  carries load 1 and the length-free rod 6, a translating counterweight hung from the ceiling by
  the spring. v6 = v1 = ẏ (the rod rises), ω5 = ẏ/r: A = m1 + m5 i'_x²/r² + m6 = 1 + 9 + 2 = 12 kg.
  The spring shortens by y: C = c = 4000 N/m; statics c f_st = (m6 − m1) g (f_st = 2.45 mm,
  stretched) clears the linear terms, and no weight changes height to second order.
  k = sqrt(4000/12) = 18.26 1/s, T = 0.3441 s. Every given enters: m1, m5, i'_x, m6 through A,
  c through C; y0 = 0, ẏ0 = 6 cm/s give a = ẏ0/k = 0.3286 cm.
assumed:
  r: {value: 5, unit: cm, why: "hub radius of disk 5 (i'_x = r√3): only i'_x/r enters, r cancels", changes_answer: false}
cancels:
  r: "ω5 = ẏ/r and J5 = m5 (r√3)²: T5 = 3 m5 ẏ²/2 whatever r"
scene:
  title: "8.5 variant 24"
  parameters: {m1: kg, m345: kg, m6: kg, c: N/m, r: m, ix_prime: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "5", mass: m345, shape: gyration, gyration: ix_prime}
    - {name: "6", mass: m6}
  connections:
    - {kind: fixed, body: "5", x: 0, y: 0}
    - {kind: slides, body: "1", x: r, y: -0.5, angle: 270, coordinate: y}
    - kind: thread
      name: "1-5"
      segments: [{a: {body: "5", radius: r, side: left}, b: {body: "1"}, angle: 270}]
    - {kind: slides, body: "6", x: -r, y: -0.4, angle: 90}
    - kind: thread
      name: "5-6"
      segments: [{a: {body: "5", radius: r, side: right}, b: {body: "6"}, angle: 270}]
  forces:
    # a point of the (translating) rod 5 cm left of its middle; the anchor on the ceiling above
    # it: e points down (from anchor to the rod)
    - {kind: spring, name: c, body: "6", radius: 0.05, at: 180, angle: 270, c: c}
