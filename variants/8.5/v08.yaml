# Task 8.5, variant 8: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "8"
title: "Load 1 over block 2 pulls disk 4 rolling on a table; a horizontal spring holds the disk's axle"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed axis at the
  edge of a horizontal table). The thread goes over block 2 and runs horizontally to the left, to
  the axle C of disk 4, which rolls without sliding on the table. A horizontal spring joins C to a
  wall on the left; at rest it is stretched by the weight of the load.
assumptions:
  - "Block 2 is a solid homogeneous disk on a fixed axis; its radius (not given) cancels."
  - "Body 4 (the m3, m4, m5 column: no i_x, i'_x or r4 given) is a solid homogeneous disk rolling without sliding; its radius (not given) cancels."
  - "The horizontal branch and the spring stay horizontal; the thread does not slip on block 2."
reasoning: >-
  The row gives block 2, a mass in the m3, m4, m5 column without i_x, i'_x or r4, no rod and no
  length, so no radius may matter: solid disks only, block 2 on a fixed axis and disk 4 rolling,
  both moving with the load's speed. v_C = ẏ, ω4 = ẏ/r4, ω2 = ẏ/r2, so A = m1 + m2/2 + (3/2) m4 =
  1 + 1.5 + 3 = 5.5 kg. The spring stretches by λ = y, so C = c = 4000 N/m (the load's weight is
  linear in y and is removed by the static equation c f_st = G1; the disk moves horizontally).
  Then k = sqrt(4000/5.5) = 26.97 1/s, T = 0.2330 s. Every given enters: m1, m2, m4 in A, c in C.
assumed:
  r2: {value: 10, unit: cm, why: "solid disk on a fixed axis: its radius cancels (drawn size only)", changes_answer: false}
  r4: {value: 10, unit: cm, why: "solid rolling disk: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.5 variant 8"
  parameters: {m1: kg, m2: kg, m345: kg, c: N/m, r2: m, r4: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "4", mass: m345, shape: disk, radius: r4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.5, angle: 270, coordinate: y}
    - {kind: rolls, body: "4", x: -0.5, y: r2, angle: 0, radius: r4}
    - kind: thread
      name: "4-2-1"
      segments:
        - {a: {body: "4"}, b: {body: "2", radius: r2, side: left}, angle: 0}
        - {a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}
  forces:
    # The anchor on the left wall: e points right (from the anchor to C).
    - {kind: spring, name: K, body: "4", angle: 0, c: c}
