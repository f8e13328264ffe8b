# Task 8.5, variant 28: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "28"
title: "Load 1 over block 2 unwinds a thread from the top of the shaft of disk 5, which rolls on horizontal rails; a spring at its centre"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed horizontal
  axis). The thread leaves the top of block 2 horizontally to the left and is wound on the shaft
  (radius r) of disk 5, leaving it at the top. Disk 5 (radius of gyration i'_x = r√3) rolls
  without sliding on its shaft along two horizontal rails, the disk itself hanging between them.
  A horizontal spring joins the centre of disk 5 to a wall on its left; at rest it is stretched.
assumptions:
  - "Disk 5 rolls on its shaft of radius r and the thread is wound on the same shaft (i'_x = r√3 > r: the mass lies outside the shaft); r cancels, only i'_x/r enters."
  - "Block 2 is a solid homogeneous disk; its radius r2 cancels (drawn size only)."
  - "No sliding on the rails; the thread is weightless and does not slip; thread and spring stay horizontal."
reasoning: >-
  The row gives m1, m2, m5 with i'_x = r√3 and c: a wheel on a shaft rolling on rails, driven by
  load 1 over block 2, uses them all. The thread leaves the shaft at its top, 2r above the
  contact with the rails, so v_C5 = ẏ/2 and ω5 = ẏ/(2r); ω2 = ẏ/r2. A = m1 + m2/2 +
  m5 (1 + i'_x²/r²)/4 = 1 + 1 + 3 = 5 kg. The spring at the centre stretches by y/2: C = c/4 =
  1000 N/m; statics (moments about the contact) c f_st r = 2 G1 r, f_st = 4.9 mm. k = sqrt(1000/5)
  = 14.14 1/s, T = 0.4443 s. Every given enters: m1, m2, m5, i'_x through A, c through C;
  y0 = 0.2 cm, ẏ0 = 0 give a = 0.2 cm.
assumed:
  r: {value: 4, unit: cm, why: "shaft radius of disk 5 (i'_x = r√3): only i'_x/r enters, r cancels", changes_answer: false}
  r2: {value: 10, unit: cm, why: "solid disk 2: its radius cancels (drawn size only)", changes_answer: false}
cancels:
  r: "v5 = ẏ/2, ω5 = ẏ/(2r), J5 = m5 (r√3)²: T5 = m5 ẏ²/2 whatever r"
  r2: "a solid disk pulley: T2 = m2 ẏ²/4 whatever r2"
scene:
  title: "8.5 variant 28"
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
    # the rails are at y = r2 - 2r, so the top of the shaft is level with the top of block 2
    - {kind: rolls, body: "5", x: -0.6, y: r2 - r, angle: 0, radius: r}
    - kind: thread
      name: "5-2"
      segments: [{a: {body: "5", radius: r, side: left}, b: {body: "2", radius: r2, side: left}, angle: 0}]
  forces:
    # anchor on the wall to the left of the centre: e points right (from anchor to the centre)
    - {kind: spring, name: c, body: "5", angle: 0, c: c}
