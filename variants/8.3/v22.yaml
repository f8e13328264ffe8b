# Task 8.3, variant 22: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the crank at (0, 0).
task: "8.3"
variant: "22"
title: "A Scotch yoke: the crank OA drives a slotted crosshead B through a sliding stone A"
picture: >-
  The crank OA turns about the fixed axis O under a couple of moment M (counter-clockwise). Its
  pin A carries a stone that slides in the vertical slot of the crosshead (yoke) B; the yoke moves
  in a horizontal guide through O. The force P on the yoke, along the guide to the right, holds
  the mechanism.
configuration:
  - "the crank OA points up to the right at φ = 30° to the horizontal guide of the yoke B"
  - "the slot of the yoke is vertical (at right angles to the guide), through the stone A"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 22): the weights do no work."
  - "The stone slides in the slot without friction (the statement neglects resistance); the links are weightless."
  - "The angle φ = 30° is not given (the figure is lost); it is the drawn position."
reasoning: >-
  The row gives OA and M and asks for P: a couple on a crank balancing a force on a slider; the
  Scotch yoke (a crank with a slotted crosshead) is the simplest such mechanism besides the
  crank-slider of variant 1. The yoke follows the horizontal position of A: x_B = OA cos φ + const,
  so a turn δφ of the crank (counter-clockwise) moves the yoke by δx_B = −OA sin φ δφ (to the
  left). Then M δφ + P δx_B = 0 gives P = M/(OA sin φ) = 400/(0.4·0.5) = 2000 N.
hand: "M/(OA*sin(phi*pi/180))"
assumed:
  phi: {value: 30, unit: deg, why: "the drawn inclination of the crank to the guide (the figure is lost)", changes_answer: true}
scene:
  title: "8.3 variant 22"
  parameters: {OA: m, phi: deg, M: N*m, P: N}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "1", mass: 0, shape: disk, radius: OA/8}
    - {name: "B", mass: 0}
    - {name: "slot", mass: 0, shape: rod, length: OA}
    - {name: "OA", mass: 0, shape: rod, length: OA}
    - {name: "A", mass: 0}
  connections:
    - {kind: fixed, body: "1", x: 0, y: 0}
    # q: the crank's rotation (rad, counter-clockwise).
    - {kind: turn, body: "1", coordinate: q}
    # The yoke B on the horizontal guide through O, below the stone; its slot drawn as a rod.
    - {kind: slides, body: "B", x: OA*cos(phi*pi/180), y: 0, angle: 0}
    - {kind: carried, body: "slot", carrier: "B", radius: OA*sin(phi*pi/180)/2, angle: 90, rigid: true}
    # The crank arm, welded to the hub (drawn).
    - {kind: carried, body: "OA", carrier: "1", radius: OA/2, angle: phi, rigid: true}
    # The stone A on the crank pin (it turns freely on it) ...
    - {kind: carried, body: "A", carrier: "1", radius: OA, angle: phi}
    # ... and in the vertical slot of the yoke (it translates with the yoke).
    - {kind: slides, body: "A", carrier: "B", x: OA*cos(phi*pi/180), y: OA*sin(phi*pi/180), angle: 90}
  forces:
    - {kind: couple, body: "1", moment: M}
    - {kind: force, body: "B", magnitude: P, angle: 0}
