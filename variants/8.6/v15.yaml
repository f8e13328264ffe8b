# Task 8.6, variant 15: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "15"
title: "Belt conveyor: pulley 2 (moment M) drives the belt over pulley 3; cylinder 1 rolls on the belt, pushed by P"
picture: >-
  Two equal pulleys 2 (left) and 3 (right), of radius r, turn about fixed horizontal axles 8r
  apart; a weightless belt runs round them, its upper and lower runs horizontal. A couple M
  (counter-clockwise) drives pulley 2; φ is its angle (counter-clockwise), so the upper run moves
  to the left at r φ'. The homogeneous cylinder 1 (radius r) lies on the upper run and rolls on it
  without slipping; a horizontal force P to the right acts at its axle. x is the travel of the
  cylinder's axle to the right (absolute).
assumptions:
  - "The belt is weightless (the table's note), inextensible, does not slip on the pulleys, and its upper run stays straight and horizontal under the cylinder (it is tight, or slides on a smooth support plate)."
  - "Pulleys 2, 3 and cylinder 1 are solid homogeneous disks of radius r (the table gives no radii of gyration and no radii: equal pulleys, so the belt turns them at the same rate)."
  - "The cylinder rolls on the belt without slipping (rolling friction neglected); bearing resistance is neglected. The weights do no work (every centre moves horizontally)."
  - "The system starts from rest at φ = x = 0."
reasoning: >-
  The row gives three bodies, a force P and a moment M, the coordinates φ (a turning wheel) and x
  (a translation), and the note 'neglect the mass of the belt': a belt drive whose belt carries a
  body that can still move along it, the cylinder rolling on the belt (a classic conveyor problem).
  Kinematics: the belt moves at v_b = -r φ' (upper run, to the left for φ' > 0); ω3 = φ'; the
  cylinder rolls on the belt: its lowest point moves with it, x' + r ω1 = v_b, ω1 = -(x' + r φ')/r.
  T = (1/2)(m2 r²/2) φ'² + (1/2)(m3 r²/2) φ'² + (1/2) m1 x'² + (1/2)(m1 r²/2) ω1²
    = m (3/2 r² φ'² + 3/2 r φ' x' + 9/4 x'²).
  Q1 = M, Q2 = P. Equations: 3 m r² φ'' + (3/2) m r x'' = M;  (3/2) m r φ'' + (9/2) m x'' = P.
  Constant accelerations (Δ = (27/2 - 9/4) m² r² = (45/4) m² r²): φ'' = (6M - 2Pr)/(15 m r²), x'' = (4 P r - 2 M)/(15 m r). dynagrade solve 8.6 15 prints the same.
check_values: {m: 1.0, r: 0.1, P: 10.0, M: 1.0}
law_horizon: 1.0
scene:
  title: "8.6 variant 15"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, P: N, M: N*m}
  coordinates: [phi, x]
  bodies:
    - {name: "1", mass: m1, shape: disk, radius: r}
    - {name: "2", mass: m2, shape: disk, radius: r}
    - {name: "3", mass: m3, shape: disk, radius: r}
    - {name: belt, mass: 0}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0, coordinate: phi}
    - {kind: fixed, body: "3", x: 8*r, y: 0}
    # a point of the upper run of the belt (weightless), under the cylinder
    - {kind: slides, body: belt, x: 4*r, y: r, angle: 0}
    - {kind: slides, body: "1", x: 4*r, y: 2*r, angle: 0, rotates: true, coordinate: x}
    - kind: thread
      name: belt
      segments:
        - {a: {body: "2", radius: r, side: left}, b: {body: belt}, angle: 0}
        - {a: {body: belt}, b: {body: "3", radius: r, side: left}, angle: 0}
    # rolling without slipping on the moving run: the cylinder's lowest point moves with the belt
    - kind: thread
      name: contact
      segments:
        - {a: {body: belt}, b: {body: "1", radius: r, side: right}, angle: 0}
  forces:
    - {kind: couple, body: "2", moment: M}
    - {kind: force, body: "1", magnitude: P, angle: 0}
