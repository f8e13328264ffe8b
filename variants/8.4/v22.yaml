# Task 8.4, variant 22: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
#
# Thread sides (connections.py): for a segment of direction e the "left" tangent point is on the
# k×e side. Downward (270°) segment: left = the +x side of a wheel, right = the -x side; upward
# (90°): left = the -x side, right = the +x side.
task: "8.4"
variant: "22"
title: "Force P pulls movable block 2 down; drum R of step pulley 3 carries it, drum r lifts weight 1"
picture: >-
  The step pulley 3 (drums R = 2r and r, radius of gyration i3 = r√2) turns about a fixed
  horizontal axis. Weight 1 hangs on a thread wound on drum r (left side). A thread wound on drum R
  (right side) goes down, under the movable block 2 (a solid disk) and up to the ceiling; both
  branches are vertical. A constant vertical force P is applied to the axle of block 2, downwards.
assumptions:
  - "P acts on the axle of block 2, vertically downwards."
  - "Block 2 is a solid homogeneous disk (no radius of gyration is given); its radius cancels."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
  - "All threads are vertical; they do not slip on the drums and the block."
reasoning: >-
  G1 = G is the only weight; G3 with i3x = r√2 and R/r = 2 is a step pulley on a fixed axis;
  G2 = 0.2G without a radius of gyration is a solid disk, here a movable block pulled down by
  P = G. No friction is given, so all threads are vertical. Per unit rotation the block side gives
  (P + G2)/2 · R = 0.6G · 2r = 1.2 G r against G1 r = G r on drum r: block 2 descends, weight 1
  rises. With v1 (weight 1 up) = ω3 r: drum R runs at 2v1, v2 = v1, ω2 = v1/R2.
  A = m1 + m3 i3²/r² + m2 (1 + 1/2) = 1 + 0.6 + 0.3 = 1.9 m; driving generalized force
  Q = P + G2 − G1 = 0.2 G; a1 = 0.2 g/1.9 = 1.0326 m/s²; T(1-3) = G1 + m1 a1 = G(1 + 0.10526) =
  1.1053 G. Every given enters: G1, G2, G3, R/r, i3x and P.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
  R2: {value: 12, unit: cm, why: "block 2 is a uniform disk: its radius cancels", changes_answer: false}
scene:
  title: "8.4 variant 22"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R_over_r: "", i3: m, R2: m, P: N}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: gyration, gyration: i3, radius: R_over_r*r}
  connections:
    - {kind: fixed, body: "3", x: 0, y: 0}
    - {kind: slides, body: "1", x: -r, y: -0.95, angle: 90, coordinate: q}
    - {kind: slides, body: "2", x: R_over_r*r + R2, y: -0.6, angle: 270, rotates: true}
    - kind: thread
      name: "1-3"
      segments: [{a: {body: "3", radius: r, side: right}, b: {body: "1"}, angle: 270}]
    - kind: thread
      name: "3-2-ceiling"
      segments:
        - {a: {body: "3", radius: R_over_r*r, side: left}, b: {body: "2", radius: R2, side: right}, angle: 270}
        - {a: {body: "2", radius: R2, side: right}, b: {}, angle: 90}
  forces:
    - {kind: force, body: "2", magnitude: P, angle: 270}
