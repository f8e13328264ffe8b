# Task 8.4, variant 19: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "19"
title: "Weight 4 hangs from drum r3 of step pulley 3, which winds a thread off drum r of step pulley 2; drum R of 2 drags weight 1 along a rough horizontal plane"
picture: >-
  Two step pulleys turn about fixed horizontal axes: pulley 2 (drums R = 3r and r, radius of
  gyration 2r) on the left, pulley 3 (drums R3 = 1.2 r3 and r3 = 1.2 r, radius of gyration 1.2r)
  on the right, its axis lower so that the top of drum R3 is level with the top of drum r.
  Weight 1 lies on a rough horizontal plane to the left; its horizontal thread is wound over the
  top of drum R. A horizontal thread runs from the top of drum r of pulley 2 to the top of drum R3
  of pulley 3 (it unwinds from 2 and winds onto 3; both pulleys turn the same way). Weight 4 hangs
  on a vertical thread wound on the right of drum r3.
assumptions:
  - "The plane of weight 1 is horizontal and its thread is horizontal: no angle needs assuming."
  - "The chain: weight 1 on drum R of pulley 2, a thread from drum r of pulley 2 to drum R3 of pulley 3, weight 4 on drum r3 (so every radius of the row enters; R3 = 1.2 r3 and r3 = 1.2 r fix pulley 3 in units of r)."
  - "The connecting thread between the pulleys is straight and horizontal and does not slip."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  Four bodies: heavy weights 1 (4G) and 4 (3G), light step pulleys 2 (R/r = 3, i2x = 2r) and 3
  (r3 = 1.2r, R3 = 1.44r, i3x = 1.2r, all in units of r), and f = 0.1 for weight 1, which slides
  on a horizontal plane (no angle to assume) and is dragged by the falling weight 4 through the
  two pulleys coupled by a thread; every radius enters the velocity ratios. With q the travel of
  weight 1: ω2 = q'/(3r), ω3 = ω2 r/R3 = q'/(4.32 r), v4 = ω3 r3 = q'/3.6 = 0.27778 q'.
  A = m1 + m2 i2²/(3r)² + m3 i3²/(4.32r)² + m4/3.6² = 4 + 0.13333 + 0.015432 + 0.23148 =
  4.3802 kg; the driving generalized force Q = G4/3.6 − f G1 = (0.83333 − 0.4) G = 0.43333 G > 0,
  so friction does not hold it. a1 = 0.43333·9.81/4.3802 = 0.9705 m/s², a4 = a1/3.6 =
  0.2696 m/s²; T(1-2) = f G1 + m1 a1 = 0.7957 G, T(3-4) = G4 − m4 a4 = 2.918 G, both taut. Every
  given enters: G1..G4, R/r, i2x, i3x, f.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
  r3: {value: "1.2*r", unit: "", why: "the table: r3 = 1.2 r", changes_answer: false}
  R3: {value: "1.2*r3", unit: "", why: "the table: R3 = 1.2 r3", changes_answer: false}
scene:
  title: "8.4 variant 19"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, R_over_r: "", i2: m, i3: m, r3: m, R3: m, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3, shape: gyration, gyration: i3, radius: R3}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: "3", x: 0.7, y: r - R3}
    # weight 1 on the plane at the height of the top of drum R, moving right (to 2)
    - {kind: slides, body: "1", x: -0.7, y: R_over_r*r, angle: 0, coordinate: q}
    - {kind: slides, body: "4", x: 0.7 + r3, y: -0.6, angle: 270}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R_over_r*r, side: right}, b: {body: "1"}, angle: 180}]
    - kind: thread
      name: "2-3"
      segments: [{a: {body: "2", radius: r, side: left}, b: {body: "3", radius: R3, side: left}, angle: 0}]
    - kind: thread
      name: "3-4"
      segments: [{a: {body: "3", radius: r3, side: left}, b: {body: "4"}, angle: 270}]
  forces:
    - {kind: friction, body: "1", f: f}
