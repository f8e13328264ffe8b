# Task 8.5, variant 30: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "30"
title: "Load 1 over block 2 pulls the centre of disk 5, which rolls on rails on its shaft; the spring's thread is wound on the top of the shaft"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed horizontal
  axis). The thread leaves the top of block 2 horizontally to the left and is tied to the centre
  of disk 5. Disk 5 (radius of gyration i'_x = r√2) rolls without sliding on its shaft of radius
  r along two horizontal rails, the disk itself hanging between them. A second thread, wound on
  the shaft, leaves it at the top and runs horizontally left to a spring fixed to a wall; at rest
  the spring is stretched.
assumptions:
  - "Disk 5 rolls on its shaft of radius r and the spring's thread is wound on the same shaft (i'_x = r√2 > r: the mass lies outside the shaft); r cancels, only i'_x/r enters."
  - "Block 2 is a solid homogeneous disk; its radius r2 cancels (drawn size only)."
  - "No sliding on the rails; the threads are weightless and do not slip; threads and spring stay horizontal."
reasoning: >-
  The row gives m1, m2, m5 with i'_x = r√2 and c: a wheel on a shaft rolling on rails, pulled at
  its centre by load 1 over block 2 and held by a spring, uses them all. v_C5 = ẏ, ω5 = ẏ/r,
  ω2 = ẏ/r2: A = m1 + m2/2 + m5 (1 + i'_x²/r²) = 1 + 1 + 9 = 11 kg. The top of the shaft, 2r above
  the contact with the rails, moves 2y, so the spring stretches by λ = 2y: C = 4c = 16000 N/m;
  statics (moments about the contact) G1 r = c f_st 2r, f_st = 1.23 mm. k = sqrt(16000/11) =
  38.14 1/s, T = 0.1647 s. Every given enters: m1, m2, m5, i'_x through A, c through C;
  y0 = 0.3 cm, ẏ0 = 7 cm/s give a = sqrt(y0² + (ẏ0/k)²) = 0.3517 cm.
assumed:
  r: {value: 4, unit: cm, why: "shaft radius of disk 5 (i'_x = r√2): only i'_x/r enters, r cancels", changes_answer: false}
  r2: {value: 10, unit: cm, why: "solid disk 2: its radius cancels (drawn size only)", changes_answer: false}
cancels:
  r: "ω5 = ẏ/r and J5 = m5 (r√2)²: T5 = 3 m5 ẏ²/2 whatever r; the top of the shaft moves 2y whatever r"
  r2: "a solid disk pulley: T2 = m2 ẏ²/4 whatever r2"
scene:
  title: "8.5 variant 30"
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
    # the spring's thread leaves the top of the shaft; the anchor on the wall to the left:
    # e points right (from anchor to the shaft)
    - {kind: spring, name: c, body: "5", radius: r, at: 90, angle: 0, c: c}
