# Task 8.4, variant 25: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
#
# Thread sides (connections.py): for a segment of direction e the "left" tangent point is on the
# k×e side. Rightward (0°): left = top. Downward (270°): left = the +x side, right = the -x side;
# upward (90°): right = the +x side.
task: "8.4"
variant: "25"
title: "Weight 1 on movable block 2; the thread runs over fixed pulley 3 to the top of roller 4"
picture: >-
  Weight 1 hangs on a vertical thread from the axle of the movable block 2 (a solid disk). A thread
  from the ceiling goes down, under block 2, up to the fixed pulley 3 (a solid disk on a
  horizontal axis at the edge of a horizontal table), over it and horizontally along the table to
  the top of the roller 4, a solid homogeneous cylinder that rolls without slipping on the table.
  The roller and the pulley have equal radii (r3 = r4), so their axes are at the same height and
  the thread between their tops is horizontal.
assumptions:
  - "Bodies 2, 3, 4 are solid homogeneous disks (no radii of gyration are given); their radii cancel. r3 = r4 (the table) makes the thread from the top of roller 4 to the top of pulley 3 horizontal."
  - "Roller 4 rolls on the horizontal table without slipping; the thread is wound on it and leaves it from the top."
  - "All other threads are vertical; no thread slips."
  - "r3 = r4 = 10 cm and R2 = 12 cm are drawing sizes only."
reasoning: >-
  No R/r, gyration radii, P or f are given and r3 = r4 names radii of bodies 3 and 4, so 2, 3, 4
  are solid wheels and weight 1 (6G) is the only load; the ratios must be radius-free: a movable
  block (1:2), a fixed pulley and a roller pulled at its top (2:1). With v1 of weight 1 down:
  v2 = v1, ω2 = v1/R2; the thread runs at 2v1, ω3 = 2v1/r3; the top of roller 4 moves at 2v1, so
  v4 = v1, ω4 = v1/r4. A = m1 + 1.5 m2 + 2 m3 + 1.5 m4 = 6 + 3 + 4 + 1.5 = 14.5 m; the driving
  generalized force Q = G1 + G2 = 8G (the roller moves horizontally), weight 1 descends:
  a1 = 8 g/14.5 = 5.412 m/s²; T(1-2) = G1 − m1 a1 = 6G(1 − 0.55172) = 2.6897 G.
  Every given enters: G1, G2, G3, G4.
assumed:
  r3: {value: 10, unit: cm, why: "pulley 3 is a uniform disk: its radius cancels (drawing only)", changes_answer: false}
  r4: {value: "r3", unit: m, why: "the table's r3 = r4 (roller 4 is a uniform cylinder: its radius cancels)", changes_answer: false}
  R2: {value: 12, unit: cm, why: "block 2 is a uniform disk: its radius cancels (drawing only)", changes_answer: false}
scene:
  title: "8.4 variant 25"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r3: m, r4: m, R2: m}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: r3}
    - {name: "4", mass: m4, shape: disk, radius: r4}
  connections:
    - {kind: fixed, body: "3", x: 0, y: 0}
    - {kind: rolls, body: "4", x: -0.6, y: 0, angle: 0, radius: r4}
    - {kind: slides, body: "2", x: r3 + R2, y: -0.45, angle: 270, rotates: true}
    - {kind: slides, body: "1", x: r3 + R2, y: -0.8, angle: 270, coordinate: q}
    - kind: thread
      name: "4-3-2-ceiling"
      segments:
        - {a: {body: "4", radius: r4, side: left}, b: {body: "3", radius: r3, side: left}, angle: 0}
        - {a: {body: "3", radius: r3, side: left}, b: {body: "2", radius: R2, side: right}, angle: 270}
        - {a: {body: "2", radius: R2, side: right}, b: {}, angle: 90}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2"}, b: {body: "1"}, angle: 270}]
