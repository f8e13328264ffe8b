# Task 8.6, variant 4: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "4"
title: "Cart 2 on a smooth floor with an inclined tube; particle 1 slides down the tube against viscous resistance"
picture: >-
  Cart 2 moves along a smooth horizontal floor (x, to the right). A straight tube is fixed on the
  cart, inclined at α = 30° to the horizontal and falling to the right. Particle 1 moves inside
  the tube; ξ is its travel down the tube relative to the cart. The tube is smooth (f = 0), but a
  viscous medium (oil) in it resists the relative motion, R = −b ξ̇. At the start the cart is
  pushed to the right with the velocity ẋ0, the particle being at rest relative to the cart at
  the upper part of the tube.
assumptions:
  - "The tube is straight, fixed in cart 2 and inclined at α = 30° to the horizontal; the particle does not leave it."
  - "f = 0: no sliding friction in the tube or under the cart; the only resistance is the viscous force R = −b v_r of the velocity of particle 1 relative to cart 2 (both feel it)."
  - "The cart translates (its wheels are neglected: the cart is one body of mass m2)."
reasoning: >-
  'Body 1 is a particle', f = 0, a viscosity b of the relative velocity of bodies 1 and 2, x and
  ξ, and an initial velocity ẋ0 only: particle 1 moves relative to body 2, which moves freely
  along a smooth floor; the simplest such body 2 is a cart with a straight tube. The inclined
  tube lets gravity drive the relative motion (a horizontal tube would make m g idle). With e the
  tube's direction (cos 330°, sin 330°): v1² = ẋ² + √3 ẋξ̇ + ξ̇², T = ½[5 m ẋ² + √3 m ẋξ̇ + m ξ̇²].
  Q_x = 0 (the viscous forces on 1 and 2 cancel in δx), Q_ξ = m g sin30° − b ξ̇. Equations:
  5 m ẍ + (√3/2) m ξ̈ = 0;  (√3/2) m ẍ + m ξ̈ = m g/2 − b ξ̇. Linear with constant
  coefficients, damping through ξ alone: ξ̈ + (20 b/17m) ξ̇ = 10 g/17, ξ → exponential
  approach to the terminal relative speed g m/(2b); x = ẋ0 t − (√3/10) ξ.
check_values: {m: 1.0, r: 0.1, b: 3.0, xdot0: 1.0}
law_horizon: 2.0
assumed:
  alpha: {value: 30, unit: deg, why: "inclination of the tube to the horizontal (not given by the table)", changes_answer: true}
scene:
  title: "8.6 variant 4"
  parameters: {m1: kg, m2: kg, r: m, b: N*s/m, alpha: deg}
  coordinates: [x, xi]
  vertical: true
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2}
  connections:
    - {kind: slides, body: "2", x: 0, y: 0, angle: 0, coordinate: x}
    - {kind: slides, body: "1", carrier: "2", x: -3*r, y: 3*r, angle: "360 - alpha", coordinate: xi}
  forces:
    - {kind: viscous, body: "1", to: "2", b: b}
