# Task 8.5, variant 29: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "29"
title: "Load 1 over block 2 turns disk 5 on a fixed axis through a thread on its shaft; a second thread on the shaft goes up to a spring"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed horizontal
  axis). The thread leaves the top of block 2 horizontally to the left and is wound on the shaft
  (radius r) of disk 5, leaving it at the top; disk 5 (radius of gyration i'_x = 4r/3) turns about
  a fixed horizontal axis. A second thread, wound on the same shaft, leaves it on the right and
  goes vertically up to a spring hung from the ceiling. At rest the spring is stretched and its
  moment balances that of the first thread.
assumptions:
  - "Disk 5 is a wheel on a shaft: both threads are wound on the shaft of radius r, its mass lies farther out (i'_x = 4r/3 > r); r cancels (only i'_x/r enters)."
  - "Block 2 is a solid homogeneous disk; its radius r2 cancels (drawn size only)."
  - "The threads are weightless and do not slip; the horizontal thread and the vertical thread with the spring keep their directions (small vibrations)."
reasoning: >-
  The row gives m1, m2, m5 with i'_x = 4r/3 and c: load 1 over block 2 turning disk 5 on a fixed
  axis, held by a spring on the same shaft, uses them all. ω2 = ẏ/r2, ω5 = ẏ/r, so A = m1 + m2/2
  + m5 i'_x²/r² = 1 + 1 + 3·16/9 = 7.333 kg. The spring's thread is pulled down by λ = y: C = c =
  4000 N/m; statics c f_st r = G1 r (f_st = 2.45 mm) removes G1 from Π, and no weight changes
  height to second order. k = sqrt(4000/7.333) = 23.35 1/s, T = 0.2690 s. Every given enters:
  m1, m2, m5, i'_x through A, c through C; y0 = 0, ẏ0 = 7 cm/s give a = ẏ0/k = 0.2997 cm.
assumed:
  r: {value: 4, unit: cm, why: "shaft radius of disk 5 (i'_x = 4r/3): only i'_x/r enters, r cancels", changes_answer: false}
  r2: {value: 10, unit: cm, why: "solid disk 2: its radius cancels (drawn size only)", changes_answer: false}
cancels:
  r: "ω5 = ẏ/r and J5 = m5 (4r/3)²: T5 = (16/9) m5 ẏ²/2 whatever r"
  r2: "a solid disk pulley: T2 = m2 ẏ²/4 whatever r2"
scene:
  title: "8.5 variant 29"
  parameters: {m1: kg, m2: kg, m345: kg, c: N/m, r: m, ix_prime: m, r2: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "5", mass: m345, shape: gyration, gyration: ix_prime}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.5, angle: 270, coordinate: y}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
    # the axis of disk 5 is r below the top of block 2: the top of the shaft is level with it
    - {kind: fixed, body: "5", x: -0.5, y: r2 - r}
    - kind: thread
      name: "5-2"
      segments: [{a: {body: "5", radius: r, side: left}, b: {body: "2", radius: r2, side: left}, angle: 0}]
  forces:
    # the second thread leaves the shaft on its right; the spring is above it on the ceiling:
    # e points down (from anchor to the shaft)
    - {kind: spring, name: c, body: "5", radius: r, at: 0, angle: 270, c: c}
