# Task 8.5, variant 22: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "22"
title: "Load 1 over block 2 pulls the axle of disk 5, which rolls on horizontal rails on its shaft; a horizontal spring"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed horizontal
  axis). The thread leaves the top of block 2 horizontally to the left and is tied to the centre
  of disk 5. Disk 5 (radius of gyration i'_x = r√2) rolls without sliding on its shaft of radius
  r along two horizontal rails, the disk itself hanging between them. A horizontal spring joins
  the centre of disk 5 to a wall on its left; at rest it is stretched and balances the load.
assumptions:
  - "Disk 5 rolls on its shaft of radius r (i'_x = r√2 > r: the mass lies outside the shaft); r cancels, only i'_x/r enters."
  - "Block 2 is a solid homogeneous disk; its radius r2 cancels (drawn size only)."
  - "No sliding on the rails; the thread is weightless and does not slip on block 2; thread and spring stay horizontal."
reasoning: >-
  The row gives m1, m2, m5 with i'_x = r√2 and c: a wheel with a radius of gyration larger than
  its rolling radius is the wheel-and-shaft rolling on rails, pulled at its centre over block 2
  and held by a spring. v_C5 = ẏ, ω5 = ẏ/r, ω2 = ẏ/r2, so A = m1 + m2/2 + m5 (1 + i'_x²/r²) =
  1 + 1 + 12 = 14 kg (r and r2 cancel). The spring stretches by y: C = c = 4000 N/m; statics c f_st
  = G1 (f_st = 2.45 mm) removes G1 from Π, and no weight changes height to second order.
  k = sqrt(4000/14) = 16.90 1/s, T = 0.3717 s. Every given enters: m1, m2, m5, i'_x through A,
  c through C; y0 = 0.1 cm and ẏ0 = 7 cm/s give a = sqrt(y0² + (ẏ0/k)²) = 0.4260 cm.
assumed:
  r: {value: 4, unit: cm, why: "shaft radius of disk 5 (i'_x = r√2): only i'_x/r enters, r cancels", changes_answer: false}
  r2: {value: 10, unit: cm, why: "solid disk 2: its radius cancels (drawn size only)", changes_answer: false}
cancels:
  r: "ω5 = ẏ/r and J5 = m5 (r√2)²: T5 = 3 m5 ẏ²/2 whatever r"
  r2: "a solid disk pulley: T2 = m2 ẏ²/4 whatever r2"
scene:
  title: "8.5 variant 22"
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
    # the rails are at y = r2 - r, so the centre of disk 5 is level with the top of block 2
    - {kind: rolls, body: "5", x: -0.6, y: r2, angle: 0, radius: r}
    - kind: thread
      name: "5-2"
      segments: [{a: {body: "5"}, b: {body: "2", radius: r2, side: left}, angle: 0}]
  forces:
    # anchor on the wall to the left of the centre: e points right (from anchor to the centre)
    - {kind: spring, name: c, body: "5", angle: 0, c: c}
