# Task 8.6, variant 25: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; the centre of plank 2 drawn at (0, 0).
task: "8.6"
variant: "25"
title: "Load 1 on a rough floor tows roller 3, which rolls on plank 2; forces P1 and P2"
picture: >-
  Plank 2 lies on a smooth horizontal floor; the horizontal force P2 pulls it to the right. A
  homogeneous roller 3 rolls without slipping on the top of the plank. Its axle is pinned by a
  light horizontal drawbar to load 1, which slides on a rough horizontal floor to the right of
  the plank under the horizontal force P1 to the right. x1 and x2 are the absolute travels of
  load 1 and plank 2 to the right.
assumptions:
  - "Roller 3 is a solid homogeneous disk of radius r (no radius of gyration given); it rolls on the plank without slipping."
  - "Load 1 slides on a rough floor (friction f, N = m1 g: the drawbar is horizontal); plank 2 slides on a smooth floor."
  - "P1 and P2 are horizontal, to the right; the system starts from rest with load 1 sliding to the right (P1 > f m1 g), friction written for that sense."
reasoning: >-
  The row gives three masses, two forces, f and two absolute coordinates x1, x2 of two loads
  (bodies 1 and 2), and body 3 without gyration radius: a solid roller coupling them. Rolling on
  the plank, the roller's centre moves with load 1 (drawbar) and it turns at ω3 = (x1' − x2')/r
  relative to the plank, which is its absolute rate (the plank translates).
  2T = m1 x1'² + m2 x2'² + m3 x1'² + (m3 r²/2) ω3² = m[7/2 x1'² − x1'x2' + 5/2 x2'²].
  Q1 = P1 − f m1 g = P1 − 2fmg, Q2 = P2. Equations: 7/2 m x1'' − m x2''/2 = P1 − 2fmg,
  −m x1''/2 + 5/2 m x2'' = P2: constant accelerations, x1 = (5(P1 − 2fmg) + P2) t²/(34 m),
  x2 = ((P1 − 2fmg) + 7 P2) t²/(34 m). dynagrade solve 8.6 25 prints the same.
check_values: {m: 1.0, r: 0.1, P1: 20.0, P2: 10.0, f: 0.1}
law_horizon: 1.0
scene:
  title: "8.6 variant 25"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, P1: N, P2: N, f: ""}
  coordinates: [x1, x2]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2}
    - {name: "3", mass: m3, shape: disk, radius: r}
  connections:
    - {kind: slides, body: "2", x: 0, y: 0, angle: 0, coordinate: x2}
    - {kind: slides, body: "1", x: 5*r, y: r, angle: 0, coordinate: x1}
    - {kind: rolls, body: "3", carrier: "2", x: 2*r, y: r, angle: 0, radius: r}
    - {kind: attached, body: "3", to: "1", along: 0}
  forces:
    - {kind: force, body: "1", magnitude: P1, angle: 0}
    - {kind: force, body: "2", magnitude: P2, angle: 0}
    - {kind: friction, body: "1", f: f}
