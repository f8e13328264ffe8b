# Task 8.4, variant 21: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
#
# Thread sides (connections.py): for a segment of direction e the "left" tangent point is on the
# k×e side. Rightward (0°) segment: left = top of a wheel. Downward (270°): left = the +x side.
task: "8.4"
variant: "21"
title: "Step roller 3 pulled back by P; weight 1 hangs over guide pulley 2 from drum r of the roller"
picture: >-
  The step roller 3 (drums R = 3r and r, radius of gyration i3 = r√2) rolls without slipping on a
  horizontal rail on its drum R (a spool: it rolls on the two rims R, the thread is wound on
  the hub r between them). A thread wound on drum r leaves the top of that drum horizontally
  to the right, passes over the fixed guide pulley 2 (a solid disk) and hangs down vertically with
  weight 1 at its end. A constant horizontal force P is applied to the axle of roller 3, directed
  to the left, away from pulley 2.
assumptions:
  - "Roller 3 rolls on its larger drum R = 3r; the thread is wound on drum r and leaves it from the top, horizontally."
  - "P acts on the axle of roller 3, horizontally, away from pulley 2 (against the pull of the thread)."
  - "Pulley 2 is a solid homogeneous disk (no radius of gyration is given); its radius cancels."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
  - "The rail is horizontal, rolling friction is neglected (statement), so f is not needed."
reasoning: >-
  G1 = 5G is the only weight; G3 with i3x = r√2 and R/r = 3 is a step body, and with P given and no
  f it is a roller on a horizontal rail pulled by P; G2 = 0.1G without a radius of gyration is a
  solid guide pulley. P must resist: weight 1 alone makes the roller's top of drum r run at (R+r)/R
  of its centre, so if P also pulled towards pulley 2 weight 1 would have to fall faster than g and
  its thread would go slack; P = G pulling back keeps it taut. Kinematics (v1 of weight 1 down):
  roller's top of drum r moves at v1, so v3 = v1 R/(R+r) = 3v1/4, ω3 = v3/R = v1/(4r); ω2 = v1/R2.
  A = m1 + m2/2 + m3 (9/16) + m3 i3²/(16 r²) = 5 + 0.05 + 0.1125 + 0.025 = 5.1875 m; driving
  generalized force Q = G1 − P·3/4 = 4.25 G > 0, so weight 1 descends and the roller runs towards
  pulley 2 against P. a1 = 4.25 g/5.1875 = 8.037 m/s²; T(1-2) = G1 − m1 a1 = 5G(1 − 0.8193) =
  0.9036 G. Every given enters: G1, G2, G3, R/r (ratio 3/4), i3x and P.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
  R2: {value: 8, unit: cm, why: "guide pulley 2 is a uniform disk: its radius cancels", changes_answer: false}
scene:
  title: "8.4 variant 21"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R_over_r: "", i3: m, R2: m, P: N}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: gyration, gyration: i3, radius: R_over_r*r}
  connections:
    - {kind: fixed, body: "2", x: 0, y: r - R2}
    - {kind: rolls, body: "3", x: -0.8, y: 0, angle: 0, radius: R_over_r*r}
    - {kind: slides, body: "1", x: R2, y: -0.5, angle: 270, coordinate: q}
    - kind: thread
      name: "2-3"
      segments: [{a: {body: "3", radius: r, side: left}, b: {body: "2", radius: R2, side: left}, angle: 0}]
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R2, side: left}, b: {body: "1"}, angle: 270}]
  forces:
    - {kind: force, body: "3", magnitude: P, angle: 180}
