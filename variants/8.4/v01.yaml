# Task 8.4, variant 1: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "1"
title: "Weight 1 hangs from drum R of step pulley 2; drum r lifts the movable block 3"
picture: >-
  The step pulley 2 (drums R = 2r and r, radius of gyration r√2) turns about a fixed horizontal
  axis. Weight 1 hangs on a thread wound on drum R. A thread wound on drum r goes down, under the
  movable block 3 (a solid disk) and up to the ceiling; both branches are vertical.
assumptions:
  - "Block 3 is a solid homogeneous disk (no radius of gyration is given); its radius cancels."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
  - "Both branches at block 3 are vertical; the threads do not slip."
reasoning: >-
  Three bodies and no friction, f and P not given; G3 = 3G without a radius of gyration makes body
  3 a solid disk, so the only weight is body 1 and the answers are a1 and the tension of its
  thread. Hung on drum R it drives (torque 2 G r) against block 3 held by drum r (the block rises
  half as fast as drum r winds: 3G/2 · r/2 per unit travel of 1 ... a generalized force
  G − 3G/4 = G/4 per unit travel of 1), so weight 1 descends from rest. With v1 = ω2 R,
  v3 = v1/4, ω3 = v1/(4 R3): A = m1 + m2 i2²/R² + 3 m3/16 + 3 m3/32 = 1.78125 m, a1 = (g/4)/1.78125
  = 1.377 m/s², T(1-2) = G1 − m1 a1 = 0.860 G. Every given enters: G1, G2, G3, R/r and i2x.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
  R3: {value: 12, unit: cm, why: "uniform disk: its radius cancels", changes_answer: false}
scene:
  title: "8.4 variant 1"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R_over_r: "", i2: m, R3: m}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3, shape: disk, radius: R3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: -R_over_r*r, y: -0.6, angle: 270, coordinate: q}
    - {kind: slides, body: "3", x: r + R3, y: -0.5, angle: 90, rotates: true}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R_over_r*r, side: right}, b: {body: "1"}, angle: 270}]
    - kind: thread
      name: "2-3-ceiling"
      segments:
        - {a: {body: "2", radius: r, side: left}, b: {body: "3", radius: R3, side: right}, angle: 270}
        - {a: {body: "3", radius: R3, side: right}, b: {}, angle: 90}
