# Task 8.4, variant 11: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "11"
title: "Weight 3 hangs from drum R of step pulley 2 and drags weight 1 along a rough horizontal plane; a shoe 4 brakes drum R"
picture: >-
  The step pulley 2 (drums R = 3r and r, radius of gyration 2r) turns about a fixed horizontal
  axis. Weight 3 hangs on a vertical thread wound on the left of drum R. Weight 1 lies on a rough
  horizontal plane to the right; its horizontal thread is wound over the top of drum r. The brake
  shoe 4 lies on top of the rim of drum R, held by smooth vertical guides, and presses the rim by
  its own weight.
assumptions:
  - "The plane of weight 1 is horizontal and its thread is horizontal: no angle needs assuming."
  - "The shoe 4 presses drum R by its own weight only: the normal force on the rim is N = G4 (its guides are smooth and vertical); braking torque f G4 R."
  - "The same f for weight 1 on the plane and for the shoe (the statement, variants 9-12)."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
  - "The threads do not slip on the drums."
reasoning: >-
  The row has the data of variants 6-9 (2G, G, 2G, R/r = 3, i2x = 2r, f) plus G4 = 0.2G in place
  of P of variant 9: variants 9-12 have a braking shoe, and a body of 0.2G without a radius of
  gyration that is not asked for a motion reads as the shoe 4 pressing the rim by its weight (9
  presses it with P). Weights 1 and 3 are point loads; 3 hangs from the big drum and drives, 1 is
  dragged on the plane with friction f G1. With q the travel of weight 1 towards the pulley,
  ω2 = q'/r, v3 = 3 q'. A = m1 + m2 i2²/r² + 9 m3 = 2 + 4 + 18 = 24 kg; the driving generalized
  force is Q = G3·3 − f G1 − f G4·R/r = (6 − 0.4 − 0.12) G = 5.48 G (positive: weight 3 falls,
  friction cannot hold it). a1 = 5.48·9.81/24 = 2.240 m/s², a3 = 3 a1 = 6.720 m/s²;
  T(1-2) = f G1 + m1 a1 = 0.8567 G, T(2-3) = G3 − m3 a3 = 0.6300 G, both taut. Every given enters:
  G1 (friction, inertia), G2 and i2x (inertia of 2), G3, G4 (brake), R/r, f.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
scene:
  title: "8.4 variant 11"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, R_over_r: "", i2: m, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    # weight 1 on the horizontal plane at the height of the top of drum r, moving left (to 2)
    - {kind: slides, body: "1", x: 0.7, y: r, angle: 180, coordinate: q}
    - {kind: slides, body: "3", x: -R_over_r*r, y: -0.6, angle: 270}
    # the shoe 4 at rest on top of drum R
    - {kind: fixed, body: "4", x: 0, y: R_over_r*r + 0.03, rotates: false}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r, side: left}, b: {body: "1"}, angle: 0}]
    - kind: thread
      name: "2-3"
      segments: [{a: {body: "2", radius: R_over_r*r, side: right}, b: {body: "3"}, angle: 270}]
  forces:
    - {kind: friction, body: "1", f: f}
    - {kind: brake, body: "2", press: m4*g, radius: R_over_r*r, f: f}
