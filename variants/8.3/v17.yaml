# Task 8.3, variant 17: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the crank at (0, 0).
task: "8.3"
variant: "17"
title: "A slotted yoke (Scotch yoke): the crank OA's stone A slides in the vertical slot of the yoke"
picture: >-
  The crank OA turns about the fixed axis O under a couple of moment M (counter-clockwise). A
  sliding stone at A moves in a vertical slot of the yoke, a slider that moves in a horizontal
  guide; the force P on the yoke, along the guide to the right, holds the mechanism.
configuration:
  - "the crank OA points up to the right at φ = 30° above the horizontal guide of the yoke"
  - "the yoke's slot is vertical (at right angles to its guide), through A"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 17): the weights do no work."
  - "The stone slides in the slot without friction (the statement neglects resistance)."
  - "φ = 30° is not given (the figure is lost)."
reasoning: >-
  The row gives only OA and M and asks for P: a crank driving a slider, here through a slotted
  yoke (a rocker-and-stone mechanism). The yoke follows the horizontal coordinate of A:
  x = OA cos φ, δx = −OA sin φ δφ. Then M δφ + P δx = 0 gives
  P = M/(OA sin φ) = 200/(0.2·0.5) = 2000 N.
hand: "M/(OA*sin(phi*pi/180))"
assumed:
  phi: {value: 30, unit: deg, why: "the drawn inclination of the crank to the guide (the figure is lost)", changes_answer: true}
scene:
  title: "8.3 variant 17"
  parameters: {OA: m, phi: deg, M: N*m, P: N}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "O", mass: 0, shape: disk, radius: OA/8}
    - {name: "OA", mass: 0, shape: rod, length: OA}
    - {name: "A", mass: 0}
    - {name: "yoke", mass: 0}
    - {name: "slot", mass: 0, shape: rod, length: 2*OA*sin(phi*pi/180)}
  connections:
    - {kind: fixed, body: "O", x: 0, y: 0}
    # q: the crank's rotation (rad, counter-clockwise).
    - {kind: turn, body: "O", coordinate: q}
    - {kind: carried, body: "OA", carrier: "O", radius: OA/2, angle: phi, rigid: true}
    # The stone A on the crank pin (its rotation is the yoke's: it slides in the slot).
    - {kind: carried, body: "A", carrier: "O", radius: OA, angle: phi}
    # The yoke: a slider on the horizontal guide through O, below A; its slotted bar stands on it.
    - {kind: slides, body: "yoke", x: OA*cos(phi*pi/180), y: 0, angle: 0}
    - {kind: carried, body: "slot", carrier: "yoke", radius: OA*sin(phi*pi/180), angle: 90, rigid: true}
    # The slot: vertical, fixed in the yoke, through A.
    - {kind: slides, body: "A", carrier: "yoke", x: OA*cos(phi*pi/180), y: OA*sin(phi*pi/180), angle: 90}
  forces:
    - {kind: couple, body: "O", moment: M}
    - {kind: force, body: "yoke", magnitude: P, angle: 0}
