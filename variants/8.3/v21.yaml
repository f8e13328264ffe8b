# Task 8.3, variant 21: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the crank at (0, 0).
task: "8.3"
variant: "21"
title: "A Scott Russell mechanism (crank OA, rod BAC with the slider B) driving the slider D by the link CD"
picture: >-
  The crank OA turns about the fixed axis O under a couple of moment M (counter-clockwise). Its
  pin A is the middle of the straight rod BAC (AB = AC = OA); the end B slides in a horizontal
  guide through O, to the right of O, so that the end C moves along the vertical through O. The
  link DC joins C to the slider D, which moves in a horizontal guide on the left; the force P on
  D, along its guide to the left, holds the mechanism.
configuration:
  - "the crank OA points up to the right at φ = 30° above the guide of B; the rod BAC runs down to the right at 30° below the horizontal, so C is right above O, 2·OA·sin φ = 25 cm"
  - "the guide of D is horizontal, y_D = 12.5 cm above O, to the left; the link CD runs down to the left from C at β = 30° below the horizontal (sin β = (2·OA·sin φ − y_D)/DC)"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 21): the weights do no work."
  - "φ = 30° and the height y_D of the guide of D are not given (the figure is lost); the rod BAC is straight, B and C its ends."
reasoning: >-
  The row gives OA = AB = AC = DC and P and asks for M. OA = AB = AC is the Scott Russell
  mechanism: A is the middle of BC and on the circle of radius OA about O, so with B on a line
  through O, C stays on the perpendicular through O (x_C = 0, y_C = 2 OA sin φ) and
  δy_C = 2 OA cos φ δφ. The link DC joins C to the slider D on a horizontal guide: the
  projections of the displacements of C and D on DC are equal, δx_D cos β = δy_C sin β, so
  δx_D = 2 OA cos φ tan β δφ (D moves to the right). Then M δφ − P δx_D = 0 gives
  M = 2 P OA cos φ tan β = 2·200·0.25·0.8660·0.5774 = 50 N·m (2 cos 30° tan 30° = 1).
  Every length enters: with the others fixed, a longer AB or AC takes C off the vertical, and a
  longer DC changes β.
hand: "2*P*OA*cos(phi*pi/180)*tan(asin((2*OA*sin(phi*pi/180) - yD)/DC))"
assumed:
  phi: {value: 30, unit: deg, why: "the drawn inclination of the crank to the guide of B (the figure is lost)", changes_answer: true}
  yD: {value: 12.5, unit: cm, why: "the height of the guide of D above O (the figure is lost); it gives β = 30°", changes_answer: true}
scene:
  title: "8.3 variant 21"
  parameters: {OA: m, AB: m, AC: m, DC: m, phi: deg, yD: m, P: N, M: N*m}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "O", mass: 0, shape: disk, radius: OA/8}
    - {name: "B", mass: 0}
    - {name: "BC", mass: 0, shape: rod, length: AB + AC}
    - {name: "D", mass: 0}
    - {name: "CD", mass: 0, shape: rod, length: DC}
  connections:
    - {kind: fixed, body: "O", x: 0, y: 0}
    # q: the crank's rotation (rad, counter-clockwise).
    - {kind: turn, body: "O", coordinate: q}
    # The crank pin A drives the rod BAC (the engine's rod body: centre at the middle of AB) and the slider B.
    - {kind: crank_slider, crank: "O", pin: OA, pin_angle: phi, slider: "B", rod: "BC", length: AB, x: 0, y: 0, angle: 0, side: 1}
    # C is the point of the rod AB/2 + AC from its centre, on the side of A (the direction from B to A);
    # the link CD drives the slider D on the horizontal line y = yD, to the left of C.
    - kind: crank_slider
      crank: "BC"
      pin: AB/2 + AC
      pin_angle: 180 - asin(OA*sin(phi*pi/180)/AB)*180/pi
      slider: "D"
      rod: "CD"
      length: DC
      x: 0
      y: yD
      angle: 0
      side: -1
  forces:
    - {kind: couple, body: "O", moment: M}
    - {kind: force, body: "D", magnitude: P, angle: 180}
