# Task 8.6, variant 3: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
# The cage is hinged on the axle of the rolling wheel 2 (a moving point): its massless hub O
# moves with the axle and its rotation is the coordinate φ (`attached … coordinate: phi`).
task: "8.6"
variant: "3"
title: "Stepped wheel 2 rolls on a horizontal rail; cage 1 (moment M) hangs from its axle and carries disk 3"
picture: >-
  Wheel 2 (radius R2 = 2r, radius of gyration i2y = r√2) rolls without slipping along the top of
  a horizontal rail; x is the travel of its axle O to the right. Cage 1, a thin homogeneous rod
  OA = 4r, is hinged on the axle O and hangs down in front of the rail; the homogeneous disk 3
  (radius r) is fixed rigidly to its lower end A. The couple M acts on the cage
  counter-clockwise. φ is the angle of the cage from the downward vertical, counter-clockwise.
  The system starts from rest with the cage hanging vertically.
assumptions:
  - "Wheel 2 has radius R2 = 2r (larger than its radius of gyration r√2) and rolls without slipping; rolling friction and friction in the hinge O are neglected."
  - "The cage OA = 4r is a thin homogeneous rod hinged at its end O; body 3 is a solid homogeneous disk of radius r (no i3y given) welded to the cage with its centre at A."
  - "M is an external couple acting on the cage alone (the row: 'Moment M is applied at cage'); the mechanism is in a vertical plane."
  - "Because the cage turns in a vertical plane, its weight and the weight of disk 3 give terms in sin φ and the inertia couples ẋ and φ̇ through cos φ: the equations are nonlinear and have no closed-form solution; only the equations are asked for."
reasoning: >-
  Three masses, i2y of body 2, one moment M at the cage, coordinates φ and x, vertical plane:
  the cage (body 1, a rod) is hinged on a body moving along x; with i2y given body 2 is a wheel,
  so it rolls on a rail carrying the cage's hinge, and body 3 hangs at the end of the cage. The
  row forces the cage to turn in a vertical plane, so the equations are nonlinear (documented).
  Kinematics: ω2 = ẋ/(2r); the centre of the rod C1 and A move with v = ẋ i + ω × OC:
  v_C1² = ẋ² + 4r ẋφ̇ cos φ + 4 r² φ̇², v_A² = ẋ² + 8r ẋφ̇ cos φ + 16 r² φ̇². T = ½[(m2 + m2
  i2y²/R2² + m1 + m3) ẋ² + (4 m1 + 8 m3) r cos φ ẋφ̇ + (16 m1/3 + 16 m3 + m3/2) r² φ̇²] =
  ½[(3 + 1.5 + 1 + 2) m ẋ² + 20 m r cos φ ẋφ̇ + (115/3) m r² φ̇²] (J_O of the rod m (4r)²/3;
  disk 3: 2m (4r)² + 2m r²/2 = 33 m r²). Π = −(m1·2r + m3·4r) g cos φ = −10 m g r cos φ.
  Q_φ = M − 10 m g r sin φ, Q_x = 0. Equations: (115/3) m r² φ̈ + 10 m r cos φ ẍ = M −
  10 m g r sin φ;  10 m r cos φ φ̈ + 7.5 m ẍ − 10 m r sin φ φ̇² = 0.
check_values: {m: 1.0, r: 0.25, M: 5.0}
law_horizon: 1.0
assumed:
  R2: {value: "2*r", why: "radius of wheel 2, larger than its radius of gyration r√2", changes_answer: true}
scene:
  title: "8.6 variant 3"
  parameters: {m1: kg, m2: kg, m3: kg, i2y: m, r: m, R2: m, M: N*m}
  coordinates: [phi, x]
  vertical: true
  bodies:
    - {name: "1", mass: m1, shape: rod, length: 4*r}
    - {name: "2", mass: m2, shape: gyration, gyration: i2y, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: r}
    - {name: "O", mass: 0, shape: rod, length: 0}
  connections:
    - {kind: rolls, body: "2", x: 0, y: 0, angle: 0, radius: R2, coordinate: x}
    # the cage's hinge: a massless hub on the axle O (moves with it, turns with the cage)
    - {kind: slides, body: "O", x: 0, y: 0, angle: 0, rotates: true}
    - {kind: attached, body: "O", to: "2", along: 0, coordinate: phi}
    - {kind: carried, body: "1", carrier: "O", radius: 2*r, angle: 270, rigid: true}
    - {kind: carried, body: "3", carrier: "O", radius: 4*r, angle: 270, rigid: true}
  forces:
    - {kind: couple, body: "1", moment: M}
