# Task 8.3, variant 7: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the bell crank at (0, 0).
task: "8.3"
variant: "7"
title: "A bell crank AOC with equal arms: the force P at A held by a compressed spring at C"
picture: >-
  The bell crank (an angle lever) turns about the fixed axis O; its arms OA and OC are at right
  angles, OA to the right and OC upwards. The force P acts at the end A at right angles to OA
  (downwards in the drawing); a horizontal spring to the right of C, compressed by h, pushes C to
  the left and holds the lever.
configuration:
  - "the arm OA is horizontal (A to the right of O), the arm OC vertical (C above O): the angle AOC is 90°"
  - "P at A is at right angles to OA (downwards in the drawing); the spring at C is at right angles to OC (horizontal, its fixed end to the right of C)"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 7): the weights do no work ('down' is a direction in the drawing)."
  - "The spring is compressed by h (the table's note): it pushes C to the left, against P."
  - "OA is drawn 30 cm long; only OC = OA is given and only the ratio OC/OA matters."
reasoning: >-
  The row gives OC = OA, c and h and asks for P: a lever with a force and a spring; with the
  spring at the end of the second arm the ratio OC/OA enters. A clockwise turn δφ of the bell
  crank moves A down by OA δφ (along P) and C to the right by OC δφ (against the spring's push
  c h). Then P OA δφ − c h OC δφ = 0 gives P = c h OC/OA = 1000·0.03·1 = 30 N (10 N/cm · 3 cm).
  OA itself cancels.
hand: "c*h*OC/OA"
assumed:
  OA: {value: 30, unit: cm, why: "not given (only OC = OA is); any length gives the same P", changes_answer: false}
scene:
  title: "8.3 variant 7"
  parameters: {OA: m, OC: m, P: N, c: N/m, h: m}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "O", mass: 0, shape: disk, radius: OA/15}
    - {name: "OA", mass: 0, shape: rod, length: OA}
    - {name: "OC", mass: 0, shape: rod, length: OC}
  connections:
    - {kind: fixed, body: "O", x: 0, y: 0}
    # q: the bell crank's rotation (rad, counter-clockwise).
    - {kind: turn, body: "O", coordinate: q}
    - {kind: carried, body: "OA", carrier: "O", radius: OA/2, angle: 0, rigid: true}
    - {kind: carried, body: "OC", carrier: "O", radius: OC/2, angle: 90, rigid: true}
  forces:
    # A is OA/2 from the centre of the arm OA (at 0°), C is OC/2 from the centre of OC (at 90°).
    - {kind: force, body: "OA", magnitude: P, angle: 270, radius: OA/2, at: 0}
    - {kind: spring, name: "C", body: "OC", radius: OC/2, at: 90, c: c, angle: 180, static_extension: -h}
