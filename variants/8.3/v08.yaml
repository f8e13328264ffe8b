# Task 8.3, variant 8: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the fixed hinge O at (0, 0).
task: "8.3"
variant: "8"
title: "A toggle press: the force Q on the knee C of equal links OC and AC drives the slider A against P and a spring"
picture: >-
  The link OC turns about the fixed hinge O; the link AC, as long as OC, joins the knee C to the
  slider A, which moves in a horizontal guide through O, to the right of O. The force Q presses
  the knee C vertically downwards; the slider A is held by the force P along the guide towards O
  (the resistance of the pressed piece) and by a horizontal spring to the right of A, compressed
  by h, which also pushes A towards O.
configuration:
  - "OC is inclined at α = 30° above the guide OA (up to the right); AC = OC, so AC runs down to the right at 30° to A (OA = 2·OC·cos α)"
  - "Q at C is vertical, downwards; P and the spring's push on A are horizontal, to the left (towards O)"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 8): the weights do no work ('down' is a direction in the drawing)."
  - "The spring is compressed by h ('The same': as in variant 7)."
  - "α = 30° and the length OC = AC = 30 cm are not given (the figure is lost); the length does not change Q, only the ratio OC/AC and α do."
reasoning: >-
  The row gives OC = AC, P, c and h and asks for Q: a toggle (knee) with equal links, whose knee
  force Q is balanced by the load P and the spring at the slider. With C = OC (cos α, sin α) and
  x_A = OC cos α + AC cos β, AC sin β = OC sin α (β = α for OC = AC), a turn δα of OC gives
  δy_C = OC cos α δα and δx_A = −OC (sin α + cos α tan β) δα = −2 OC sin α δα. Pressing the
  knee down (δα < 0): Q OC cos α |δα| − (P + c h) 2 OC sin α |δα| = 0, so
  Q = 2 (P + c h) tan α = 2·(200 + 1000·0.02)·tan 30° = 254.03 N.
hand: "2*(P + c*h)*tan(alpha*pi/180)"
assumed:
  alpha: {value: 30, unit: deg, why: "the drawn inclination of OC to the guide (the figure is lost)", changes_answer: true}
  AC: {value: 30, unit: cm, why: "not given (only OC = AC is); any length gives the same Q", changes_answer: false}
scene:
  title: "8.3 variant 8"
  parameters: {OC: m, AC: m, alpha: deg, P: N, c: N/m, h: m, Q: N}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "O", mass: 0, shape: disk, radius: AC/15}
    - {name: "A", mass: 0}
    - {name: "AC", mass: 0, shape: rod, length: AC}
  connections:
    - {kind: fixed, body: "O", x: 0, y: 0}
    # q: the rotation of the link OC about O (rad, counter-clockwise).
    - {kind: turn, body: "O", coordinate: q}
    # The link OC is the crank arm of O (pin C at radius OC, at α); AC is the rod to the slider A.
    - {kind: crank_slider, crank: "O", pin: OC, pin_angle: alpha, slider: "A", rod: "AC", length: AC, x: 0, y: 0, angle: 0, side: 1}
  forces:
    - {kind: force, body: "O", magnitude: Q, angle: 270, radius: OC, at: alpha}
    - {kind: force, body: "A", magnitude: P, angle: 180}
    - {kind: spring, name: "A", body: "A", c: c, angle: 180, static_extension: -h}
