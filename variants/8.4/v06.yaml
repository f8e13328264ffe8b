# Task 8.4, variant 6: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "6"
title: "Weight 3 hangs from drum r of step pulley 2; drum R drags weight 1 along a rough horizontal table"
picture: >-
  The step pulley 2 (drums R = 3r and r, radius of gyration 2r) turns about a fixed horizontal
  axis at the edge of a horizontal table. Weight 1 lies on the rough table (friction coefficient
  f) to the left; its horizontal thread runs to the top of drum R. Weight 3 hangs on a vertical
  thread leaving the right side of drum r; as it descends it turns the pulley clockwise and drum
  R winds in the thread of weight 1.
assumptions:
  - "Body 3 has no radius of gyration and is not called a pulley or a block: it is a weight (a point load)."
  - "The table is horizontal (the row gives no angle) and weight 1's thread is parallel to it, so the normal force is G1."
  - "The thread of weight 3 is vertical; the threads do not slip on the drums."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  G1 = G3 = 2G, a step pulley (R/r = 3, i2x = 2r) and f = 0.2 with no P: a weight slides on a
  plane, and with no angle given the plane is horizontal. Here weight 1 lies on the table on drum
  R and weight 3 hangs from drum r: it drags weight 1, since its moment G3 r = 2G r exceeds the
  friction moment f G1 R = 0.2·2G·3r = 1.2G r, and the system starts from rest with weight 3
  descending. With q the travel of weight 1 toward the pulley, ω2 = q'/R, v3 = q' r/R = q'/3:
  A = m1 + m2 i2²/R² + m3 (r/R)² = 2 + 4/9 + 2/9 = 8/3 m = 2.667 m, driving generalized force
  G3/3 − f G1 = (2/3 − 0.4) G = 0.2667 G, so a1 = 0.2667 g/2.667 = g/10 = 0.981 m/s² and
  a3 = a1/3 = 0.327 m/s². Cutting the threads: T(1-2) = f G1 + m1 a1 = (0.4 + 0.2) G = 0.600 G,
  T(2-3) = G3 − m3 a3 = (2 − 1/15) G = 1.933 G. Every given enters: G1, G2, G3, R/r, i2x and f.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
scene:
  title: "8.4 variant 6"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R_over_r: "", i2: m, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: -0.65, y: R_over_r*r, angle: 0, coordinate: q}
    - {kind: slides, body: "3", x: r, y: -0.55, angle: 270}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "1"}, b: {body: "2", radius: R_over_r*r, side: left}, angle: 0}]
    - kind: thread
      name: "2-3"
      segments: [{a: {body: "2", radius: r, side: left}, b: {body: "3"}, angle: 270}]
  forces:
    - {kind: friction, body: "1", f: f}
