# Task 8.3, variant 4: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the lever at (0, 0).
task: "8.3"
variant: "4"
title: "A lever OA held by a spring at C against a force P at its end A"
picture: >-
  The straight lever OA turns about the fixed axis O at its left end. The force P acts at the end
  A at right angles to the lever (downwards in the drawing); a spring attached at the point C of
  the lever, also at right angles to it, runs up to a fixed support and is stretched by h.
configuration:
  - "the lever OA is straight; P at A and the spring at C are both at right angles to OA (P downwards, the spring upwards)"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 4): the weights do no work ('down' is a direction in the drawing)."
  - "The spring is stretched by h (the table does not say; stretched is drawn): it pulls C up, against P."
  - "OA is drawn 50 cm long; only the ratio OC:OA = 4:5 is given and only the ratio matters."
reasoning: >-
  The row gives the ratio OC:OA, P and h and asks for c: a lever with a force and a spring. A turn
  δφ of the lever moves A by OA δφ and C by OC δφ, both along the forces; then
  P OA δφ − c h OC δφ = 0 gives c = P OA/(h OC) = 200·5/(4·4) = 62.5 N/cm. OA itself cancels.
hand: "P*OA/(h*OC)"
assumed:
  OA: {value: 50, unit: cm, why: "not given (only OC:OA = 4:5 is); any length gives the same c", changes_answer: false}
scene:
  title: "8.3 variant 4"
  parameters: {OA: m, OC: m, P: N, c: N/m, h: m}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "O", mass: 0, shape: disk, radius: OA/25}
    - {name: "OA", mass: 0, shape: rod, length: OA}
  connections:
    - {kind: fixed, body: "O", x: 0, y: 0}
    # q: the lever's rotation (rad, counter-clockwise).
    - {kind: turn, body: "O", coordinate: q}
    - {kind: carried, body: "OA", carrier: "O", radius: OA/2, angle: 0, rigid: true}
  forces:
    # Points of the lever are given from its centre (OA/2 from O): A at +OA/2, C at OC − OA/2.
    - {kind: force, body: "OA", magnitude: P, angle: 270, radius: OA/2, at: 0}
    - {kind: spring, name: "C", body: "OA", radius: OC - OA/2, at: 0, c: c, angle: 270, static_extension: h}
