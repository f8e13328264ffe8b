# Task 8.5, variant 15: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 3 at (0, 0).
task: "8.5"
variant: "15"
title: "Block 3 with a hanging rod 6 welded to it; a horizontal spring at the middle of the rod"
picture: >-
  Block 3 is a wheel on a fixed horizontal axis: load 1 hangs on a vertical thread wound on the
  right of its hub (radius r), just below the hub; the wheel's mass is mostly in a rim beyond the hub. Rod 6 is welded
  to block 3 with its upper end on the axis and hangs vertically down. A horizontal spring joins the
  middle K of the rod to a wall on the right; at rest it is stretched and pulls K to the right,
  balancing the moment of the load's weight.
assumptions:
  - "Block 3 has the radius of gyration i_x = r·sqrt(3) given in the row, r being the radius of the hub that carries load 1 (r = l/4, as r2 = l/4 in the worked example); r does not cancel because of the rod."
  - "Rod 6 is thin and homogeneous, welded to block 3, vertical at rest."
  - "The spring stays horizontal (small vibrations); the thread does not slip."
reasoning: >-
  The row gives block 3 (m3, i_x = r·sqrt(3), no block 2) and rod 6 of length l, so block 3 plays
  the worked example's pulley 2 and carries the welded rod; i_x > r means a wheel whose mass lies
  outside the hub of radius r carrying the load. With φ = y/r = 4y/l: A = m1 + m3 i_x²/r² +
  m6 l²/(3r²) = 1 + 2·3 + 2·16/3 = 17.67 kg. K moves by λ = (l/2) sin φ ≈ 2y (4c) and the hanging
  rod's centre rises by (l/2)(1 − cos φ) (+8 G6/l): C = 4c + 8G6/l = 8000 + 392.4 = 8392.4 N/m;
  the static equation 2c f_st = G1 removes G1. Then k = sqrt(8392.4/17.67) = 21.80 1/s,
  T = 0.2883 s. Every given enters: m1, m3 and i_x in A, m6 and l in A and C, c in C.
assumed:
  r: {value: 10, unit: cm, why: "radius of the hub of block 3 carrying load 1; r = l/4 as in the worked example (phi = 4y/l)", changes_answer: true}
scene:
  title: "8.5 variant 15"
  parameters: {m1: kg, m345: kg, m6: kg, l: m, c: N/m, r: m, ix: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "3", mass: m345, shape: gyration, gyration: ix}
    - {name: "6", mass: m6, shape: rod, length: l}
  connections:
    - {kind: fixed, body: "3", x: 0, y: 0}
    # The load hangs just below the hub, above the level of the spring.
    - {kind: slides, body: "1", x: r, y: -0.3*l, angle: 270, coordinate: y}
    - kind: thread
      name: "1-3"
      segments: [{a: {body: "3", radius: r, side: left}, b: {body: "1"}, angle: 270}]
    - {kind: carried, body: "6", carrier: "3", radius: l/2, angle: 270, rigid: true}
  forces:
    # K is the rod's centre; the anchor on the wall to the right: e points left.
    - {kind: spring, name: K, body: "6", angle: 180, c: c}
