# Task 8.4, variant 9: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "9"
title: "Weight 1 hangs from drum R of braked step pulley 2; drum r drags weight 3 along a rough table"
picture: >-
  The step pulley 2 (drums R = 3r and r, radius of gyration 2r) turns about a fixed horizontal
  axis at the edge of a horizontal table; a brake shoe is pressed against the rim of drum R with
  the force P. Weight 1 hangs on a vertical thread leaving the left side of drum R. A horizontal
  thread leaves the top of drum r and is tied to weight 3, which lies on the rough table to the
  right of the pulley.
assumptions:
  - "Body 3 has no radius of gyration and is not called a pulley or a block: it is a weight (a point load) sliding on the table."
  - "The shoe presses on the rim of drum R (radius R = 3r) with the force P; its friction moment is f P R, with the same f as the sliding (the statement, variants 9-12)."
  - "The table is horizontal (the row gives no angle) and weight 3's thread is parallel to it, so the normal force is G3; the thread of weight 1 is vertical; the threads do not slip."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  The data of variants 6-8 plus P = 0.2G: variants 9-12 have a braking shoe with the same f as
  the sliding, so P is the force pressing a shoe on the rim of drum R, and a weight slides: here
  weight 1 hangs from drum R and weight 3 is dragged along a horizontal table by drum r. Per unit
  descent of weight 1 the resistances are f G3 r/R = 0.1333 G (sliding) and f P R/R = 0.04 G
  (shoe), far below G1 = 2G, so weight 1 descends from rest. With q its descent, ω2 = q'/R,
  v3 = q' r/R = q'/3: A = m1 + m2 i2²/R² + m3 (r/R)² = 2 + 4/9 + 2/9 = 8/3 m = 2.667 m, driving
  generalized force 2 − 0.1333 − 0.04 = 1.8267 G, so a1 = 1.8267 g/2.667 = 0.685 g = 6.720 m/s²
  and a3 = a1/3 = 2.240 m/s². Cutting the threads: T(1-2) = G1 − m1 a1 = 2G (1 − 0.685) = 0.630 G,
  T(2-3) = f G3 + m3 a3 = (0.4 + 0.4567) G = 0.8567 G. Every given enters: G1, G2, G3, R/r, i2x,
  P and f.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
scene:
  title: "8.4 variant 9"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R_over_r: "", i2: m, P: N, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: -R_over_r*r, y: -0.6, angle: 270, coordinate: q}
    - {kind: slides, body: "3", x: 0.65, y: r, angle: 180}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R_over_r*r, side: right}, b: {body: "1"}, angle: 270}]
    - kind: thread
      name: "2-3"
      segments: [{a: {body: "2", radius: r, side: left}, b: {body: "3"}, angle: 0}]
  forces:
    - {kind: friction, body: "3", f: f}
    - {kind: brake, body: "2", press: P, radius: R_over_r*r, f: f}
