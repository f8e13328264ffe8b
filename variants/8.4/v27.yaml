# Task 8.4, variant 27: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
#
# Thread sides (connections.py): for a segment of direction e the "left" tangent point is on the
# k×e side. Downward (270°): left = the +x side, right = the -x side; upward (90°): left = -x side.
# Block 3 hangs on two threads wound on its two drums (one relation each: they fix y3 and θ3).
task: "8.4"
variant: "27"
title: "Weight 1 on drum R of step pulley 2; drum r lifts the step block 3, which carries weight 4"
picture: >-
  The step pulley 2 (drums R = 2r and r, radius of gyration i2 = r√2) turns about a fixed
  horizontal axis; weight 1 hangs on a thread wound on drum R (right side). A thread wound on drum
  r (left side) goes vertically down to the movable step block 3 (drums R = 2r and r, radius of
  gyration i3 = r√2) and is wound on its drum R (right side); a second thread wound on the block's
  drum r (left side) goes vertically up to the ceiling. Weight 4 hangs on a vertical thread from
  the axle of block 3.
assumptions:
  - "Block 3 has the same drums as pulley 2 (R = 2r and r): the row's single R/r serves both step bodies, which have the same radius of gyration r√2."
  - "Block 3 hangs on two vertical threads: from drum r of pulley 2 onto its drum R, and from its drum r up to the ceiling; neither slips."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  G2 and G3 both have radii of gyration (r√2) with R/r = 2, so both are step bodies; G1 = G and
  G4 = 4G are the weights, and no f or P is given, so every thread is vertical. A fixed step pulley
  2 and a movable step block 3 hung on its two drums give weight 4 the large reduction needed to be
  balanced by weight 1: with v1 of weight 1 down, ω2 = v1/(2r), drum r winds in at v1/2; block 3
  turns about the tangent point of its ceiling thread, so ω3 = (v1/2)/(R + r) = v1/(6r) and
  v3 = v4 = ω3 r = v1/6 (up). A = m1 + m2 i2²/R² + m3/36 + m3 i3²/(36 r²) + m4/36 = 1 + 0.5 +
  (1 + 2 + 4)/36 = 1.69444 m; Q = G1 − (G3 + G4)/6 = G/6 > 0, weight 1 descends:
  a1 = (g/6)/1.69444 = 0.9649 m/s² (6g/61), a4 = a1/6 = 0.1608 m/s²; T(1-2) = G1 − m1 a1 =
  0.9016 G (55/61); T(3-4) = G4 + m4 a4 = 4G(1 + 1/61) = 4.0656 G. Every given enters: G1..G4,
  R/r, i2x, i3x.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
scene:
  title: "8.4 variant 27"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, R_over_r: "", i2: m, i3: m}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3, shape: gyration, gyration: i3, radius: R_over_r*r}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: R_over_r*r, y: -0.5, angle: 270, coordinate: q}
    - {kind: slides, body: "3", x: -r - R_over_r*r, y: -0.45, angle: 90, rotates: true}
    - {kind: slides, body: "4", x: -r - R_over_r*r, y: -0.85, angle: 90}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R_over_r*r, side: left}, b: {body: "1"}, angle: 270}]
    - kind: thread
      name: "2-3"
      segments: [{a: {body: "2", radius: r, side: right}, b: {body: "3", radius: R_over_r*r, side: left}, angle: 270}]
    - kind: thread
      name: "3-ceiling"
      segments: [{a: {body: "3", radius: r, side: left}, b: {}, angle: 90}]
    - kind: thread
      name: "3-4"
      segments: [{a: {body: "3"}, b: {body: "4"}, angle: 270}]
