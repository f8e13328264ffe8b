# Task 8.6, variant 10: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "10"
title: "Cart 2 pushed along a smooth floor; block 1 on its rough deck is drawn forward by load 4 hanging from movable block 5"
picture: >-
  Cart 2 moves along a smooth horizontal floor (x, to the right); at the start it is pushed with
  the velocity ẋ0. Block 1 lies on the rough horizontal deck of the cart (coefficient f). A
  horizontal thread from block 1 runs forward over block 3 (axle at the front edge of the cart),
  down, under the movable block 5 and up to a bracket of the cart. Load 4 hangs from the axle of
  block 5; block 5 and load 4 move in a smooth vertical guide on the front of the cart. ξ is the
  travel of block 1 along the deck relative to the cart (forwards); block 5 and load 4 descend
  ξ/2 relative to the cart.
assumptions:
  - "Blocks 3 and 5 are solid homogeneous disks of radius r (no i given); the thread does not slip on them; its branches at block 5 are vertical."
  - "The deck is horizontal: N = m1 g on block 1. The floor is smooth (no friction under the cart)."
  - "Block 5 and load 4 are held in a smooth vertical guide of the cart (their thread branches stay vertical while the cart accelerates); load 4 hangs rigidly from the axle of block 5."
  - "The equations are written for block 1 sliding forwards on the deck (ξ̇ > 0), the sense in which it starts: the pull (m4 + m5) g/2 = 1.5 mg exceeds the friction f m1 g = 2 f mg."
reasoning: >-
  The row gives five masses, f, the coordinates x and ξ and the initial velocity ẋ0 of the
  cart: a body sliding with friction on a moving body. For the friction to matter the block must
  really slide relative to the cart, so it is drawn by a load hanging at the front of the cart;
  with masses m3 = m5 = m and m4 = 2m the load hangs from a movable block 5 (a thread over block
  3, under block 5, to the cart). Kinematics: v1 = ẋ + ξ̇ (horizontal), ω3 = ξ̇/r; block 5 and
  load 4: v² = ẋ² + ξ̇²/4, ω5 = ξ̇/(2r). T = ½[(m1 + m2 + m3 + m4 + m5) ẋ² + 2 m1 ẋξ̇ + (m1 +
  m3/2 + m4/4 + 3 m5/8) ξ̇²] = ½[8 m ẋ² + 4 m ẋξ̇ + 27/8 m ξ̇²]. Q_x = 0 (the friction on the
  block and its reaction on the cart cancel in δx; gravity is vertical), Q_ξ = (m4 + m5) g/2 −
  f m1 g = m g (3/2 − 2f). Equations: 8 m ẍ + 2 m ξ̈ = 0;  2 m ẍ + 27/8 m ξ̈ = m g (3/2 − 2f).
  Uniform accelerations: ξ̈ = 8 g (3/2 − 2f)/23, ẍ = −ξ̈/4; x = ẋ0 t − ξ/4.
check_values: {m: 1.0, r: 0.1, f: 0.1, xdot0: 1.0}
law_horizon: 1.0
scene:
  title: "8.6 variant 10"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, m5: kg, r: m, f: ""}
  coordinates: [x, xi]
  vertical: true
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2}
    - {name: "3", mass: m3, shape: disk, radius: r}
    - {name: "4", mass: m4}
    - {name: "5", mass: m5, shape: disk, radius: r}
    - {name: bracket, mass: 0}
  connections:
    - {kind: slides, body: "2", x: 0, y: 0, angle: 0, coordinate: x}
    - {kind: slides, body: "1", carrier: "2", x: -4*r, y: r, angle: 0, coordinate: xi}
    - {kind: carried, body: "3", carrier: "2", radius: 4*r, angle: 0}
    - {kind: carried, body: bracket, carrier: "2", radius: 7*r, angle: 0, rigid: true}
    - {kind: slides, body: "5", carrier: "2", x: 6*r, y: -5*r, angle: 270, rotates: true}
    - {kind: slides, body: "4", carrier: "2", x: 6*r, y: -9*r, angle: 270}
    - {kind: attached, body: "5", to: "4", along: 270}
    - kind: thread
      name: "1-3-5"
      segments:
        - {a: {body: "1"}, b: {body: "3", radius: r, side: left}, angle: 0}
        - {a: {body: "3", radius: r, side: left}, b: {body: "5", radius: r, side: right}, angle: 270}
        - {a: {body: "5", radius: r, side: right}, b: {body: bracket}, angle: 90}
  forces:
    - {kind: friction, body: "1", f: f}
