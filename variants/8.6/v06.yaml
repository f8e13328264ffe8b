# Task 8.6, variant 6: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "6"
title: "Differential gear in a horizontal plane: cage 1 (moment M1) carries satellite 3 round the free central gear 2 (moment M2)"
picture: >-
  The mechanism lies in a horizontal plane. Central gear 2 (radius R2 = 3r, radius of gyration
  i2y = 2r) turns freely about the fixed vertical axle O; the couple M2 acts on it. Cage 1, a
  thin homogeneous rod OA = R2 + r = 4r, turns about the same axle O; the couple M1 acts on it.
  Satellite gear 3 (a solid disk of radius r) turns freely on the pin A at the end of the cage and
  meshes externally with gear 2. φ1 is the angle of the cage, φ2 the angle of gear 2, both
  counter-clockwise, as are M1 and M2.
assumptions:
  - "Gear 2 has radius R2 = 3r (its radius of gyration 2r must be smaller than its radius); satellite 3 is a solid homogeneous disk of radius r (no i3y given), so the cage OA = R2 + r = 4r."
  - "The cage is a thin homogeneous rod of length OA pivoted at its end O (moment of inertia m1 OA²/3); the gears mesh without slipping or loss; no friction in the bearings."
  - "The plane of the mechanism is horizontal (statement): gravity does no work. M1 and M2 are counter-clockwise, like φ1 and φ2."
reasoning: >-
  The row: three masses, a radius of gyration of body 2 only, two moments M1 (at the cage) and
  M2, absolute angles φ1, φ2 and a horizontal plane: a planetary (differential) gear whose cage
  1 and central gear 2 both turn freely and are driven by M1 and M2; body 3, a disk without i, is
  the satellite. Willis: R2 (ω2 − ω1) + r (ω3 − ω1) = 0, so ω3 = 4 φ̇1 − 3 φ̇2; v_A = 4r φ̇1.
  T = ½[J1 φ̇1² + J2 φ̇2² + m3 (4r)² φ̇1² + J3 ω3²] with J1 = m (4r)²/3, J2 = 2m (2r)² = 8 m r²,
  J3 = 3m r²/2: T = ½ m r²[(16/3 + 48 + 24) φ̇1² − 36 φ̇1φ̇2 + (8 + 27/2) φ̇2²]. Q1 = M1, Q2 = M2.
  Equations: (232/3) m r² φ̈1 − 18 m r² φ̈2 = M1;  −18 m r² φ̈1 + (43/2) m r² φ̈2 = M2. Linear with
  constant coefficients and no stiffness or damping: uniform angular accelerations from rest,
  φ1 = (129 M1 + 108 M2) t²/(16064 m r²), φ2 = (108 M1 + 464 M2) t²/(16064 m r²).
check_values: {m: 1.0, r: 0.1, M1: 2.0, M2: 1.0}
law_horizon: 1.0
assumed:
  R2: {value: "3*r", why: "radius of central gear 2, larger than its radius of gyration 2r", changes_answer: true}
scene:
  title: "8.6 variant 6"
  parameters: {m1: kg, m2: kg, m3: kg, i2y: m, r: m, R2: m, M1: N*m, M2: N*m}
  coordinates: [phi1, phi2]
  vertical: false
  bodies:
    - {name: "1", mass: m1, shape: rod, length: R2 + r}
    - {name: "2", mass: m2, shape: gyration, gyration: i2y, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: r}
    - {name: O, mass: 0, shape: rod, length: 0}
  connections:
    # the cage: a massless hub O turning about the axle, with rod 1 (its centre at OA/2) welded on
    - {kind: fixed, body: O, x: 0, y: 0, coordinate: phi1}
    - {kind: fixed, body: "2", x: 0, y: 0, coordinate: phi2}
    - {kind: carried, body: "1", carrier: O, radius: (R2 + r)/2, angle: 0, rigid: true}
    - {kind: carried, body: "3", carrier: O, radius: R2 + r, angle: 0}
    - {kind: gear, a: "2", ra: R2, b: "3", rb: r, carrier: O}
  forces:
    - {kind: couple, body: "1", moment: M1}
    - {kind: couple, body: "2", moment: M2}
