# Task 8.3, variant 23: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the lever at (0, 0).
task: "8.3"
variant: "23"
title: "A lever OC loaded by a force P at A and a couple M, held by a spring at its end C"
picture: >-
  The straight lever OC turns about the fixed axis O at its right end. The force P acts at the
  point A (OA = OC/2) at right angles to the lever, downwards in the drawing; a couple of moment M
  acts on the lever counter-clockwise. A spring attached at the end C at right angles to the lever runs up
  to a fixed support; it is stretched by h and holds the lever.
configuration:
  - "the lever OC is straight and points from O to the left; A is its midpoint (OA = 50 cm, OC = 100 cm)"
  - "P at A is at right angles to OC, downwards in the drawing; the couple M is counter-clockwise; the spring at C is at right angles to OC and runs upwards to its support"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 23): the weights do no work ('down' is a direction in the drawing)."
  - "The table does not say whether the spring is compressed or stretched: it is drawn stretched, pulling C up against P and M."
  - "The senses of P and M are not given (the figure is lost): both turn the lever counter-clockwise (C moves down)."
reasoning: >-
  The row gives OC, OA, P, M and c and asks for h: a lever with a force, a couple and a spring,
  where every given enters. A counter-clockwise turn δφ of the lever moves A down by OA δφ and C down by
  OC δφ, stretching the spring further. Then P OA δφ + M δφ − c h OC δφ = 0 gives
  h = (P OA + M)/(c OC) = (200·0.5 + 50)/(5000·1.0) m = 0.03 m = 3 cm.
hand: "(P*OA + M)/(c*OC)"
scene:
  title: "8.3 variant 23"
  parameters: {OA: m, OC: m, P: N, M: N*m, c: N/m, h: m}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "O", mass: 0, shape: disk, radius: OC/25}
    - {name: "OC", mass: 0, shape: rod, length: OC}
  connections:
    - {kind: fixed, body: "O", x: 0, y: 0}
    # q: the lever's rotation (rad, counter-clockwise).
    - {kind: turn, body: "O", coordinate: q}
    - {kind: carried, body: "OC", carrier: "O", radius: OC/2, angle: 180, rigid: true}
  forces:
    # Points of the lever are given from its centre (OC/2 to the left of O): A at OA − OC/2, C at +OC/2, both at 180°.
    - {kind: force, body: "OC", magnitude: P, angle: 270, radius: OA - OC/2, at: 180}
    - {kind: couple, body: "O", moment: M}
    - {kind: spring, name: "C", body: "OC", radius: OC/2, at: 180, c: c, angle: 270, static_extension: h}
