# Task 8.6, variant 18: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "18"
title: "A winch 5 on cart 2 (wheels 3, 4) pulls block 1 along the cart's rough top"
picture: >-
  Cart 2 runs on two wheels 3 and 4 (rear and front) along a horizontal floor. On the cart, to
  the right, the drum 5 of a winch turns about an axle fixed in the cart; a couple M (counter-clockwise)
  drives it. A thread wound on the drum leaves its bottom horizontally to the left and is tied to
  block 1, which lies on the cart's horizontal top with friction (coefficient f). x is the travel
  of the cart to the right, ξ the travel of block 1 to the right relative to the cart.
assumptions:
  - "Wheels 3, 4 and drum 5 are solid homogeneous disks of radius r (the table gives no radii of gyration); the wheels roll on the floor without slipping (rolling friction and bearing resistance neglected)."
  - "The thread is horizontal between the block and the bottom of the drum, so the block presses on the cart with its weight: N = m1 g, the friction force is f m1 g against the block's sliding relative to the cart (the cart feels the reaction)."
  - "The couple M is exerted by a motor mounted on the cart (its reaction turns nothing: the cart translates); it winds the thread, so block 1 slides toward the drum."
  - "The system starts from rest at x = ξ = 0."
reasoning: >-
  The row gives five bodies, a moment M, friction f, no P, no b, and x (absolute), ξ (relative):
  a cart on wheels with a block sliding on it with friction, pulled by a winch the moment drives.
  Kinematics: v2 = v3 = v4 = v5 = x', ω3 = ω4 = x'/r, ω5 = ξ'/r (counter-clockwise), v1 = x' + ξ'.
  T = m2 x'²/2 + 2·(3/4) m x'² + (m5 x'²/2 + (m5 r²/2)(ξ'/r)²/2) + m1 (x' + ξ')²/2
    = 5 m x'² + 2 m x' ξ' + (7/4) m ξ'².
  Friction and the winch's thread are internal to the pair cart-block along x: Q1 = 0;
  Q2 = M/r - f m1 g = M/r - 2 f m g (block sliding toward the drum, M/r > 2 f m g).
  Equations: 10 m x'' + 2 m ξ'' = 0;  2 m x'' + (7/2) m ξ'' = M/r - 2 f m g. Linear with constant
  coefficients: uniform accelerations, ξ'' = (10/31)(M/(m r) - 2 f g), x'' = -ξ''/5 (the cart
  recoils to the left). dynagrade solve 8.6 18 prints the same.
check_values: {m: 1.0, r: 0.1, M: 1.0, f: 0.1}
law_horizon: 1.0
scene:
  title: "8.6 variant 18"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, m5: kg, r: m, M: N*m, f: ""}
  coordinates: [x, xi]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2}
    - {name: "3", mass: m3, shape: disk, radius: r}
    - {name: "4", mass: m4, shape: disk, radius: r}
    - {name: "5", mass: m5, shape: disk, radius: r}
  connections:
    - {kind: slides, body: "2", x: 0, y: 4*r, angle: 0, coordinate: x}
    - {kind: rolls, body: "3", x: -3*r, y: r, angle: 0, radius: r}
    - {kind: attached, body: "3", to: "2", along: 0}
    - {kind: rolls, body: "4", x: 3*r, y: r, angle: 0, radius: r}
    - {kind: attached, body: "4", to: "2", along: 0}
    - {kind: carried, body: "5", carrier: "2", radius: 3*r, angle: 0}
    - {kind: slides, body: "1", carrier: "2", x: -2*r, y: 3*r, angle: 0, coordinate: xi}
    - kind: thread
      name: "1-5"
      segments:
        - {a: {body: "1"}, b: {body: "5", radius: r, side: right}, angle: 0}
  forces:
    - {kind: couple, body: "5", moment: M}
    - {kind: friction, body: "1", f: f}
