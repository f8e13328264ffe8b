# Task 8.5, variant 10: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "10"
title: "Block 2 with an upright rod 6 welded to it; a horizontal spring at the rod's upper end"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed axis). Rod 6
  is welded to block 2 with its lower end on the axis and stands vertically up (an inverted
  pendulum). A horizontal spring joins the upper end A of the rod to a wall on the left; at rest it
  is stretched and pulls A to the left, balancing the moment of the load's weight.
assumptions:
  - "Block 2 is a solid homogeneous disk of radius r2 = l/4, as in the worked example; r2 does not cancel."
  - "Rod 6 is thin and homogeneous, welded to block 2, vertical at rest."
  - "The spring stays horizontal (small vibrations); the thread does not slip."
reasoning: >-
  The row gives block 2, rod 6 (l) and c only: the worked example's block 2 with its upright
  welded rod, without disk 4, the spring moved to the top of the rod. With φ = y/r2 = 4y/l:
  A = m1 + m2/2 + 16 m6/3 = 1 + 1 + 16 = 18 kg. A moves by λ = l sin φ ≈ 4y (16c) and the upright
  rod's centre sinks by (l/2)(1 − cos φ) (−8 G6/l, as in Fig. 119): C = 16c − 8G6/l = 51200 −
  392.4 = 50808 N/m > 0 (stable); the static equation 4c f_st = G1 removes G1. Then
  k = sqrt(50808/18) = 53.13 1/s, T = 0.1183 s. Every given enters: m1, m2, m6 in A, l in A
  (l/r2) and C (G6/l), c in C.
assumed:
  r2: {value: 15, unit: cm, why: "r2 = l/4 as in the worked example (Fig. 119): phi = 4y/l", changes_answer: true}
scene:
  title: "8.5 variant 10"
  parameters: {m1: kg, m2: kg, m6: kg, l: m, c: N/m, r2: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "6", mass: m6, shape: rod, length: l}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.5*l, angle: 270, coordinate: y}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
    - {kind: carried, body: "6", carrier: "2", radius: l/2, angle: 90, rigid: true}
  forces:
    # A is l/2 above the rod's centre; the anchor on the left wall: e points right.
    - {kind: spring, name: A, body: "6", radius: l/2, at: 90, angle: 0, c: c}
