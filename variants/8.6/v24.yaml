# Task 8.6, variant 24: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; the centre of body 2 drawn at (0, 0).
task: "8.6"
variant: "24"
title: "Particle 1 in an inclined tube of body 2, which P pushes over the floor with roller 3 in tow"
picture: >-
  Body 2 slides on a smooth horizontal floor under a horizontal force P to the right. A straight
  tube fixed in body 2 rises to the right at α = 30° to the horizontal; particle 1 moves in it,
  resisted by the viscous force R = −b v of its velocity relative to the tube. A homogeneous
  roller 3 rolls on the floor behind body 2; its axle is pinned to body 2 by a light horizontal
  drawbar. x is the travel of body 2 to the right, ξ the travel of the particle up the tube; at
  the start the particle is at ξ0 from the drawn point of the tube and everything is at rest.
assumptions:
  - "The tube is straight and inclined at α = 30°, fixed in body 2; there is no sliding friction in it (f not given), only the viscous resistance R = −b v of the relative velocity."
  - "Roller 3 is a solid homogeneous disk of radius r rolling without slipping; the drawbar is light and horizontal; body 2 slides without friction."
  - "x is the absolute travel of body 2 to the right, ξ the particle's travel up the tube relative to it."
reasoning: >-
  'Body 1 is a particle' with viscosity b of its velocity relative to body 2 and the relative
  coordinate ξ: a particle moving in a tube of body 2, which P moves over a smooth floor (x
  absolute). Body 3 has a mass and no gyration radius: a solid roller, here towed by body 2
  (ω3 = x'/r). The particle's velocity is x' along the floor plus ξ' at α:
  2T = (m2 + 3 m3/2 + m1) x'² + 2 m1 cos α x'ξ' + m1 ξ'² = m[11/2 x'² + √3 x'ξ' + ξ'²].
  Q_x = P (the viscous force is internal: it does no work in δx), Q_ξ = −m1 g sin α − b ξ'
  = −mg/2 − b ξ'. Equations: 11/2 m x'' + (√3/2) m ξ'' = P, (√3/2) m x'' + m ξ'' = −mg/2 − b ξ'.
  Linear with the damping on ξ alone: ξ obeys ξ'' + (22/19)(b/m) ξ' = const, so the laws are
  exponentials plus a drift, with ξ(0) = ξ0. dynagrade solve 8.6 24 prints the same.
check_values: {m: 1.0, r: 0.1, P: 20.0, b: 3.0, xi0: 0.2}
law_horizon: 2.0
assumed:
  alpha: {value: 30, unit: deg, why: "the tube's drawn inclination (the figure is lost)", changes_answer: true}
scene:
  title: "8.6 variant 24"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, P: N, b: N*s/m, alpha: deg}
  coordinates: [x, xi]
  bodies:
    - {name: "2", mass: m2}
    - {name: "1", mass: m1}
    - {name: "3", mass: m3, shape: disk, radius: r}
  connections:
    - {kind: slides, body: "2", x: 0, y: 0, angle: 0, coordinate: x}
    - {kind: slides, body: "1", carrier: "2", x: r, y: 2*r, angle: alpha, coordinate: xi}
    - {kind: rolls, body: "3", x: -5*r, y: -r, angle: 0, radius: r}
    - {kind: attached, body: "3", to: "2", along: 0}
  forces:
    - {kind: force, body: "2", magnitude: P, angle: 0}
    - {kind: viscous, body: "1", to: "2", b: b}
