# Task 8.3, variant 28: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the bell crank at (0, 0).
task: "8.3"
variant: "28"
title: "A bell crank AOB: the force P at the end A of one arm balances the force Q at the end B of the other"
picture: >-
  The bell crank (an angle lever) turns about the fixed axis O; its arms OA and OB are at right
  angles. The arm OA points to the right, the arm OB upwards. The force P acts at A at right
  angles to OA (downwards in the drawing); the force Q acts at B at right angles to OB (to the
  left) and holds the lever.
configuration:
  - "the arm OA is horizontal, pointing to the right of O; the arm OB is vertical, pointing up (the angle AOB is 90°)"
  - "P at A is at right angles to OA, downwards; Q at B is at right angles to OB, to the left"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 28): the weights do no work; Q is a force ('down', 'up' are directions in the drawing)."
  - "OA is not given (only OB = (5/4)·OA): OA = 40 cm is drawn (OB = 50 cm); Q does not depend on it."
  - "The angle AOB = 90° and the senses of the forces are not given (the figure is lost): both forces are at right angles to their arms."
reasoning: >-
  The row gives OB = (5/4)·OA and P and asks for Q: the simplest mechanism is a lever with the
  two arms of the relation; it is drawn as a bell crank. A turn δφ of the lever (clockwise) moves
  A down by OA δφ and B to the right by OB δφ. Then P OA δφ − Q OB δφ = 0 gives
  Q = P OA/OB = 450·4/5 = 360 N.
hand: "P*OA/OB"
assumed:
  OA: {value: 40, unit: cm, why: "not given (only OB = (5/4)·OA); any length gives the same Q", changes_answer: false}
scene:
  title: "8.3 variant 28"
  parameters: {OA: m, OB: m, P: N, Q: N}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "O", mass: 0, shape: disk, radius: OA/15}
    - {name: "OA", mass: 0, shape: rod, length: OA}
    - {name: "OB", mass: 0, shape: rod, length: OB}
  connections:
    - {kind: fixed, body: "O", x: 0, y: 0}
    # q: the lever's rotation (rad, counter-clockwise).
    - {kind: turn, body: "O", coordinate: q}
    # The two arms welded to the hub: OA to the right, OB upwards.
    - {kind: carried, body: "OA", carrier: "O", radius: OA/2, angle: 0, rigid: true}
    - {kind: carried, body: "OB", carrier: "O", radius: OB/2, angle: 90, rigid: true}
  forces:
    # The ends of the arms, half an arm from each arm's centre along it.
    - {kind: force, body: "OA", magnitude: P, angle: 270, radius: OA/2, at: 0}
    - {kind: force, body: "OB", magnitude: Q, angle: 180, radius: OB/2, at: 90}
