# Task 8.5, variant 16: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "16"
title: "Load 1 over block 2 pulls rolling disk 4 against a horizontal spring"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed horizontal
  axis). The thread leaves the top of block 2 horizontally to the left and is tied to the axle of
  disk 4, which rolls without sliding on a horizontal table at the height of the pulley's top. A
  horizontal spring joins the axle of disk 4 to a wall on its left. At rest the spring is
  stretched and balances the weight of load 1.
assumptions:
  - "The row gives m1, m2, m3,4,5 and c only and no l, i_x, i'_x or r4: the body of the shared mass column is taken as the solid disk 4 (its radius r4 is then not needed: it cancels)."
  - "Block 2 and disk 4 are solid homogeneous disks; their radii r2 and r4 cancel (drawn sizes only)."
  - "Disk 4 rolls without sliding; the thread is weightless, inextensible and does not slip on block 2; the spring stays horizontal."
reasoning: >-
  With only masses of bodies 1, 2 and one of 3-5 and a stiffness, the simplest system that uses
  every given is the textbook pulley-and-rolling-cylinder: load 1 over block 2 pulls the centre of
  disk 4, held by a spring. Kinematics: ω2 = ẏ/r2, v_C4 = ẏ, ω4 = ẏ/r4, so A = m1 + m2/2 + 3 m4/2
  = 1 + 1 + 4.5 = 6.5 kg (both radii cancel). The spring stretches by λ = y, so C = c = 3200 N/m;
  the static condition c f_st = G1 (f_st = 3.07 mm) removes G1 from Π, and no weight changes height
  to second order. k = sqrt(3200/6.5) = 22.19 1/s, T = 2π/k = 0.2832 s. Every given enters: m1, m2,
  m4 through A, c through C; y0 and ẏ0 fix the amplitude a = sqrt(y0² + (ẏ0/k)²) = 0.4039 cm.
assumed:
  r2: {value: 10, unit: cm, why: "solid disk 2: its radius cancels (drawn size only)", changes_answer: false}
  r4: {value: 8, unit: cm, why: "solid disk 4 (the row gives no r4): its radius cancels", changes_answer: false}
cancels:
  r2: "a solid disk pulley: ω2 = ẏ/r2 and J2 = m2 r2²/2 give T2 = m2 ẏ²/4"
  r4: "a solid disk rolling: T4 = (3/4) m4 v_C², whatever its radius"
scene:
  title: "8.5 variant 16"
  parameters: {m1: kg, m2: kg, m345: kg, c: N/m, r2: m, r4: m}
  coordinates: [y]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "4", mass: m345, shape: disk, radius: r4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.5, angle: 270, coordinate: y}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
    # the table top is at y = r2 - r4, so the axle of disk 4 is level with the top of block 2
    - {kind: rolls, body: "4", x: -0.6, y: r2, angle: 0, radius: r4}
    - kind: thread
      name: "4-2"
      segments: [{a: {body: "4"}, b: {body: "2", radius: r2, side: left}, angle: 0}]
  forces:
    # anchor on the wall to the left of the axle: e points right (from anchor to the axle)
    - {kind: spring, name: c, body: "4", angle: 0, c: c}
