# Task 8.3, variant 11: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the crank at (0, 0).
task: "8.3"
variant: "11"
title: "Crank OA and connecting rod AB driving a slider B; the rod at right angles to the crank"
picture: >-
  The crank OA turns about the fixed axis O under a couple of moment M (counter-clockwise) and
  carries the pin A; the connecting rod AB runs up and to the right from A to the slider B, which
  moves in a horizontal guide above O. The force P on the slider, along the guide to the right,
  holds the mechanism.
configuration:
  - "the rod AB is inclined at α = 30° to the horizontal guide of the slider B (up to the right)"
  - "the angle OAB between the crank and the rod is 90°, so the crank OA points at 120° (up to the left)"
  - "the guide of B is horizontal, OA sin 120° + AB sin 30° above O"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 11): the weights do no work."
  - "The links are weightless (a horizontal plane); the crank turns on a small hub at O."
  - "α = 30°, the right angle OAB and the length AB = 2·OA = 40 cm are not given (the figure is lost); AB does not change P, only the angles do."
reasoning: >-
  The row gives OA and M and asks for P: a couple on a crank balancing a force on a slider through
  a connecting rod. With OA at right angles to AB, δs_A = OA δφ is directed along the rod, and the
  projections of the displacements of A and B on AB are equal: δs_B cos α = δs_A (the
  instantaneous centre P of AB gives PB/PA = 1/cos α). Then M δφ − P OA δφ/cos α = 0 gives
  P = M cos α/OA = 300·cos 30°/0.20 = 1299.04 N. The rod's length cancels.
hand: "M*cos(alpha*pi/180)/OA"
assumed:
  alpha: {value: 30, unit: deg, why: "the drawn inclination of the rod to the guide (the figure is lost)", changes_answer: true}
  AB: {value: "2*OA", why: "not given; any length gives the same P (only the angles matter)", changes_answer: false}
scene:
  title: "8.3 variant 11"
  parameters: {OA: m, AB: m, alpha: deg, M: N*m, P: N}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "1", mass: 0, shape: disk, radius: OA/8}
    - {name: "B", mass: 0}
    - {name: "AB", mass: 0, shape: rod, length: AB}
  connections:
    - {kind: fixed, body: "1", x: 0, y: 0}
    # q: the crank's rotation (rad, counter-clockwise).
    - {kind: turn, body: "1", coordinate: q}
    # Crank pin at 90° + α (= 120°, OAB = 90°); the guide through B: A's height plus AB sin α.
    - kind: crank_slider
      crank: "1"
      pin: OA
      pin_angle: 90 + alpha
      slider: "B"
      rod: "AB"
      length: AB
      x: 0
      y: OA*sin((90 + alpha)*pi/180) + AB*sin(alpha*pi/180)
      angle: 0
      side: 1
  forces:
    - {kind: couple, body: "1", moment: M}
    - {kind: force, body: "B", magnitude: P, angle: 0}
