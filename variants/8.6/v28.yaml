# Task 8.6, variant 28: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; the centre of prism 2 drawn at (0, 0).
task: "8.6"
variant: "28"
title: "Block 1 and roller 3 joined by a rod on the smooth face of prism 2, which P pushes"
picture: >-
  Prism 2 slides on a smooth horizontal floor under a horizontal force P to the right. Its smooth
  face rises to the right at α = 30°. Block 1 slides on that face; a light rod parallel to the
  face joins it to the axle of a homogeneous roller 3 which rolls without slipping on the same
  face above the block. x is the travel of the prism to the right, ξ the travel of block 1 (and
  of the roller's axle) up the face relative to the prism.
assumptions:
  - "The face of prism 2 is plane and inclined at α = 30°; block 1 slides on it without friction (f not given); roller 3 is a solid homogeneous disk of radius r rolling on it without slipping."
  - "The rod joining block 1 to the roller's axle is light and parallel to the face; the prism slides on the floor without friction."
  - "x is the prism's absolute travel to the right, ξ the travel of block 1 up the face relative to the prism; at the start the prism is at rest and block 1 moves up the face at ξ̇0."
reasoning: >-
  The row gives bodies 1, 2, 3, one force P, no friction, the coordinates x (absolute) and ξ
  (relative) and the relative initial velocity ξ̇0: body 1 moves on body 2, which P moves over a
  smooth floor. Body 3 has no gyration radius: a solid roller, here moving with body 1 on the
  same face (its spin relative to the translating prism is ξ'/r). Block and roller centre move
  at x' along the floor plus ξ' at α: 2T = (m1 + m2 + m3) x'² + 2(m1 + m3) cos α x'ξ' +
  (m1 + 3 m3/2) ξ'² = m[5 x'² + 2√3 x'ξ' + 5/2 ξ'²]. Q_x = P, Q_ξ = −(m1 + m3) g sin α = −mg.
  Equations: 5m x'' + √3 m ξ'' = P, √3 m x'' + 5/2 m ξ'' = −mg: constant accelerations
  (x'' = (5P/2 + √3 mg)/(19m/2), ξ'' = −(√3 P + 5mg)/(19m/2)). dynagrade solve 8.6 28 prints the
  same.
check_values: {m: 1.0, r: 0.1, P: 20.0, xidot0: 1.0}
law_horizon: 1.0
assumed:
  alpha: {value: 30, unit: deg, why: "the face's drawn inclination (the figure is lost)", changes_answer: true}
scene:
  title: "8.6 variant 28"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, P: N, alpha: deg}
  coordinates: [x, xi]
  bodies:
    - {name: "2", mass: m2}
    - {name: "1", mass: m1}
    - {name: "3", mass: m3, shape: disk, radius: r}
  connections:
    - {kind: slides, body: "2", x: 0, y: 0, angle: 0, coordinate: x}
    - {kind: slides, body: "1", carrier: "2", x: -4*r, y: r, angle: alpha, coordinate: xi}
    # The roller's centre: 3r up the face from block 1 and r off the face.
    - {kind: rolls, body: "3", carrier: "2", angle: alpha, radius: r,
       x: "-4*r + 3*sqrt(3)*r/2 - r/2", y: "r + 3*r/2 + sqrt(3)*r/2"}
    - {kind: attached, body: "3", to: "1", along: alpha}
  forces:
    - {kind: force, body: "2", magnitude: P, angle: 0}
