# Task 8.4, variant 24: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
#
# Thread sides (connections.py): for a segment of direction e the "left" tangent point is on the
# k×e side. Downward (270°): left = the +x side, right = the -x side; upward (90°): left = -x side.
task: "8.4"
variant: "24"
title: "Weight 1 over fixed pulley 2; movable block 3 carries weight 4"
picture: >-
  The fixed pulley 2 (a solid disk) turns about a horizontal axis. Weight 1 hangs on its right
  side. From its left side a thread goes down, under the movable block 3 (a solid disk, equal in
  mass to pulley 2) and up to the ceiling; both branches are vertical. Weight 4 hangs on a vertical
  thread from the axle of block 3.
assumptions:
  - "The wheels 2 and 3 are solid homogeneous disks of equal mass (the row's note; G2 = G3 = G); their radii cancel."
  - "All threads are vertical; they do not slip on the wheels."
  - "r2 = 10 cm, r3 = 12 cm are drawing sizes only."
reasoning: >-
  No radii, gyration radii, P or f are given, so both wheels 2 and 3 are plain solid disks (the
  note "masses of the wheels are equal" is G2 = G3 = G) and the kinematic ratios must be free of
  radii: a fixed pulley (1:1) and a movable block (1:2). Weights 1 (2G) and 4 (8G) are the loads;
  weight 4 on the movable block 3 is balanced 2:1 by weight 1. Taking v1 of weight 1 downwards:
  ω2 = v1/r2, v3 = v4 = v1/2 (up), ω3 = v1/(2 r3). A = m1 + m2/2 + m3 (1/4 + 1/8) + m4/4 =
  2 + 0.5 + 0.375 + 2 = 4.875 m; Q = G1 − (G3 + G4)/2 = 2G − 4.5G = −2.5G < 0, so weight 4 and
  block 3 descend and weight 1 rises (q, the scene's coordinate, is the rise of weight 1): a1 = 2.5 g/4.875 = 5.031 m/s², a4 = a1/2 = 2.515 m/s²;
  T(1-2) = G1 + m1 a1 = 2G(1 + 0.51282) = 3.0256 G; T(3-4) = G4 − m4 a4 = 8G(1 − 0.25641) =
  5.9487 G. Every given enters: G1, G2, G3, G4.
assumed:
  r2: {value: 10, unit: cm, why: "pulley 2 is a uniform disk: its radius cancels (drawing only)", changes_answer: false}
  r3: {value: 12, unit: cm, why: "block 3 is a uniform disk: its radius cancels (drawing only)", changes_answer: false}
scene:
  title: "8.4 variant 24"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r2: m, r3: m}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r2}
    - {name: "3", mass: m3, shape: disk, radius: r3}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: r2, y: -0.45, angle: 90, coordinate: q}
    - {kind: slides, body: "3", x: -r2 - r3, y: -0.4, angle: 90, rotates: true}
    - {kind: slides, body: "4", x: -r2 - r3, y: -0.75, angle: 90}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: r2, side: left}, b: {body: "1"}, angle: 270}]
    - kind: thread
      name: "2-3-ceiling"
      segments:
        - {a: {body: "2", radius: r2, side: right}, b: {body: "3", radius: r3, side: left}, angle: 270}
        - {a: {body: "3", radius: r3, side: left}, b: {}, angle: 90}
    - kind: thread
      name: "3-4"
      segments: [{a: {body: "3"}, b: {body: "4"}, angle: 270}]
