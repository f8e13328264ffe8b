# Task 8.5, variant 3: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 3 at (0, 0).
task: "8.5"
variant: "3"
title: "Stepped block 3 with a hanging rod 6 welded to it; a vertical spring on the large step"
picture: >-
  Block 3 is a stepped wheel on a fixed horizontal axis: load 1 hangs on a vertical thread wound on
  the right of its small step (radius r); its large step has radius 2r. Rod 6 is welded to block 3
  with its upper end on the axis and hangs vertically down (a pendulum). A vertical spring joins the
  left end of the large step's horizontal diameter to the floor below; at rest it is stretched and
  pulls that point down, balancing the moment of the load's weight.
assumptions:
  - "Block 3 has the radius of gyration i_x = 3r/2 given in the row, r being the radius of the step that carries load 1 (r = l/4, as r2 = l/4 in the worked example); r does not cancel because of the rod."
  - "The large step (radius 2r, drawn) only carries the spring; i_x = 3r/2 = 0.75·(2r) means a rim-heavy wheel."
  - "Rod 6 is thin and homogeneous, hanging vertically down from the axis at rest; the spring stays vertical; the thread does not slip."
reasoning: >-
  The row gives block 3 (m3 with i_x = 3r/2, no block 2) and rod 6 of length l, so block 3 plays
  the worked example's pulley 2 and carries the welded rod; i_x > r says block 3 is bigger than the
  radius r that carries the load, so it is stepped and the spring acts on its large step. With
  φ = y/r = 4y/l: A = m1 + m3 i_x²/r² + m6 l²/(3r²) = 1 + 4·2.25 + 3·16/3 = 26 kg. The spring point
  moves by λ = 2r sin φ ≈ 2y (c·4), and the hanging rod's centre rises by (l/2)(1 − cos φ), which
  adds G6 l/(2r²) = 470.9 N/m: C = 4c + G6 l/(2r²) = 8000 + 470.9 = 8470.9 N/m; the static equation
  c f_st·2r = G1 r removes G1. Then k = sqrt(8470.9/26) = 18.05 1/s, T = 0.3481 s. Every given
  enters: m1, m3, i_x in A, m6 and l in A and C, c in C.
assumed:
  r: {value: 12.5, unit: cm, why: "radius of the step of block 3 carrying load 1; r = l/4 as in the worked example (phi = 4y/l)", changes_answer: true}
scene:
  title: "8.5 variant 3"
  parameters: {m1: kg, m345: kg, m6: kg, l: m, c: N/m, r: m, ix: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "3", mass: m345, shape: gyration, gyration: ix}
    - {name: "6", mass: m6, shape: rod, length: l}
  connections:
    - {kind: fixed, body: "3", x: 0, y: 0}
    - {kind: slides, body: "1", x: r, y: -l, angle: 270, coordinate: y}
    - kind: thread
      name: "1-3"
      segments: [{a: {body: "3", radius: r, side: left}, b: {body: "1"}, angle: 270}]
    - {kind: carried, body: "6", carrier: "3", radius: l/2, angle: 270, rigid: true}
  forces:
    # The left end of the large step's horizontal diameter; the anchor on the floor below (e up).
    - {kind: spring, name: K, body: "3", radius: 2*r, at: 180, angle: 90, c: c}
