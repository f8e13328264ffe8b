# Task 8.4, variant 10: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "10"
title: "Movable block 2 descends on drum R of braked step pulley 3; drum r drags weight 1 along a rough table"
picture: >-
  The step pulley 3 (drums R = 4r and r, radius of gyration 2r) turns about a fixed horizontal
  axis at the edge of a horizontal table; a brake shoe is pressed against the rim of drum R with
  the force P. Weight 1 lies on the rough table to the left; its horizontal thread runs to the
  top of drum r. A thread wound on drum R leaves its right side, goes vertically down, under the
  movable block 2 (a solid disk) and vertically up to the ceiling.
assumptions:
  - "Body 3 carries the radius of gyration i3x = 2r and the ratio R/r = 4: it is the step pulley. Body 2 has no radius of gyration: it is a solid homogeneous disk, a movable block; its radius cancels."
  - "The shoe presses on the rim of drum R (radius R = 4r) with the force P; its friction moment is f P R, with the same f as the sliding (the statement, variants 9-12)."
  - "The table is horizontal (the row gives no angle) and weight 1's thread is parallel to it (normal force G1); both branches at block 2 are vertical; the threads do not slip."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  The row gives i3x (not i2x) with R/r = 4, so the step pulley is body 3 and body 2 (2G, no i) is
  a solid disk; P = G/3 presses a shoe on drum R (variants 9-12) and f = 0.4 also acts on a
  sliding weight, weight 1 on a horizontal table (no angle given), dragged through drum r by
  block 2 hanging in a loop from drum R. Per unit travel of weight 1 the block's pull
  G2 (R/r)/2 = 4G beats f G1 = 0.8G plus the shoe's f P R/r = 0.5333G, so the block descends
  from rest. With q the travel of weight 1 toward the pulley, ω3 = q'/r, v2 = q' R/(2r) = 2q',
  ω2 = v2/R2: A = m1 + m3 i3²/r² + m2·4 + (m2/2)·4 = 2 + 4 + 8 + 4 = 18 m, driving generalized
  force (4 − 0.8 − 0.5333) G = 2.6667 G, so a1 = 2.6667 g/18 = 1.453 m/s²; cutting the thread at
  weight 1, T(1-3) = f G1 + m1 a1 = (0.8 + 0.2963) G = 1.096 G. Every given enters: G1, G2, G3,
  R/r, i3x, P and f.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
  R2: {value: 12, unit: cm, why: "uniform disk: its radius cancels", changes_answer: false}
scene:
  title: "8.4 variant 10"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R_over_r: "", i3: m, R2: m, P: N, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: gyration, gyration: i3, radius: R_over_r*r}
  connections:
    - {kind: fixed, body: "3", x: 0, y: 0}
    - {kind: slides, body: "1", x: -0.8, y: r, angle: 0, coordinate: q}
    - {kind: slides, body: "2", x: R_over_r*r + R2, y: -0.75, angle: 270, rotates: true}
    - kind: thread
      name: "1-3"
      segments: [{a: {body: "1"}, b: {body: "3", radius: r, side: left}, angle: 0}]
    - kind: thread
      name: "3-2-ceiling"
      segments:
        - {a: {body: "3", radius: R_over_r*r, side: left}, b: {body: "2", radius: R2, side: right}, angle: 270}
        - {a: {body: "2", radius: R2, side: right}, b: {}, angle: 90}
  forces:
    - {kind: friction, body: "1", f: f}
    - {kind: brake, body: "3", press: P, radius: R_over_r*r, f: f}
