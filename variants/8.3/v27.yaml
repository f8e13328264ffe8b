# Task 8.3, variant 27: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the link OB at (0, 0).
task: "8.3"
variant: "27"
title: "A knee (toggle) press: the force P at the knee B of equal links OB and BA compresses a spring through the slider A"
picture: >-
  The link OB turns about the fixed axis O; the link BA, as long as OB, joins the knee B to the
  slider A, which moves in a horizontal guide through O to the right of O. The force P acts at the
  knee B vertically downwards (straightening the toggle and pushing A away from O); a compressed
  spring between A and a fixed support to the right of A, along the guide, holds the mechanism.
configuration:
  - "OB points up to the right at α = 30° above the guide OA; AB = OB, so BA runs down to the right at 30° to A (OA = 2·OB·cos α)"
  - "P at B is vertical, downwards in the drawing; the spring is horizontal, to the right of A"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 27): the weights do no work ('down' is a direction in the drawing)."
  - "The lengths are not given, only OB = AB: OB = 40 cm is drawn; P does not depend on it (only the ratio AB/OB and the angle enter)."
  - "The angle α = 30° is not given (the figure is lost); it is the drawn position."
  - "The table does not say whether the spring is compressed or stretched: it is drawn compressed, pushing A towards O."
reasoning: >-
  The row gives OB = AB, c and h and asks for P: a symmetric toggle with a force at the knee and
  a spring on the slider. With B = OB (cos α, sin α) and A on the guide, x_A = OB cos α +
  sqrt(AB² − OB² sin² α) (= 2 OB cos α for AB = OB); a turn δα of OB (counter-clockwise) raises B
  by OB cos α δα and moves A by δx_A = −OB sin α (1 + OB cos α/sqrt(AB² − OB² sin² α)) δα =
  −2 OB sin α δα. Then −P OB cos α δα + c h · 2 OB sin α δα = 0 gives P = 2 c h tan α
  = 2·18000·0.02·tan 30° = 720·0.57735 = 415.69 N. The length OB cancels; AB ≠ OB would change P.
hand: "c*h*tan(alpha*pi/180)*(1 + OB*cos(alpha*pi/180)/sqrt(AB**2 - OB**2*sin(alpha*pi/180)**2))"
assumed:
  OB: {value: 40, unit: cm, why: "not given (only OB = AB); any length gives the same P", changes_answer: false}
  alpha: {value: 30, unit: deg, why: "the drawn inclination of the links to the guide (the figure is lost)", changes_answer: true}
scene:
  title: "8.3 variant 27"
  parameters: {OB: m, AB: m, alpha: deg, P: N, c: N/m, h: m}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "O", mass: 0, shape: disk, radius: OB/10}
    - {name: "OB", mass: 0, shape: rod, length: OB}
    - {name: "A", mass: 0}
    - {name: "AB", mass: 0, shape: rod, length: AB}
  connections:
    - {kind: fixed, body: "O", x: 0, y: 0}
    # q: the rotation of OB (rad, counter-clockwise).
    - {kind: turn, body: "O", coordinate: q}
    - {kind: carried, body: "OB", carrier: "O", radius: OB/2, angle: alpha, rigid: true}
    - {kind: crank_slider, crank: "O", pin: OB, pin_angle: alpha, slider: "A", rod: "AB", length: AB, x: 0, y: 0, angle: 0, side: 1}
  forces:
    # P at the knee B, the end of OB (OB/2 from its centre, along α).
    - {kind: force, body: "OB", magnitude: P, angle: 270, radius: OB/2, at: alpha}
    # The spring's support is to the right of A: the direction from it to A is 180°.
    - {kind: spring, name: "A", body: "A", c: c, angle: 180, static_extension: -h}
