# Task 8.3, variant 5: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the lever OA at (0, 0).
task: "8.3"
variant: "5"
title: "A toggle: lever OA and link AB of equal length push the slider B along OB"
picture: >-
  The lever OA turns about the fixed axis O under a couple of moment M (counter-clockwise,
  opening the toggle). The link AB, as long as OA, joins A to the slider B, which moves along the
  horizontal line OB to the left of O; the force P on the slider, along BO (to the right), holds
  the mechanism.
configuration:
  - "OA points up to the left, inclined at α = 30° above the line OB; AB = OA, so AB runs down to the left at 30° to B (OB = 2·OA·cos α)"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 5): the weights do no work."
  - "AB = OA (a symmetric toggle) and α = 30° are not given (the figure is lost); the lever turns on a small hub at O."
reasoning: >-
  The row gives OA and M and asks for P. With OB = 2 OA cos α, a turn δα of the lever (opening,
  δα = −δφ for the counter-clockwise turn δφ) moves B away from O by 2 OA sin α δφ. Then
  M δφ − P 2 OA sin α δφ = 0 gives P = M/(2 OA sin α) = 10/(2·1·0.5) = 10 N.
hand: "M/(2*OA*sin(alpha*pi/180))"
assumed:
  alpha: {value: 30, unit: deg, why: "the drawn inclination of OA to OB (the figure is lost)", changes_answer: true}
  AB: {value: "OA", why: "a symmetric toggle (the figure is lost); AB changes P unless it equals OA", changes_answer: true}
scene:
  title: "8.3 variant 5"
  parameters: {OA: m, AB: m, alpha: deg, M: N*m, P: N}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "1", mass: 0, shape: disk, radius: OA/8}
    - {name: "B", mass: 0}
    - {name: "AB", mass: 0, shape: rod, length: AB}
  connections:
    - {kind: fixed, body: "1", x: 0, y: 0}
    - {kind: turn, body: "1", coordinate: q}
    - {kind: crank_slider, crank: "1", pin: OA, pin_angle: 180 - alpha, slider: "B", rod: "AB", length: AB, x: 0, y: 0, angle: 0, side: -1}
  forces:
    - {kind: couple, body: "1", moment: M}
    - {kind: force, body: "B", magnitude: P, angle: 0}
