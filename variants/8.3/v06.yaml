# Task 8.3, variant 6: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis of gear 2 and its drum at (0, 0).
task: "8.3"
variant: "6"
title: "A hand winch: the handle O1A turns gear 1, which drives gear 2 with the drum holding the load Q"
picture: >-
  Gear 1 (radius r1) turns about the fixed horizontal axis O1; the handle O1A is rigidly fixed to
  its axle. Gear 1 meshes with gear 2 (radius r2) on its left; a drum of radius r3 is fixed on the
  axle of gear 2, and the load Q hangs from a thread wound on the drum's right side. The force P
  at the end A of the handle, at right angles to it (downwards), holds the load.
configuration:
  - "the axes O1 and O of the gears are at one level, gear 1 to the right of gear 2"
  - "the handle O1A is horizontal, A to the right of O1; the force P at A is vertical, downwards (at right angles to the handle)"
  - "the thread leaves the drum's right side and hangs vertically"
assumptions:
  - "The mechanism is in a vertical plane (the statement, variant 6): the load's weight Q does work; the gears' weights do no work (fixed axes) and the handle's weight is neglected (the table's note)."
  - "The thread is inextensible and does not slip on the drum; the gears do not slip."
reasoning: >-
  The row gives the radii r1, r2 of a gear pair, the drum radius r3, the handle length O1A and the
  load Q, and asks for P: a hand winch. When the load drops by δs, the drum and gear 2 turn by
  δφ2 = δs/r3 (clockwise), gear 1 by δφ1 = (r2/r1) δφ2 (counter-clockwise), and the end A of the
  handle rises by δs_A = O1A δφ1 = O1A r2 δs/(r1 r3). Then Q δs − P δs_A = 0 gives
  P = Q r1 r3/(r2 O1A) = 200·0.15·0.20/(0.50·0.80) = 15 N.
hand: "Q*r1*r3/(r2*O1A)"
scene:
  title: "8.3 variant 6"
  parameters: {r1: m, r2: m, r3: m, O1A: m, Q: N, P: N}
  coordinates: [q]
  vertical: true
  bodies:
    - {name: "1", mass: 0, shape: disk, radius: r1}
    - {name: "2", mass: 0, shape: disk, radius: r2}
    - {name: "O1A", mass: 0, shape: rod, length: O1A}
    - {name: "Q", mass: Q/g}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: "1", x: r1 + r2, y: 0}
    - {kind: gear, a: "1", ra: r1, b: "2", rb: r2}
    # The handle is welded to the axle of gear 1 and points to the right.
    - {kind: carried, body: "O1A", carrier: "1", radius: O1A/2, angle: 0, rigid: true}
    # q: the drop of the load (m).
    - {kind: slides, body: "Q", x: r3, y: -(r2 + r3), angle: 270, coordinate: q}
    - kind: thread
      name: "2-Q"
      segments: [{a: {body: "2", radius: r3, side: left}, b: {body: "Q"}, angle: 270}]
  forces:
    - {kind: force, body: "O1A", magnitude: P, angle: 270, radius: O1A/2, at: 0}
