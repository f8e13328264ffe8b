# Task 8.4, variant 20: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "20"
title: "Weight 4 hangs from drum r of step pulley 3, which winds a thread off drum r2 of step pulley 2; drum R2 of 2 drags weight 1 along a rough horizontal plane"
picture: >-
  Two step pulleys turn about fixed horizontal axes: pulley 2 (drums R2 = 1.2 r2 and r2 = 1.5 r,
  radius of gyration 1.6r) on the left, pulley 3 (drums R = 2r and r, radius of gyration r√2) on
  the right, its axis lower so that the top of drum R is level with the top of drum r2. Weight 1
  lies on a rough horizontal plane to the left; its horizontal thread is wound over the top of
  drum R2. A horizontal thread runs from the top of drum r2 of pulley 2 to the top of drum R of
  pulley 3 (it unwinds from 2 and winds onto 3; both pulleys turn the same way). Weight 4 hangs on
  a vertical thread wound on the right of drum r of pulley 3.
assumptions:
  - "The plane of weight 1 is horizontal and its thread is horizontal: no angle needs assuming."
  - "The chain of variant 19 with the roles of the pulleys' data exchanged: weight 1 on drum R2 of pulley 2, a thread from drum r2 of pulley 2 to drum R of pulley 3, weight 4 on drum r of pulley 3 (every radius of the row enters; r2 = 1.5 r and R2 = 1.2 r2 fix pulley 2 in units of r)."
  - "The connecting thread between the pulleys is straight and horizontal and does not slip."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  The row mirrors variant 19: here pulley 2 is given by r2 = 1.5r, R2 = 1.8r, i2x = 1.6r and
  pulley 3 by R/r = 2, i3x = r√2 (R/r belongs to pulley 3, since pulley 2's radii are given
  apart), with weights 1 (4G, f = 0.2 on a horizontal plane) and 4 (3G, falling and driving);
  the same chain of two pulleys coupled by a thread makes every radius enter. With q the travel
  of weight 1: ω2 = q'/(1.8r), ω3 = ω2 r2/R = 0.75 ω2, v4 = ω3 r = q'/2.4 = 0.41667 q'.
  A = m1 + m2 (1.6/1.8)² + m3·2·(0.75/1.8)² + m4/2.4² = 4 + 0.15802 + 0.034722 + 0.52083 =
  4.7136 kg; the driving generalized force Q = G4/2.4 − f G1 = (1.25 − 0.8) G = 0.45 G > 0, so
  friction does not hold it. a1 = 0.45·9.81/4.7136 = 0.9366 m/s², a4 = a1/2.4 = 0.3902 m/s²;
  T(1-2) = f G1 + m1 a1 = 1.182 G, T(3-4) = G4 − m4 a4 = 2.881 G, both taut. Every given enters:
  G1..G4, R/r, i2x, i3x, f.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
  r2: {value: "1.5*r", unit: "", why: "the table: r2 = 1.5 r", changes_answer: false}
  R2: {value: "1.2*r2", unit: "", why: "the table: R2 = 1.2 r2", changes_answer: false}
scene:
  title: "8.4 variant 20"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, R_over_r: "", i2: m, i3: m, r2: m, R2: m, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: "3", mass: m3, shape: gyration, gyration: i3, radius: R_over_r*r}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: "3", x: 0.7, y: r2 - R_over_r*r}
    # weight 1 on the plane at the height of the top of drum R2, moving right (to 2)
    - {kind: slides, body: "1", x: -0.7, y: R2, angle: 0, coordinate: q}
    - {kind: slides, body: "4", x: 0.7 + r, y: -0.6, angle: 270}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R2, side: right}, b: {body: "1"}, angle: 180}]
    - kind: thread
      name: "2-3"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "3", radius: R_over_r*r, side: left}, angle: 0}]
    - kind: thread
      name: "3-4"
      segments: [{a: {body: "3", radius: r, side: left}, b: {body: "4"}, angle: 270}]
  forces:
    - {kind: friction, body: "1", f: f}
