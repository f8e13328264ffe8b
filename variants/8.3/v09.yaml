# Task 8.3, variant 9: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the crank at (0, 0).
task: "8.3"
variant: "9"
title: "A Scotch yoke: the crank OA with a sliding block A in the vertical slot of a crosshead B loaded by Q"
picture: >-
  The crank OA turns about the fixed axis O under a couple of moment M (counter-clockwise). Its
  pin A carries a block that slides in the vertical slot of the slotted bar fixed to the crosshead
  B; B moves in a horizontal guide below O. The force Q on the crosshead, along its guide to the
  right, holds the mechanism.
configuration:
  - "the crank OA is inclined at φ = 60° to the horizontal guide of the crosshead (up to the right)"
  - "the slot is vertical, through A; the crosshead B slides on a horizontal line 1.2·OA below O; Q acts along the guide to the right"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 9): the weights do no work; Q is a force on the crosshead."
  - "The block slides in the slot without friction (the statement neglects resistance)."
  - "φ = 60°, the slot's length (2.4·OA) and the guide's level are not given (the figure is lost); only φ changes M."
reasoning: >-
  The row gives OA and Q and asks for M: a couple on a crank balancing a force on a translating
  link, here through a slotted crosshead (sine mechanism). The crosshead follows the horizontal
  coordinate of A: x_B = OA cos φ + const, so δx_B = −OA sin φ δφ. Then M δφ + Q δx_B = 0 gives
  M = Q OA sin φ = 200·0.20·sin 60° = 34.641 N·m.
hand: "Q*OA*sin(phi*pi/180)"
assumed:
  phi: {value: 60, unit: deg, why: "the drawn inclination of the crank to the guide (the figure is lost)", changes_answer: true}
scene:
  title: "8.3 variant 9"
  parameters: {OA: m, phi: deg, Q: N, M: N*m}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "1", mass: 0, shape: disk, radius: OA/8}
    - {name: "B", mass: 0}
    - {name: "slot", mass: 0, shape: rod, length: 2.4*OA}
    - {name: "A", mass: 0}
  connections:
    - {kind: fixed, body: "1", x: 0, y: 0}
    # q: the crank's rotation (rad, counter-clockwise).
    - {kind: turn, body: "1", coordinate: q}
    # The crosshead B slides along a horizontal guide below O; the slotted bar stands on it.
    - {kind: slides, body: "B", x: OA*cos(phi*pi/180), y: -1.2*OA, angle: 0}
    - {kind: carried, body: "slot", carrier: "B", radius: 1.2*OA, angle: 90, rigid: true}
    # The block A slides in the vertical slot and is hinged to the crank at A.
    - {kind: slides, body: "A", carrier: "slot", x: OA*cos(phi*pi/180), y: OA*sin(phi*pi/180), angle: 90}
    - {kind: pin, body: "A", to: "1", x: OA*cos(phi*pi/180), y: OA*sin(phi*pi/180)}
  forces:
    - {kind: couple, body: "1", moment: M}
    - {kind: force, body: "B", magnitude: Q, angle: 0}
