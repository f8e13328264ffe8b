# Task 8.5, variant 25: a reconstruction (Figs. 120-122 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md, with the 8.5 differences (coordinate y = the drop of load 1).
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis of block 2 at (0, 0).
task: "8.5"
variant: "25"
title: "As in the worked example: block 2 carries the upright rod 6, whose tip drives rolling disk 4 through link 7; spring at K"
picture: >-
  Load 1 hangs on a vertical thread from the right of block 2 (a solid disk on a fixed horizontal
  axis, r2 = l/4). Rod 6 (length l) is welded to block 2 with its lower end on the axis and stands
  vertically up. The massless horizontal link 7 joins the upper end A of the rod to the top B of
  disk 4 (radius r4), which rolls without sliding on a horizontal floor to the right. A horizontal
  spring joins the point K of the rod, 3l/4 above the axis, to a wall on the left; at rest it is
  stretched and its moment balances that of the load's weight.
assumptions:
  - "The bodies and data are those of the worked example (Fig. 119), so its mechanism is kept: r2 = l/4, K at 3l/4 from the axis, link 7 from A to the top of disk 4; v_B = v_A (small vibrations)."
  - "Block 2 and disk 4 are solid homogeneous disks; the given r4 only sizes the drawing: it cancels, as in the example."
  - "Rod 7 is massless; the spring stays horizontal; the thread is weightless and does not slip."
reasoning: >-
  Row 25 has exactly the example's bodies (1, 2, 4, 6, link 7, a spring) with l, so the example's
  scene is kept. φ = y/r2 = 4y/l, v_A = lφ̇ = 4ẏ, v_C4 = v_B/2 = 2ẏ, ω4 = 2ẏ/r4: A = m1 + m2/2 +
  16 m6/3 + 6 m4 = 1 + 1 + 5.333 + 12 = 19.33 kg. λ_K = (3l/4) sin φ ≈ 3y, and the rod's centre
  sinks by (l/2)(1 − cos φ): C = 9c − 8G6/l = 36000 − 261.6 = 35738.4 N/m > 0; statics
  3 c f_st = G1 (f_st = 0.82 mm). k = sqrt(35738.4/19.33) = 43.00 1/s, T = 0.1461 s. m1, m2, m4, m6
  enter A, l and c enter C; r4 cancels (a rolling solid disk: T4 = (3/4) m4 v_C²). y0 = 0.2 cm,
  ẏ0 = 5 cm/s give a = sqrt(y0² + (ẏ0/k)²) = 0.2314 cm.
assumed:
  r2: {value: 7.5, unit: cm, why: "r2 = l/4 as in the worked example (Fig. 119): phi = 4y/l", changes_answer: true}
cancels:
  r4: "a solid disk rolling, driven at its top: v_C = v_B/2, T4 = (3/4) m4 v_C² whatever r4 (as in the worked example)"
scene:
  title: "8.5 variant 25"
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
    # the floor is at y = l - 2 r4, so the top B of disk 4 is level with the tip A of the rod
    - {kind: rolls, body: "4", x: 1.5*l, y: l - r4, angle: 0, radius: r4}
    - kind: thread
      name: "7 (link A-B, massless)"
      segments: [{a: {body: "2", radius: l, side: left}, b: {body: "4", radius: r4, side: left}, angle: 0}]
  forces:
    # K is l/4 above the rod's centre; the anchor on the wall to the left: e points right
    - {kind: spring, name: K, body: "6", radius: l/4, at: 90, angle: 0, c: c}
