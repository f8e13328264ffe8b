# Task 8.4, variant 30: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
#
# Thread sides (connections.py): for a segment of direction e the "left" tangent point is on the
# k×e side. Leftward (180°): right = top. Downward (270°): left = the +x side, right = the -x side;
# upward (90°): right = the +x side.
task: "8.4"
variant: "30"
title: "Weight 1 on a rough table, over fixed pulley 2 to movable block 3 carrying weight 4"
picture: >-
  Weight 1 lies on a horizontal table; its thread runs horizontally to the top of the fixed pulley
  2 (a solid disk on a horizontal axis at the edge of the table), passes over it, goes vertically
  down, under the movable block 3 (a solid disk) and up to a fixed point; both branches at block 3
  are vertical. Weight 4 hangs on a vertical thread from the axle of block 3. Weight 1 slides on
  the table with friction.
assumptions:
  - "The table is horizontal (no angle is given); weight 1 slides on it with the coefficient f, N = G1."
  - "Wheels 2 and 3 are solid homogeneous disks (no radii of gyration or R/r are given); their radii cancel."
  - "The thread of weight 1 is horizontal, all other threads vertical; no thread slips."
  - "R2 = 10 cm, R3 = 12 cm are drawing sizes only."
reasoning: >-
  G1 = 8G with f = 0.1 is a weight sliding on a plane; G2 = G3 = G without radii are solid wheels;
  G4 = 2G is a second weight. With no radii the ratios are 1:1 (fixed pulley) and 1:2 (movable
  block): weight 4 on block 3 pulls weight 1 along a horizontal table (no angle to assume). With v1
  of weight 1 towards the pulley: ω2 = v1/R2, v3 = v4 = v1/2 (down), ω3 = v1/(2 R3).
  A = m1 + m2/2 + m3 (1/4 + 1/8) + m4/4 = 8 + 0.5 + 0.375 + 0.5 = 9.375 m; Q = (G3 + G4)/2 −
  f G1 = 1.5G − 0.8G = 0.7 G > 0, friction does not hold it: a1 = 0.7 g/9.375 = 0.7325 m/s²,
  a4 = a1/2 = 0.3662 m/s²; T(1-2) = m1 a1 + f G1 = G(0.59733 + 0.8) = 1.3973 G;
  T(3-4) = G4 − m4 a4 = 2G(1 − 0.037333) = 1.9253 G. Every given enters: G1 (inertia and
  friction), G2, G3, G4, f.
assumed:
  R2: {value: 10, unit: cm, why: "pulley 2 is a uniform disk: its radius cancels (drawing only)", changes_answer: false}
  R3: {value: 12, unit: cm, why: "block 3 is a uniform disk: its radius cancels (drawing only)", changes_answer: false}
scene:
  title: "8.4 variant 30"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, R2: m, R3: m, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: -0.6, y: R2, angle: 0, coordinate: q}
    - {kind: slides, body: "3", x: R2 + R3, y: -0.45, angle: 270, rotates: true}
    - {kind: slides, body: "4", x: R2 + R3, y: -0.8, angle: 270}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R2, side: right}, b: {body: "1"}, angle: 180}]
    - kind: thread
      name: "2-3-ceiling"
      segments:
        - {a: {body: "2", radius: R2, side: left}, b: {body: "3", radius: R3, side: right}, angle: 270}
        - {a: {body: "3", radius: R3, side: right}, b: {}, angle: 90}
    - kind: thread
      name: "3-4"
      segments: [{a: {body: "3"}, b: {body: "4"}, angle: 270}]
  forces:
    - {kind: friction, body: "1", f: f}
