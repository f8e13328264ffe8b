# Task 8.4, the worked example (Fig. 114, figure lost), rebuilt from the solution's own text;
# tests/scenes/example84.yaml holds the same mechanism with the full reasoning on thread sides.
# Book: a1 = 2.96 m/s² (with √3 and 3.41 rounded; exact 2.972), a4 = 0.74, T1-2 = 0.93 G
# (0.926), T3-4 = 1.08 G (1.076).
task: "8.4"
variant: "example"
title: "Load 1 on a 60° incline turns step pulley 2; a thread loop lifts block 3 with load 4"
picture: >-
  Load 1 slides down a plane inclined at 60° (friction f); its thread, parallel to the plane, is
  wound on drum R = 2r of block 2 (radius of gyration r√2). Block 3, a solid cylinder of radius
  1.5 r, hangs in a loop: one branch from drum r, the other from drum R, both vertical. Load 4
  hangs from the axle of block 3.
assumptions:
  - "The 60° incline and the radius 1.5 r of block 3 come from the book's solution, not from its data list."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  The solution fixes the kinematics: ω2 = ω3 = v1/R, v3 = v4 = ω3 b with b = 3r/2 − r = r/2, so
  the instantaneous centre of block 3 lies on the vertical through the axis of block 2; a loop
  from drum r (left) and drum R (right) gives exactly that. The general equation
  g√3 − f g − 2a1 − a1 − g/4 − a1/16 − 9a1/32 − g/4 − a1/16 = 0 gives a1 = g(√3 − f − 0.5)/(109/32)
  = 2.972 m/s² (the book divides by 3.41 with √3 ≈ 1.73: 2.96); a4 = a1/4 = 0.743 m/s²;
  T1-2 = G1 sin 60° − F − m1 a1 = 0.926 G; T3-4 = G4 + m4 a4 = 1.076 G.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
  R3: {value: "1.5*r", why: "the solution: block 3 is a solid cylinder of radius 1.5 r", changes_answer: false}
scene:
  title: "8.4 worked example"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, R_over_r: "", i2: m, R3: m, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3, shape: disk, radius: R3}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: -2.982*r, y: -1.165*r, angle: 240, coordinate: q}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R_over_r*r, side: right}, b: {body: "1"}, angle: 240}]
    - {kind: slides, body: "3", x: r/2, y: -5*r, angle: 90, rotates: true}
    - kind: thread
      name: "2-3 left branch (drum r to block 3)"
      segments: [{a: {body: "2", radius: r, side: right}, b: {body: "3", radius: R3, side: right}, angle: 270}]
    - kind: thread
      name: "2-3 right branch (drum R to block 3)"
      segments: [{a: {body: "2", radius: R_over_r*r, side: left}, b: {body: "3", radius: R3, side: left}, angle: 270}]
    - {kind: slides, body: "4", x: r/2, y: -9*r, angle: 90}
    - kind: thread
      name: "3-4"
      segments: [{a: {body: "3"}, b: {body: "4"}, angle: 270}]
  forces:
    - {kind: friction, body: "1", f: f}
