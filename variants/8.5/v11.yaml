# Task 8.5, variant 11: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "11"
title: "Load 1 over block 2 lifts a horizontal rod 6 hung on two equal springs"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed axis). The
  thread goes over block 2 and down on the left to the middle of the horizontal rod 6. The rod hangs
  from the ceiling on two equal vertical springs of stiffness c at its ends, symmetric about the
  thread, so it stays horizontal. At rest the springs are stretched and, with the thread, carry the
  rod's weight.
assumptions:
  - "Block 2 is a solid homogeneous disk on a fixed axis; its radius (not given) cancels."
  - "Rod 6 is hung symmetrically (thread at its middle, one spring at each end), so it moves in translation and its length (not given) does not enter."
  - "Both springs have the stiffness c of the row and stay vertical; the thread does not slip on block 2."
reasoning: >-
  The row gives block 2 and rod 6 without l, so the rod must move in translation and the block's
  radius must cancel: load 1 over the fixed block 2 lifts the rod, which hangs on springs. Load and
  rod move by y (down and up), ω2 = ẏ/r2, so A = m1 + m2/2 + m6 = 1 + 1 + 3 = 5 kg. Each spring
  shortens by y, so C = 2c = 6000 N/m (the weights are linear in y; the static equation
  2c f_st = G6 − G1 = 19.62 N, f_st = 3.27 mm > 0, removes them; G6 > G1, so the springs must hang
  from above). Then k = sqrt(6000/5) = 34.64 1/s, T = 0.1814 s. Every given enters: m1, m2, m6 in
  A, c in C.
assumed:
  r2: {value: 10, unit: cm, why: "solid disk on a fixed axis: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.5 variant 11"
  parameters: {m1: kg, m2: kg, m6: kg, c: N/m, r2: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "6", mass: m6}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.5, angle: 270, coordinate: y}
    - {kind: slides, body: "6", x: -r2, y: -0.4, angle: 90}
    - kind: thread
      name: "6-2-1"
      segments:
        - {a: {body: "2", radius: r2, side: right}, b: {body: "6"}, angle: 270}
        - {a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}
  forces:
    # The springs act on the rod's ends, drawn 15 cm either side of its middle (the rod
    # translates, so that distance is drawn size only). Anchors on the ceiling: e points down.
    - {kind: spring, name: "left", body: "6", radius: 0.15, at: 180, angle: 270, c: c}
    - {kind: spring, name: "right", body: "6", radius: 0.15, at: 0, angle: 270, c: c}
