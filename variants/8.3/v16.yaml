# Task 8.3, variant 16: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis O1 of the first lever at (0, 0).
task: "8.3"
variant: "16"
title: "A compound lever: lever O1A lifts the load Q, its pin A works the short arm of lever O2B, P presses B"
picture: >-
  The lever O1A (length l1) turns about the fixed axis O1 at its left end; the load Q hangs from
  it at the distance d1 from O1, and a compressed spring under the end A pushes A up. A pin at A
  slides in a slot of the short arm of the second lever, which turns about the fixed axis O2 at
  the distance d2 to the right of A; the long arm O2B (length l2) runs on to the right, and the
  force P presses its end B down.
configuration:
  - "both levers are horizontal and in one line: O1, the load at d1, A at l1, O2 at l1 + d2, B at l1 + d2 + l2 from O1"
  - "the load's thread, the spring under A and the force P at B are vertical (P downwards)"
assumptions:
  - "The mechanism is in a vertical plane (the statement, variant 16): the load's weight Q does work; the weights of the levers O1A and O2B are neglected (the table's note), and the pin A is light."
  - "The spring is compressed by h (the table's note): it stands on the floor under A and pushes A up."
  - "The pin A slides without friction in a straight slot along the short arm O2A of the second lever (d2 = O2A)."
  - "The load hangs on a short thread at d1 from O1: it moves vertically with that point of the lever (to first order), so it is drawn as a point mass there."
reasoning: >-
  The row gives two levers (l1 = O1A, l2 = O2B, neglect their weights), two more distances d1,
  d2, the load Q and a compressed spring, and asks for P: a compound lever. A turn δφ1 of O1A
  (counter-clockwise) raises the load by d1 δφ1 and A by l1 δφ1; the slot at d2 from O2 rises
  with A, so O2B turns clockwise by l1 δφ1/d2 and B goes down by l2 l1 δφ1/d2. The works:
  −Q d1 δφ1 (the load rises), +c h l1 δφ1 (the spring pushes A up), +P l1 l2 δφ1/d2 (P down at B):
  P = (Q d1 − c h l1) d2/(l1 l2) = (5000·0.8 − 10000·0.04·1.0)·0.25/(1.0·0.5) = 3600·0.5 = 1800 N.
hand: "(Q*d1 - c*h*l1)*d2/(l1*l2)"
scene:
  title: "8.3 variant 16"
  parameters: {d1: m, d2: m, l1: m, l2: m, Q: N, c: N/m, h: m, P: N}
  coordinates: [q]
  vertical: true
  bodies:
    - {name: "O1", mass: 0, shape: disk, radius: l1/40}
    - {name: "O1A", mass: 0, shape: rod, length: l1}
    - {name: "Q", mass: Q/g}
    - {name: "A", mass: 0}
    - {name: "O2", mass: 0, shape: disk, radius: l1/40}
    - {name: "O2B", mass: 0, shape: rod, length: l2}
    - {name: "O2A", mass: 0, shape: rod, length: d2}
  connections:
    - {kind: fixed, body: "O1", x: 0, y: 0}
    # q: the rotation of the lever O1A (rad, counter-clockwise).
    - {kind: turn, body: "O1", coordinate: q}
    - {kind: carried, body: "O1A", carrier: "O1", radius: l1/2, angle: 0, rigid: true}
    # The load at d1 and the pin at A, both points of the lever O1A.
    - {kind: carried, body: "Q", carrier: "O1", radius: d1, angle: 0, rigid: true}
    - {kind: carried, body: "A", carrier: "O1", radius: l1, angle: 0, rigid: true}
    # The second lever: the long arm O2B to the right, the slotted short arm O2A to the left.
    - {kind: fixed, body: "O2", x: l1 + d2, y: 0}
    - {kind: carried, body: "O2B", carrier: "O2", radius: l2/2, angle: 0, rigid: true}
    - {kind: carried, body: "O2A", carrier: "O2", radius: d2/2, angle: 180, rigid: true}
    # The slot: the pin A stays on the line of the short arm (its travel along it is free).
    - {kind: slides, body: "A", carrier: "O2A", x: l1, y: 0, angle: 0, rotates: true}
  forces:
    # Points of the rods are given from their centres: A at l1/2 right of O1A's, B at l2/2 right of O2B's.
    - {kind: spring, name: "A", body: "O1A", radius: l1/2, at: 0, c: c, angle: 90, static_extension: -h}
    - {kind: force, body: "O2B", magnitude: P, angle: 270, radius: l2/2, at: 0}
