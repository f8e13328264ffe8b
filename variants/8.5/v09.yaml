# Task 8.5, variant 9: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "9"
title: "Block 2 with a hanging rod 6 welded to it; a horizontal spring at the rod's lower end"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed axis). Rod 6
  is welded to block 2 with its upper end on the axis and hangs vertically down (a pendulum). A
  horizontal spring joins the lower end B of the rod to a wall on the right; at rest it is
  stretched and pulls B to the right, balancing the moment of the load's weight.
assumptions:
  - "Block 2 is a solid homogeneous disk of radius r2 = l/4, as in the worked example; r2 does not cancel."
  - "Rod 6 is thin and homogeneous, welded to block 2, vertical at rest."
  - "The spring stays horizontal (small vibrations); the thread does not slip."
reasoning: >-
  The row gives block 2, rod 6 (l) and c only, so the mechanism is the worked example's block 2
  with its welded rod, without disk 4; here the rod hangs down and the spring holds its lower end.
  With φ = y/r2 = 4y/l: A = m1 + m2/2 + 16 m6/3 = 1 + 1 + 16 = 18 kg. B moves by λ = l sin φ ≈ 4y
  (16c) and the hanging rod's centre rises by (l/2)(1 − cos φ) (+8 G6/l): C = 16c + 8G6/l = 60800
  + 392.4 = 61192 N/m; the static equation 4c f_st = G1 removes G1. Then k = sqrt(61192/18) =
  58.31 1/s, T = 0.1078 s. Every given enters: m1, m2, m6 in A, l in A (l/r2) and C (G6/l), c in C.
assumed:
  r2: {value: 15, unit: cm, why: "r2 = l/4 as in the worked example (Fig. 119): phi = 4y/l", changes_answer: true}
scene:
  title: "8.5 variant 9"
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
    - {kind: carried, body: "6", carrier: "2", radius: l/2, angle: 270, rigid: true}
  forces:
    # B is l/2 below the rod's centre; the anchor on the wall to the right: e points left.
    - {kind: spring, name: B, body: "6", radius: l/2, at: 270, angle: 180, c: c}
