# Task 8.3, variant 10: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis of gear 2 and its drum at (0, 0).
task: "8.3"
variant: "10"
title: "A winch held by a spring: the lever OA on gear 1, tied down at A by a stretched spring, holds the load Q through gear 2 and its drum"
picture: >-
  Gear 1 (radius r1) turns about the fixed horizontal axis O; the handle (lever) OA is rigidly
  fixed to its axle. Gear 1 meshes with gear 2 (radius r2) on its left; a drum of radius r3 is
  fixed on the axle of gear 2, and the load Q hangs from a thread wound on the drum's right side.
  A vertical spring below A, stretched by h, pulls the end A of the handle down and holds the load.
configuration:
  - "the axes of the gears are at one level, gear 1 to the right of gear 2"
  - "the handle OA is horizontal, A to the right of O; the spring at A is vertical (at right angles to the handle), its fixed end below A"
  - "the thread leaves the drum's right side and hangs vertically"
assumptions:
  - "The mechanism is in a vertical plane (the statement, variant 10): the load's weight Q does work; the gears' weights do no work (fixed axes) and the handle's weight is neglected (the table's note)."
  - "The spring is stretched by h (the table does not say; stretched is drawn): it pulls A down, against the load."
  - "The thread is inextensible and does not slip on the drum; the gears do not slip."
reasoning: >-
  The row gives the radii r1, r2, the drum radius r3, the handle length OA, the load Q and the
  deflection h, and asks for c: a hand winch whose handle is held by a spring instead of a hand.
  When the load drops by δs, the drum and gear 2 turn by δφ2 = δs/r3 (clockwise), gear 1 by
  δφ1 = (r2/r1) δφ2 (counter-clockwise), and A rises by δs_A = OA r2 δs/(r1 r3), stretching the
  spring further. Then Q δs − c h δs_A = 0 gives c = Q r1 r3/(r2 OA h)
  = 2000·0.15·0.20/(0.40·1.00·0.04) = 3750 N/m = 37.5 N/cm.
hand: "Q*r1*r3/(r2*OA*h)"
scene:
  title: "8.3 variant 10"
  parameters: {r1: m, r2: m, r3: m, OA: m, Q: N, h: m, c: N/m}
  coordinates: [q]
  vertical: true
  bodies:
    - {name: "1", mass: 0, shape: disk, radius: r1}
    - {name: "2", mass: 0, shape: disk, radius: r2}
    - {name: "OA", mass: 0, shape: rod, length: OA}
    - {name: "Q", mass: Q/g}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: "1", x: r1 + r2, y: 0}
    - {kind: gear, a: "1", ra: r1, b: "2", rb: r2}
    # The handle is welded to the axle of gear 1 and points to the right.
    - {kind: carried, body: "OA", carrier: "1", radius: OA/2, angle: 0, rigid: true}
    # q: the drop of the load (m).
    - {kind: slides, body: "Q", x: r3, y: -(r2 + r3), angle: 270, coordinate: q}
    - kind: thread
      name: "2-Q"
      segments: [{a: {body: "2", radius: r3, side: left}, b: {body: "Q"}, angle: 270}]
  forces:
    # The spring runs up from its fixed end to A (OA/2 from the handle's centre).
    - {kind: spring, name: "A", body: "OA", radius: OA/2, at: 0, c: c, angle: 90, static_extension: h}
