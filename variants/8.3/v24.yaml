# Task 8.3, variant 24: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the lever at (0, 0).
task: "8.3"
variant: "24"
title: "A straight lever BOA on the axis O: the force Q at B balances the force P at A and a compressed spring at D"
picture: >-
  The straight lever BOA turns about the fixed axis O between its ends. On the arm OA the point D
  lies midway (OD = DA); the arm OB on the other side of O is as long as OD. The force P acts at
  the end A and the force Q at the end B, both at right angles to the lever and downwards in the
  drawing; a compressed spring between a fixed support above the lever and the point D pushes D
  downwards.
configuration:
  - "the lever is straight: B on the left of O, D and A on the right (OB = OD = DA)"
  - "P at A, Q at B and the spring at D are all at right angles to the lever: P and Q downwards, the spring above D"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 24): the weights do no work; Q is a force ('down' is a direction in the drawing)."
  - "The length OB is not given: OB = 30 cm is assumed. The answer does not depend on it: with AD = OD = OB it enters only through the ratios AD/OB and OD/OB."
  - "The spring is compressed by h (the table's note); it pushes D away from its support, downwards."
reasoning: >-
  The row gives the relation AD = OD = OB, P, c and h and asks for Q: a lever with three points
  B, D, A whose arms the relation fixes, a force at each end and a spring between. A turn δφ of
  the lever (counter-clockwise) raises A by (OD + AD) δφ and D by OD δφ and lowers B by OB δφ.
  Then −P (OD + AD) δφ − c h OD δφ + Q OB δφ = 0 gives Q = (P (OD + AD) + c h OD)/OB
  = P·2 + c h = 2·250 + 15000·0.025 = 500 + 375 = 875 N, whatever the lost length OB.
hand: "(P*(OD + AD) + c*h*OD)/OB"
assumed:
  OB: {value: 30, unit: cm, why: "the number is lost in the OCR ('AD = OD = OBcm'); Q does not depend on it (AD = OD = OB)", changes_answer: false}
scene:
  title: "8.3 variant 24"
  parameters: {OB: m, OD: m, AD: m, P: N, Q: N, c: N/m, h: m}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "O", mass: 0, shape: disk, radius: OB/15}
    - {name: "OA", mass: 0, shape: rod, length: OD + AD}
    - {name: "OB", mass: 0, shape: rod, length: OB}
  connections:
    - {kind: fixed, body: "O", x: 0, y: 0}
    # q: the lever's rotation (rad, counter-clockwise).
    - {kind: turn, body: "O", coordinate: q}
    # The two arms welded to the hub: OA to the right, OB to the left.
    - {kind: carried, body: "OA", carrier: "O", radius: (OD + AD)/2, angle: 0, rigid: true}
    - {kind: carried, body: "OB", carrier: "O", radius: OB/2, angle: 180, rigid: true}
  forces:
    # Points of an arm are given from its centre: A at +(OD + AD)/2, D at OD − (OD + AD)/2 on OA;
    # B at OB/2 towards 180° on OB.
    - {kind: force, body: "OA", magnitude: P, angle: 270, radius: (OD + AD)/2, at: 0}
    - {kind: spring, name: "D", body: "OA", radius: OD - (OD + AD)/2, at: 0, c: c, angle: 270, static_extension: -h}
    - {kind: force, body: "OB", magnitude: Q, angle: 270, radius: OB/2, at: 180}
