# Task 8.4, variant 2: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "2"
title: "Two weights on the drums of step pulley 2, hanging on opposite sides"
picture: >-
  The step pulley 2 (drums R = 2r and r, radius of gyration r√2) turns about a fixed horizontal
  axis. Weight 1 hangs on a vertical thread wound on drum R and leaving its left side; weight 3
  hangs on a vertical thread wound the other way on drum r and leaving its right side, so that
  one weight goes down while the other goes up.
assumptions:
  - "Body 3 has no radius of gyration and is not called a pulley or a block: it is a weight (a point load), like body 1."
  - "Both threads are vertical and wound on the drums in opposite senses; they do not slip."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  Three bodies, no f and no P: the only rotating body, 2, is the step pulley the row describes
  (R/r = 2, i2x = r√2), so bodies 1 and 3 are weights, one on each drum, on opposite sides (the
  simplest 1-DOF system where R/r, G1, G2 and G3 all count; vertical threads, since no friction
  is given). Weight 1 on the large drum wins: its moment G·2r exceeds G·r, so it descends from
  rest. With q the descent of weight 1, ω2 = q'/R and v3 = q' r/R = q'/2: A = m1 + m2 i2²/R² +
  m3 (r/R)² = 1 + 0.5 + 0.25 = 1.75 m, and the driving generalized force is G1 − G3 r/R = 0.5 G.
  Hence a1 = 0.5 g/1.75 = 2.803 m/s², a3 = a1/2 = 1.401 m/s²; cutting the threads,
  T(1-2) = G1 − m1 a1 = (1 − 2/7) G = 0.7143 G and T(2-3) = G3 + m3 a3 = (1 + 1/7) G = 1.143 G.
  Every given enters: G1, G2, G3, R/r and i2x.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
scene:
  title: "8.4 variant 2"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R_over_r: "", i2: m}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: -R_over_r*r, y: -0.6, angle: 270, coordinate: q}
    - {kind: slides, body: "3", x: r, y: -0.4, angle: 270}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R_over_r*r, side: right}, b: {body: "1"}, angle: 270}]
    - kind: thread
      name: "2-3"
      segments: [{a: {body: "2", radius: r, side: left}, b: {body: "3"}, angle: 270}]
