# Task 8.6, variant 12: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "12"
title: "Cart 2 pushed by P; block 1 on its rough top is pulled by load 3 hanging over a block at the cart's front"
picture: >-
  Cart 2 moves on a smooth horizontal floor; a horizontal force P pushes it to the right. Block 1
  lies on the cart's horizontal top (friction coefficient f). A thread tied to block 1 runs
  horizontally to the right, over the top of a weightless block B fixed at the cart's front edge,
  and down to load 3, which hangs against the cart's smooth front face (a vertical guide of the
  cart). x is the travel of the cart to the right, ξ the travel of block 1 to the right relative
  to the cart; at the start block 1 is at ξ = ξ0.
assumptions:
  - "The floor under the cart and the cart's front face are smooth; block B is weightless (the row gives no fourth body) and its bearing frictionless; the thread is weightless, inextensible, horizontal between block 1 and B."
  - "Load 3 moves along the cart's front face (it does not swing): it shares the cart's horizontal motion."
  - "The thread is horizontal, so block 1 presses on the cart with its weight: N = m1 g; the friction f m1 g opposes the block's sliding relative to the cart (the cart feels the reaction)."
  - "The system starts from rest with x = 0 and block 1 at ξ = ξ0; it then slides toward B (m3 g beats the friction and the inertia of the accelerating cart, P < 4 m g (1 - 2f))."
reasoning: >-
  The row gives three bodies without radii of gyration, a force P, friction f, and x (absolute),
  ξ (relative) with the initial position ξ0: the classic cart with a block on its rough top tied
  over a block at the cart's edge to a load hanging against the cart, the cart pushed by P.
  v2 = x', v1 = x' + ξ' (horizontal), v3 = (x', -ξ').
  T = m2 x'²/2 + m1 (x' + ξ')²/2 + m3 (x'² + ξ'²)/2 = m (4 x'² + 2 x' ξ' + (3/2) ξ'²).
  Q1 = P (friction is internal to cart and block, gravity vertical); Q2 = m3 g - f m1 g =
  m g (1 - 2f). Equations: 8 m x'' + 2 m ξ'' = P;  2 m x'' + 3 m ξ'' = m g (1 - 2f).
  Constant accelerations: x'' = (3P - 2 m g (1 - 2f))/(20 m), ξ'' = (4 m g (1 - 2f) - P)/(10 m);
  x = x'' t²/2, ξ = ξ0 + ξ'' t²/2. dynagrade solve 8.6 12 prints the same.
check_values: {m: 1.0, r: 0.1, P: 10.0, f: 0.1, xi0: 0.1}
law_horizon: 1.0
scene:
  title: "8.6 variant 12"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, P: N, f: ""}
  coordinates: [x, xi]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2}
    - {name: "3", mass: m3}
    - {name: B, mass: 0, shape: disk, radius: r}
  connections:
    - {kind: slides, body: "2", x: 0, y: 0, angle: 0, coordinate: x}
    - {kind: carried, body: B, carrier: "2", radius: 4*r, angle: 0}
    - {kind: slides, body: "1", carrier: "2", x: -2*r, y: r, angle: 0, coordinate: xi}
    - {kind: slides, body: "3", carrier: "2", x: 5*r, y: -4*r, angle: 270}
    - kind: thread
      name: "1-3"
      segments:
        - {a: {body: "1"}, b: {body: B, radius: r, side: left}, angle: 0}
        - {a: {body: B, radius: r, side: left}, b: {body: "3"}, angle: 270}
  forces:
    - {kind: force, body: "2", magnitude: P, angle: 0}
    - {kind: friction, body: "1", f: f}
