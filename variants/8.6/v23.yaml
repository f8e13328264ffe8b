# Task 8.6, variant 23: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; the end of the thread on cart 2 at (5r, 0).
task: "8.6"
variant: "23"
title: "Block 1 on the rough top of cart 2, pulled over block 3 by the movable block 4 with load 5"
picture: >-
  Cart 2 slides on a smooth horizontal floor. Block 1 lies on the rough horizontal top of the
  cart; a horizontal thread runs from it to the right over the top of block 3, whose axle is fixed
  in the cart, down from the right of block 3, under the movable block 4 and up again to a point
  of the cart. Block 4 moves in a smooth vertical guide of the cart; load 5 hangs from its axle.
  x is the travel of the cart to the right, ξ the travel of block 1 to the right relative to the
  cart.
assumptions:
  - "Blocks 3 and 4 are solid homogeneous disks of radius r (no radius of gyration given); the branches of the thread at block 4 are vertical."
  - "Block 1 slides on the cart's top with friction f (N = m1 g: the thread is horizontal and the cart moves horizontally); the floor and the guide are smooth."
  - "x is the cart's absolute travel to the right, ξ the travel of block 1 to the right relative to the cart; at the start block 1 slides to the right relative to the cart at ξ̇0 > 0, the cart is at rest; friction is written for that sense."
reasoning: >-
  The row gives five masses, f and the relative initial velocity ξ̇0, no forces: gravity drives
  block 1 over the rough top of the moving cart 2 (x absolute, ξ relative of bodies 1 and 2).
  Two blocks without gyration radii and a heavy fifth mass make a movable block 4 carrying load 5
  (it drops ξ/2 relative to the cart, ω3 = ξ'/r, ω4 = ξ'/(2r)). Everything but block 1 moves
  with the cart horizontally. 2T/m = (1 + 1 + 1 + 3 + 2) x'² + 2·2 x'ξ' + (2 + 1/2 + 1/4 + 1/8 +
  3/4) ξ'² = 8 x'² + 4 x'ξ' + 29/8 ξ'². Q_x = 0 (friction is internal: block 1 and the cart feel
  opposite forces), Q_ξ = (m4 + m5) g/2 − f m1 g = 2mg(1 − f). Equations: 8m x'' + 2m ξ'' = 0,
  2m x'' + 29/8 m ξ'' = 2mg(1 − f): ξ'' = 32g(1 − f)/50, x'' = −ξ''/4 (uniform accelerations).
  dynagrade solve 8.6 23 prints the same.
check_values: {m: 1.0, r: 0.1, f: 0.1, xidot0: 0.5}
law_horizon: 1.0
scene:
  title: "8.6 variant 23"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, m5: kg, r: m, f: ""}
  coordinates: [x, xi]
  bodies:
    - {name: "2", mass: m2}
    - {name: "1", mass: m1}
    - {name: "3", mass: m3, shape: disk, radius: r}
    - {name: "4", mass: m4, shape: disk, radius: r}
    - {name: "5", mass: m5}
  connections:
    - {kind: slides, body: "2", x: 5*r, y: 0, angle: 0, coordinate: x}
    - {kind: slides, body: "1", carrier: "2", x: -2*r, y: r, angle: 0, coordinate: xi}
    - {kind: carried, body: "3", carrier: "2", radius: 3*r, angle: 180}
    - {kind: slides, body: "4", carrier: "2", x: 4*r, y: -4*r, angle: 270, rotates: true}
    - {kind: slides, body: "5", carrier: "2", x: 4*r, y: -6*r, angle: 270}
    - kind: thread
      name: "1-3-4-2"
      segments:
        - {a: {body: "1"}, b: {body: "3", radius: r, side: left}, angle: 0}
        - {a: {body: "3", radius: r, side: left}, b: {body: "4", radius: r, side: right}, angle: 270}
        - {a: {body: "4", radius: r, side: right}, b: {body: "2"}, angle: 90}
    - kind: thread
      name: "4-5"
      segments:
        - {a: {body: "4"}, b: {body: "5"}, angle: 270}
  forces:
    - {kind: friction, body: "1", f: f}
