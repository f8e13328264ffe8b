# Task 8.4, variant 18: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "18"
title: "The worked example's mechanism (Fig. 114): weight 1 on a rough 60° incline, step pulley 2, block 3 in a loop from both drums, weight 4 on its axle"
picture: >-
  The step pulley 2 (drums R = 2r and r; no radius of gyration: a solid disk of radius R) turns
  about a fixed horizontal axis. Weight 1 lies on a rough plane inclined at 60° to the
  horizontal, down to the left; its thread, parallel to the plane, leaves the upper left of drum
  R. The movable block 3 (a solid disk of radius (R + r)/2) hangs in a loop of thread: the left
  branch comes vertically down from the left of drum r, the right branch from the right of drum
  R. Weight 4 hangs on a vertical thread from the axle of block 3.
assumptions:
  - "The arrangement of the worked example (Fig. 114), whose data columns (G1..G4, R/r, f) the row repeats without i2x."
  - "The incline of weight 1 is at 60° to the horizontal, the angle of the worked example; the table gives none. Its thread is parallel to the incline."
  - "Pulley 2, without a radius of gyration, is a solid homogeneous disk of its outer radius R (the statement's rule; the hub r is not counted separately): J2 = m2 R²/2."
  - "Block 3 is a solid homogeneous disk; both branches of its loop are vertical, so its radius is (R + r)/2 = 1.5 r, as in the example."
  - "The loop does not slip on block 3 (modelled as two threads, as in the example's scene)."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  The row has exactly the worked example's columns: G1..G4, R/r = 2 and f, only without i2x (so
  pulley 2 is a solid disk of radius R, by the statement) and with lighter pulleys; the example's
  mechanism is the natural reading, and there R/r enters through the differential loop
  (v3 = (R − r) ω2/2) and weight 4 is the second point load. With q the travel of weight 1 down
  the incline: ω2 = ω3 = q'/R, v3 = v4 = q'/4. A = m1 + m2/2 + m3/16 + (m3 (1.5r)²/2)/R² + m4/16 =
  3 + 0.1 + 0.00625 + 0.028125 + 0.03125 = 3.1656 kg; the driving generalized force Q = G1 sin60°
  − f G1 cos60° − (G3 + G4)/4 = (2.5981 − 0.6 − 0.15) G = 1.8481 G > 0. a1 = 1.8481·9.81/3.1656 =
  5.727 m/s², a4 = a1/4 = 1.432 m/s²; T(1-2) = G1 sin60° − f G1 cos60° − m1 a1 = 0.2467 G,
  T(3-4) = G4 + m4 a4 = 0.5730 G, both taut. Every given enters: G1..G4, R/r, f.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
scene:
  title: "8.4 variant 18"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, R_over_r: "", f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R_over_r*r}
    - {name: "3", mass: m3, shape: disk, radius: (R_over_r + 1)*r/2}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    # weight 1 0.4 m down the incline from the tangent point R (cos 150°, sin 150°) of drum R
    - {kind: slides, body: "1", x: -R_over_r*r*sqrt(3)/2 - 0.2, y: R_over_r*r/2 - 0.2*sqrt(3), angle: 240, coordinate: q}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R_over_r*r, side: right}, b: {body: "1"}, angle: 240}]
    # block 3 midway between the branches at x = -r and x = R
    - {kind: slides, body: "3", x: (R_over_r - 1)*r/2, y: -0.5, angle: 90, rotates: true}
    - kind: thread
      name: "2-3 left branch (drum r to block 3)"
      segments: [{a: {body: "2", radius: r, side: right}, b: {body: "3", radius: (R_over_r + 1)*r/2, side: right}, angle: 270}]
    - kind: thread
      name: "2-3 right branch (drum R to block 3)"
      segments: [{a: {body: "2", radius: R_over_r*r, side: left}, b: {body: "3", radius: (R_over_r + 1)*r/2, side: left}, angle: 270}]
    - {kind: slides, body: "4", x: (R_over_r - 1)*r/2, y: -0.9, angle: 90}
    - kind: thread
      name: "3-4"
      segments: [{a: {body: "3"}, b: {body: "4"}, angle: 270}]
  forces:
    - {kind: friction, body: "1", f: f}
