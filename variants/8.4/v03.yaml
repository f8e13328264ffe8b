# Task 8.4, variant 3: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "3"
title: "Weight 1 hangs from drum R of step pulley 2; drum r drags weight 3 along a rough horizontal table"
picture: >-
  The step pulley 2 (drums R = 2r and r, radius of gyration r√2) turns about a fixed horizontal
  axis at the edge of a horizontal table. Weight 1 hangs on a vertical thread wound on drum R
  and leaving its left side. A horizontal thread leaves the top of drum r and is tied to weight
  3, which lies on the rough table (friction coefficient f) to the right of the pulley.
assumptions:
  - "Body 3 has no radius of gyration and is not called a pulley or a block: it is a weight (a point load) sliding on the table."
  - "The table is horizontal (the row gives no angle) and weight 3's thread is parallel to it, so the normal force is G3."
  - "The thread of weight 1 is vertical; the threads do not slip on the drums."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  The row gives f = 0.1 but no P, so a weight must slide on a plane; body 2 is the step pulley
  (R/r = 2, i2x = r√2) and bodies 1 and 3 are weights, the heavy one (3G) hanging from drum R,
  the light one (G) dragged along a horizontal table by drum r (horizontal: no angle is given).
  Weight 1 descends from rest: its G1 = 3G against the friction f G3 r/R = 0.05 G per unit
  descent. With q the descent of weight 1, ω2 = q'/R, v3 = q' r/R = q'/2: A = m1 + m2 i2²/R² +
  m3 (r/R)² = 3 + 0.5 + 0.25 = 3.75 m, driving generalized force G1 − f G3/2 = 2.95 G. Hence
  a1 = 2.95 g/3.75 = 7.717 m/s², a3 = a1/2 = 3.859 m/s²; cutting the threads,
  T(1-2) = G1 − m1 a1 = 3G (1 − 0.7867) = 0.640 G, T(2-3) = f G3 + m3 a3 = (0.1 + 0.3933) G =
  0.4933 G. Every given enters: G1, G2, G3, R/r, i2x and f.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
scene:
  title: "8.4 variant 3"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R_over_r: "", i2: m, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: -R_over_r*r, y: -0.6, angle: 270, coordinate: q}
    - {kind: slides, body: "3", x: 0.55, y: r, angle: 180}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R_over_r*r, side: right}, b: {body: "1"}, angle: 270}]
    - kind: thread
      name: "2-3"
      segments: [{a: {body: "2", radius: r, side: left}, b: {body: "3"}, angle: 0}]
  forces:
    - {kind: friction, body: "3", f: f}
