# Task 8.6, variant 29: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; the centre of cart 2 drawn at (0, 0).
task: "8.6"
variant: "29"
title: "Cart 2 pushed by P; block 1 on its rough top pulled over block 3 by load 4 in its guide"
picture: >-
  Cart 2 slides on a smooth horizontal floor under a horizontal force P to the right. Block 1
  lies on the rough horizontal top of the cart; a horizontal thread runs from it to the left over
  the top of block 3, whose axle is fixed at the left end of the cart, and down from the left of
  block 3 to load 4, which moves in a smooth vertical guide of the cart. x is the travel of the
  cart to the right, ξ the travel of block 1 to the LEFT relative to the cart.
assumptions:
  - "Block 3 is a solid homogeneous disk of radius r (no radius of gyration given)."
  - "Block 1 slides on the cart's top with friction f (N = m1 g: the thread is horizontal and the cart moves horizontally); the floor and the vertical guide are smooth."
  - "x is the cart's absolute travel to the right, ξ the travel of block 1 to the left relative to the cart. At the start the cart moves at ẋ0 and block 1 is at rest on it; it then slides to the left relative to the cart (both the weight of load 4 and the push P drive it that way, m4 > f m1), and friction is written for that sense."
reasoning: >-
  The row gives four masses, one force P, f, the coordinates x (absolute) and ξ (relative) and
  the initial velocity ẋ0 of the absolute motion: a cart with a block sliding on its rough top
  (bodies 1 and 2), a block 3 on the cart and a load 4 hanging in a guide of the cart. Block 1
  moves at x' − ξ', load 4 at x' horizontally and ξ' down, ω3 = ξ'/r.
  2T = m2 x'² + m1 (x' − ξ')² + m3 x'² + (m3 r²/2)(ξ'/r)² + m4 (x'² + ξ'²)
  = m[8 x'² − 4 x'ξ' + 7/2 ξ'²]. Q_x = P (friction is internal between block 1 and the cart),
  Q_ξ = m4 g − f m1 g = mg(1 − 2f). Equations: 8m x'' − 2m ξ'' = P, −2m x'' + 7/2 m ξ'' =
  mg(1 − 2f): uniform accelerations x'' = (7P/2 + 2mg(1 − 2f))/(24m), ξ'' = (2P + 8mg(1 −
  2f))/(24m) > 0, so the sense of sliding holds. dynagrade solve 8.6 29 prints the same.
check_values: {m: 1.0, r: 0.1, P: 20.0, f: 0.1, xdot0: 0.5}
law_horizon: 1.0
scene:
  title: "8.6 variant 29"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, P: N, f: ""}
  coordinates: [x, xi]
  bodies:
    - {name: "2", mass: m2}
    - {name: "1", mass: m1}
    - {name: "3", mass: m3, shape: disk, radius: r}
    - {name: "4", mass: m4}
  connections:
    - {kind: slides, body: "2", x: 0, y: 0, angle: 0, coordinate: x}
    - {kind: slides, body: "1", carrier: "2", x: 2*r, y: r, angle: 180, coordinate: xi}
    - {kind: carried, body: "3", carrier: "2", radius: 2*r, angle: 180}
    - {kind: slides, body: "4", carrier: "2", x: -3*r, y: -3*r, angle: 270}
    - kind: thread
      name: "1-3-4"
      segments:
        - {a: {body: "1"}, b: {body: "3", radius: r, side: right}, angle: 180}
        - {a: {body: "3", radius: r, side: right}, b: {body: "4"}, angle: 270}
  forces:
    - {kind: force, body: "2", magnitude: P, angle: 0}
    - {kind: friction, body: "1", f: f}
