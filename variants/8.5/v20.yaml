# Task 8.5, variant 20: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "20"
title: "Block 2 with rod 6 welded to it hanging down (a pendulum); load 1 and a vertical spring on the block's rim"
picture: >-
  Block 2 (a solid disk on a fixed horizontal axis, r2 = l/4) carries rod 6, welded to it with its
  upper end on the axis and hanging vertically down. Load 1 hangs on a vertical thread from the
  right of block 2; a second thread, wound on the left of the block, goes straight down to a
  vertical spring anchored to the floor. At rest the spring is stretched and balances the load.
assumptions:
  - "Block 2 is a solid homogeneous disk of radius r2 = l/4, as in the worked example (the row gives no r2); r2 does not cancel: it sets ω6 = ẏ/r2 and the pendulum term."
  - "Rod 6 is thin and homogeneous, welded to block 2 with its end on the axis, hanging vertically at rest."
  - "The threads are weightless and do not slip; the spring stays vertical (small vibrations)."
reasoning: >-
  The row gives the worked example's l, m1, m2, m6 and c without disk 4, so block 2 carries a
  welded rod 6; here it hangs down, a pendulum whose weight stiffens the system, and the spring
  acts on the block's rim. With φ = y/r2 = 4y/l: A = m1 + m2/2 + m6 l²/(3 r2²) = 1 + 1 + 16 = 18 kg.
  The spring's thread end rises by λ = r2 sin φ ≈ y: c = 2000 N/m; the rod's centre rises by
  (l/2)(1 − cos φ) ≈ (l/4) φ², adding m6 g l/(2 r2²) = 8 G6/l = 470.9 N/m: C = 2470.9 N/m. The
  static condition c f_st = G1 (f_st = 4.9 mm) removes G1 from Π. k = sqrt(2470.9/18) = 11.72 1/s,
  T = 0.5363 s. Every given enters: m1, m2, m6 through A, l through the rod's inertia and the
  pendulum term, c through C; y0 = 0.4 cm, ẏ0 = 7 cm/s give a = sqrt(y0² + (ẏ0/k)²) = 0.7190 cm.
assumed:
  r2: {value: 12.5, unit: cm, why: "r2 = l/4 as in the worked example (Fig. 119): phi = 4y/l", changes_answer: true}
scene:
  title: "8.5 variant 20"
  parameters: {m1: kg, m2: kg, m6: kg, l: m, c: N/m, r2: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "6", mass: m6, shape: rod, length: l}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.7, angle: 270, coordinate: y}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
    - {kind: carried, body: "6", carrier: "2", radius: l/2, angle: 270, rigid: true}
  forces:
    # the thread's tangent point on the left of block 2; the anchor on the floor below: e points up
    - {kind: spring, name: c, body: "2", radius: r2, at: 180, angle: 90, c: c}
