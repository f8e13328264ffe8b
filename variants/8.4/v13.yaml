# Task 8.4, variant 13: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "13"
title: "Step pulleys 2 and 3 in mesh at their equal outer rims; weight 1 hangs from drum r2, weight 4 from drum r3"
picture: >-
  Two step pulleys turn about fixed horizontal axes side by side: pulley 2 (drums R2 and r2,
  radius of gyration r2√2) on the left, pulley 3 (drums R3 = R2 and r3 = r2/2, radius of gyration
  2r3) on the right; their outer rims R2 and R3 are in mesh (toothed rims), so they turn opposite
  ways. Weight 1 hangs on a vertical thread wound on the left of drum r2; weight 4 hangs on a
  vertical thread wound on the left of drum r3, between the pulleys.
assumptions:
  - "The outer rims R2 and R3 are in mesh (no slip): ω2 R2 = ω3 R3; the table's R2 = R3 is then the gear ratio 1."
  - "The weights hang on the small drums r2 and r3; all threads are vertical (no friction is given)."
  - "r3 = 10 cm sets the scale and R2 = 2 r2 the drawing: only the ratios r2/r3 = 2 and R2/R3 = 1 of the table enter the answers."
  - "The threads do not slip on the drums."
reasoning: >-
  The row gives two pulleys with radii of gyration (i2x = r2√2, i3x = 2r3), two weights 1 and 4
  of 4G each, and only the relations r2 = 2r3, R2 = R3: with the weights on the small drums and
  the pulleys coupled at the outer rims every answer depends on exactly these ratios, and R2 = R3
  makes the coupling 1:1. With q the descent of weight 1, ω2 = ω3 = q'/r2, v4 = ω3 r3 = q'/2, so
  weight 1 (torque 4G r2) beats weight 4 (4G r3 = 2G r2) and falls. A = m1 + m2 i2²/r2² + m3 i3²/r2²
  + m4/4 = 4 + 4 + 1 + 1 = 10 kg; the driving generalized force Q = G1 − G4/2 = 2G. a1 = 0.2 g =
  1.962 m/s², a4 = a1/2 = 0.981 m/s²; T(1-2) = G1 − m1 a1 = 3.200 G, T(3-4) = G4 + m4 a4 = 4.400 G,
  both taut. Every given enters: G1..G4, i2x, i3x.
assumed:
  r3: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on it", changes_answer: false}
  r2: {value: "2*r3", unit: "", why: "the table: r2 = 2 r3", changes_answer: false}
  R2: {value: "2*r2", unit: "", why: "drawing only (i2 = r2√2 < R2 needs R2 > 1.41 r2): R2 cancels, only R2/R3 enters", changes_answer: false}
  R3: {value: "R2", unit: "", why: "the table: R2 = R3", changes_answer: false}
scene:
  title: "8.4 variant 13"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r2: m, r3: m, R2: m, R3: m, i2: m, i3: m}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: "3", mass: m3, shape: gyration, gyration: i3, radius: R3}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: "3", x: R2 + R3, y: 0}
    - {kind: gear, a: "2", ra: R2, b: "3", rb: R3, external: true}
    - {kind: slides, body: "1", x: -r2, y: -0.7, angle: 270, coordinate: q}
    - {kind: slides, body: "4", x: R2 + R3 - r3, y: -0.6, angle: 90}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: right}, b: {body: "1"}, angle: 270}]
    - kind: thread
      name: "3-4"
      segments: [{a: {body: "3", radius: r3, side: right}, b: {body: "4"}, angle: 270}]
