# Task 8.5, variant 19: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "19"
title: "Block 2 with rod 6 welded to it standing up; a horizontal spring at the rod's middle"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed horizontal
  axis, r2 = l/2). Rod 6 is welded to block 2 with its lower end on the axis and stands vertically
  up. A horizontal spring joins the middle K of the rod (l/2 above the axis) to a wall on the
  left. At rest the spring is stretched and its moment balances that of the load's weight.
assumptions:
  - "Block 2 is a solid homogeneous disk of radius r2 = l/2 (the row gives no r2); r2 does not cancel: it is the load's lever against the rod."
  - "Rod 6 is thin and homogeneous, welded to block 2 with its end on the axis, standing vertically up at rest (as in the worked example)."
  - "The spring stays horizontal (small vibrations); the thread is weightless and does not slip."
reasoning: >-
  The row gives l, m1, m2, m6 and c, the bodies of the worked example without disk 4, so block 2
  carries the welded rod 6 standing up, as in the example; its weight lowers the stiffness.
  With φ = y/r2 = 2y/l: A = m1 + m2/2 + m6 l²/(3 r2²) = 1 + 0.5 + 1.333 = 2.833 kg. K moves
  horizontally by λ = (l/2) sin φ ≈ y, so the spring gives c = 3200 N/m; the rod's centre sinks by
  (l/2)(1 − cos φ) ≈ (l/4) φ², taking m6 g l/(2 r2²) = 98.1 N/m: C = 3101.9 N/m > 0 (stable). The
  static condition c f_st l/2 = G1 r2 (f_st = 3.07 mm) removes G1 from Π. k = sqrt(3101.9/2.833)
  = 33.09 1/s, T = 0.1899 s. Every given enters: m1, m2, m6 through A, l through the rod's inertia
  and the pendulum term, c through C; y0 = 0.1 cm and ẏ0 = 0 give a = 0.1 cm.
assumed:
  r2: {value: 10, unit: cm, why: "r2 = l/2: the rod's middle K moves with the load (λ = y)", changes_answer: true}
scene:
  title: "8.5 variant 19"
  parameters: {m1: kg, m2: kg, m6: kg, l: m, c: N/m, r2: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "6", mass: m6, shape: rod, length: l}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.5, angle: 270, coordinate: y}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
    - {kind: carried, body: "6", carrier: "2", radius: l/2, angle: 90, rigid: true}
  forces:
    # K is the rod's centre; the anchor on the wall to its left: e points right (anchor to K)
    - {kind: spring, name: K, body: "6", angle: 0, c: c}
