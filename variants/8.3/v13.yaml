# Task 8.3, variant 13: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the crank at (0, 0).
task: "8.3"
variant: "13"
title: "A four-bar linkage: the crank OA turned by a couple drives the rocker O1B through the coupler AB; P at B"
picture: >-
  The crank OA turns about the fixed axis O under a couple of moment M (counter-clockwise). The
  coupler AB joins A to the end B of the rocker O1B, which turns about the fixed axis O1 to the
  right of O, at O's level. The force P at B, at right angles to the rocker (up to the right),
  holds the mechanism.
configuration:
  - "the crank OA is vertical, A above O; the coupler AB is horizontal, B to the right of A"
  - "the rocker O1B is inclined at 45° to the coupler, running up to the left from O1 to B; O1 is at the level of O, OO1 = OA + AB"
  - "P at B is at right angles to O1B, pointing up to the right (at 45°)"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 13): the weights do no work ('up' is a direction in the drawing)."
  - "The links are weightless; the crank and the rocker turn on small hubs at O and O1."
  - "The lengths AB = 2·OA = 80 cm and O1B = √2·OA = 56.57 cm and the angles (OA ⟂ AB, 45° between AB and O1B) are not given (the figure is lost); the lengths do not change P, only the angles do."
reasoning: >-
  The row gives OA and M and asks for P: a couple on a crank balancing a force on the rocker of a
  four-bar linkage. With OA at right angles to AB, δs_A = OA δφ is directed along the coupler;
  δs_B is at right angles to O1B, at 45° to AB, and the projections of the displacements of A and
  B on AB are equal (the instantaneous centre of AB is where OA and O1B meet): δs_B cos 45° = δs_A.
  Then M δφ − P OA δφ/cos 45° = 0 gives P = M cos 45°/OA = 200·0.70711/0.40 = 353.55 N.
hand: "M*cos(45*pi/180)/OA"
assumed:
  AB: {value: "2*OA", why: "the coupler's length (the figure is lost); it does not change P", changes_answer: false}
  O1B: {value: "sqrt(2)*OA", why: "the rocker's length (the figure is lost): puts O1 at the level of O; it does not change P", changes_answer: false}
scene:
  title: "8.3 variant 13"
  parameters: {OA: m, AB: m, O1B: m, M: N*m, P: N}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "1", mass: 0, shape: disk, radius: OA/8}
    - {name: "AB", mass: 0, shape: rod, length: AB}
    - {name: "O1", mass: 0, shape: disk, radius: OA/8}
    - {name: "O1B", mass: 0, shape: rod, length: O1B}
  connections:
    - {kind: fixed, body: "1", x: 0, y: 0}
    # q: the crank's rotation (rad, counter-clockwise).
    - {kind: turn, body: "1", coordinate: q}
    # The rocker: O1 = B − O1B (cos 135°, sin 135°), B = (AB, OA).
    - {kind: fixed, body: "O1", x: AB + O1B*cos(45*pi/180), y: OA - O1B*sin(45*pi/180)}
    - {kind: carried, body: "O1B", carrier: "O1", radius: O1B/2, angle: 135, rigid: true}
    # The coupler, horizontal, hinged to the crank at A and to the rocker at B.
    - {kind: free, body: "AB", x: AB/2, y: OA}
    - {kind: pin, body: "AB", to: "1", x: 0, y: OA}
    - {kind: pin, body: "AB", to: "O1B", x: AB, y: OA}
  forces:
    - {kind: couple, body: "1", moment: M}
    # B is O1B/2 from the rocker's centre (at 135°).
    - {kind: force, body: "O1B", magnitude: P, angle: 45, radius: O1B/2, at: 135}
