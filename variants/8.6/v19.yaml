# Task 8.6, variant 19: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "19"
title: "Load 4 turns the step pulley 3 on cart 2 and drags block 1 along the cart's rough top"
picture: >-
  Cart 2 moves on a smooth horizontal floor; at the start it moves to the right at ẋ0. On the
  cart, to the right, the step pulley 3 (drums of radii r and R3 = 2r) turns about an axle fixed in
  the cart. A thread from the top of the small drum runs horizontally to the left to block 1, which
  lies on the cart's horizontal top with friction (coefficient f). Load 4 hangs on a thread wound
  on the right of the large drum and moves in a smooth vertical guide of the cart. x is the travel
  of the cart to the right, ξ the travel of block 1 to the right relative to the cart.
assumptions:
  - "Step pulley 3 has drums r and R3 = 2r (not given: the figure is lost; i3y = r√2 < 2r) and the radius of gyration i3y = r√2 of the table."
  - "The floor under the cart and the vertical guide of load 4 are smooth; the threads are weightless, inextensible, and do not slip on the drums; load 4 does not swing (the guide keeps it on the vertical)."
  - "The thread to block 1 is horizontal, so N = m1 g: friction f m1 g opposes the block's sliding relative to the cart (the cart feels the reaction)."
  - "At t = 0: x = ξ = 0, the cart moves at ẋ0, the block is at rest on the cart and starts to slide toward the pulley (2 m4 g > f m1 g)."
reasoning: >-
  The row gives four bodies, i3y of body 3 (a step pulley), friction f, ẋ0 and the coordinates x
  (absolute), ξ (relative), no force or moment: gravity drives, so a load falls on the moving body
  and pulls a rough block along it. Kinematics: v2 = v3 = x', ω3 = ξ'/r, v1 = x' + ξ' (along),
  load 4: x' across, 2ξ' down (relative).
  T = m2 x'²/2 + (m3 x'² + m3 i3² (ξ'/r)²)/2 + m1 (x' + ξ')²/2 + m4 (x'² + 4 ξ'²)/2
    = 4 m x'² + 2 m x' ξ' + 6 m ξ'².
  Q1 = 0 (gravity vertical, friction internal to cart and block); Q2 = 2 m4 g - f m1 g =
  2 m g (1 - f). Equations: 8 m x'' + 2 m ξ'' = 0;  2 m x'' + 12 m ξ'' = 2 m g (1 - f).
  Constant accelerations: ξ'' = (4/23) g (1 - f), x'' = -ξ''/4; x(t) = ẋ0 t - (g/46)(1 - f) t².
  dynagrade solve 8.6 19 prints the same.
check_values: {m: 1.0, r: 0.1, f: 0.1, xdot0: 1.0}
law_horizon: 1.0
assumed:
  R3: {value: "2*r", why: "the large drum of step pulley 3 (the figure is lost); i3y = r√2 < R3", changes_answer: true}
scene:
  title: "8.6 variant 19"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, i3y: m, r: m, R3: m, f: ""}
  coordinates: [x, xi]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2}
    - {name: "3", mass: m3, shape: gyration, gyration: i3y, radius: R3}
    - {name: "4", mass: m4}
  connections:
    - {kind: slides, body: "2", x: 0, y: 0, angle: 0, coordinate: x}
    - {kind: carried, body: "3", carrier: "2", radius: 3*r, angle: 0}
    - {kind: slides, body: "1", carrier: "2", x: -2*r, y: r, angle: 0, coordinate: xi}
    - {kind: slides, body: "4", carrier: "2", x: 3*r + R3, y: -5*r, angle: 270}
    - kind: thread
      name: "1-3"
      segments:
        - {a: {body: "1"}, b: {body: "3", radius: r, side: left}, angle: 0}
    - kind: thread
      name: "3-4"
      segments:
        - {a: {body: "3", radius: R3, side: left}, b: {body: "4"}, angle: 270}
  forces:
    - {kind: friction, body: "1", f: f}
