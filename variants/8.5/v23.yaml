# Task 8.5, variant 23: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "23"
title: "Load 1 over block 2 pulls rolling disk 4, which carries the upright rod 6 fixed to it; a horizontal spring"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed horizontal
  axis). The thread leaves the top of block 2 horizontally to the left and is tied to the axle of
  disk 4 (radius r4), which rolls without sliding on a horizontal floor. Rod 6 is rigidly fixed to
  disk 4 with its lower end at the disk's centre and stands vertically up. A horizontal spring
  joins the axle of disk 4 to a wall on the left; at rest it is stretched and balances the load.
assumptions:
  - "Rod 6 is rigidly fixed to disk 4 (as the statement says for variant 23), its end at the centre of the disk, upright at rest: an inverted pendulum on the rolling disk."
  - "Block 2 is a solid homogeneous disk; its radius r2 cancels (drawn size only)."
  - "Disk 4 rolls without sliding; the thread is weightless and does not slip; thread and spring stay horizontal."
reasoning: >-
  The row gives l, r4, m1, m2, m4, m6 and c, and the statement fixes rod 6 to disk 4, so disk 4,
  pulled by load 1 over block 2, rolls and turns the rod with it; r4 enters because the rod turns
  at ω = ẏ/r4. v_C = ẏ, ω4 = ẏ/r4 = 5ẏ; the rod's centre, l/2 above C, moves at ẏ (1 + l/(2 r4)) =
  2ẏ. A = m1 + m2/2 + 3 m4/2 + m6 (1 + l/(2 r4))² + m6 l²/(12 r4²) = 1 + 1 + 3 + 12 + 1 = 18 kg.
  The spring stretches by y (c = 4000 N/m); the rod's centre sinks by (l/2)(1 − cos φ), φ = y/r4,
  taking m6 g l/(2 r4²) = 147.15 N/m: C = 3852.85 N/m > 0. Statics c f_st = G1 (f_st = 2.45 mm).
  k = sqrt(3852.85/18) = 14.63 1/s, T = 0.4295 s. Every given enters A or C (r2 cancels); y0 = 0.3 cm,
  ẏ0 = 0 give a = 0.3 cm.
assumed:
  r2: {value: 10, unit: cm, why: "solid disk 2: its radius cancels (drawn size only)", changes_answer: false}
cancels:
  r2: "a solid disk pulley: T2 = m2 ẏ²/4 whatever r2"
scene:
  title: "8.5 variant 23"
  parameters: {m1: kg, m2: kg, m345: kg, m6: kg, l: m, r4: m, c: N/m, r2: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "4", mass: m345, shape: disk, radius: r4}
    - {name: "6", mass: m6, shape: rod, length: l}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.5, angle: 270, coordinate: y}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
    # the floor is at y = r2 - r4, so the axle of disk 4 is level with the top of block 2
    - {kind: rolls, body: "4", x: -0.8, y: r2, angle: 0, radius: r4}
    - kind: thread
      name: "4-2"
      segments: [{a: {body: "4"}, b: {body: "2", radius: r2, side: left}, angle: 0}]
    - {kind: carried, body: "6", carrier: "4", radius: l/2, angle: 90, rigid: true}
  forces:
    # anchor on the wall to the left of the axle: e points right (from anchor to the axle)
    - {kind: spring, name: c, body: "4", angle: 0, c: c}
