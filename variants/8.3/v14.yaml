# Task 8.3, variant 14: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the lever at (0, 0).
task: "8.3"
variant: "14"
title: "A two-arm lever AOB: the load Q hangs at A, a stretched spring and the force P act at B"
picture: >-
  The straight lever AOB turns about the fixed horizontal axis O; the arm OA is to the left of O,
  the arm OB (twice as long) to the right. The load Q hangs from the end A. At the end B a
  vertical spring, anchored to the floor below B and stretched by h, pulls B down; the force P,
  vertical and upwards at B, holds the lever.
configuration:
  - "the lever AOB is horizontal: A to the left of O, B to the right, OB = 2·OA"
  - "the load's thread, the spring at B and the force P at B are vertical (P upwards, the spring below B)"
assumptions:
  - "The mechanism is in a vertical plane (the statement, variant 14): the load's weight Q does work; the weights of the arms OA and OB are neglected (the table's note)."
  - "The spring is stretched by h (the table's note): anchored below B, it pulls B down."
  - "OA is drawn 30 cm long; only the ratio OB = 2·OA is given and only the ratio matters."
  - "The load hangs on a short thread from A: it moves vertically with A (to first order), so it is drawn as a point mass at A."
reasoning: >-
  The row gives OB = 2·OA, the load Q, the spring's c and h (stretched) and asks for P: a lever
  with a load, a spring and a force. A turn δφ of the lever (counter-clockwise) lowers A by
  OA δφ and raises B by OB δφ. The weight does Q·OA δφ, the spring (force c h downwards at B)
  −c h·OB δφ, the force P (upwards at B) P·OB δφ:
  Q OA δφ − c h OB δφ + P OB δφ = 0, so P = c h − Q OA/OB = 2500·0.03 − 20/2 = 75 − 10 = 65 N.
  OA itself cancels (only the ratio OB/OA enters).
hand: "c*h - Q*OA/OB"
assumed:
  OA: {value: 30, unit: cm, why: "not given (only OB = 2·OA is); any length gives the same P", changes_answer: false}
scene:
  title: "8.3 variant 14"
  parameters: {OA: m, OB: m, Q: N, c: N/m, h: m, P: N}
  coordinates: [q]
  vertical: true
  bodies:
    - {name: "O", mass: 0, shape: disk, radius: OA/10}
    - {name: "AB", mass: 0, shape: rod, length: OA + OB}
    - {name: "Q", mass: Q/g}
  connections:
    - {kind: fixed, body: "O", x: 0, y: 0}
    # q: the lever's rotation (rad, counter-clockwise).
    - {kind: turn, body: "O", coordinate: q}
    # The rod's centre is (OB - OA)/2 to the right of O; A and B are (OA + OB)/2 from it.
    - {kind: carried, body: "AB", carrier: "O", radius: (OB - OA)/2, angle: 0, rigid: true}
    # The load at A (a point mass moving with the end A).
    - {kind: carried, body: "Q", carrier: "O", radius: OA, angle: 180, rigid: true}
  forces:
    - {kind: spring, name: "B", body: "AB", radius: (OA + OB)/2, at: 0, c: c, angle: 90, static_extension: h}
    - {kind: force, body: "AB", magnitude: P, angle: 90, radius: (OA + OB)/2, at: 0}
