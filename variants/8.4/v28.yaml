# Task 8.4, variant 28: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
#
# Thread sides (connections.py): for a segment of direction e the "left" tangent point is on the
# k×e side. Leftward (180°): left = bottom, right = top. Downward (270°): left = the +x side,
# right = the -x side; upward (90°): right = the +x side.
task: "8.4"
variant: "28"
title: "Block 3 hangs from drum R of step pulley 2 and drags weight 1 along a rough table on drum r"
picture: >-
  The step pulley 2 (drums R = 2r and r, radius of gyration i2 = r√2) turns about a fixed
  horizontal axis at the edge of a horizontal table. Weight 1 lies on the table; its thread runs
  horizontally to the top of drum r and is wound on it. A thread wound on drum R (right side) goes
  down, under the movable block 3 (a solid disk) and up to the ceiling; both branches are vertical.
  Weight 1 slides on the table with friction.
assumptions:
  - "The table is horizontal (no angle is given); weight 1 slides on it with the coefficient f, N = G1."
  - "Block 3 is a solid homogeneous disk (no radius of gyration is given); its radius cancels."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
  - "The thread of weight 1 is horizontal; the branches at block 3 are vertical; no thread slips."
reasoning: >-
  G1 = 3G with f = 0.1 is a weight sliding on a plane; G2 with i2x = r√2 and R/r = 2 is a step
  pulley; G3 = G without a radius of gyration is a solid block, the only body left to drive, so it
  hangs (in a loop) from the larger drum and weight 1 lies on a horizontal table, wound on drum r:
  a horizontal plane needs no assumed angle. With v1 of weight 1 towards the pulley: ω2 = v1/r,
  drum R runs at 2v1, v3 = v1 (down), ω3 = v1/R3. A = m1 + m2 i2²/r² + m3 (1 + 1/2) = 3 + 2 + 1.5
  = 6.5 m; Q = G3 − f G1 = G(1 − 0.3) = 0.7 G > 0, so block 3 descends and friction does not hold
  the system: a1 = 0.7 g/6.5 = 1.0565 m/s² (7g/65); T(1-2) = m1 a1 + f G1 = G(21/65 + 0.3) =
  0.6231 G. Every given enters: G1 (inertia and friction), G2, G3, R/r, i2x, f.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
  R3: {value: 12, unit: cm, why: "block 3 is a uniform disk: its radius cancels", changes_answer: false}
scene:
  title: "8.4 variant 28"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R_over_r: "", i2: m, R3: m, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3, shape: disk, radius: R3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: -0.6, y: r, angle: 0, coordinate: q}
    - {kind: slides, body: "3", x: R_over_r*r + R3, y: -0.55, angle: 270, rotates: true}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r, side: right}, b: {body: "1"}, angle: 180}]
    - kind: thread
      name: "2-3-ceiling"
      segments:
        - {a: {body: "2", radius: R_over_r*r, side: left}, b: {body: "3", radius: R3, side: right}, angle: 270}
        - {a: {body: "3", radius: R3, side: right}, b: {}, angle: 90}
  forces:
    - {kind: friction, body: "1", f: f}
