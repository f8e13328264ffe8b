# Task 8.4, variant 26: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
#
# Thread sides (connections.py): for a segment of direction e the "left" tangent point is on the
# k×e side. Rightward (0°): left = top. Downward (270°): left = the +x side.
task: "8.4"
variant: "26"
title: "Weight 1 hangs over fixed pulley 2; the thread runs horizontally to the top of roller 3"
picture: >-
  The fixed pulley 2 (a solid disk) turns about a horizontal axis at the edge of a horizontal
  table. Weight 1 hangs on its right side. From the top of pulley 2 the thread runs horizontally
  along the table to the top of the roller 3, a solid homogeneous cylinder that rolls without
  slipping on the table. The roller and the pulley have equal radii (r3 = r2), so their axes are
  at the same height and the thread between their tops is horizontal.
assumptions:
  - "Bodies 2 and 3 are solid homogeneous disks (no radii of gyration are given); their radii cancel. r3 = r2 (the table) makes the thread from the top of roller 3 to the top of pulley 2 horizontal."
  - "Roller 3 rolls on the horizontal table without slipping; the thread is wound on it and leaves it from the top."
  - "r2 = r3 = 10 cm are drawing sizes only."
reasoning: >-
  No R/r, gyration radii, P or f are given and r3 = r2 names radii of bodies 2 and 3, so they are
  solid wheels and weight 1 (6G) is the only load; with no friction given the roller runs on a
  horizontal table, and the equal radii put the axes of pulley and roller at one height. With v1
  of weight 1 down: ω2 = v1/r2; the top of roller 3 moves at v1, so v3 = v1/2, ω3 = v1/(2 r3).
  A = m1 + m2/2 + (3/2) m3 (1/2)² = 6 + 0.5 + 0.75 = 7.25 m; the driving generalized force is
  Q = G1 = 6G, weight 1 descends: a1 = 6 g/7.25 = 8.119 m/s²; T(1-2) = G1 − m1 a1 =
  6G(1 − 0.82759) = 1.0345 G. Every given enters: G1, G2, G3.
assumed:
  r2: {value: 10, unit: cm, why: "pulley 2 is a uniform disk: its radius cancels (drawing only)", changes_answer: false}
  r3: {value: "r2", unit: m, why: "the table's r3 = r2 (roller 3 is a uniform cylinder: its radius cancels)", changes_answer: false}
scene:
  title: "8.4 variant 26"
  parameters: {m1: kg, m2: kg, m3: kg, r2: m, r3: m}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "3", mass: m3, shape: disk, radius: r3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: rolls, body: "3", x: -0.6, y: 0, angle: 0, radius: r3}
    - {kind: slides, body: "1", x: r2, y: -0.5, angle: 270, coordinate: q}
    - kind: thread
      name: "2-3"
      segments: [{a: {body: "3", radius: r3, side: left}, b: {body: "2", radius: r2, side: left}, angle: 0}]
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
