# Task 8.6, variant 21: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; the centre of cart 2 drawn at (-2r, 0), the axle of block 3 at (2r, 0).
task: "8.6"
variant: "21"
title: "Cart 2 with stepped block 3: load 1 on its top, load 4 in its vertical guide, roller 5 in tow"
picture: >-
  Cart 2 slides on a smooth horizontal floor. Load 1 lies on the smooth horizontal top of the
  cart; a horizontal thread runs from it to the right and is wound on the top of the large step
  (radius 2r) of block 3, whose axle is fixed in the cart. From the right of the small step
  (radius r) of block 3 a vertical thread goes down to load 4, which moves in a smooth vertical
  guide of the cart. A homogeneous roller 5 rolls on the floor behind the cart; its axle is pinned
  to the cart by a light horizontal drawbar. x is the travel of the cart to the right, ξ the
  travel of load 1 to the right relative to the cart.
assumptions:
  - "Block 3 is a stepped wheel with steps 2r (thread of load 1) and r (thread of load 4) and the radius of gyration i3y = r√2 given; roller 5 is a solid homogeneous disk of radius r."
  - "The cart, the top face and the vertical guide are smooth; roller 5 rolls without slipping; the drawbar is light and horizontal."
  - "x is the cart's absolute travel to the right, ξ the travel of load 1 to the right relative to the cart; at the start the cart moves at ẋ0 and nothing moves relative to it."
reasoning: >-
  The row gives five masses, the gyration of body 3 only, no forces, no friction: gravity drives
  the system through a hanging load, and the cart's motion x is the absolute coordinate, ξ the
  relative one of load 1 (bodies 1 and 2 of the statement's viscosity convention). A stepped block
  (i3y given) makes the steps differ: ω3 = ξ'/(2r), load 4 drops ξ/2 relative to the cart. The
  five bodies move with the cart horizontally, load 1 at x' + ξ', the roller turns at x'/r.
  T = (m/2)[(2 + 3 + 2 + 1 + 1/2 + 2) x'² + 2·2 x'ξ' + (2 + 3·2/4 + 2/4) ξ'²] = (m/2)[10.5 x'² +
  4 x'ξ' + 4 ξ'²]. Q_x = 0 (all forces vertical), Q_ξ = m4 g/2 = mg. Equations: 10.5 m x'' +
  2 m ξ'' = 0, 2 m x'' + 4 m ξ'' = mg, so ξ'' = 21g/76, x'' = -g/19: uniform accelerations,
  x = ẋ0 t - g t²/38, ξ = 21 g t²/152. dynagrade solve 8.6 21 prints the same.
check_values: {m: 1.0, r: 0.1, xdot0: 0.5}
law_horizon: 1.0
assumed:
  R3: {value: "2*r", why: "the large step of block 3 (i3y = r√2 lies between its steps r and 2r)", changes_answer: true}
scene:
  title: "8.6 variant 21"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, m5: kg, i3y: m, r: m, R3: m}
  coordinates: [x, xi]
  bodies:
    - {name: "2", mass: m2}
    - {name: "1", mass: m1}
    - {name: "3", mass: m3, shape: gyration, gyration: i3y}
    - {name: "4", mass: m4}
    - {name: "5", mass: m5, shape: disk, radius: r}
  connections:
    - {kind: slides, body: "2", x: -2*r, y: 0, angle: 0, coordinate: x}
    - {kind: slides, body: "1", carrier: "2", x: -3*r, y: 2*r, angle: 0, coordinate: xi}
    - {kind: carried, body: "3", carrier: "2", radius: 4*r, angle: 0}
    - {kind: slides, body: "4", carrier: "2", x: 3*r, y: -3*r, angle: 270}
    - {kind: rolls, body: "5", x: -6*r, y: -r, angle: 0, radius: r}
    - {kind: attached, body: "5", to: "2", along: 0}
    - kind: thread
      name: "1-3-4"
      segments:
        - {a: {body: "1"}, b: {body: "3", radius: R3, side: left}, angle: 0}
        - {a: {body: "3", radius: r, side: left}, b: {body: "4"}, angle: 270}
