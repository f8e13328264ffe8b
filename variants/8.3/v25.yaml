# Task 8.3, variant 25: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the lever at (0, 0).
task: "8.3"
variant: "25"
title: "A lever AOB on the axis O: the load Q at B, a stretched spring at D and the force P at A"
picture: >-
  The lever made of the arms AO and OB turns about the fixed horizontal axis O. The arm OA points
  to the left, the arm OB to the right; D is the midpoint of OB (OD = DB = 0.8·AO). The load Q
  hangs at the end B; a stretched spring between the point D and a fixed support above it pulls D
  up; the force P at the end A, vertically downwards, holds the lever.
configuration:
  - "the lever AOB is straight and horizontal: A on the left of O, D and B on the right"
  - "P at A acts vertically downwards; the spring at D is vertical, its support above D"
assumptions:
  - "The mechanism lies in a vertical plane (the statement, variant 25): the weight Q of the load does work; the weights of AO and BO are neglected (the table's note)."
  - "AO is not given (only OD = DB = 0.8·AO): AO = 50 cm is drawn (OD = DB = 40 cm); P does not depend on it, only the ratios enter."
  - "The load hangs at B: its centre is taken at B (a load on a short thread moves with B to first order)."
  - "The spring is stretched by h (the table's note): it pulls D up, towards its support."
reasoning: >-
  The row gives OD = DB = 0.8·AO, Q, c and h and asks for P: a lever whose arms the relation
  fixes, with the load at the end of one arm, the spring at its midpoint and the force at the end
  of the other. A turn δφ of the lever (counter-clockwise) lowers A by AO δφ and raises D by
  OD δφ and B by (OD + DB) δφ. Then P AO δφ + c h OD δφ − Q (OD + DB) δφ = 0 gives
  P = (Q (OD + DB) − c h OD)/AO = 400·1.6 − 12000·0.03·0.8 = 640 − 288 = 352 N.
hand: "(Q*(OD + DB) - c*h*OD)/AO"
assumed:
  AO: {value: 50, unit: cm, why: "not given (only OD = DB = 0.8·AO); any length gives the same P", changes_answer: false}
scene:
  title: "8.3 variant 25"
  parameters: {AO: m, OD: m, DB: m, Q: N, P: N, c: N/m, h: m}
  coordinates: [q]
  vertical: true
  bodies:
    - {name: "O", mass: 0, shape: disk, radius: AO/20}
    - {name: "AO", mass: 0, shape: rod, length: AO}
    - {name: "OB", mass: 0, shape: rod, length: OD + DB}
    - {name: "Q", mass: Q/g}
  connections:
    - {kind: fixed, body: "O", x: 0, y: 0}
    # q: the lever's rotation (rad, counter-clockwise).
    - {kind: turn, body: "O", coordinate: q}
    # The two arms welded to the hub: AO to the left, OB to the right; the load at B.
    - {kind: carried, body: "AO", carrier: "O", radius: AO/2, angle: 180, rigid: true}
    - {kind: carried, body: "OB", carrier: "O", radius: (OD + DB)/2, angle: 0, rigid: true}
    - {kind: carried, body: "Q", carrier: "O", radius: OD + DB, angle: 0, rigid: true}
  forces:
    # Points of an arm are given from its centre: A at AO/2 towards 180° on AO; D at
    # OD − (OD + DB)/2 on OB.
    - {kind: force, body: "AO", magnitude: P, angle: 270, radius: AO/2, at: 180}
    - {kind: spring, name: "D", body: "OB", radius: OD - (OD + DB)/2, at: 0, c: c, angle: 270, static_extension: h}
