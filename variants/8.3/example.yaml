# Task 8.3, the worked example (Fig. 109, lost): rebuilt from the book's text. Its numbers are in
# table.yaml (row "example"). Schema: variants/8.3/README.md.
# Frame: x right, y up, metres; angles in degrees (ccw from x); the axis O of gear 3 at (0, 0).
task: "8.3"
variant: "example"
title: "Shaft 1 with gear 2, gear 3 with the crank OA, connecting rod AB, slider B held by a spring"
picture: >-
  A load Q hangs on a thread wound on shaft 1 (radius r1). Gear 2 (radius r2) on the same shaft
  meshes with gear 3 (radius r3) to its right; the crank OA (length l) is rigidly fixed to gear 3
  and points up and to the left. The connecting rod AB runs up and to the right from A to the
  slider B, which moves in a horizontal guide; a horizontal spring to the left of B, compressed,
  pushes B to the right and holds the load.
configuration:
  - "the rod AB is inclined at α = 30° to the horizontal guide of the slider B (up to the right)"
  - "the angle OAB between the crank and the rod is β = 90°, so the crank OA points at 120° (up to the left)"
  - "the load hangs on the right of shaft 1; gear 3 is to the right of gear 2"
assumptions:
  - "The mechanism is in a vertical plane: the load Q hangs (its weight does work); the weights G1 of the shaft, G3 of gear 3 and G4 of the slider do no work (fixed axes, horizontal guide), and those of OA and AB are neglected."
  - "The spring is horizontal, to the left of B, compressed by h (its force c·h pushes B to the right)."
  - "The length of the rod AB is not given; 60 cm is drawn (it does not change h: only the angles α, β matter)."
reasoning: >-
  Rebuilt from the book's solution: the load's displacement δs_Q turns shaft 1 by δs_Q/r1, the
  contact point K moves (r2/r1) δs_Q, gear 3 and the crank turn by r2 δs_Q/(r1 r3), A moves
  δs_A = l r2 δs_Q/(r1 r3) at right angles to OA, i.e. along AB (β = 90°), and B moves
  δs_B = δs_A / cos α (projections on AB are equal; the book's PB/PA = 1/cos 30°). Then
  Q δs_Q − c h δs_B = 0 gives h = Q r1 r3 cos α/(c r2 l) = 100·0.2·0.1·0.8660/(500·0.4·0.5) m
  = 1.732 cm (the book prints 1.74 cm: a slip). The rod's length cancels.
hand: "Q*r1*r3*cos(alpha*pi/180)/(c*r2*l)"
assumed:
  AB: {value: 60, unit: cm, why: "not given; any length gives the same h (only α and β matter)", changes_answer: false}
scene:
  title: "8.3 worked example"
  parameters: {Q: N, c: N/m, h: m, r1: m, r2: m, r3: m, l: m, AB: m, alpha: deg, beta: deg}
  coordinates: [q]
  vertical: true
  bodies:
    - {name: "1", mass: 0, shape: disk, radius: r2}
    - {name: "3", mass: 0, shape: disk, radius: r3}
    - {name: "Q", mass: Q/g}
    - {name: "B", mass: 0}
    - {name: "AB", mass: 0, shape: rod, length: AB}
  connections:
    - {kind: fixed, body: "3", x: 0, y: 0}
    - {kind: fixed, body: "1", x: -(r2 + r3), y: 0}
    - {kind: gear, a: "1", ra: r2, b: "3", rb: r3}
    # q: the drop of the load (m); the thread leaves the drum's right side vertically.
    - {kind: slides, body: "Q", x: -(r2 + r3) + r1, y: -l, angle: 270, coordinate: q}
    - kind: thread
      name: "1-Q"
      segments: [{a: {body: "1", radius: r1, side: left}, b: {body: "Q"}, angle: 270}]
    # Crank pin at 180° + α − β (= 120°); the guide through B: A's height plus AB sin α.
    - kind: crank_slider
      crank: "3"
      pin: l
      pin_angle: 180 + alpha - beta
      slider: "B"
      rod: "AB"
      length: AB
      x: 0
      y: l*sin((180 + alpha - beta)*pi/180) + AB*sin(alpha*pi/180)
      angle: 0
      side: 1
  forces:
    - {kind: spring, name: "F", body: "B", c: c, angle: 0, static_extension: -h}
