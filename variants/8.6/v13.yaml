# Task 8.6, variant 13: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "13"
title: "Particle 1 in an inclined groove of cart 2; the cart is pulled by load 3 over a fixed block"
picture: >-
  Cart 2 stands on a smooth horizontal table. A straight smooth groove is cut in the cart at
  α = 30° to the horizontal, rising to the right; particle 1 moves in it (ξ: its travel up the
  groove from the drawn position). A horizontal thread tied to the cart runs to the right, over the
  top of a weightless block B fixed at the edge of the table, and down to load 3, which hangs on it.
  x is the travel of the cart to the right. In the groove the particle meets the viscous
  resistance R = -b v_r (v_r = ξ' its velocity relative to the cart; the cart feels -R).
assumptions:
  - "The groove is inclined at α = 30° (not given: the figure is lost) and is smooth: besides gravity only the viscous force R = -b v_r acts on the particle along it."
  - "The table under cart 2 is smooth; the block B at the edge of the table is weightless (the row gives no mass for it) and its bearing is frictionless; the thread is weightless and inextensible, horizontal between the cart and block B."
  - "Load 3 hangs vertically (it does not swing) and the cart does not tip over."
  - "x is the travel of the cart to the right, ξ the travel of the particle up the groove relative to the cart; both are measured from the drawn position, where the system is released with the particle moving up the groove at ξ'0 and the cart at rest."
reasoning: >-
  The row gives a particle 1 (the statement: it moves relative to body 2) with the viscosity b
  of its relative velocity, two more bodies 2 and 3 without radii of gyration, no P, M or f, and
  the coordinates x (absolute) and ξ (relative): a cart (x) with the particle in a straight groove
  (ξ), driven by a hanging load 3 (the only way body 3 can move with the cart without another
  degree of freedom). v1 = (x' + ξ' cos α, ξ' sin α), v2 = x', v3 = x' (down).
  T = (m2 + m3) x'²/2 + m1 (x'² + 2 x' ξ' cos α + ξ'²)/2 = (m/2)(6 x'² + √3 x' ξ' + ξ'²).
  Q1 = m3 g = 2 m g (the load descends by δx); Q2 = -m1 g sin α - b ξ' = -m g/2 - b ξ'.
  Equations: 6 m x'' + (√3/2) m ξ'' = 2 m g;  (√3/2) m x'' + m ξ'' = -m g/2 - b ξ'. Linear with
  constant coefficients and the damping on ξ only: eliminating x'', ξ'' + (8/7)(b/m) ξ' =
  -(4/21)(3 + √3) g, so ξ tends exponentially to a steady slide down the groove, and x follows
  by integrating x'' = g/3 - (√3/12) ξ'' twice, from x = ξ = 0, x' = 0, ξ' = ξ'0. dynagrade solve 8.6 13 prints the same A and right-hand sides.
check_values: {m: 1.0, r: 0.1, b: 2.0, xidot0: 1.0}
law_horizon: 1.0
assumed:
  alpha: {value: 30, unit: deg, why: "the groove's inclination (the figure is lost)", changes_answer: true}
scene:
  title: "8.6 variant 13"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, b: N*s/m, alpha: deg}
  coordinates: [x, xi]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2}
    - {name: "3", mass: m3}
    - {name: B, mass: 0, shape: disk, radius: r}
  connections:
    - {kind: slides, body: "2", x: 0, y: 0, angle: 0, coordinate: x}
    - {kind: slides, body: "1", carrier: "2", x: -r, y: 0, angle: alpha, coordinate: xi}
    - {kind: fixed, body: B, x: 5*r, y: -r}
    - {kind: slides, body: "3", x: 6*r, y: -5*r, angle: 270}
    - kind: thread
      name: "2-3"
      segments:
        - {a: {body: "2"}, b: {body: B, radius: r, side: left}, angle: 0}
        - {a: {body: B, radius: r, side: left}, b: {body: "3"}, angle: 270}
  forces:
    - {kind: viscous, body: "1", b: b, to: "2"}
