# Task 8.5, variant 2: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "2"
title: "The worked example's mechanism: block 2 with an upright rod 6 driving a rolling disk 4"
picture: >-
  As in Fig. 119: load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a
  fixed axis). Rod 6 is welded to block 2 with its lower end on the axis and stands vertically up.
  Its upper end A is joined by the horizontal massless rod 7 to the top point B of disk 4, which
  rolls without sliding on a horizontal floor to the right. A horizontal spring, anchored to a wall
  on the left, is attached to the rod at K, 3l/4 above the axis; at rest it is stretched.
assumptions:
  - "Block 2 is a solid homogeneous disk of radius r2 = l/4, as in the worked example (φ = 4y/l); r2 does not cancel."
  - "Disk 4 is a solid homogeneous disk rolling without sliding; link 7 stays horizontal (small vibrations: v_B = v_A)."
  - "The spring stays horizontal; the thread is weightless and does not slip."
reasoning: >-
  The row has every body of the worked example (1, 2, 4, 6) plus r4, so the mechanism is Fig. 119
  itself with l = 0.5 m. With φ = y/r2 = 4y/l: v_A = l φ̇ = 4ẏ, v_C = v_A/2 = 2ẏ, ω4 = v_C/r4, so
  A = m1 + m2/2 + 16 m6/3 + 6 m4 = 1 + 1 + 16 + 12 = 30 kg. K moves by λ = (3l/4) sin φ ≈ 3y and
  the rod's centre sinks by h = (l/2)(1 − cos φ) = 4y²/l, so C = 9c − 8 G6/l = 36000 − 470.9 =
  35529 N/m (stable), and the static equation 3c f_st = G1 removes G1. Then k = sqrt(35529/30) =
  34.41 1/s, T = 0.1826 s. The radius r4 of the solid disk cancels (T4 = 3 m4 v_C²/4 whatever r4);
  m1, m2, m4, m6 enter A, l enters A through l/r2 = 4 and C through G6/l, c enters C.
assumed:
  r2: {value: 12.5, unit: cm, why: "r2 = l/4 as in the worked example (Fig. 119): phi = 4y/l", changes_answer: true}
cancels:
  r4: "disk 4 is a solid homogeneous disk rolling without sliding: T4 = (3/4) m4 v_C^2 does not depend on its radius"
scene:
  title: "8.5 variant 2"
  parameters: {m1: kg, m2: kg, m345: kg, m6: kg, l: m, r4: m, c: N/m, r2: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "6", mass: m6, shape: rod, length: l}
    - {name: "4", mass: m345, shape: disk, radius: r4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -l, angle: 270, coordinate: y}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
    - {kind: carried, body: "6", carrier: "2", radius: l/2, angle: 90, rigid: true}
    - {kind: rolls, body: "4", x: 1.5*l, y: l - r4, angle: 0, radius: r4}
    - kind: thread
      name: "7 (link A-B, massless)"
      segments: [{a: {body: "2", radius: l, side: left}, b: {body: "4", radius: r4, side: left}, angle: 0}]
  forces:
    # K is l/4 above the rod's centre; the anchor on the left wall: e points right (anchor to K).
    - {kind: spring, name: K, body: "6", radius: l/4, at: 90, angle: 0, c: c}
