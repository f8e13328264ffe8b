# Task 8.4, variant 17: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "17"
title: "Weight 1 slides down a rough 60° incline on drum R of step pulley 2; drum r lifts the movable block 3"
picture: >-
  The step pulley 2 (drums R = 2r and r, radius of gyration r√2) turns about a fixed horizontal
  axis. Weight 1 lies on a rough plane inclined at 60° to the horizontal, down to the left of the
  pulley; its thread, parallel to the plane, leaves the upper left of drum R. A thread wound on
  the right of drum r goes down, under the movable block 3 (a solid disk) and up to the ceiling;
  both branches are vertical.
assumptions:
  - "The incline of weight 1 is at 60° to the horizontal, the angle of the worked example (Fig. 114); the table gives none. Its thread is parallel to the incline."
  - "Block 3 is a solid homogeneous disk (no radius of gyration is given); its radius cancels."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
  - "Both branches at block 3 are vertical; the threads do not slip."
reasoning: >-
  Three bodies (2G, G, G), R/r = 2, i2x = r√2 and f = 0.1: the bodies of variant 1 (weight 1 on
  drum R, step pulley 2, block 3 without a radius of gyration, i.e. a solid disk lifted by drum r
  in a loop), with friction, so weight 1 slides on a rough incline as in the worked example
  (on a horizontal plane block 3 would have to drag it: G3/4 − f G1 = 0.05 G, a barely moving
  system). The only weight is 1; q is its travel down the incline. ω2 = q'/R, v3 = ω2 r/2 = q'/4,
  ω3 = v3/R3. A = m1 + m2 i2²/R² + m3/16 + m3/32 = 2 + 0.5 + 0.0625 + 0.03125 = 2.59375 kg; the
  driving generalized force Q = G1 sin60° − f G1 cos60° − G3/4 = (1.7321 − 0.1 − 0.25) G =
  1.3821 G > 0: weight 1 slides down. a1 = 1.3821·9.81/2.59375 = 5.227 m/s²; T(1-2) = G1 sin60°
  − f G1 cos60° − m1 a1 = 0.5664 G, taut. Every given enters: G1, G2, G3, R/r, i2x, f.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
  R3: {value: 12, unit: cm, why: "uniform disk: its radius cancels", changes_answer: false}
scene:
  title: "8.4 variant 17"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R_over_r: "", i2: m, R3: m, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3, shape: disk, radius: R3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    # weight 1 0.4 m down the incline from the tangent point R (cos 150°, sin 150°) of drum R
    - {kind: slides, body: "1", x: -R_over_r*r*sqrt(3)/2 - 0.2, y: R_over_r*r/2 - 0.2*sqrt(3), angle: 240, coordinate: q}
    - {kind: slides, body: "3", x: r + R3, y: -0.5, angle: 90, rotates: true}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R_over_r*r, side: right}, b: {body: "1"}, angle: 240}]
    - kind: thread
      name: "2-3-ceiling"
      segments:
        - {a: {body: "2", radius: r, side: left}, b: {body: "3", radius: R3, side: right}, angle: 270}
        - {a: {body: "3", radius: R3, side: right}, b: {}, angle: 90}
  forces:
    - {kind: friction, body: "1", f: f}
