# Task 8.4, variant 12: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "12"
title: "Weight 1 slides down a rough 60° incline, unwinding drum R of step pulley 2; drum r lifts weight 3; a shoe 4 brakes drum R"
picture: >-
  The step pulley 2 (drums R = 3r and r, radius of gyration 2r) turns about a fixed horizontal
  axis. Weight 1 lies on a rough plane inclined at 60° to the horizontal, down to the left of the
  pulley; its thread, parallel to the plane, leaves the upper left of drum R. Weight 3 hangs on a
  vertical thread wound on the right of drum r. The brake shoe 4 lies on top of the rim of drum R,
  held by smooth vertical guides, and presses the rim by its own weight.
assumptions:
  - "The incline of weight 1 is at 60° to the horizontal, the angle of the worked example (Fig. 114); the table gives none. Its thread is parallel to the incline."
  - "The shoe 4 presses drum R by its own weight only: the normal force on the rim is N = G4 (its guides are smooth and vertical); braking torque f G4 R."
  - "The same f for weight 1 on the plane and for the shoe (the statement, variants 9-12)."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
  - "The threads do not slip on the drums."
reasoning: >-
  The row is that of variant 11 (2G, G, 2G, G4 = 0.2G, R/r = 3, i2x = 2r, f): as there, the
  0.2G body 4 is the brake shoe pressing drum R by its weight (variants 9-12 have a shoe), and
  weights 1 and 3 are the point loads. Here weight 1 drives, as in the worked example: it slides
  down a 60° incline on the big drum and lifts weight 3 on the small one. With q its travel,
  ω2 = q'/R, v3 = q'/3. A = m1 + m2 i2²/R² + m3/9 = 2 + 4/9 + 2/9 = 2.6667 kg; the driving
  generalized force Q = G1 sin60° − f G1 cos60° − G3/3 − f G4 = (1.7321 − 0.2 − 0.6667 − 0.04) G
  = 0.8254 G > 0, so weight 1 does slide down. a1 = 0.8254·9.81/2.6667 = 3.036 m/s², a3 = a1/3 =
  1.012 m/s²; T(1-2) = G1 sin60° − f G1 cos60° − m1 a1 = 0.9130 G, T(2-3) = G3 + m3 a3 = 2.206 G,
  both taut. Every given enters: G1, G2 and i2x, G3, G4 (brake), R/r, f.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
scene:
  title: "8.4 variant 12"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, R_over_r: "", i2: m, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    # weight 1 0.4 m down the incline from the tangent point R (cos 150°, sin 150°) of drum R
    - {kind: slides, body: "1", x: -R_over_r*r*sqrt(3)/2 - 0.2, y: R_over_r*r/2 - 0.2*sqrt(3), angle: 240, coordinate: q}
    - {kind: slides, body: "3", x: r, y: -0.5, angle: 90}
    # the shoe 4 at rest on top of drum R
    - {kind: fixed, body: "4", x: 0, y: R_over_r*r + 0.03, rotates: false}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R_over_r*r, side: right}, b: {body: "1"}, angle: 240}]
    - kind: thread
      name: "2-3"
      segments: [{a: {body: "2", radius: r, side: left}, b: {body: "3"}, angle: 270}]
  forces:
    - {kind: friction, body: "1", f: f}
    - {kind: brake, body: "2", press: m4*g, radius: R_over_r*r, f: f}
