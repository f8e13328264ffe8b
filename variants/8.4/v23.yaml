# Task 8.4, variant 23: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
#
# Thread sides (connections.py): for a segment of direction e the "left" tangent point is on the
# k×e side. Rightward (0°) segment: left = top of a wheel. Downward (270°): right = the -x side.
task: "8.4"
variant: "23"
title: "Force P pulls roller 3 away from step pulley 2; drum r is tied to the roller's axle, drum R lifts weight 1"
picture: >-
  The step pulley 2 (drums R = 1.5r and r, radius of gyration i2 = 1.2r) turns about a fixed
  horizontal axis. Weight 1 hangs on a thread wound on drum R (left side). A thread wound on drum r
  leaves the top of that drum horizontally to the right and is tied to the axle of the roller 3, a
  solid homogeneous cylinder of radius R3 = 1.2r that rolls without slipping on a horizontal rail
  (its axle at the height of the top of drum r). A constant horizontal force P is applied to the
  axle of roller 3, directed to the right, away from pulley 2.
assumptions:
  - "Body 3 (no radius of gyration given, R3 = 1.2r) is a solid homogeneous cylinder rolling on a horizontal rail; its radius cancels (a rolling uniform cylinder always has T = 3/4 m v²)."
  - "The thread from drum r is tied to the axle of roller 3 and is horizontal; P acts on that axle, horizontally, away from pulley 2."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
  - "Rolling friction is neglected (statement); no sliding friction is given."
reasoning: >-
  G1 = G is the only weight; G2 with i2x = 1.2r and R/r = 1.5 is a step pulley on a fixed axis;
  G3 = 0.1G has no radius of gyration but a radius R3 = 1.2r, so it is a solid cylinder: with P
  given and no f, a roller pulled by P on a horizontal rail. Per unit rotation of pulley 2, P acts
  at lever r (2G r) against G1 at lever R (1.5 G r): P wins, the roller runs away from the pulley
  and weight 1 rises. With v1 (weight 1 up) = ω2 R: v3 = ω2 r = v1/1.5, ω3 = v3/R3.
  A = m1 + m2 i2²/R² + (3/2) m3 (1/1.5)² = 1 + 0.2·1.44/2.25 + 0.15·4/9 = 1 + 0.128 + 0.06667 =
  1.19467 m; driving generalized force Q = P/1.5 − G1 = (4/3 − 1) G = G/3;
  a1 = (g/3)/1.19467 = 2.737 m/s²; T(1-2) = G1 + m1 a1 = G(1 + 0.27902) = 1.2790 G.
  Every given enters: G1, G2, G3, R/r, i2x and P; R3 = 1.2r is kept as the table says but cancels.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
  R3: {value: "1.2*r", unit: m, why: "the table's R3 = 1.2 r (radius of the uniform roller 3; it cancels)", changes_answer: false}
scene:
  title: "8.4 variant 23"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R_over_r: "", i2: m, R3: m, P: N}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3, shape: disk, radius: R3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: -R_over_r*r, y: -0.45, angle: 90, coordinate: q}
    - {kind: rolls, body: "3", x: 0.55, y: r, angle: 0, radius: R3}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R_over_r*r, side: right}, b: {body: "1"}, angle: 270}]
    - kind: thread
      name: "2-3"
      segments: [{a: {body: "2", radius: r, side: left}, b: {body: "3"}, angle: 0}]
  forces:
    - {kind: force, body: "3", magnitude: P, angle: 0}
