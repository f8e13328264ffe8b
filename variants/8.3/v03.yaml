# Task 8.3, variant 3: a reconstruction (Figs. 111-113 are lost). The row's numbers are in table.yaml.
# Schema: variants/8.3/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x);
# the axis of gear 2 and the drum at (0, 0).
task: "8.3"
variant: "3"
title: "A winch: gear 1 turned by a couple drives gear 2, whose drum holds the load Q"
picture: >-
  Gear 1 (radius r1) turns about a fixed horizontal axis under a couple of moment M
  (counter-clockwise). It meshes with gear 2 (radius r2) on its left; a drum of radius r3 is
  fixed on the axle of gear 2, and the load Q hangs from a thread wound on the drum's left side.
configuration:
  - "the axes of the gears are horizontal and at one level, gear 1 to the right; the thread hangs vertically from the left of the drum"
assumptions:
  - "The mechanism lies in a vertical plane (the statement, variant 3): the load's weight Q does work; the gears' weights do not (fixed axes)."
  - "The thread is inextensible and does not slip on the drum; the gears do not slip."
reasoning: >-
  The row gives three radii and M and asks for Q: a gear pair and a drum. When the load rises by
  δs, gear 2 and the drum turn by δs/r3, gear 1 by (r2/r1) δs/r3. Then M (r2/(r1 r3)) δs − Q δs = 0
  gives Q = M r2/(r1 r3) = 100·0.3/(0.2·0.4) = 375 N.
hand: "M*r2/(r1*r3)"
scene:
  title: "8.3 variant 3"
  parameters: {r1: m, r2: m, r3: m, M: N*m, Q: N}
  coordinates: [q]
  vertical: true
  bodies:
    - {name: "1", mass: 0, shape: disk, radius: r1}
    - {name: "2", mass: 0, shape: disk, radius: r3}
    - {name: "Q", mass: Q/g}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: "1", x: r1 + r2, y: 0}
    - {kind: gear, a: "1", ra: r1, b: "2", rb: r2}
    # q: the drop of the load (m).
    - {kind: slides, body: "Q", x: -r3, y: -(r3 + r2), angle: 270, coordinate: q}
    - kind: thread
      name: "2-Q"
      segments: [{a: {body: "2", radius: r3, side: right}, b: {body: "Q"}, angle: 270}]
  forces:
    - {kind: couple, body: "1", moment: M}
