# Task 8.6, variant 8: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "8"
title: "Block 1 pushed along the rough horizontal deck of cart 2, which rolls on three wheels 3, 4, 5"
picture: >-
  Cart 2 stands on three wheels 3, 4, 5 (equal solid disks of radius r on axles fixed in the
  cart) which roll without slipping on a horizontal floor; x is the travel of the cart to the
  right. Block 1 lies on the rough horizontal deck of the cart (coefficient of friction f). At
  the start the cart is at rest and block 1 is pushed along the deck to the right with the
  velocity ξ̇0 relative to the cart; ξ is its travel along the deck relative to the cart.
assumptions:
  - "Wheels 3, 4 and 5 are solid homogeneous disks of radius r (no i given) rolling without slipping; rolling friction and friction in the axles are neglected (statement)."
  - "The deck of cart 2 is horizontal, so the normal force on block 1 is N = m1 g; the cart translates."
  - "The equations are written for block 1 sliding forwards (ξ̇ > 0), as it starts; they hold until the block stops relative to the cart."
reasoning: >-
  The row gives five masses (m2 = m3 = m4 = m5 = 2m), f, the coordinates x and ξ and the initial
  relative velocity ξ̇0 only: a block thrown along a moving body and dragging it by friction. The
  three equal masses m3 = m4 = m5 fit three equal wheels of the cart. Kinematics: v2 = ẋ, each
  wheel v = ẋ, ω = ẋ/r; v1 = ẋ + ξ̇. T = ½[(m1 + m2 + 3/2 (m3 + m4 + m5)) ẋ² + 2 m1 ẋξ̇ +
  m1 ξ̇²] = ½[12 m ẋ² + 2 m ẋξ̇ + m ξ̇²]. Friction F = f m1 g acts on the block against ξ̇ and on
  the cart forwards: in δξ its work is −f m g δξ, in δx the two cancel (Q_x = 0). Equations:
  12 m ẍ + m ξ̈ = 0;  m ẍ + m ξ̈ = −f m g. Uniform accelerations: ξ̈ = −12 f g/11,
  ẍ = f g/11; ξ = ξ̇0 t − 6 f g t²/11, x = f g t²/22, valid until ξ̇ = 0 at t = 11 ξ̇0/(12 f g).
check_values: {m: 1.0, r: 0.1, f: 0.1, xidot0: 4.0}
law_horizon: 1.0
scene:
  title: "8.6 variant 8"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, m5: kg, r: m, f: ""}
  coordinates: [x, xi]
  vertical: true
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2}
    - {name: "3", mass: m3, shape: disk, radius: r}
    - {name: "4", mass: m4, shape: disk, radius: r}
    - {name: "5", mass: m5, shape: disk, radius: r}
  connections:
    - {kind: slides, body: "2", x: 0, y: 2*r, angle: 0, coordinate: x}
    - {kind: slides, body: "1", carrier: "2", x: -2*r, y: 3*r, angle: 0, coordinate: xi}
    # the wheels roll on the floor (y = 0) and their axles move with the cart
    - {kind: rolls, body: "3", x: -4*r, y: r, angle: 0, radius: r}
    - {kind: rolls, body: "4", x: 0, y: r, angle: 0, radius: r}
    - {kind: rolls, body: "5", x: 4*r, y: r, angle: 0, radius: r}
    - {kind: attached, body: "3", to: "2", along: 0}
    - {kind: attached, body: "4", to: "2", along: 0}
    - {kind: attached, body: "5", to: "2", along: 0}
  forces:
    - {kind: friction, body: "1", f: f}
