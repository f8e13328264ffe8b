# Task 8.5, variant 4: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "4"
title: "Block 2 with a hanging rod 6; rod 7 from its lower end drives rolling disk 4, held by a spring"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed axis). Rod 6
  is welded to block 2 with its upper end on the axis and hangs vertically down. Its lower end A is
  pinned to the massless horizontal rod 7, whose other end is pinned to the centre C of disk 4;
  disk 4 rolls without sliding on the horizontal floor to the right of the rod. A horizontal spring
  joins C to a wall further right; at rest it is stretched.
assumptions:
  - "Block 2 is a solid homogeneous disk of radius r2 = l/4, as in the worked example; r2 does not cancel."
  - "Body 4 (the m3, m4, m5 column: no i_x, i'_x or r4 is given) is a solid homogeneous disk rolling without sliding; as in the worked example its radius r4 (not given) cancels."
  - "Rod 7 and the spring stay horizontal (small vibrations); the thread does not slip."
reasoning: >-
  The row gives block 2, rod 6 (l), a mass in the m3, m4, m5 column without i_x, i'_x or r4 and c:
  as in the worked example that is a solid disk 4 whose radius is not needed, so a rolling disk 4
  driven by the rod through link 7, here from the lower end of a hanging rod. With φ = y/r2 = 4y/l:
  v_C = v_A = l φ̇ = 4ẏ, ω4 = v_C/r4, so A = m1 + m2/2 + 16 m6/3 + (3/2)·16 m4 = 1 + 1 + 10.667 + 72 =
  84.67 kg. The spring stretches by λ = l sin φ ≈ 4y (16c) and the hanging rod's centre rises by
  (l/2)(1 − cos φ), which adds 8 G6/l: C = 16c + 8G6/l = 57600 + 261.6 = 57862 N/m; the static
  equation 4c f_st = G1 removes G1. Then k = sqrt(57862/84.67) = 26.14 1/s, T = 0.2403 s. Every
  given enters: m1, m2, m4, m6 in A, l in A (l/r2) and C (G6/l), c in C; r4 cancels.
assumed:
  r2: {value: 15, unit: cm, why: "r2 = l/4 as in the worked example (Fig. 119): phi = 4y/l", changes_answer: true}
  r4: {value: 10, unit: cm, why: "solid rolling disk: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.5 variant 4"
  parameters: {m1: kg, m2: kg, m345: kg, m6: kg, l: m, c: N/m, r2: m, r4: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "6", mass: m6, shape: rod, length: l}
    - {name: "4", mass: m345, shape: disk, radius: r4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.5*l, angle: 270, coordinate: y}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
    - {kind: carried, body: "6", carrier: "2", radius: l/2, angle: 270, rigid: true}
    - {kind: rolls, body: "4", x: l, y: -l, angle: 0, radius: r4}
    - kind: thread
      name: "7 (link A-C, massless)"
      segments: [{a: {body: "2", radius: l, side: right}, b: {body: "4"}, angle: 0}]
  forces:
    # The anchor on the wall to the right of C: e points left (from anchor to C).
    - {kind: spring, name: K, body: "4", angle: 180, c: c}
