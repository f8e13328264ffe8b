# Task 8.6, variant 14: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "14"
title: "Drum 2 (moment M) lifts load 3 and pulls prism 1; cylinder 4 rolls on the prism's inclined face"
picture: >-
  The drum 2 (radius r) turns about a fixed horizontal axle; a couple M (counter-clockwise)
  drives it; φ is its angle (counter-clockwise). A thread wound on the drum leaves its bottom
  horizontally to the left and is tied to prism 1, which slides on a smooth horizontal floor; a
  second thread, wound on the right of the drum, carries load 3 hanging below it. The prism's
  upper face rises to the right at α = 30°; the homogeneous cylinder 4 (radius r) rolls on it
  without slipping; ξ is the travel of the cylinder's centre up the face, relative to the prism.
assumptions:
  - "The drum and cylinder 4 are solid homogeneous disks of radius r (the table gives no radii of gyration); the face is inclined at α = 30° (not given: the figure is lost)."
  - "The floor under the prism is smooth; the threads are weightless, inextensible, do not slip on the drum; the thread to the prism is horizontal, the load's thread vertical."
  - "The cylinder rolls without slipping (rolling friction neglected) and stays on the face; the prism does not tip."
  - "At t = 0: φ = ξ = 0, the drum and the prism at rest, the cylinder rolling up the face at ξ'0 relative to the prism."
reasoning: >-
  The row gives four bodies without radii of gyration, one moment M, and the coordinates φ
  (absolute: the driven wheel) and ξ (relative: a body on a moving one), vertical plane: a drum
  turned by M moving a body 1 on which a cylinder rolls, the drum also lifting a load.
  Kinematics: v1 = r φ' (to the right), v3 = r φ' (up), cylinder 4: v = (r φ' + ξ' cos α, ξ' sin α),
  ω4 = -ξ'/r relative to the non-turning prism.
  T = (1/2)(m2 r²/2) φ'² + (1/2) m3 r² φ'² + (1/2) m1 r² φ'² + (1/2) m4 (r² φ'² + 2 r φ' ξ' cos α
      + ξ'²) + (1/2)(m4 r²/2)(ξ'/r)² = m (11/4 r² φ'² + √3 r φ' ξ' + 3/2 ξ'²).
  Q1 = M - m3 g r = M - m g r; Q2 = -m4 g sin α = -m g.
  Equations: (11/2) m r² φ'' + √3 m r ξ'' = M - m g r;  √3 m r φ'' + 3 m ξ'' = -m g.
  Constant accelerations: φ'' = 2(3M - (3 - √3) m g r)/(27 m r²),
  ξ'' = -((11 - 2√3) m g r + 2√3 M)/(27 m r); φ = φ'' t²/2, ξ = ξ'0 t + ξ'' t²/2.
  dynagrade solve 8.6 14 prints the same.
check_values: {m: 1.0, r: 0.1, M: 2.0, xidot0: 1.0}
law_horizon: 1.0
assumed:
  alpha: {value: 30, unit: deg, why: "the inclination of the prism's face (the figure is lost)", changes_answer: true}
scene:
  title: "8.6 variant 14"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, M: N*m, alpha: deg}
  coordinates: [phi, xi]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: r}
    - {name: "3", mass: m3}
    - {name: "4", mass: m4, shape: disk, radius: r}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0, coordinate: phi}
    - {kind: slides, body: "1", x: -6*r, y: -r, angle: 0}
    - {kind: slides, body: "3", x: r, y: -5*r, angle: 90}
    - {kind: rolls, body: "4", carrier: "1", x: -8*r, y: r, angle: alpha, radius: r, coordinate: xi}
    - kind: thread
      name: "1-2"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: r, side: right}, angle: 0}
    - kind: thread
      name: "2-3"
      segments:
        - {a: {body: "2", radius: r, side: left}, b: {body: "3"}, angle: 270}
  forces:
    - {kind: couple, body: "2", moment: M}
