# Task 8.3, variant 15: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O of the lever DOC at (0, 0).
task: "8.3"
variant: "15"
title: "A toggle press: the two-arm lever DOC and the link CA push the slider A; a return spring at D"
picture: >-
  The straight two-arm lever DOC turns about the fixed axis O; the link CA (as long as OC) joins
  its end C, the knee of the toggle, to the slider A, which moves in a horizontal guide through O
  to the right of O. The force P at the knee C, at right angles to OC, straightens the toggle and
  pushes A away from O; the resistance Q acts on the slider along the guide towards O. A
  compressed spring at the other end D of the lever, at right angles to OD, opposes P.
configuration:
  - "the arm OC points up to the right at α = 30° above the guide OA; CA = OC runs down to the right at 30° to A (OA = 2·OC·cos α)"
  - "the arm OD is the continuation of CO beyond O (down to the left), OD = OC"
  - "P at C and the spring at D are at right angles to the lever: P down to the right (at α − 90°), the spring pushing D down to the right too (it is anchored above D, to the upper left)"
assumptions:
  - "The mechanism lies in a horizontal plane (the statement, variant 15): the weights do no work; Q is a force (the resistance of the press)."
  - "The spring is compressed by h (the table's note): it pushes D at right angles to OD, turning the lever against P."
  - "AC is drawn 20 cm long (only AC = OC = OD is given); α = 30° is not given (the figure is lost)."
reasoning: >-
  The row gives AC = OC = OD, Q, the spring's c and h (compressed) and asks for P: three links
  of one length suggest a toggle O-C-A (OC = CA) worked by a two-arm lever DOC. A turn δφ of the
  lever (counter-clockwise: the toggle closes) moves C by OC δφ and D by OD δφ at right angles to
  the lever, and A towards O: x_A = 2 OC cos φ, δx_A = −2 OC sin α δφ. The works: P (against the
  motion of C) −P OC δφ; Q (towards O, along the motion of A) +Q·2 OC sin α δφ; the spring
  (c h, along the motion of D) +c h OD δφ. So P = 2 Q sin α + c h OD/OC
  = 2·3000·0.5 + 25000·0.03·1 = 3000 + 750 = 3750 N. Every given enters: OC and OD through the
  lever's arms and OC also through the toggle (with AC fixed, a longer OC tilts CA).
hand: "2*Q*sin(alpha*pi/180) + c*h*OD/OC"
assumed:
  AC: {value: 20, unit: cm, why: "not given (only AC = OC = OD is); the drawn length", changes_answer: false}
  alpha: {value: 30, unit: deg, why: "the drawn inclination of OC to the guide (the figure is lost)", changes_answer: true}
scene:
  title: "8.3 variant 15"
  parameters: {AC: m, OC: m, OD: m, alpha: deg, Q: N, c: N/m, h: m, P: N}
  coordinates: [q]
  vertical: false
  bodies:
    - {name: "O", mass: 0, shape: disk, radius: OC/10}
    - {name: "OC", mass: 0, shape: rod, length: OC}
    - {name: "OD", mass: 0, shape: rod, length: OD}
    - {name: "A", mass: 0}
    - {name: "CA", mass: 0, shape: rod, length: AC}
  connections:
    - {kind: fixed, body: "O", x: 0, y: 0}
    # q: the lever's rotation (rad, counter-clockwise).
    - {kind: turn, body: "O", coordinate: q}
    # The lever DOC: its arms OC and OD welded to the hub O (each arm's centre halfway along it).
    - {kind: carried, body: "OC", carrier: "O", radius: OC/2, angle: alpha, rigid: true}
    - {kind: carried, body: "OD", carrier: "O", radius: OD/2, angle: 180 + alpha, rigid: true}
    # The toggle: the knee C at OC, the link CA to the slider A on the guide through O.
    - {kind: crank_slider, crank: "O", pin: OC, pin_angle: alpha, slider: "A", rod: "CA", length: AC, x: 0, y: 0, angle: 0, side: 1}
  forces:
    # Points of the arms are given from their centres: C at OC/2 beyond the centre of OC, D at OD/2 beyond that of OD.
    - {kind: force, body: "OC", magnitude: P, angle: alpha - 90, radius: OC/2, at: alpha}
    - {kind: force, body: "A", magnitude: Q, angle: 180}
    - {kind: spring, name: "D", body: "OD", radius: OD/2, at: 180 + alpha, c: c, angle: alpha - 90, static_extension: -h}
