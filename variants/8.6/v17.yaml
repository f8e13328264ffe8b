# Task 8.6, variant 17: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "17"
title: "Particle 1 on the smooth inclined face of prism 2, which the force P pushes along a smooth floor"
picture: >-
  Prism 2 lies on a smooth horizontal floor; its right face is inclined at α = 30° to the
  horizontal (it rises to the left). Particle 1 moves on this face (ξ: its travel up the face,
  relative to the prism, from the drawn position ξ = ξ0). A horizontal constant force P pushes the
  prism to the right (x: the prism's travel to the right). Between the particle and the face acts
  the viscous resistance R = -b v_r (v_r = ξ' the particle's velocity relative to the prism; the
  prism feels -R).
assumptions:
  - "The face is inclined at α = 30° (not given: the figure is lost); the table's f = 0: the face and the floor are smooth, the only resistance is the viscous force R = -b v_r."
  - "The particle stays on the face (the prism pushed to the right presses the face against it) and the prism does not tip."
  - "x is the travel of the prism to the right, ξ the travel of the particle up the face relative to the prism; the system starts from rest with x = 0 and the particle at ξ = ξ0 up the face."
reasoning: >-
  The row gives a particle 1 with viscosity b of its relative motion, the body 2 carrying it,
  the force P and f = 0 (a smooth face), coordinates x (absolute) and ξ (relative): the classic
  prism on a smooth floor with a point sliding on its face, the prism pushed by P. With the face
  rising to the left, v1 = (x' - ξ' cos α, ξ' sin α), v2 = x'.
  T = m2 x'²/2 + m1 (x'² - 2 x' ξ' cos α + ξ'²)/2 = (m/2)(4 x'² - √3 x' ξ' + ξ'²).
  Q1 = P; Q2 = -m1 g sin α - b ξ' = -m g/2 - b ξ'.
  Equations: 4 m x'' - (√3/2) m ξ'' = P;  -(√3/2) m x'' + m ξ'' = -m g/2 - b ξ'. Linear with
  constant coefficients, damping on ξ only: eliminating x'', ξ'' + (16/13)(b/m) ξ' =
  (2√3 P/m - 8 g)/13 (with P = 30 N, m = 1 kg the particle is driven up the face); then
  x'' = P/(4m) + (√3/8) ξ'' integrates twice; ξ0 enters through ξ(0) = ξ0. dynagrade solve 8.6 17
  prints the same equations.
check_values: {m: 1.0, r: 0.1, P: 30.0, b: 3.0, xi0: 0.2}
law_horizon: 1.0
assumed:
  alpha: {value: 30, unit: deg, why: "the inclination of the prism's face (the figure is lost)", changes_answer: true}
scene:
  title: "8.6 variant 17"
  parameters: {m1: kg, m2: kg, r: m, P: N, b: N*s/m, alpha: deg}
  coordinates: [x, xi]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2}
  connections:
    - {kind: slides, body: "2", x: 0, y: 0, angle: 0, coordinate: x}
    - {kind: slides, body: "1", carrier: "2", x: 2*r, y: r, angle: 180 - alpha, coordinate: xi}
  forces:
    - {kind: force, body: "2", magnitude: P, angle: 0}
    - {kind: viscous, body: "1", b: b, to: "2"}
