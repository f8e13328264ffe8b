# Task 8.5, variant 17: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "17"
title: "Block 2 with rod 6 welded across it as a diameter; load 1 on one side, a vertical spring on the other"
picture: >-
  Block 2 (a solid disk on a fixed horizontal axis) carries rod 6 welded across its face along a
  diameter, the rod's middle on the axis (its length is the block's diameter, 2 r2). Load 1 hangs
  on a vertical thread from the right of block 2; a second thread, wound on the left of the block,
  goes straight down to a vertical spring anchored to the floor. At rest the spring is stretched
  and balances the weight of load 1.
assumptions:
  - "The row gives m6 but no l: rod 6 is taken as a diameter of block 2 (l = 2 r2), welded to it with its centre on the axis, so its length is fixed by the block and is not a given."
  - "Block 2 is a solid homogeneous disk; its radius r2 cancels (drawn size only)."
  - "The threads are weightless and do not slip; the spring stays vertical (small vibrations)."
reasoning: >-
  The row has bodies 1, 2, 6 and a spring but no length, so rod 6 must enter through a ratio that
  needs no l: a rod welded to block 2 as its diameter turns with it, its centre on the axis.
  With ω2 = ω6 = ẏ/r2: T2 = (m2 r2²/2) ω²/2, T6 = (m6 (2r2)²/12) ω²/2, so A = m1 + m2/2 + m6/3 =
  1 + 1 + 0.6667 = 2.667 kg (r2 cancels). The spring end rises by λ = r2 sin φ ≈ y, so C = c =
  2000 N/m; the static condition c f_st = G1 (f_st = 4.9 mm) removes G1 from Π, and the rod's
  centre stays on the axis (no gravity term). k = sqrt(2000/2.667) = 27.39 1/s, T = 0.2294 s.
  Every given enters: m1, m2, m6 through A, c through C; y0 = 0 and ẏ0 = 5 cm/s give a = ẏ0/k
  = 0.1826 cm.
assumed:
  r2: {value: 10, unit: cm, why: "solid disk 2 (and rod 6 = its diameter): the radius cancels", changes_answer: false}
cancels:
  r2: "ω = ẏ/r2 with J2 = m2 r2²/2 and J6 = m6 (2 r2)²/12: T = (m1 + m2/2 + m6/3) ẏ²/2"
scene:
  title: "8.5 variant 17"
  parameters: {m1: kg, m2: kg, m6: kg, c: N/m, r2: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "6", mass: m6, shape: rod, length: 2*r2}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.5, angle: 270, coordinate: y}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
    - {kind: carried, body: "6", carrier: "2", radius: 0, angle: 0, rigid: true}
  forces:
    # the thread's tangent point on the left of block 2; the anchor on the floor below: e points up
    - {kind: spring, name: c, body: "2", radius: r2, at: 180, angle: 90, c: c}
